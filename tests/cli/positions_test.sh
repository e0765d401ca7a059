#!/usr/bin/env bash
# dancecut positions: .npy (frames x points x 3, float64 or float32) with its .points.json, CSV,
# --frame-base 1; the root's positions checked against the BVH text itself (OFFSET + position
# channels), the CSV against the .npy, a glTF clip's against its BVH source; refusals.
source "$(dirname "$0")/lib.sh" "$@"

"$DC" synth -q -o "$TMP/d.bvh" --phrases 1 --bpm 120 --start 2 --seed 2 || { echo "synth failed" >&2; exit 1; }
PY=/usr/bin/python3  # Debian's, with python3-numpy (as python_example_test.sh)
"$PY" -c "import numpy" 2> /dev/null || { echo "skip: $PY has no numpy (Debian: python3-numpy)"; exit 77; }

expect_exit 0 "$DC" positions "$TMP/d.bvh" -o "$TMP/p.npy" && [ -s "$TMP/p.points.json" ] && pass "writes p.npy and p.points.json" || fail "npy"
expect_exit 0 "$DC" positions "$TMP/d.bvh" -o "$TMP/p32.npy" --float32 || fail "float32"
expect_exit 0 "$DC" positions "$TMP/d.bvh" -o "$TMP/p.csv" --frame-base 1 || fail "csv"
"$PY" - "$TMP" <<'PY' && pass "npy shape, names, root = OFFSET + channels, float32 and CSV agree, frame base 1" || fail "positions content"
import csv, json, sys
import numpy as np
d = sys.argv[1]
p = np.load(d + '/p.npy')
names = json.load(open(d + '/p.points.json'))
assert names['format'] == 'dancecut-points' and names['first_frame'] == 0, names
lines = open(d + '/d.bvh').read().split('\n')
i = lines.index('MOTION')
frames = int(lines[i + 1].split(':')[1])
assert p.shape == (frames, len(names['points']), 3) == tuple(names['shape']), (p.shape, names['shape'])
assert p.dtype == np.float64
assert [q['name'] for q in names['points']][0] == 'Hips' and names['points'][0]['parent'] == -1
# The root: OFFSET + its first three (position) channels, straight from the text.
off = [float(v) for v in next(l for l in lines if l.strip().startswith('OFFSET')).split()[1:4]]
for f in (0, frames // 2, frames - 1):
    row = [float(v) for v in lines[i + 3 + f].split()]
    assert np.allclose(p[f, 0], np.add(off, row[:3]), atol=1e-9), (f, p[f, 0], row[:3])
p32 = np.load(d + '/p32.npy')
assert p32.dtype == np.float32 and np.allclose(p32, p, atol=1e-3)
rows = list(csv.reader(open(d + '/p.csv')))
assert rows[0][:5] == ['frame', 'time_s', 'Hips_x', 'Hips_y', 'Hips_z'], rows[0][:5]
assert rows[1][0] == '1' and rows[-1][0] == str(frames), (rows[1][0], rows[-1][0])
c = np.array([[float(v) for v in r[2:]] for r in rows[1:]]).reshape(p.shape)
assert np.array_equal(c, p)
PY

# A glTF copy gives the same positions (float rounding).
"$DC" cut "$TMP/d.bvh" --bpm 120 --start 2 --format gltf -q -o "$TMP/g" && "$DC" cut "$TMP/d.bvh" --bpm 120 --start 2 -q -o "$TMP/b" || fail "cut"
clip=$(ls "$TMP/g"/seg*.glb | head -1)
expect_exit 0 "$DC" positions "$clip" -o "$TMP/g.npy" && expect_exit 0 "$DC" positions "$TMP/b/$(basename "${clip%.glb}").bvh" -o "$TMP/b.npy" \
  && "$PY" -c "
import numpy as np, sys
a, b = np.load('$TMP/g.npy'), np.load('$TMP/b.npy')
assert a.shape == b.shape, (a.shape, b.shape)
assert np.abs(a - b).max() < 1e-4 * 170, np.abs(a - b).max()
" && pass "a glTF clip's positions are its BVH twin's" || fail "glTF vs BVH positions"

expect_exit 2 "$DC" positions "$TMP/d.bvh" --format xyz -o "$TMP/x" && pass "bad --format: exit 2" || fail "--format xyz"
expect_exit 2 "$DC" positions "$TMP/d.bvh" --frame-base 2 -o "$TMP/x.npy" && pass "bad --frame-base: exit 2" || fail "--frame-base 2"
expect_exit 2 "$DC" positions "$TMP/d.bvh" && pass "npy to standard output refused" || fail "npy to stdout"
printf 'HIERARCHY\nROOT A\n{\n' > "$TMP/bad.bvh"
expect_exit 2 "$DC" positions "$TMP/bad.bvh" -o "$TMP/bad.npy" && [ ! -e "$TMP/bad.npy" ] && [ ! -e "$TMP/bad.points.json" ] \
  && pass "a broken file: exit 2, nothing written" || fail "broken file"
finish
