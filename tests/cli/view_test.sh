#!/usr/bin/env bash
# dancecut view: one self-contained page per call holding every dancer, its counts and segments
# (the same as `dancecut segment` finds) and the song; refusals leave no file. The page itself is
# driven in a browser by tests/browser/view_browser_test.sh (ctest browser.view).
source "$(dirname "$0")/lib.sh" "$@"

for s in 1 2; do
  "$DC" synth -q -o "$TMP/d$s.bvh" --phrases 2 --bpm 120 --start 2 --seed "$s" || { echo "synth failed" >&2; exit 1; }
done
# The data block of a page, as JSON, to stdout.
data_of() {
  python3 - "$1" <<'PY'
import json, re, sys
page = open(sys.argv[1], encoding='utf-8').read()
m = re.search(r'<script type="application/json" id="dancecut-data">(.*?)</script>', page, re.S)
print(json.dumps(json.loads(m.group(1))))
PY
}

if ! expect_exit 0 "$DC" view "$TMP/d1.bvh" "$TMP/d2.bvh" --bpm 120 --start 2 -o "$TMP/page.html"; then
  if grep -q "built without the viewer page" "$TMP/err"; then echo "skip: no bundled viewer page"; exit 77; fi
  finish
fi
grep -q "<canvas id=\"scene\"" "$TMP/page.html" && pass "page has the 3D canvas" || fail "no canvas"
if grep -Eqi "(src|href)=[\"']?(https?:)?//" "$TMP/page.html"; then fail "page refers to an outside resource"; else pass "no outside resource"; fi
grep -q "three" "$TMP/page.html" && grep -q "WebGLRenderer\|WebGL" "$TMP/page.html" && pass "three.js is bundled" ||
  fail "three.js not in the page"
data_of "$TMP/page.html" > "$TMP/data.json" || fail "data block does not parse"
for s in 1 2; do
  "$DC" segment "$TMP/d$s.bvh" --bpm 120 --start 2 --format json -o "$TMP/seg$s.json" || fail "segment d$s"
done
python3 - "$TMP/data.json" "$TMP/seg1.json" "$TMP/seg2.json" <<'PY' && pass "dancers, counts and segments match dancecut segment" || fail "data differs from segment"
import json, sys
d = json.load(open(sys.argv[1]))
assert d['format'] == 'dancecut-view' and d['audio'] is None
assert [x['name'] for x in d['dancers']] == ['d1', 'd2'], [x['name'] for x in d['dancers']]
for dancer, path in zip(d['dancers'], sys.argv[2:]):
    seg = json.load(open(path))
    got = [(s['start_count'], s['end_count']) for s in dancer['segments']]
    want = [(s['start_count'], s['end_count']) for s in seg['segments']]
    assert got == want, (got, want)
    assert len(dancer['counts']['times_s']) == seg['tempo']['counts']
    assert abs(dancer['tempo']['bpm'] - 120) < 1e-9
PY

# The song is embedded, whatever its extension says; a file that is no song is refused.
python3 -c "
import wave, sys
w = wave.open(sys.argv[1], 'wb'); w.setnchannels(1); w.setsampwidth(2); w.setframerate(8000); w.writeframes(b'\0\0' * 8000); w.close()
" "$TMP/song.dat"
if expect_exit 0 "$DC" view "$TMP/d1.bvh" --bpm 120 --start 2 --audio "$TMP/song.dat" --audio-offset 0.5 -o "$TMP/song.html"; then
  data_of "$TMP/song.html" | python3 -c "
import json, sys, base64
d = json.load(sys.stdin)['audio']
assert d['mime'] == 'audio/wav' and d['offset_s'] == 0.5 and len(base64.b64decode(d['data_b64'])) == d['bytes'] == 16044, d['bytes']
" && pass "song embedded with its offset" || fail "song block wrong"
fi
printf 'not a song' > "$TMP/song.txt"
expect_exit 2 "$DC" view "$TMP/d1.bvh" --bpm 120 --start 2 --audio "$TMP/song.txt" -o "$TMP/nosong.html" &&
  grep -q "song.txt" "$TMP/err" && [ ! -e "$TMP/nosong.html" ] && pass "non-audio --audio refused, no page" ||
  fail "bad song: $(cat "$TMP/err")"
printf 'HIERARCHY\nROOT Hips\n{\n' > "$TMP/bad.bvh"
expect_exit 2 "$DC" view "$TMP/d1.bvh" "$TMP/bad.bvh" --bpm 120 --start 2 -o "$TMP/bad.html" &&
  grep -q "bad.bvh" "$TMP/err" && [ ! -e "$TMP/bad.html" ] && pass "bad BVH refused, no page" || fail "bad bvh: $(cat "$TMP/err")"
expect_exit 0 "$DC" view "$TMP/d1.bvh" --bpm 120 --start 2 -o - && grep -q "dancecut-data" "$TMP/out" &&
  pass "-o - writes the page to stdout" || fail "stdout page"

# The Perfume trio on one timeline (only read here; nothing derived is kept).
if [ -n "$SHARED" ] && [ -e "$SHARED/perfume/aachan.bvh" ]; then
  P=$SHARED/perfume
  if expect_exit 0 "$DC" view "$P/aachan.bvh" "$P/kashiyuka.bvh" "$P/nocchi.bvh" --bpm 130 --start 2.8 -o "$TMP/trio.html"; then
    n=$(data_of "$TMP/trio.html" | python3 -c "import json,sys; print(len(json.load(sys.stdin)['dancers']))")
    [ "$n" = 3 ] && pass "Perfume trio: 3 dancers in one page" || fail "trio has $n dancers"
  fi
else
  echo "skip: shared Perfume data absent"
fi
finish
