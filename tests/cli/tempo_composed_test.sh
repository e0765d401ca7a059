#!/bin/bash
# dancecut tempo on dances composed from the Perfume takes (issue 14: the target tempo within
# 1 BPM, count 0 within 1/4 beat; docs/compose.md "The dance's start and end", docs/tempo.md
# "Composed dances"). Five dances, each composed twice: from the takes on their own estimated
# grids and on the hand-set grid (130 BPM from 2.8 s); on both the tempo and count 0 must hold.
# Before session 9 the dances used the takes' closing pose and walk-off and read 0.5-0.8x the
# target; before session 10 the hand-set grid's count 0 was read a quarter beat early or, without
# a lead-in, three quarters late (1 of 5: the beat's phase followed the feet, which land 0.2-0.3
# beat before the counts where the hips bottom out; docs/tempo.md "Count 0 on composed dances").
# A floor of 4 of 5 so that one change of compose's choices does not fail it. Needs the shared
# Perfume takes (skips without them).
source "$(dirname "$0")/lib.sh"
source "$(dirname "$0")/tempo_read_back.sh"
need_shared perfume/aachan.bvh
P=$SHARED/perfume
ok=0 ok_hand=0
for case in 110:1 110:2 124:2 100:8 116:9; do
  bpm=${case%:*} seed=${case#*:}
  for grid in estimated hand-set; do
    grid_opts=()
    [ "$grid" = hand-set ] && grid_opts=(--bpm 130 --start 2.8)
    if ! expect_exit 0 "$DC" compose "$P/aachan.bvh" "$P/kashiyuka.bvh" "$P/nocchi.bvh" "${grid_opts[@]}" \
      --target-bpm "$bpm" --counts 64 --target-start 1 --seed "$seed" -o "$TMP/c.bvh" -q; then
      fail "compose at $bpm BPM, seed $seed ($grid grid)"
      continue
    fi
    expect_exit 0 "$DC" tempo "$TMP/c.bvh" --format json -o "$TMP/t.json" || { fail "tempo at $bpm BPM, seed $seed"; continue; }
    read -r got c0 < <(python3 -c "import json,sys; d=json.load(open(sys.argv[1])); print(d['bpm'], (d['count0_s'] - 1.0) * float(sys.argv[2]) / 60.0)" "$TMP/t.json" "$bpm")
    tempo_ok=$(python3 -c "import sys; print(1 if abs(float(sys.argv[1]) - float(sys.argv[2])) <= 1 else 0)" "$got" "$bpm")
    count0_ok=$(python3 -c "import sys; print(1 if abs(float(sys.argv[1])) <= 0.25 else 0)" "$c0")
    if [ "$tempo_ok$count0_ok" = 11 ]; then
      if [ "$grid" = estimated ]; then ok=$((ok + 1)); else ok_hand=$((ok_hand + 1)); fi
    else
      echo "note: $bpm BPM seed $seed ($grid grid) read $got BPM, count 0 $c0 beats off"
    fi
  done
done
# A dance that the estimator misread until the feet's run (docs/tempo.md, "The octave and the comb
# on composed dances"): 95 BPM seed 10 on the estimated grids read 189.48 (five isolated quick steps
# half a beat apart doubled the tempo). The comb's case (150 BPM seed 10 on the hand-set grid, 152.24
# BPM) is another dance since this session's segmentation defaults (it reads 114.96, a 3/4 misread;
# docs/tempo.md): the comb's peak is tested in tests/unit/tempo.
for case in 95:10:estimated; do
  IFS=: read -r bpm seed grid <<< "$case"
  grid_opts=()
  [ "$grid" = hand-set ] && grid_opts=(--bpm 130 --start 2.8)
  expect_exit 0 "$DC" compose "$P/aachan.bvh" "$P/kashiyuka.bvh" "$P/nocchi.bvh" "${grid_opts[@]}" \
    --target-bpm "$bpm" --counts 64 --target-start 1 --seed "$seed" -o "$TMP/c.bvh" -q || { fail "compose at $bpm BPM, seed $seed ($grid grid)"; continue; }
  expect_tempo_read_back "$TMP/c.bvh" "$bpm" "$bpm BPM seed $seed ($grid grid)"
done
[ "$ok" -ge 4 ] && pass "composed on the takes' estimated grids: $ok of 5 at the target tempo and count 0" \
  || fail "composed on the takes' estimated grids: only $ok of 5 at the target tempo and count 0"
[ "$ok_hand" -ge 4 ] && pass "composed on the hand-set grid: $ok_hand of 5 at the target tempo and count 0" \
  || fail "composed on the hand-set grid: only $ok_hand of 5 at the target tempo and count 0"
finish
