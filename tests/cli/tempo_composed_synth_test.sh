#!/bin/bash
# dancecut tempo on dances composed from a synthetic library (issue 14: the target tempo within
# 1 BPM, count 0 within 1/4 beat), slow targets. Four `dancecut synth` takes at 100-136 BPM
# (their grids estimated by compose) composed to 64 counts at 80 and 90 BPM from 1 s. The
# estimate doubles these dances (off-beats as strong as beats) and the feet halve them back; until
# session 10 count 0's margin before the dance start (0.15 beat) stayed the doubled tempo's, so the
# beat on count 0, 0.11 beat before the start the estimate reads, was left out and count 0 read
# 0.89 beat late (docs/tempo.md, "The octave and the comb on composed dances").
source "$(dirname "$0")/lib.sh"
source "$(dirname "$0")/tempo_read_back.sh"
takes=()
for s in 1 2 3 4; do
  expect_exit 0 "$DC" synth -q -o "$TMP/take$s.bvh" --bpm $((88 + 12 * s)) --fps 60 --phrases 4 --seed $((80 + s)) \
    --jitter 1 --wobble 0.05 --start 2 || { fail "synth take $s"; finish; }
  takes+=("$TMP/take$s.bvh")
done
for bpm in 80 90; do
  expect_exit 0 "$DC" compose "${takes[@]}" --target-bpm $bpm --counts 64 --target-start 1 --seed 1 -o "$TMP/c$bpm.bvh" -q \
    || { fail "compose at $bpm BPM"; continue; }
  expect_tempo_read_back "$TMP/c$bpm.bvh" "$bpm" "$bpm BPM"
done
finish
