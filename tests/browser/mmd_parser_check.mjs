// The outside check of the MMD files dancecut writes: mmd-parser (the parser three.js' MMDLoader
// uses, shipped with three as examples/jsm/libs/mmdparser.module.js) reads a PMX model and VMD
// motions written by our writers, and what it reads is compared with what was meant to be written
// (the bones' names, parents and rest positions; the keys' bone names, frame numbers, translations
// and rotations; the model name). Run by tests/unit/io/mmd_test.cpp.
//
//   node mmd_parser_check.mjs THREE_DIR EXPECTED.json
//
// EXPECTED.json: {"pmx": {"path", "bones": [{"name", "english_name", "parent", "position"}]},
//                 "vmd": [{"path", "model_name", "keys": [{"bone", "frame", "translation", "rotation"}]}]}
// Prints "ok: ..." / "FAIL: ..." per file; exits 1 when a check fails.
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { pathToFileURL } from 'node:url';

const [three_dir, expected_path] = process.argv.slice(2);
const { MMDParser } = await import(pathToFileURL(join(three_dir, 'examples/jsm/libs/mmdparser.module.js')).href);
const parser = new MMDParser.Parser();
const expected = JSON.parse(readFileSync(expected_path, 'utf8'));
let failures = 0;
const check = (cond, what) => {
  console.log(`${cond ? 'ok' : 'FAIL'}: ${what}`);
  if (!cond) failures++;
};
const buffer_of = (path) => {
  const b = readFileSync(path);
  return b.buffer.slice(b.byteOffset, b.byteOffset + b.byteLength);
};
// Floats are stored as float32: equal within float32 rounding of the value written.
const near = (a, b) => a.length === b.length && a.every((x, i) => Math.abs(x - b[i]) <= 1e-6 * Math.max(1, Math.abs(b[i])));

{
  const pmx = parser.parsePmx(buffer_of(expected.pmx.path), false);
  const want = expected.pmx.bones;
  check(pmx.bones.length === want.length, `PMX: ${pmx.bones.length} bones (want ${want.length})`);
  let bad = [];
  want.forEach((w, i) => {
    const b = pmx.bones[i];
    if (!b || b.name !== w.name || b.englishName !== w.english_name || b.parentIndex !== w.parent || !near(b.position, w.position))
      bad.push(`${i} ${w.name}: read ${b && JSON.stringify([b.name, b.englishName, b.parentIndex, b.position])}`);
  });
  check(bad.length === 0, `PMX: every bone's name, English name, parent and rest position${bad.length ? ': ' + bad.slice(0, 3).join('; ') : ''}`);
}

for (const v of expected.vmd) {
  const vmd = parser.parseVmd(buffer_of(v.path), false);
  check(vmd.metadata.name === v.model_name, `${v.path}: model name "${vmd.metadata.name}" (want "${v.model_name}")`);
  check(vmd.motions.length === v.keys.length, `${v.path}: ${vmd.motions.length} bone keys (want ${v.keys.length})`);
  const bad = [];
  v.keys.forEach((w, i) => {
    const k = vmd.motions[i];
    if (!k || k.boneName !== w.bone || k.frameNum !== w.frame || !near(k.position, w.translation) || !near(k.rotation, w.rotation))
      bad.push(`${i} ${w.bone}@${w.frame}: read ${k && JSON.stringify([k.boneName, k.frameNum, k.position, k.rotation])}`);
  });
  check(bad.length === 0, `${v.path}: every key's bone name, frame number, translation and rotation${bad.length ? ': ' + bad.slice(0, 3).join('; ') : ''}`);
}
process.exit(failures ? 1 : 0);
