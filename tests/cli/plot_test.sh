#!/usr/bin/env bash
# dancecut plot: PNG/SVG/PDF files that are what they claim (signature, size, XML), the width
# option, refusals without a half-written file; on the shared Perfume and CMU takes when present.
source "$(dirname "$0")/lib.sh" "$@"

"$DC" synth -q -o "$TMP/dance.bvh" --phrases 3 --bpm 120 --start 2 --seed 4 || { echo "synth failed" >&2; exit 1; }

# PNG: signature, and the IHDR size the command reports.
if expect_exit 0 "$DC" plot "$TMP/dance.bvh" --bpm 120 --start 2 -o "$TMP/d.png"; then
  sig=$(head -c 8 "$TMP/d.png" | od -An -tx1 | tr -d ' \n')
  [ "$sig" = "89504e470d0a1a0a" ] && pass "png signature" || fail "png signature is $sig"
  w=$(python3 -c "import struct,sys; d=open(sys.argv[1],'rb').read(24); print(struct.unpack('>II', d[16:24])[0])" "$TMP/d.png")
  h=$(python3 -c "import struct,sys; d=open(sys.argv[1],'rb').read(24); print(struct.unpack('>II', d[16:24])[1])" "$TMP/d.png")
  [ "$w" = 1600 ] && pass "default width 1600" || fail "png width $w, expected 1600"
  grep -q "($w x $h, 1 row, " "$TMP/err" && pass "reports the size it wrote" || fail "stderr: $(cat "$TMP/err")"
  [ "$h" -gt 500 ] && [ "$h" -lt 1200 ] && pass "height $h for one row" || fail "png height $h"
fi
if expect_exit 0 "$DC" plot "$TMP/dance.bvh" --bpm 120 --start 2 --width 900 -q -o "$TMP/narrow.png"; then
  w=$(python3 -c "import struct,sys; d=open(sys.argv[1],'rb').read(24); print(struct.unpack('>II', d[16:24])[0])" "$TMP/narrow.png")
  [ "$w" = 900 ] && pass "--width 900" || fail "png width $w, expected 900"
  [ ! -s "$TMP/err" ] && pass "-q prints nothing" || fail "-q printed: $(cat "$TMP/err")"
fi

# SVG parses as XML with an <svg> root; PDF has its header and trailer.
if expect_exit 0 "$DC" plot "$TMP/dance.bvh" --bpm 120 --start 2 -o "$TMP/d.SVG"; then
  python3 - "$TMP/d.SVG" <<'PY' && pass "svg is XML with an svg root" || fail "svg does not parse"
import sys, xml.etree.ElementTree as ET
root = ET.parse(sys.argv[1]).getroot()
assert root.tag.endswith('svg'), root.tag
assert float(root.get('width').rstrip('pt')) == 1600.0, root.get('width')
PY
fi
if expect_exit 0 "$DC" plot "$TMP/dance.bvh" --bpm 120 --start 2 -o "$TMP/d.pdf"; then
  [ "$(head -c 5 "$TMP/d.pdf")" = "%PDF-" ] && tail -c 32 "$TMP/d.pdf" | grep -q "%%EOF" && pass "pdf header and trailer" ||
    fail "not a PDF"
fi

# Refusals: exit 2, a message naming the problem, nothing written.
expect_exit 2 "$DC" plot "$TMP/dance.bvh" --bpm 120 --start 2 -o "$TMP/d.jpg" &&
  grep -q "jpg" "$TMP/err" && [ ! -e "$TMP/d.jpg" ] && pass "unknown extension refused" || fail "jpg: $(cat "$TMP/err")"
expect_exit 2 "$DC" plot "$TMP/dance.bvh" --bpm 120 --start 2 --width 100 -o "$TMP/w.png" &&
  grep -q -- "--width" "$TMP/err" && [ ! -e "$TMP/w.png" ] && pass "too narrow refused" || fail "width: $(cat "$TMP/err")"
printf 'HIERARCHY\nROOT Hips\n{\n  OFFSET 0 0 0\n  CHANNELS 6 Xposition\n' > "$TMP/bad.bvh"
expect_exit 2 "$DC" plot "$TMP/bad.bvh" -o "$TMP/bad.png" && grep -q "bad.bvh" "$TMP/err" && [ ! -e "$TMP/bad.png" ] &&
  pass "bad BVH refused with its name" || fail "bad bvh: $(cat "$TMP/err")"

# The shared takes: a long Perfume dance is split into rows; the CMU take at 120 fps.
if [ -n "$SHARED" ] && [ -e "$SHARED/perfume/aachan.bvh" ]; then
  if expect_exit 0 "$DC" plot "$SHARED/perfume/aachan.bvh" --bpm 130 --start 2.8 -o "$TMP/aachan.png"; then
    rows=$(sed -n 's/.*, \([0-9]*\) rows,.*/\1/p' "$TMP/err")
    [ -n "$rows" ] && [ "$rows" -ge 2 ] && pass "Perfume aachan in $rows rows" || fail "aachan rows: $(cat "$TMP/err")"
  fi
else
  echo "skip: shared Perfume data absent"
fi
if [ -n "$SHARED" ] && [ -e "$SHARED/cmu_dance/05_02.bvh" ]; then
  expect_exit 0 "$DC" plot "$SHARED/cmu_dance/05_02.bvh" -o "$TMP/cmu.svg" && pass "CMU 05_02 plotted"
else
  echo "skip: shared CMU data absent"
fi
finish
