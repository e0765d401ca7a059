// The timeline: a ruler with seconds and the count grid (phrase starts labelled "1.1", "2.1", ...),
// one lane per dancer with its segments as coloured blocks, a playhead, and the loop band.
import { segment_colour } from './data.js';

const k_ruler_h = 34;      // px
const k_lane_h = 34;       // px, matches .lane in style.css
const k_pad_px = 12;       // px of empty timeline before 0 s and after the end
const k_max_width_px = 30000;

export class timeline {
  // `on_seek(t_s)` is called for a click on the ruler or an empty part of a lane;
  // `on_segment(dancer, index)` for a click on a segment block.
  constructor(root, data, duration_s, on_seek, on_segment) {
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
    this.on_seek = on_seek;
    data.dancers.forEach((d, di) => {
      const lane = document.createElement('div');
      lane.className = 'lane';
      lane.dataset.dancer = String(di);
      const name = document.createElement('span');
      name.className = 'lane-name';
      name.textContent = d.name;
      lane.appendChild(name);
      const row = [];
      d.segments.forEach((s, si) => {
        const b = document.createElement('div');
        b.className = 'segment-block';
        b.dataset.dancer = String(di);
        b.dataset.index = String(si);
        b.dataset.startS = String(s.start_s);
        b.dataset.endS = String(s.end_s);
        b.style.background = segment_colour(si);
        b.title = `${d.name}: segment ${si + 1}, counts ${s.start_label} to ${s.end_label} ` +
          `(c${s.start_count}-c${s.end_count}), ${s.start_s.toFixed(2)}-${s.end_s.toFixed(2)} s` +
          (s.cues && s.cues.length ? `, cues: ${s.cues.join(', ')}` : '');
        b.textContent = String(si + 1);
        b.addEventListener('click', (e) => { e.stopPropagation(); on_segment(di, si); });
        lane.appendChild(b);
        row.push(b);
      });
      this.blocks.push(row);
      this.lanes.appendChild(lane);
    });
    const seek_from_event = (e) => {
      const r = this.inner.getBoundingClientRect();
      on_seek(Math.min(Math.max(this.time_of_x(e.clientX - r.left), 0), this.duration_s));
    };
    this.ruler.addEventListener('click', seek_from_event);
    this.lanes.addEventListener('click', seek_from_event);
    this.layout();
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
        b.textContent = x1 - x0 > 18 ? String(si + 1) : '';
      });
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
      const lane = this.lanes.children[di];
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
      this.loop_band.style.top = `${k_ruler_h + loop.dancer * k_lane_h}px`;
    } else {
      this.loop_band.hidden = true;
    }
  }
}
