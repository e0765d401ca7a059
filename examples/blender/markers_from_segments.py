"""Put dancecut's segmentation into Blender: a timeline marker on every boundary and an NLA strip
per unit (choreography segment) on the imported take.

    dancecut segment take.bvh --format json -o take.segments.json
    blender --python examples/blender/markers_from_segments.py -- take.bvh take.segments.json

The take may be BVH, FBX, glTF (.gltf/.glb) or Collada (.dae): it is imported with Blender's own
importer for its type. Options after the file names:

    --frame-offset N   Blender frame of motion frame 0 (default: 1, Blender's BVH and FBX importers
                       start a take at frame 1; dancecut's frames are 0-based)
    --no-import        use the active object (an armature already in the scene) instead of importing

Markers are named by their count label ("3.1") and cues; strips by segment ("seg03 3.1-4.1"), on
two NLA tracks (odd and even segments: consecutive segments share their boundary frame, and strips
on one track may not touch). The take's action is kept in the NLA strips, not as the active action,
so the strips play. Tested with a stand-in for bpy (tests/cli/blender_script_test.sh); written
against Blender 3.x/4.x's Python API (bpy.ops.import_anim.bvh, import_scene.fbx / gltf,
Scene.timeline_markers, AnimData.nla_tracks).
"""
import json
import os
import sys

import bpy


def arguments(argv):
    args = argv[argv.index("--") + 1:] if "--" in argv else []
    files = [a for a in args if not a.startswith("--")]
    if len(files) != 2:
        raise SystemExit("usage: blender --python markers_from_segments.py -- TAKE SEGMENTS.json "
                         "[--frame-offset N] [--no-import]")
    offset = 1
    if "--frame-offset" in args:
        offset = int(args[args.index("--frame-offset") + 1])
        files = [f for f in files if f != str(offset)]
    return files[0], files[1], offset, "--no-import" in args


def read_segments(path):
    with open(path, encoding="utf-8") as f:
        doc = json.load(f)
    if doc.get("format") != "dancecut-segments" or doc.get("version") != 1:
        raise SystemExit(f"{path}: not a dancecut-segments version 1 file (dancecut segment --format json)")
    return doc


def import_take(path):
    ext = os.path.splitext(path)[1].lower()
    if ext == ".bvh":
        bpy.ops.import_anim.bvh(filepath=path, frame_start=1, use_fps_scale=False, update_scene_fps=True,
                                update_scene_duration=True)
    elif ext == ".fbx":
        bpy.ops.import_scene.fbx(filepath=path)
    elif ext in (".gltf", ".glb"):
        bpy.ops.import_scene.gltf(filepath=path)
    elif ext == ".dae":
        bpy.ops.wm.collada_import(filepath=path)
    else:
        raise SystemExit(f"{path}: expected .bvh, .fbx, .gltf, .glb or .dae")


def animated_object(scene):
    obj = bpy.context.active_object
    if obj is not None and obj.animation_data is not None and obj.animation_data.action is not None:
        return obj
    for o in scene.objects:
        if o.animation_data is not None and o.animation_data.action is not None:
            return o
    raise SystemExit("no animated object in the scene (import the take, or select its armature)")


def apply(doc, scene, obj, offset):
    fps = doc["input"]["fps"]
    scene.render.fps = int(round(fps))
    scene.render.fps_base = scene.render.fps / fps
    for b in doc["boundaries"]:
        name = b["label"] + (" " + "+".join(b["cues"]) if b.get("cues") else "")
        scene.timeline_markers.new(name, frame=b["frame"] + offset)
    ad = obj.animation_data
    action = ad.action
    tracks = [ad.nla_tracks.new(), ad.nla_tracks.new()]
    tracks[0].name, tracks[1].name = "dancecut units (odd)", "dancecut units (even)"
    strips = []
    for i, s in enumerate(doc["segments"]):
        name = f"seg{i + 1:02d} {s['start_label']}-{s['end_label']}"
        start, end = s["start_frame"] + offset, s["end_frame"] + offset
        strip = tracks[i % 2].strips.new(name, start, action)
        strip.action_frame_start = start
        strip.action_frame_end = end
        strips.append(strip)
    ad.action = None  # the strips play the take
    if doc["segments"]:
        scene.frame_start = doc["segments"][0]["start_frame"] + offset
        scene.frame_end = doc["segments"][-1]["end_frame"] + offset
    return strips


def main():
    take, segments, offset, no_import = arguments(sys.argv)
    doc = read_segments(segments)
    if not no_import:
        import_take(take)
    scene = bpy.context.scene
    strips = apply(doc, scene, animated_object(scene), offset)
    print(f"dancecut: {len(doc['boundaries'])} markers, {len(strips)} NLA strips from {segments}")


if __name__ == "__main__":
    main()
