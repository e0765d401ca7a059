#!/usr/bin/env bash
# Motion files other than BVH: `cut --format gltf` writes glTF 2.0 binary clips, and every command
# reads them back unchanged (info with its animation list, features, trim);
# --animation and --fps; refusals exit 2 with the file named. assimp's own animated FBX test model
# (Debian's assimp-testmodels, a Blender export) when installed.
source "$(dirname "$0")/lib.sh" "$@"

"$DC" synth -q -o "$TMP/dance.bvh" --phrases 2 --bpm 120 --start 2 --seed 3 || { echo "synth failed" >&2; exit 1; }

if expect_exit 0 "$DC" cut "$TMP/dance.bvh" --bpm 120 --start 2 --format gltf -o "$TMP/clips"; then
  ls "$TMP/clips"/seg*.glb > /dev/null 2>&1 && ! ls "$TMP/clips"/*.bvh > /dev/null 2>&1 && pass "cut --format gltf writes .glb clips" \
    || fail "clips: $(ls "$TMP/clips")"
  python3 - "$TMP/clips" "$DC" <<'PY' && pass "every .glb clip reads back with index.json's frames, one animation listed" || fail "glb clips"
import json, os, subprocess, sys
d, dc = sys.argv[1], sys.argv[2]
idx = json.load(open(os.path.join(d, 'index.json')))
for c in idx['clips']:
    assert c['file'].endswith('.glb'), c['file']
    info = json.loads(subprocess.run([dc, 'info', '--json', os.path.join(d, c['file'])], check=True, capture_output=True, text=True).stdout)
    assert info['input']['format'] == 'gltf', info['input']
    assert info['frames'] == c['frames']['clip_frames'], (c['file'], info['frames'])
    assert abs(info['fps'] - 40) < 1e-9, info['fps']
    assert len(info['animations']) == 1 and info['animation'] == 0, info['animations']
    assert info['joints'] == 23 and info['points'] == 28, (info['joints'], info['points'])
PY
fi

# three.js' GLTFLoader (the viewer's three) reads every clip with the right duration and joints.
THREE="$SRC/viewer/node_modules/three"
if command -v node > /dev/null 2>&1 && [ -f "$THREE/examples/jsm/loaders/GLTFLoader.js" ]; then
  node "$SRC/tests/browser/gltf_clip_three.mjs" "$THREE" "$TMP/clips" 23 28 > "$TMP/three.log" 2>&1 \
    && pass "three.js GLTFLoader: $(grep -c '^ok' "$TMP/three.log") checks on the clips" || fail "GLTFLoader: $(grep -v '^ok' "$TMP/three.log" | head -c 600)"
else
  echo "skip: node or viewer/node_modules/three absent: the three.js GLTFLoader check"
fi

first=$(ls "$TMP/clips"/seg*.glb | head -1)
expect_exit 0 "$DC" features "$first" -o "$TMP/f.csv" && [ "$(wc -l < "$TMP/f.csv")" -gt 10 ] && pass "features reads a .glb" || fail "features on glb"
expect_exit 0 "$DC" trim "$first" --from-frame 0 --to-frame 10 -o "$TMP/t.bvh" && expect_exit 0 "$DC" info "$TMP/t.bvh" \
  && grep -q "frames        10 at" "$TMP/out" && pass "trim converts a .glb to BVH" || fail "trim glb: $(head -c 300 "$TMP/out")"
printf '4\n' > "$TMP/truth.txt"
expect_exit 0 "$DC" eval "$first" --truth "$TMP/truth.txt" --bpm 120 --start 0 --method tempo --format json -o "$TMP/ev.json" \
  && pass "eval takes a .glb as the take (not as a truth file)" || fail "eval glb: $(head -c 300 "$TMP/err")"
expect_exit 0 "$DC" info "$first" --fps 80 && grep -q "sampled at 80" "$TMP/out" && pass "--fps resamples" || fail "--fps: $(head -c 300 "$TMP/out")"
expect_exit 2 "$DC" info "$first" --animation walk && grep -q "is not in the file" "$TMP/err" && grep -q "$first" "$TMP/err" \
  && pass "unknown --animation: exit 2, names the file" || fail "--animation walk"
expect_exit 0 "$DC" --fps 80 info "$first" && grep -q "sampled at 80" "$TMP/out" && pass "--fps before the command resamples too" || fail "app-wide --fps: $(head -c 300 "$TMP/out")"
expect_exit 0 "$DC" info "$TMP/dance.bvh" --fps 30 && grep -q "fps from --fps (header 40" "$TMP/out" \
  && pass "--fps on a BVH file replaces its Frame Time" || fail "--fps on bvh: $(head -c 300 "$TMP/out")"
expect_exit 2 "$DC" info "$TMP/dance.bvh" --animation 1 && grep -q "holds one motion" "$TMP/err" && pass "--animation 1 on a BVH: exit 2" || fail "--animation on bvh"
expect_exit 2 "$DC" info "$TMP/dance.bvh" --model "$TMP/dance.bvh" && grep -q "PMX model of a VMD" "$TMP/err" && pass "--model on a BVH: exit 2" || fail "--model on bvh"
expect_exit 2 "$DC" segment "$first" --bpm 120 --animation walk && grep -q "is not in the file" "$TMP/err" \
  && pass "segment takes --animation too (exit 2 on an unknown one)" || fail "segment --animation: $(head -c 300 "$TMP/err")"
expect_exit 2 "$DC" cut "$TMP/dance.bvh" --bpm 120 --start 2 --format fbx -o "$TMP/fbx" && [ ! -e "$TMP/fbx" ] \
  && pass "cut --format fbx refused, nothing written" || fail "cut --format fbx"
# A cut whose clips cannot all be written leaves the folder's earlier cut as it was: the VMD clips
# are built in cut's staging folder with the rest (a joint name over VMD's 15 bytes fails the write).
sed 's/JOINT Chest4$/JOINT Chest4ExtraLongName/' "$TMP/dance.bvh" > "$TMP/long.bvh"
before=$(cd "$TMP/clips" && ls -A | sort && cat ./* | md5sum)
expect_exit 2 "$DC" cut "$TMP/long.bvh" --bpm 120 --start 2 --format vmd -o "$TMP/clips" && grep -q "15" "$TMP/err" \
  && [ "$(cd "$TMP/clips" && ls -A | sort && cat ./* | md5sum)" = "$before" ] \
  && pass "a failed VMD cut leaves the earlier glTF cut untouched, no staging left" || fail "failed cut: $(ls -A "$TMP/clips"; head -c 300 "$TMP/err")"
printf 'glTF\x02\x00\x00\x00garbage' > "$TMP/broken.glb"
expect_exit 2 "$DC" info "$TMP/broken.glb" && grep -q "assimp cannot read it" "$TMP/err" && pass "a broken .glb: exit 2" || fail "broken glb: $(head -c 300 "$TMP/err")"

# MMD through the app-wide --model: the fixture made by our own writers (tests/unit/data/mmd).
MMD="$SRC/tests/unit/data/mmd"
expect_exit 0 "$DC" info --json "$MMD/dance.vmd" --model "$MMD/model.pmx" && python3 - "$TMP/out" <<'PY' && pass "info reads a VMD on its PMX (--model after the command)" || fail "VMD info: $(head -c 300 "$TMP/err")"
import json, sys
j = json.load(open(sys.argv[1]))
assert j['input']['format'] == 'vmd' and j['frames'] == 31 and j['fps'] == 30 and j['points'] == 13, (j['frames'], j['fps'], j['points'])
PY
expect_exit 0 "$DC" --model "$MMD/model.pmx" positions "$MMD/dance.vmd" -o "$TMP/vmd.csv" && [ "$(wc -l < "$TMP/vmd.csv")" -eq 32 ] \
  && pass "positions of a VMD (--model before the command): 31 frames" || fail "VMD positions: $(head -c 300 "$TMP/err")"
expect_exit 2 "$DC" info "$MMD/dance.vmd" && grep -q "give the PMX model" "$TMP/err" && pass "a VMD without --model: exit 2, says what to give" || fail "VMD without model"
expect_exit 2 "$DC" info "$MMD/dance.vmd" --model "$MMD/model.pmx" --fps 60 && grep -q "30 fps" "$TMP/err" && pass "--fps on a VMD: exit 2" || fail "VMD --fps"

MODEL=/usr/share/assimp/models/FBX/animation_with_skeleton.fbx
if [ -e "$MODEL" ]; then
  expect_exit 0 "$DC" info --json "$MODEL" && python3 - "$TMP/out" <<'PY' && pass "assimp's animated FBX test model (a Blender export) reads" || fail "FBX model: $(head -c 300 "$TMP/err")"
import json, sys
j = json.load(open(sys.argv[1]))
assert j['input']['format'] == 'fbx' and j['frames'] == 21 and j['joints'] == 15 and j['fps'] == 24, (j['frames'], j['joints'], j['fps'])
assert j['animations'][0]['name'] == 'Armature|ArmatureAction', j['animations']
PY
else
  echo "skip: $MODEL absent (Debian's assimp-testmodels)"
fi
finish
