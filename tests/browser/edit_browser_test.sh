#!/usr/bin/env bash
# The viewer's edit mode driven in headless Chromium (ctest browser.edit, cmake/viewer.cmake) on a
# shipped take (examples/data/cmu_05_02.bvh): toggle, move, undo, phrase starts, Save; then the
# downloaded segments JSON read back by `dancecut eval` and `dancecut cut --segments`.
#
#   bash tests/browser/edit_browser_test.sh path/to/dancecut
#
# Skips (exit 77) as view_browser_test.sh does. Artifacts in $DANCECUT_BINARY_DIR/test-artifacts/edit/.
set -u
DC=${1:?usage: edit_browser_test.sh path/to/dancecut}
SRC=${DANCECUT_SOURCE_DIR:-$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)}
BIN=${DANCECUT_BINARY_DIR:-$(dirname "$DC")}
OUT="$BIN/test-artifacts/edit"
TAKE="$SRC/examples/data/cmu_05_02.bvh"

skip() { echo "skip: $*"; exit 77; }
CHROMIUM=${DANCECUT_CHROMIUM:-}
if [ -z "$CHROMIUM" ]; then
  for c in /usr/bin/chromium /usr/bin/chromium-browser; do [ -x "$c" ] && { CHROMIUM=$c; break; }; done
fi
[ -n "$CHROMIUM" ] && [ -x "$CHROMIUM" ] || skip "Chromium not found (/usr/bin/chromium; set DANCECUT_CHROMIUM)"
command -v node >/dev/null 2>&1 || skip "node not found: install Debian's nodejs (scripts/setup.sh does)"
[ -f "$SRC/viewer/node_modules/playwright-core/package.json" ] || skip "viewer/node_modules/playwright-core is missing: run (cd $SRC/viewer && npm ci)"
command -v python3 >/dev/null 2>&1 || skip "python3 not found (JSON checks)"
rm -rf "$OUT"
mkdir -p "$OUT"

# A fixed grid, so the take has two phrases and a phrase start inside it.
"$DC" view "$TAKE" --bpm 120 --start 1.0 --edit -o "$OUT/edit.html" 2> "$OUT/view.err"
rc=$?
if [ $rc -ne 0 ]; then
  grep -q "built without the viewer page" "$OUT/view.err" && skip "no bundled viewer page"
  echo "FAIL: dancecut view --edit exited $rc: $(head -c 600 "$OUT/view.err")"; exit 1
fi
node "$SRC/tests/browser/edit_browser_test.mjs" --chromium "$CHROMIUM" --page "$OUT/edit.html" \
  --playwright "$SRC/viewer/node_modules/playwright-core/index.mjs" --out "$OUT" 2>&1 | tee "$OUT/checks.log"
rc=${PIPESTATUS[0]}
[ -f "$OUT/downloads.txt" ] || { echo "FAIL: no downloads to read back"; exit 1; }
JSON=$(sed -n 1p "$OUT/downloads.txt"); TRUTH=$(sed -n 2p "$OUT/downloads.txt")
want=$(cat "$OUT/expected_counts.txt")

# eval reads the download back: the edited boundaries score F1 = 1 against the page's truth file.
if "$DC" eval --truth "$TRUTH" "$JSON" --no-trim --format json -o "$OUT/eval.json" 2> "$OUT/eval.err" &&
   python3 - "$OUT/eval.json" <<'PY'; then
import json, sys
r = json.load(open(sys.argv[1]))["results"][0]
assert r["method"].startswith("edited:"), r["method"]
assert r["scores"]["count_exact"]["f1"] == 1.0, r["scores"]["count_exact"]
PY
  echo "ok: dancecut eval reads the downloaded segments JSON and truth file (F1 1.0)"
else
  echo "FAIL: dancecut eval of the downloads: $(head -c 400 "$OUT/eval.err")"; rc=1
fi
# cut --segments: one clip per edited segment.
if "$DC" cut "$TAKE" --segments "$JSON" -q -o "$OUT/clips" 2> "$OUT/cut.err" &&
   python3 - "$OUT/clips/index.json" "$want" <<'PY'; then
import json, sys
clips = json.load(open(sys.argv[1]))["clips"]
starts = [c["counts"]["start"] for c in clips]
last = clips[-1]["counts"]["end"]
want = [int(c) for c in sys.argv[2].split() if int(c) < last]
if not want or want[0] != 0: want = [0] + want
assert starts == want, (starts, want)
PY
  echo "ok: dancecut cut --segments cuts the take at the edited boundaries"
else
  echo "FAIL: dancecut cut --segments of the download: $(head -c 400 "$OUT/cut.err")"; rc=1
fi

# Annotation mode on the same take: an annotator's download merged with the edited truth by eval.
"$DC" view "$TAKE" --bpm 120 --start 1.0 --annotate tester -o "$OUT/annotate.html" 2> "$OUT/annotate.err" ||
  { echo "FAIL: dancecut view --annotate: $(head -c 400 "$OUT/annotate.err")"; rc=1; }
node "$SRC/tests/browser/annotate_browser_test.mjs" --chromium "$CHROMIUM" --page "$OUT/annotate.html" \
  --playwright "$SRC/viewer/node_modules/playwright-core/index.mjs" --out "$OUT" 2>&1 | tee -a "$OUT/checks.log"
[ "${PIPESTATUS[0]}" -eq 0 ] || rc=1
if [ -f "$OUT/annotation.txt" ]; then
  ANN=$(sed -n 1p "$OUT/annotation.txt")
  if "$DC" eval --truth "$TRUTH" "$ANN" "$JSON" --format json -o "$OUT/eval2.json" 2> "$OUT/eval2.err" &&
     python3 - "$OUT/eval2.json" <<'PY'; then
import json, sys
j = json.load(open(sys.argv[1]))
a = j["agreement"]
assert a["annotators"][1] == "tester", a["annotators"]
assert len(a["pairwise"]) == 1 and 0.0 <= a["pairwise"][0]["f1"] <= 1.0
assert {r["level"] for r in j["results"]} == {"all"}
PY
    echo "ok: dancecut eval merges the edited truth and the annotator's file and reports their agreement"
  else
    echo "FAIL: eval of two annotators: $(head -c 400 "$OUT/eval2.err")"; rc=1
  fi
fi
echo "artifacts: $OUT"
exit "$rc"
