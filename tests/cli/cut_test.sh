#!/usr/bin/env bash
# dancecut cut: one BVH per segment named by position and counts, index.json describing them,
# every clip read back by `dancecut info`; --pad, --reroot, --include-reference-pose; refusals.
# On the shared Perfume and CMU takes when present (clips go to a temporary folder, then deleted).
source "$(dirname "$0")/lib.sh" "$@"

"$DC" synth -q -o "$TMP/dance.bvh" --phrases 3 --bpm 120 --start 2 --seed 6 || { echo "synth failed" >&2; exit 1; }
"$DC" synth -q -o "$TMP/nopose.bvh" --phrases 2 --no-t-pose || { echo "synth failed" >&2; exit 1; }

# check_clips DIR: the files match index.json, their names their counts, and each reads back with
# the number of frames index.json gives it.
check_clips() {
  python3 - "$1" "$DC" <<'PY'
import json, os, re, subprocess, sys
d, dc = sys.argv[1], sys.argv[2]
idx = json.load(open(os.path.join(d, 'index.json')))
assert idx['format'] == 'dancecut-clips', idx['format']
files = sorted(f for f in os.listdir(d) if f.endswith('.bvh'))
assert files == sorted(c['file'] for c in idx['clips']), (files, [c['file'] for c in idx['clips']])
for i, c in enumerate(idx['clips']):
    m = re.fullmatch(r'seg(\d+)_c(\d+)-c(\d+)\.bvh', c['file'])
    assert m and int(m.group(1)) == i + 1 and int(m.group(2)) == c['counts']['start'] and int(m.group(3)) == c['counts']['end'], c['file']
    info = json.loads(subprocess.run([dc, 'info', '--json', os.path.join(d, c['file'])], check=True, capture_output=True, text=True).stdout)
    assert info['frames'] == c['frames']['clip_frames'], (c['file'], info['frames'], c['frames'])
    assert abs(info['frame_time_s'] - idx['source']['frame_time_s']) < 1e-12
    if i:
        assert c['counts']['start'] == idx['clips'][i - 1]['counts']['end'], 'clips do not follow each other'
print(len(files))
PY
}

if expect_exit 0 "$DC" cut "$TMP/dance.bvh" --bpm 120 --start 2 -o "$TMP/clips"; then
  n=$(check_clips "$TMP/clips") && [ "$n" -ge 3 ] && pass "$n clips match index.json and read back" || fail "clips: $n"
  grep -q "wrote $n clips and index.json" "$TMP/out" && pass "reports what it wrote" || fail "stdout: $(head -c 300 "$TMP/out")"
  python3 - "$TMP/clips/index.json" <<'PY' && pass "plain clips are exactly their segments" || fail "plain clip frames"
import json, sys
idx = json.load(open(sys.argv[1]))
assert idx['options'] == {'pad_frames': 0, 'reroot': False, 'include_reference_pose': False}, idx['options']
assert idx['parameters']['features']['symmetry_threshold_deg'] == 30 and 'beta_beats' in idx['parameters']['segment'], idx.get('parameters')
for c in idx['clips']:
    f = c['frames']
    assert f['clip_frames'] == f['segment_last'] - f['segment_first'] + 1 and f['pad_before'] == f['pad_after'] == 0
    assert c['reroot'] is None and f['reference_pose_frame'] is None
    assert abs(c['times_s']['end'] - c['times_s']['start'] - 0.5 * c['counts']['length']) < 1e-9   # 120 BPM
PY
fi

if expect_exit 0 "$DC" cut "$TMP/dance.bvh" --bpm 120 --start 2 --pad 5 --reroot --include-reference-pose -q -o "$TMP/all"; then
  [ ! -s "$TMP/out" ] && pass "-q prints nothing" || fail "-q printed $(head -c 200 "$TMP/out")"
  check_clips "$TMP/all" > /dev/null && pass "padded, rerooted clips read back" || fail "padded clips"
  python3 - "$TMP/all/index.json" <<'PY' && pass "--pad, --reroot, --include-reference-pose recorded per clip" || fail "options"
import json, sys
idx = json.load(open(sys.argv[1]))
assert idx['options'] == {'pad_frames': 5, 'reroot': True, 'include_reference_pose': True}, idx['options']
for c in idx['clips']:
    f = c['frames']
    assert f['reference_pose_frame'] == 0 and f['segment_first_in_clip'] == 1 + f['pad_before']
    assert f['clip_frames'] == 1 + f['pad_before'] + (f['segment_last'] - f['segment_first'] + 1) + f['pad_after']
    assert f['source_begin'] >= 1, 'padding reached into the T-pose'
    assert c['reroot'] is not None and c['reroot']['up'] == 'y'
PY
fi

# Refusals: exit 2, a message, no clips.
expect_exit 2 "$DC" cut "$TMP/nopose.bvh" --bpm 120 --start 2 --include-reference-pose -o "$TMP/nope" &&
  grep -q "reference pose" "$TMP/err" && [ ! -e "$TMP/nope" ] && pass "no T-pose to include: refused, nothing written" ||
  fail "no T-pose: $(cat "$TMP/err"); $(ls "$TMP/nope" 2>&1)"
touch "$TMP/afile"
expect_exit 2 "$DC" cut "$TMP/dance.bvh" --bpm 120 --start 2 -o "$TMP/afile" && grep -q "afile" "$TMP/err" &&
  pass "output that is a file: refused" || fail "file as folder: $(cat "$TMP/err")"
expect_exit 2 "$DC" cut "$TMP/dance.bvh" --bpm 120 --start 2 --pad -3 -o "$TMP/neg" && pass "negative --pad refused" ||
  fail "--pad -3: $(cat "$TMP/err")"

for take in perfume/aachan.bvh cmu_dance/05_02.bvh; do
  if [ -n "$SHARED" ] && [ -e "$SHARED/$take" ]; then
    tempo=(--bpm 130 --start 2.8); [ "${take%%/*}" = cmu_dance ] && tempo=()
    if expect_exit 0 "$DC" cut "$SHARED/$take" "${tempo[@]}" --reroot --pad 4 -o "$TMP/shared"; then
      n=$(check_clips "$TMP/shared") && pass "$take: $n rerooted clips read back" || fail "$take clips"
    fi
    rm -rf "$TMP/shared"
  else
    echo "skip: shared $take absent"
  fi
done
finish
