// Boundaries chosen by hand, on counts: the edit mode's model (toggle, move, undo/redo), the
// segments that follow from them (as segments_from_boundaries in src/segment/segmentation.cpp), and
// what Save downloads: a segments JSON (format "dancecut-segments", the automatic run's document
// with "source": "edited" and the method's boundaries kept in "automatic_boundaries",
// docs/formats/segments-json.md) and a truth file (one count a line, docs/formats/truth.md).
// The annotation mode uses the same model for an annotator's marks.

// An undoable set of boundary counts. Every change is one step of the history.
export class boundary_set {
  constructor(counts) {
    this.counts = [...new Set(counts)].sort((a, b) => a - b);
    this.done = [];
    this.undone = [];
  }
  has(c) { return this.counts.includes(c); }
  change(next) {
    this.done.push(this.counts);
    this.undone = [];
    this.counts = [...new Set(next)].sort((a, b) => a - b);
  }
  toggle(c) { this.change(this.has(c) ? this.counts.filter((x) => x !== c) : [...this.counts, c]); }
  // Moves the boundary at `from` to `to` (a boundary already at `to` absorbs it).
  move(from, to) {
    if (from === to || !this.has(from)) return false;
    this.change([...this.counts.filter((x) => x !== from), to]);
    return true;
  }
  undo() {
    if (!this.done.length) return false;
    this.undone.push(this.counts);
    this.counts = this.done.pop();
    return true;
  }
  redo() {
    if (!this.undone.length) return false;
    this.done.push(this.counts);
    this.counts = this.undone.pop();
    return true;
  }
}

// The segments covering count 0 to the last count that `counts` (sorted boundaries) make on the
// dancer's grid, in the page's segment form. `cues_of(count)` gives a boundary's cues and score.
export function segments_from_counts(d, counts, cues_of) {
  const c = d.counts;
  const last = c.times_s.length - 1;
  if (last < 0) return [];
  const starts = [];
  if (!counts.length || counts[0] !== 0) starts.push(0);
  for (const k of counts) if (k < last && k >= 0) starts.push(k);
  return starts.map((k, i) => {
    const end = i + 1 < starts.length ? starts[i + 1] : last;
    const b = (counts.includes(k) && cues_of(k)) || { cues: [], score: 0 };
    return {
      start_count: k, end_count: end, start_label: c.labels[k], end_label: c.labels[end],
      start_frame: c.frames[k], end_frame: c.frames[end], start_s: c.times_s[k], end_s: c.times_s[end],
      cues: b.cues || [], score: b.score || 0,
    };
  });
}

// The method's own boundaries of a dancer's document (kept through repeated edits).
export function automatic_boundaries(doc) {
  return doc.source === 'edited' && Array.isArray(doc.automatic_boundaries) ? doc.automatic_boundaries : doc.boundaries;
}

// The segments document Save downloads: the page's document with the edited boundaries.
export function edited_document(d, counts, generator) {
  const doc = JSON.parse(JSON.stringify(d.segments_document));
  const auto = automatic_boundaries(doc);
  const known = new Map();
  for (const b of [...auto, ...doc.boundaries]) known.set(b.count, b);
  const c = d.counts;
  doc.source = 'edited';
  doc.automatic_boundaries = auto;
  doc.boundaries = counts.map((k) => {
    const b = known.get(k);
    return { count: k, label: c.labels[k], frame: c.frames[k], time_s: c.times_s[k],
             cues: b ? b.cues : [], score: b ? b.score : 0 };
  });
  const cues_of = (k) => doc.boundaries.find((b) => b.count === k);
  doc.segments = segments_from_counts(d, counts, cues_of).map((s) => ({
    start_count: s.start_count, end_count: s.end_count, start_label: s.start_label, end_label: s.end_label,
    length_counts: s.end_count - s.start_count, start_frame: s.start_frame, end_frame: s.end_frame,
    start_s: s.start_s, end_s: s.end_s }));
  const auto_counts = auto.map((b) => b.count);
  doc.edit = { generator, added: counts.filter((k) => !auto_counts.includes(k)),
               removed: auto_counts.filter((k) => !counts.includes(k)) };
  return doc;
}

// A truth file: a comment header (`# key: value` lines, read back by dancecut eval) and one
// 0-based count a line with its label and time.
export function truth_text(d, counts, fields) {
  const c = d.counts;
  const lines = ['# dancecut truth: one 0-based count a line (docs/formats/truth.md)'];
  for (const [k, v] of Object.entries(fields)) if (v !== undefined && v !== null && v !== '') lines.push(`# ${k}: ${v}`);
  lines.push(`# take: ${d.source}, ${d.num_frames} frames at ${(1 / d.frame_time_s).toFixed(3)} fps`);
  if (d.content_hash) lines.push(`# content_hash: ${d.content_hash}`);
  for (const k of counts) lines.push(`${k}  # ${c.labels[k]}  ${c.times_s[k].toFixed(3)} s`);
  return lines.join('\n') + '\n';
}

// Offers `text` as a file download (the page has no server).
export function download(name, text, mime) {
  const a = document.createElement('a');
  a.href = URL.createObjectURL(new Blob([text], { type: mime }));
  a.download = name;
  document.body.appendChild(a);
  a.click();
  setTimeout(() => { URL.revokeObjectURL(a.href); a.remove(); }, 1000);
}
