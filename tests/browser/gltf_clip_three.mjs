// Loads glTF clips written by `dancecut cut --format gltf` with three.js' own GLTFLoader (the
// viewer's three, viewer/node_modules/three) and checks what a three.js app sees: one animation
// clip whose duration is the clip's (frames - 1) / fps, one node per skeleton point, keyed tracks for
// every joint. GLTFLoader.parse runs in node: a skeleton-only .glb needs no DOM, no image or WebGL.
//
//   node gltf_clip_three.mjs THREE_DIR CLIPS_DIR JOINTS POINTS   (the source's, from dancecut info)
//
// Prints "ok: ..." / "FAIL: ..."; exits 1 when a check fails.
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { pathToFileURL } from 'node:url';

const [three_dir, clips_dir, joints_arg, points_arg] = process.argv.slice(2);
const joints = Number(joints_arg), points = Number(points_arg);
const { GLTFLoader } = await import(pathToFileURL(join(three_dir, 'examples/jsm/loaders/GLTFLoader.js')).href);
const index = JSON.parse(readFileSync(join(clips_dir, 'index.json'), 'utf8'));
let failures = 0;
const check = (cond, what) => { console.log(`${cond ? 'ok' : 'FAIL'}: ${what}`); if (!cond) failures++; };

const fps = 1 / index.source.frame_time_s;
for (const c of index.clips) {
  const bytes = readFileSync(join(clips_dir, c.file));
  const buffer = bytes.buffer.slice(bytes.byteOffset, bytes.byteOffset + bytes.byteLength);
  const gltf = await new Promise((resolve, reject) => new GLTFLoader().parse(buffer, '', resolve, reject));
  const clip = gltf.animations[0];
  const want = (c.frames.clip_frames - 1) / fps;
  let nodes = 0;
  gltf.scene.traverse(() => { nodes++; });
  const tracks = new Set(clip.tracks.map((t) => t.name.split('.')[0]));
  const keys = clip.tracks.find((t) => t.name.endsWith('.quaternion')).times.length;
  check(gltf.animations.length === 1 && Math.abs(clip.duration - want) < 1e-4,
        `${c.file}: one animation of ${clip.duration.toFixed(4)} s (want ${want.toFixed(4)} s)`);
  check(keys === c.frames.clip_frames, `${c.file}: ${keys} rotation keys (want ${c.frames.clip_frames})`);
  // The scene holds the skeleton's points (joints and End Sites), plus three's own Scene group.
  check(nodes - 1 === points && tracks.size === joints,
        `${c.file}: ${nodes - 1} nodes (want ${points}), ${tracks.size} animated (want ${joints})`);
}
process.exit(failures ? 1 : 0);
