#!/usr/bin/env bash
# examples/blender/markers_from_segments.py against a stand-in for Blender's bpy module (Blender
# is not a test dependency): on a real `dancecut segment` JSON it must import the take with the
# BVH importer, put one marker per boundary at frame + 1 (Blender's first frame), one NLA strip
# per segment over the segment's frames on alternating tracks, and leave the action to the strips.
source "$(dirname "$0")/lib.sh" "$@"

"$DC" synth -q -o "$TMP/d.bvh" --phrases 2 --bpm 120 --start 2 --seed 4 || { echo "synth failed" >&2; exit 1; }
expect_exit 0 "$DC" segment "$TMP/d.bvh" --bpm 120 --start 2 --format json -o "$TMP/s.json" || fail "segment"
mkdir -p "$TMP/stub"
cat > "$TMP/stub/bpy.py" <<'PY'
# A stand-in for the parts of bpy the script uses, recording what it is asked to do.
import types
calls = []
class Markers(list):
    def new(self, name, frame):
        m = types.SimpleNamespace(name=name, frame=frame); self.append(m); return m
class Strips(list):
    def new(self, name, start, action):
        s = types.SimpleNamespace(name=name, frame_start=start, action=action, action_frame_start=None, action_frame_end=None)
        self.append(s); return s
class Tracks(list):
    def new(self):
        t = types.SimpleNamespace(name="", strips=Strips()); self.append(t); return t
action = object()
obj = types.SimpleNamespace(animation_data=types.SimpleNamespace(action=action, nla_tracks=Tracks()))
scene = types.SimpleNamespace(timeline_markers=Markers(), render=types.SimpleNamespace(fps=24, fps_base=1.0),
                              objects=[obj], frame_start=1, frame_end=250)
context = types.SimpleNamespace(scene=scene, active_object=None)
def _importer(kind):
    def f(**kw):
        calls.append((kind, kw)); context.active_object = obj
    return f
ops = types.SimpleNamespace(import_anim=types.SimpleNamespace(bvh=_importer("bvh")),
                            import_scene=types.SimpleNamespace(fbx=_importer("fbx"), gltf=_importer("gltf")),
                            wm=types.SimpleNamespace(collada_import=_importer("collada")))
PY
PYTHONPATH="$TMP/stub" python3 - "$SRC/examples/blender/markers_from_segments.py" "$TMP/d.bvh" "$TMP/s.json" <<'PY' \
  && pass "markers on every boundary, a strip per unit, the take imported" || fail "blender script"
import json, runpy, sys
script, take, seg = sys.argv[1:4]
import bpy
sys.argv = ["blender", "--python", script, "--", take, seg]
runpy.run_path(script, run_name="__main__")
doc = json.load(open(seg))
assert bpy.calls and bpy.calls[0][0] == "bvh" and bpy.calls[0][1]["filepath"] == take, bpy.calls
assert [m.frame for m in bpy.scene.timeline_markers] == [b["frame"] + 1 for b in doc["boundaries"]]
assert bpy.scene.timeline_markers[0].name.startswith(doc["boundaries"][0]["label"])
tracks = bpy.obj.animation_data.nla_tracks
strips = [s for t in tracks for s in t.strips]
assert len(tracks) == 2 and len(strips) == len(doc["segments"]) >= 2, (len(tracks), len(strips))
for i, s in enumerate(doc["segments"]):
    st = tracks[i % 2].strips[i // 2]
    assert (st.frame_start, st.action_frame_start, st.action_frame_end) == (s["start_frame"] + 1, s["start_frame"] + 1, s["end_frame"] + 1)
    assert st.action is bpy.action
assert bpy.obj.animation_data.action is None
assert bpy.scene.render.fps == 40
PY
finish
