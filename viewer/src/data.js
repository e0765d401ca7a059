// The page's data: the JSON that `dancecut view` writes into <script id="dancecut-data">
// (format "dancecut-view", documented in docs/viewer.md), decoded for drawing.

// Decodes standard base64 into bytes.
export function base64_bytes(b64) {
  const bin = atob(b64);
  const bytes = new Uint8Array(bin.length);
  for (let i = 0; i < bin.length; i++) bytes[i] = bin.charCodeAt(i);
  return bytes;
}

// Little-endian float32 values from base64 (DataView, so it does not depend on the host's order).
export function base64_float32(b64) {
  const bytes = base64_bytes(b64);
  const n = Math.floor(bytes.length / 4);
  const view = new DataView(bytes.buffer, bytes.byteOffset, n * 4);
  const out = new Float32Array(n);
  for (let i = 0; i < n; i++) out[i] = view.getFloat32(i * 4, true);
  return out;
}

// Reads and checks the embedded data; throws an Error saying what is wrong.
export function load_data(doc) {
  const el = doc.getElementById('dancecut-data');
  if (!el) throw new Error('dancecut view: the page has no #dancecut-data block');
  const data = JSON.parse(el.textContent);
  if (data.format !== 'dancecut-view') throw new Error(`dancecut view: data format is "${data.format}", expected "dancecut-view"`);
  if (!Array.isArray(data.dancers) || data.dancers.length === 0) throw new Error('dancecut view: no dancers in the data');
  for (const d of data.dancers) {
    d.positions = base64_float32(d.positions_f32_b64);
    delete d.positions_f32_b64;
    const want = d.num_frames * d.num_points * 3;
    if (d.positions.length !== want) {
      throw new Error(`dancecut view: dancer "${d.name}" has ${d.positions.length} position values, expected ${want}`);
    }
    d.duration_s = (d.num_frames - 1) * d.frame_time_s;
    d.segments = d.segments || [];
    d.counts = d.counts || { times_s: [], labels: [], phrase_start: [] };
  }
  return data;
}

// Position of `point` of dancer `d` at time `t_s`, linearly interpolated between frames, into `out`
// (an array of 3). Does not interpolate out of a leading reference pose.
export function point_at(d, t_s, point, out) {
  const ft = Math.min(Math.max(t_s / d.frame_time_s, 0), d.num_frames - 1);
  const f0 = Math.floor(ft);
  const f1 = Math.min(f0 + 1, d.num_frames - 1);
  let a = ft - f0;
  if (d.reference_pose_frame === f0) a = 0;
  const p = d.positions;
  const i0 = (f0 * d.num_points + point) * 3;
  const i1 = (f1 * d.num_points + point) * 3;
  out[0] = p[i0] + (p[i1] - p[i0]) * a;
  out[1] = p[i0 + 1] + (p[i1 + 1] - p[i0 + 1]) * a;
  out[2] = p[i0 + 2] + (p[i1 + 2] - p[i0 + 2]) * a;
  return out;
}

// Index of the segment of `d` holding time `t_s` (start <= t < end; the last one includes its end), or -1.
export function segment_at(d, t_s) {
  const s = d.segments;
  let lo = 0, hi = s.length - 1, found = -1;
  while (lo <= hi) {
    const mid = (lo + hi) >> 1;
    if (s[mid].start_s <= t_s) { found = mid; lo = mid + 1; } else hi = mid - 1;
  }
  if (found < 0) return -1;
  const seg = s[found];
  if (t_s < seg.end_s || (found === s.length - 1 && t_s <= seg.end_s + 1e-9)) return found;
  return -1;
}

// Index of the last count of `d` at or before `t_s`, or -1 before the first count.
export function count_at(d, t_s) {
  const c = d.counts.times_s;
  let lo = 0, hi = c.length - 1, found = -1;
  while (lo <= hi) {
    const mid = (lo + hi) >> 1;
    if (c[mid] <= t_s + 1e-6) { found = mid; lo = mid + 1; } else hi = mid - 1;
  }
  return found;
}

// Segment colours: a light qualitative palette (after Tableau 10) readable with dark text.
export const k_palette = ['#7aa6d6', '#f5a55c', '#ec7f81', '#8fd0ca', '#86c17d', '#f1d66f', '#c9a0c0',
  '#ffb3bb', '#c3a28d', '#b9b2f0'];
export function segment_colour(index) { return k_palette[index % k_palette.length]; }
