// The timeline: a ruler with seconds and the count grid (phrase starts labelled "1.1", "2.1", ...),
// one lane per dancer with its segments as coloured blocks, a playhead, and the loop band.
import { segment_colour } from './data.js';

const k_ruler_h = 34;      // px
const k_lane_h = 34;       // px, matches .lane in style.css
const k_pad_px = 12;       // px of empty timeline before 0 s and after the end
const k_max_width_px = 30000;

// A block's text: its number, and the segment's label when the page names its segments (compose).
function block_text(s, si) {
  return s.label ? `${si + 1} ${s.label}` : String(si + 1);
}

export class timeline {
  // `on_seek(t_s)` is called for a click on the ruler or an empty part of a lane;
  // `on_segment(dancer, index)` for a click on a segment block.
  constructor(root, data, duration_s, on_seek, on_segment) {
    this.edit_rows = null;
    this.data = data;
    this.duration_s = Math.max(duration_s, 1e-3);
    this.scroll = root.querySelector('#timeline-scroll');
    this.inner = root.querySelector('#timeline-inner');
    this.ruler = root.querySelector('#ruler');
    this.lanes = root.querySelector('#lanes');
    this.playhead = root.querySelector('#playhead');
    this.loop_band = root.querySelector('#loop-band');
    this.zoom = 1;
    this.blocks = [];
    this.lane_els = [];
    this.on_seek = on_seek;
    this.on_segment = on_segment;
    data.dancers.forEach((d, di) => {
      const lane = document.createElement('div');
      lane.className = 'lane';
      lane.dataset.dancer = String(di);
      const name = document.createElement('span');
      name.className = 'lane-name';
      name.textContent = d.name;
      lane.appendChild(name);
      this.blocks.push([]);
      this.lane_els.push(lane);
      this.lanes.appendChild(lane);
      this.build_blocks(di);
    });
    const seek_from_event = (e) => {
      const r = this.inner.getBoundingClientRect();
      on_seek(Math.min(Math.max(this.time_of_x(e.clientX - r.left), 0), this.duration_s));
    };
    this.ruler.addEventListener('click', seek_from_event);
    this.lanes.addEventListener('click', seek_from_event);
    this.layout();
  }

  // (Re)draws dancer di's segment blocks from data.dancers[di].segments (after an edit).
  build_blocks(di) {
    const d = this.data.dancers[di];
    const lane = this.lane_els[di];
    for (const b of this.blocks[di]) b.remove();
    const row = [];
    d.segments.forEach((s, si) => {
      const b = document.createElement('div');
      b.className = 'segment-block';
      b.dataset.dancer = String(di);
      b.dataset.index = String(si);
      b.dataset.startS = String(s.start_s);
      b.dataset.endS = String(s.end_s);
      b.dataset.startCount = String(s.start_count);
      b.style.background = segment_colour(si);
      const unit = s.label ? ` (${s.label})` : '';
      b.title = `${d.name}: segment ${si + 1}${unit}, counts ${s.start_label} to ${s.end_label} ` +
        `(c${s.start_count}-c${s.end_count}), ${s.start_s.toFixed(2)}-${s.end_s.toFixed(2)} s` +
        (s.cues && s.cues.length ? `, cues: ${s.cues.join(', ')}` : '');
      b.textContent = block_text(s, si);
      b.addEventListener('click', (e) => { e.stopPropagation(); this.on_segment(di, si); });
      lane.appendChild(b);
      row.push(b);
    });
    this.blocks[di] = row;
    if (this.edit_rows) this.mark_edit_row(di);
    if (this.lane_els.length === this.data.dancers.length) this.layout();   // not while the lanes are being made
  }

  // Edit and annotation modes: under each lane a row of count cells. A click on a cell, or a drag
  // from a boundary's cell (or a segment block's left edge) to another count, calls
  // on_edit({ kind: 'toggle' | 'move', dancer, count, from, to, shift }). `marked(di)` gives the
  // counts to mark.
  enable_editing(on_edit, marked) {
    this.edit_rows = [];
    this.marked = marked;
    this.data.dancers.forEach((d, di) => {
      const row = document.createElement('div');
      row.className = 'edit-row';
      row.dataset.dancer = String(di);
      const cells = d.counts.times_s.map((t, k) => {
        const c = document.createElement('div');
        c.className = 'count-cell' + (d.counts.phrase_start[k] ? ' phrase' : '');
        c.dataset.dancer = String(di);
        c.dataset.count = String(k);
        c.title = `count ${d.counts.labels[k]} (c${k}, ${t.toFixed(2)} s): click to toggle a boundary` +
          (d.counts.phrase_start[k] ? '; a phrase start: shift-click to remove it' : '');
        row.appendChild(c);
        return c;
      });
      this.edit_rows.push(cells);
      this.lane_els[di].after(row);
    });
    // Pointer: down on a cell or on a block's edge, up on a count.
    let drag = null;
    const count_of_x = (di, client_x) => {
      const r = this.inner.getBoundingClientRect();
      const t = this.time_of_x(client_x - r.left);
      const ct = this.data.dancers[di].counts.times_s;
      let best = 0;
      for (let k = 1; k < ct.length; k++) if (Math.abs(ct[k] - t) < Math.abs(ct[best] - t)) best = k;
      return best;
    };
    this.lanes.addEventListener('pointerdown', (e) => {
      const cell = e.target.closest('.count-cell');
      const block = e.target.closest('.segment-block');
      let di, from;
      if (cell) {
        di = Number(cell.dataset.dancer); from = Number(cell.dataset.count);
      } else if (block) {
        const r = block.getBoundingClientRect();
        if (e.clientX - r.left > 6) return;   // only the left edge of a block is a handle
        di = Number(block.dataset.dancer); from = Number(block.dataset.startCount);
      } else {
        return;
      }
      drag = { di, from, x: e.clientX, on_edge: !!block };
      e.preventDefault();
      e.stopPropagation();
    });
    window.addEventListener('pointermove', (e) => {
      if (!drag) return;
      const to = count_of_x(drag.di, e.clientX);
      this.edit_rows[drag.di].forEach((c, k) => c.classList.toggle('drop', k === to && to !== drag.from));
    });
    window.addEventListener('pointerup', (e) => {
      if (!drag) return;
      const { di, from, x, on_edge } = drag;
      drag = null;
      this.edit_rows[di].forEach((c) => c.classList.remove('drop'));
      const to = count_of_x(di, e.clientX);
      if (Math.abs(e.clientX - x) < 3 || to === from) {
        if (!on_edge) on_edit({ kind: 'toggle', dancer: di, count: from, shift: e.shiftKey });
        this.suppress_click = on_edge;
        return;
      }
      this.suppress_click = true;
      on_edit({ kind: 'move', dancer: di, from, to, shift: e.shiftKey });
    });
    // A drag ends with a click on whatever is under the pointer: not a seek or a segment jump.
    this.lanes.addEventListener('click', (e) => {
      if (this.suppress_click || e.target.closest('.count-cell')) { e.stopPropagation(); this.suppress_click = false; }
    }, true);
    this.data.dancers.forEach((d, di) => this.mark_edit_row(di));
    this.layout();
  }

  mark_edit_row(di) {
    const on = new Set(this.marked(di));
    this.edit_rows[di].forEach((c, k) => c.classList.toggle('boundary', on.has(k)));
  }

  px_per_s() {
    const avail = Math.max(200, this.scroll.clientWidth - 2 * k_pad_px);
    return (avail / this.duration_s) * this.zoom;
  }
  x_of_time(t_s) { return k_pad_px + t_s * this.px_per_s(); }
  time_of_x(x) { return (x - k_pad_px) / this.px_per_s(); }

  set_zoom(z, keep_time_s) {
    const avail = Math.max(200, this.scroll.clientWidth - 2 * k_pad_px);
    const max_zoom = Math.max(1, (k_max_width_px - 2 * k_pad_px) / avail);
    this.zoom = Math.min(Math.max(z, 1), max_zoom);
    this.layout();
    if (keep_time_s !== undefined) this.reveal(keep_time_s, true);
  }

  layout() {
    const width = Math.ceil(this.x_of_time(this.duration_s) + k_pad_px);
    this.inner.style.width = `${width}px`;
    this.data.dancers.forEach((d, di) => {
      d.segments.forEach((s, si) => {
        const b = this.blocks[di][si];
        const x0 = this.x_of_time(s.start_s), x1 = this.x_of_time(s.end_s);
        b.style.left = `${x0}px`;
        b.style.width = `${Math.max(2, x1 - x0 - 1)}px`;
        b.textContent = x1 - x0 > 18 ? block_text(s, si) : '';
      });
      if (this.edit_rows) {
        const ct = d.counts.times_s;
        this.edit_rows[di].forEach((c, k) => {
          const half = (k + 1 < ct.length ? ct[k + 1] - ct[k] : ct[k] - ct[k - 1] || 0.5) / 2;
          const x0 = this.x_of_time(ct[k] - half), x1 = this.x_of_time(ct[k] + half);
          c.style.left = `${x0}px`;
          c.style.width = `${Math.max(2, x1 - x0)}px`;
        });
      }
    });
    this.draw_ruler(width);
  }

  draw_ruler(width) {
    const k = window.devicePixelRatio || 1;
    const h = k_ruler_h + this.data.dancers.length * k_lane_h;
    const c = this.ruler;
    c.width = Math.floor(width * k);
    c.height = Math.floor(k_ruler_h * k);
    c.style.width = `${width}px`;
    c.style.height = `${k_ruler_h}px`;
    const g = c.getContext('2d');
    g.setTransform(k, 0, 0, k, 0, 0);
    g.clearRect(0, 0, width, h);
    g.font = '10px system-ui, sans-serif';
    g.textBaseline = 'top';
    // Seconds along the top.
    const pps = this.px_per_s();
    const step = [0.1, 0.25, 0.5, 1, 2, 5, 10, 15, 30, 60].find((s) => s * pps >= 48) || 60;
    g.fillStyle = '#7d8394';
    g.strokeStyle = '#3a4050';
    for (let t = 0; t <= this.duration_s + 1e-9; t += step) {
      const x = Math.round(this.x_of_time(t)) + 0.5;
      g.beginPath(); g.moveTo(x, 0); g.lineTo(x, 5); g.stroke();
      g.fillText(`${step < 1 ? t.toFixed(2) : t.toFixed(0)} s`, x + 2, 1);
    }
    // Count grid of the first dancer with counts (each lane also gets its own grid lines below).
    const d = this.data.dancers.find((dd) => dd.counts.times_s.length) || this.data.dancers[0];
    const ct = d.counts.times_s;
    const count_px = ct.length > 1 ? (ct[ct.length - 1] - ct[0]) / (ct.length - 1) * pps : 0;
    for (let i = 0; i < ct.length; i++) {
      const x = Math.round(this.x_of_time(ct[i])) + 0.5;
      const phrase = d.counts.phrase_start[i];
      g.strokeStyle = phrase ? '#c9cfdb' : '#4a5163';
      g.beginPath(); g.moveTo(x, phrase ? 13 : 24); g.lineTo(x, k_ruler_h); g.stroke();
      const label = d.counts.labels[i];
      if (phrase && count_px * 8 > 26) {
        g.fillStyle = '#e6e8ee'; g.font = '600 11px system-ui, sans-serif';
        g.fillText(label, x + 3, 14);
      } else if (count_px > 22) {
        g.fillStyle = '#8a90a0'; g.font = '10px system-ui, sans-serif';
        g.fillText(label.split('.').pop(), x + 2, 22);
      }
    }
    // Lane backgrounds: phrase lines per dancer.
    this.data.dancers.forEach((dd, di) => {
      const lane = this.lane_els[di];
      const stops = [];
      dd.counts.times_s.forEach((t, i) => {
        if (dd.counts.phrase_start[i]) stops.push(this.x_of_time(t));
      });
      lane.style.backgroundImage = stops.length
        ? stops.map(() => 'linear-gradient(#3a4050, #3a4050)').join(',') : 'none';
      lane.style.backgroundSize = stops.map(() => '1px 100%').join(',');
      lane.style.backgroundPosition = stops.map((x) => `${Math.round(x)}px 0`).join(',');
      lane.style.backgroundRepeat = 'no-repeat';
    });
  }

  // Moves the playhead; when `follow`, scrolls so it stays in view.
  set_time(t_s, follow) {
    const x = this.x_of_time(t_s);
    this.playhead.style.left = `${x}px`;
    this.playhead.dataset.timeS = t_s.toFixed(4);
    if (follow) this.reveal(t_s, false);
  }

  reveal(t_s, centre) {
    const x = this.x_of_time(t_s);
    const left = this.scroll.scrollLeft, w = this.scroll.clientWidth;
    if (centre) this.scroll.scrollLeft = Math.max(0, x - w / 2);
    else if (x < left + 20 || x > left + w - 40) this.scroll.scrollLeft = Math.max(0, x - w * 0.2);
  }

  set_current(dancer_segments, loop) {
    this.blocks.forEach((row, di) => row.forEach((b, si) => {
      b.classList.toggle('current', dancer_segments[di] === si);
      b.classList.toggle('looping', !!loop && loop.dancer === di && loop.index === si);
    }));
    if (loop) {
      this.loop_band.hidden = false;
      this.loop_band.style.left = `${this.x_of_time(loop.start_s)}px`;
      this.loop_band.style.width = `${this.x_of_time(loop.end_s) - this.x_of_time(loop.start_s)}px`;
      this.loop_band.style.top = `${k_ruler_h + this.lane_els[loop.dancer].offsetTop}px`;
    } else {
      this.loop_band.hidden = true;
    }
  }
}
