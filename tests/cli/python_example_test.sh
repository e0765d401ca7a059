#!/usr/bin/env bash
# examples/python/segments_with_numpy.py, run on the build tree's Python package: one row per
# segment of `dancecut segment --format json`, and its per-segment landing counts add up to the
# landings of `features --csv` inside the segmented span.
. "$(dirname "$0")/lib.sh"
BUILD=$(cd "$(dirname "$DC")" && pwd)
PY=$(sed -n 's/^Python3_EXECUTABLE:FILEPATH=//p' "$BUILD/CMakeCache.txt" 2> /dev/null)
[ -n "$PY" ] || PY=/usr/bin/python3
export PYTHONPATH="$BUILD/python"
if ! "$PY" -c "import dancecut" 2>/dev/null; then echo "skip: no dancecut package in $BUILD/python (DANCECUT_BUILD_PYTHON)"; exit 77; fi
EX="$SRC/examples/data/cmu_05_02.bvh"
expect_exit 0 "$DC" features "$EX" --csv -o "$TMP/f.csv" || finish
expect_exit 0 "$DC" segment "$EX" --format json -o "$TMP/s.json" || finish
expect_exit 0 "$PY" "$SRC/examples/python/segments_with_numpy.py" "$EX" || finish
cp "$TMP/out" "$TMP/report"
nseg=$("$PY" -c "import json,sys; print(len(json.load(open(sys.argv[1]))['segments']))" "$TMP/s.json")
rows=$(awk 'NR > 2' "$TMP/report" | wc -l)
[ "$rows" -eq "$nseg" ] && pass "one row per segment ($rows)" || fail "$rows rows for $nseg segments"
span=$("$PY" -c "import json,sys; s=json.load(open(sys.argv[1]))['segments']; print(s[0]['start_frame'], s[-1]['end_frame'])" "$TMP/s.json")
set -- $span
want=$(awk -F, -v a="$1" -v b="$2" 'NR == 1 { for (i = 1; i <= NF; i++) col[$i] = i; next }
  $col["frame"] >= a && $col["frame"] < b && $col["analysed"] == 1 && ($col["left_landing"] == 1 || $col["right_landing"] == 1) { n++ }
  END { print n + 0 }' "$TMP/f.csv")
got=$(awk 'NR > 2 { n += $NF } END { print n + 0 }' "$TMP/report")
[ "$got" -eq "$want" ] && pass "landings per segment add up ($got)" || fail "landings: example says $got, CSV has $want"
expect_exit 2 "$PY" "$SRC/examples/python/segments_with_numpy.py" "$TMP/absent.bvh" \
  && grep -q "absent.bvh" "$TMP/err" && pass "a missing file: exit 2 naming it" || fail "missing file: $(cat "$TMP/err")"
finish
