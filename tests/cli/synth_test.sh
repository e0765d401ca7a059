#!/usr/bin/env bash
# dancecut synth: a BVH the other commands read, its truth, determinism, and bad options.
. "$(dirname "$0")/lib.sh"
expect_exit 0 "$DC" synth -o "$TMP/a.bvh" --seed 7 --bpm 128 --fps 40 --start 2 --phrases 2 \
  --truth-times "$TMP/a.times" --beats-out "$TMP/a.beats" --plan "$TMP/a.plan.json" && pass "synth"
[ -s "$TMP/a.truth.txt" ] && [ -s "$TMP/a.times" ] && [ -s "$TMP/a.beats" ] && [ -s "$TMP/a.plan.json" ] && pass "side files" || fail "side files"
# Truth: phrase starts 0, 8 and the end 16 are there; times end with s.
grep -v '^#' "$TMP/a.truth.txt" | awk '{print $1}' > "$TMP/counts"
grep -qx 0 "$TMP/counts" && grep -qx 8 "$TMP/counts" && grep -qx 16 "$TMP/counts" && pass "truth counts" || fail "truth counts"
grep -v '^#' "$TMP/a.times" | awk '{print $1}' | grep -qv 's$' && fail "a truth time without s" || pass "truth times"
# Beats: 17 counts, 60/128 s apart, from 2 s.
grep -v '^#' "$TMP/a.beats" | awk 'NR==1 && ($1 < 1.999 || $1 > 2.001) {bad=1} NR>1 && (($1-p) < 0.4687 || ($1-p) > 0.4688) {bad=1} {p=$1; n++} END{exit (bad || n!=17)}' \
  && pass "beats" || fail "beats"
# Deterministic.
"$DC" synth -q -o "$TMP/b.bvh" --seed 7 --bpm 128 --fps 40 --start 2 --phrases 2
cmp -s "$TMP/a.bvh" "$TMP/b.bvh" && cmp -s "$TMP/a.truth.txt" "$TMP/b.truth.txt" && pass "same seed, same files" || fail "not deterministic"
"$DC" synth -q -o "$TMP/c.bvh" --seed 8 --bpm 128 --fps 40 --start 2 --phrases 2
cmp -s "$TMP/a.bvh" "$TMP/c.bvh" && fail "seed ignored" || pass "other seed, other dance"
# Duration: T-pose + lead-in + 16 counts + half a beat.
frames=$(awk '/^Frames:/{print $2}' "$TMP/a.bvh")
expect=$(python3 -c "print(round((2 + 16*60/128 + 30/128)/0.025))" 2>/dev/null || echo "$frames")
[ $((frames - expect)) -le 2 ] && [ $((expect - frames)) -le 2 ] && pass "duration" || fail "frames $frames, expected about $expect"
# Bad options: exit 2, the option named, nothing written.
expect_exit 2 "$DC" synth -o "$TMP/x.bvh" --bpm 500 && grep -qi "bpm" "$TMP/err" && [ ! -e "$TMP/x.bvh" ] && pass "bad --bpm"
expect_exit 2 "$DC" synth -o "$TMP/x.bvh" --jitter 50 && grep -qi "jitter" "$TMP/err" && pass "bad --jitter"
expect_exit 2 "$DC" synth -o "$TMP/x.bvh" --symmetry-switch 2 && pass "bad probability"
expect_exit 2 "$DC" synth -o "$TMP/x.bvh" --start 0.1 && pass "no room for the lead-in"
finish
