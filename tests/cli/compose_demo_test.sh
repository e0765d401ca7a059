#!/usr/bin/env bash
# The README's compose example (examples/compose_demo.sh) runs as written: a library from three
# synthetic takes, a song made by sox, a composed dance that reads back on the song's tempo, its
# plan tiling the song's counts, the viewer page, and the score.
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
command -v sox > /dev/null || { echo "skip: sox absent"; exit 77; }
OUT="$TMP/demo"
expect_exit 0 "$SRC/examples/compose_demo.sh" "$OUT" "$DC" && pass "compose_demo.sh runs" || fail "compose_demo.sh"
for f in library.sqlite song.wav dance.bvh plan.json dance.html joins.txt counts.txt; do
  [ -s "$OUT/$f" ] || fail "compose_demo.sh wrote no $f"
done
grep -q "seam jerk ratio" "$TMP/out" && grep -q "beat align score" "$TMP/out" && pass "the dance is scored" || fail "no score"
python3 - "$OUT/plan.json" <<'PY' && pass "the plan tiles the song's counts with units" || fail "plan"
import json, sys
plan = json.load(open(sys.argv[1]))
slots = plan["slots"]
assert len(slots) >= 4, len(slots)
assert sum(s["counts"] for s in slots) == plan["parameters"]["counts"], "the slots tile the counts"
assert abs(plan["parameters"]["bpm"] - 124.0) < 0.5, plan["parameters"]["bpm"]
PY
bpm=$("$DC" tempo "$OUT/dance.bvh" --format json | python3 -c "import json,sys; print(json.load(sys.stdin)['bpm'])")
python3 -c "import sys; sys.exit(0 if abs($bpm - 124.0) <= 1.0 else 1)" && pass "the dance's own tempo is the song's (read $bpm BPM)" || fail "tempo $bpm"
grep -q "<html" "$OUT/dance.html" && pass "the viewer page is written" || fail "no viewer page"
finish
