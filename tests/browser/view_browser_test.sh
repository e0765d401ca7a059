#!/usr/bin/env bash
# The viewer page driven for real in headless Chromium (registered as ctest browser.view by
# cmake/viewer.cmake): two synthetic dancers side by side with an embedded song, checked by
# tests/browser/view_browser_test.mjs (playwright-core, pointed at the system Chromium); then the
# page of compose --view, checked by tests/browser/compose_browser_test.mjs.
#
#   bash tests/browser/view_browser_test.sh path/to/dancecut
#
# Skips (exit 77, with a message) when Chromium, node or viewer/node_modules/playwright-core is
# absent, or when this dancecut has no bundled page. Keeps its artifacts (the page, screenshots,
# the log of checks) in $DANCECUT_BINARY_DIR/test-artifacts/browser/.
set -u
DC=${1:?usage: view_browser_test.sh path/to/dancecut}
SRC=${DANCECUT_SOURCE_DIR:-$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)}
BIN=${DANCECUT_BINARY_DIR:-$(dirname "$DC")}
OUT="$BIN/test-artifacts/browser"

skip() { echo "skip: $*"; exit 77; }
CHROMIUM=${DANCECUT_CHROMIUM:-}
if [ -z "$CHROMIUM" ]; then
  for c in /usr/bin/chromium /usr/bin/chromium-browser; do
    if [ -x "$c" ]; then CHROMIUM=$c; break; fi
  done
fi
[ -n "$CHROMIUM" ] && [ -x "$CHROMIUM" ] ||
  skip "Chromium not found (/usr/bin/chromium; set DANCECUT_CHROMIUM): install Debian's chromium (scripts/setup.sh does)"
command -v node >/dev/null 2>&1 || skip "node not found: install Debian's nodejs (scripts/setup.sh does)"
[ -f "$SRC/viewer/node_modules/playwright-core/package.json" ] ||
  skip "viewer/node_modules/playwright-core is missing: run (cd $SRC/viewer && npm ci) (scripts/setup.sh does)"
command -v python3 >/dev/null 2>&1 || skip "python3 not found (used to write the test song)"

rm -rf "$OUT"
mkdir -p "$OUT"
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT

# Two dancers on the same music: 120 BPM, count 0 at 2 s, 3 phrases (26 s).
for seed in 1 2; do
  "$DC" synth -q -o "$TMP/dancer$seed.bvh" --seed "$seed" --phrases 3 --bpm 120 --start 2 \
    --beats-out "$TMP/beats$seed.txt" || { echo "FAIL: dancecut synth --seed $seed" >&2; exit 1; }
done
# A click track on the same counts, so the embedded song is real audio the browser must decode.
python3 - "$TMP/song.wav" <<'EOF' || { echo "FAIL: writing the test song" >&2; exit 1; }
import math, struct, sys, wave
rate, dur, bpm, start = 22050, 28.0, 120.0, 2.0
n = int(rate * dur)
samples = bytearray()
for i in range(n):
    t = i / rate
    k = math.floor((t - start) * bpm / 60.0) if t >= start else -1
    v = 0.0
    if k >= 0:
        dt = t - (start + k * 60.0 / bpm)
        if dt < 0.05:
            v = 0.5 * math.sin(2 * math.pi * (1760 if k % 8 == 0 else 880) * dt) * math.exp(-dt * 60)
    samples += struct.pack('<h', int(v * 32767))
with wave.open(sys.argv[1], 'wb') as w:
    w.setnchannels(1); w.setsampwidth(2); w.setframerate(rate); w.writeframes(bytes(samples))
EOF

"$DC" view "$TMP/dancer1.bvh" "$TMP/dancer2.bvh" --bpm 120 --start 2 --audio "$TMP/song.wav" \
  -o "$OUT/view.html" 2> "$TMP/view.err"
rc=$?
if [ $rc -ne 0 ]; then
  if grep -q "built without the viewer page" "$TMP/view.err"; then
    skip "this dancecut has no bundled viewer page: $(head -c 300 "$TMP/view.err")"
  fi
  echo "FAIL: dancecut view exited $rc: $(head -c 600 "$TMP/view.err")" >&2
  exit 1
fi

node "$SRC/tests/browser/view_browser_test.mjs" --chromium "$CHROMIUM" --page "$OUT/view.html" \
  --playwright "$SRC/viewer/node_modules/playwright-core/index.mjs" --out "$OUT" 2>&1 | tee "$OUT/checks.log"
rc=${PIPESTATUS[0]}
# The page of compose --view: the composed dance of the two dancers' units on the same song.
if "$DC" compose "$TMP/dancer1.bvh" "$TMP/dancer2.bvh" --bpm 120 --start 2 --song "$TMP/song.wav" \
  -o "$TMP/composed.bvh" --plan "$OUT/compose_plan.json" --view "$OUT/compose.html" -q 2> "$TMP/compose.err"; then
  node "$SRC/tests/browser/compose_browser_test.mjs" --chromium "$CHROMIUM" --page "$OUT/compose.html" \
    --playwright "$SRC/viewer/node_modules/playwright-core/index.mjs" --out "$OUT" 2>&1 | tee -a "$OUT/checks.log"
  [ "${PIPESTATUS[0]}" -eq 0 ] || rc=1
else
  echo "FAIL: dancecut compose --view: $(head -c 600 "$TMP/compose.err")" >&2
  rc=1
fi
echo "artifacts: $OUT (view.html, view_browser.png, segment_clicked.png, compose.html, compose_view.png, checks.log)"
exit "$rc"
