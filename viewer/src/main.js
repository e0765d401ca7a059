// dancecut view: the page's controller. Playback clock (the song's clock when a song is embedded and
// playing), transport, keyboard shortcuts, segment table, and the hooks the browser test reads
// (window.dancecut_viewer).
import { load_data, base64_bytes, segment_at, count_at, segment_colour } from './data.js';
import { stage, flat_stage, webgl_available } from './scene.js';
import { timeline } from './timeline.js';

const $ = (id) => document.getElementById(id);
const k_resync_s = 0.08;   // re-seek the song when it drifts further than this from the motion clock

function fmt_s(t) { return `${t.toFixed(2)} s`; }

function start() {
  const data = load_data(document);
  const dancers = data.dancers;
  const duration_s = Math.max(...dancers.map((d) => d.duration_s));
  const state = { t: 0, playing: false, speed: 1, loop: null, tab: 0, follow: true, side_by_side: true,
                  last_ms: null, current: dancers.map(() => -1) };

  // Header.
  $('title-text').textContent = dancers.map((d) => d.name).join(' · ');
  const d0 = dancers[0];
  const tempo = d0.tempo ? `${d0.tempo.bpm.toFixed(1)} BPM (${d0.tempo.source})` : 'no tempo';
  $('meta').textContent = [`${dancers.length} dancer${dancers.length > 1 ? 's' : ''}`,
    `${(1 / d0.frame_time_s).toFixed(0)} fps`, fmt_s(duration_s), tempo,
    d0.method ? `method ${d0.method}` : '', data.audio ? `song: ${data.audio.name}` : 'no song',
    data.generator || ''].filter(Boolean).join(' · ');
  $('meta').title = $('meta').textContent;
  $('title').title = $('title-text').textContent;

  // Song.
  let audio = null;
  if (data.audio) {
    const blob = new Blob([base64_bytes(data.audio.data_b64)], { type: data.audio.mime });
    audio = new Audio(URL.createObjectURL(blob));
    audio.preload = 'auto';
    audio.preservesPitch = true;
    audio.addEventListener('error', () => { $('meta').textContent += ' · the song could not be decoded'; audio = null; });
  }
  const song_offset_s = data.audio ? data.audio.offset_s || 0 : 0;   // song time = motion time + offset
  let audio_master = false;
  const audio_in_range = (t) => audio && Number.isFinite(audio.duration) &&
    t + song_offset_s >= 0 && t + song_offset_s < audio.duration;
  function sync_audio(force) {
    if (!audio) return;
    if (!state.playing || !audio_in_range(state.t)) {
      if (!audio.paused) audio.pause();
      audio_master = false;
      return;
    }
    const want = state.t + song_offset_s;
    if (force || Math.abs(audio.currentTime - want) > k_resync_s) audio.currentTime = want;
    audio.playbackRate = state.speed;
    if (audio.paused) {
      const p = audio.play();
      if (p && p.catch) p.catch(() => { audio_master = false; });
    }
  }
  if (audio) {
    audio.addEventListener('playing', () => { audio_master = true; });
    audio.addEventListener('pause', () => { audio_master = false; });
    audio.addEventListener('waiting', () => { audio_master = false; });
  }

  // Stage.
  const canvas = $('scene');
  let view;
  if (webgl_available()) {
    view = new stage(canvas, data);
  } else {
    view = new flat_stage(canvas, data);
    const note = $('no-webgl');
    note.hidden = false;
    note.style.alignItems = 'flex-end';
    note.textContent = 'WebGL is not available in this browser: showing a flat front view.';
  }

  // Timeline.
  const tl = new timeline($('timeline'), data, duration_s, (t) => seek(t), (di, si) => select_segment(di, si, true));

  // Segment table (one tab per dancer).
  const tabs = $('tabs');
  function build_table() {
    const d = dancers[state.tab];
    const thead = $('segments').querySelector('thead');
    const tbody = $('segments').querySelector('tbody');
    thead.innerHTML = '<tr><th>#</th><th>counts</th><th>time (s)</th><th>len</th><th>cues</th></tr>';
    tbody.innerHTML = '';
    d.segments.forEach((s, si) => {
      const tr = document.createElement('tr');
      tr.dataset.index = String(si);
      const len = s.end_count - s.start_count;
      const cells = [
        `<span class="swatch" style="background:${segment_colour(si)}"></span>${si + 1}`,
        `${s.start_label}–${s.end_label} <span class="cues">c${s.start_count}–${s.end_count}</span>`,
        `${s.start_s.toFixed(2)}–${s.end_s.toFixed(2)}`,
        String(len),
        `<span class="cues">${(s.cues || []).join(', ')}</span>`,
      ];
      for (const html of cells) {
        const td = document.createElement('td');
        td.innerHTML = html;
        tr.appendChild(td);
      }
      tr.addEventListener('click', () => select_segment(state.tab, si, true));
      tbody.appendChild(tr);
    });
    if (!d.segments.length) tbody.innerHTML = '<tr><td colspan="5">no segments</td></tr>';
    state.table_current = -1;
  }
  if (dancers.length > 1) {
    dancers.forEach((d, di) => {
      const b = document.createElement('button');
      b.textContent = d.name;
      b.dataset.dancer = String(di);
      b.addEventListener('click', () => { set_tab(di); b.blur(); });
      tabs.appendChild(b);
    });
  }
  function set_tab(di) {
    state.tab = di;
    [...tabs.children].forEach((b, i) => b.classList.toggle('on', i === di));
    build_table();
    refresh(true);
  }

  // Transport.
  function seek(t) {
    state.t = Math.min(Math.max(t, 0), duration_s);
    if (state.loop && (state.t < state.loop.start_s - 1e-9 || state.t > state.loop.end_s + 1e-9)) state.loop = null;
    sync_audio(true);
    view.snap(state.t);
    refresh(true);
  }
  function set_playing(p) {
    if (p && !state.loop && state.t >= duration_s - 1e-6) state.t = 0;
    state.playing = p;
    state.last_ms = null;
    $('play').innerHTML = p ? '&#10074;&#10074;' : '&#9654;';
    sync_audio(true);
  }
  function select_segment(di, si, play) {
    const s = dancers[di].segments[si];
    if (!s) return;
    if (di !== state.tab) set_tab(di);
    state.loop = { dancer: di, index: si, start_s: s.start_s, end_s: s.end_s };
    state.t = s.start_s;
    view.snap(state.t);
    if (play) set_playing(true); else sync_audio(true);
    refresh(true);
  }
  function toggle_loop() {
    if (state.loop) { state.loop = null; refresh(true); return; }
    const d = dancers[state.tab];
    const si = segment_at(d, state.t);
    if (si >= 0) {
      const s = d.segments[si];
      state.loop = { dancer: state.tab, index: si, start_s: s.start_s, end_s: s.end_s };
    }
    refresh(true);
  }
  function set_speed(v) {
    state.speed = v;
    $('speed').value = String(v);
    if (audio) audio.playbackRate = v;
  }
  function step_count(dir) {
    const d = dancers[state.tab];
    const c = d.counts.times_s;
    if (!c.length) { step_frame(dir * Math.round(0.5 / d.frame_time_s)); return; }
    const i = count_at(d, state.t);
    const on_count = i >= 0 && Math.abs(c[i] - state.t) < 1e-3;
    let j = dir > 0 ? i + 1 : (on_count ? i - 1 : i);
    j = Math.min(Math.max(j, 0), c.length - 1);
    seek(c[j]);
  }
  function step_frame(n) {
    const d = dancers[state.tab];
    const f = Math.round(state.t / d.frame_time_s) + n;
    seek(f * d.frame_time_s);
  }
  function step_segment(dir) {
    const d = dancers[state.tab];
    if (!d.segments.length) return;
    let si = segment_at(d, state.t);
    if (si < 0) si = dir > 0 ? -1 : d.segments.length;
    const looping = !!state.loop;
    const next = Math.min(Math.max(si + dir, 0), d.segments.length - 1);
    if (next === si) return;   // already in the first / last segment
    if (looping) select_segment(state.tab, next, state.playing);
    else seek(d.segments[next].start_s);
  }

  $('play').addEventListener('click', (e) => { set_playing(!state.playing); e.currentTarget.blur(); });
  $('speed').addEventListener('change', (e) => { set_speed(Number(e.target.value)); e.target.blur(); });
  $('loop').addEventListener('click', (e) => { toggle_loop(); e.currentTarget.blur(); });
  $('follow').addEventListener('click', (e) => {
    state.follow = !state.follow; view.follow = state.follow;
    e.currentTarget.classList.toggle('on', state.follow); e.currentTarget.blur();
  });
  $('layout').addEventListener('click', (e) => {
    state.side_by_side = !state.side_by_side;
    view.set_layout(state.side_by_side);
    view.snap(state.t);
    e.currentTarget.classList.toggle('on', state.side_by_side);
    e.currentTarget.textContent = state.side_by_side ? 'side by side' : 'as captured';
    e.currentTarget.blur();
  });
  if (dancers.length < 2) $('layout').hidden = true;
  $('zoom-in').addEventListener('click', (e) => { tl.set_zoom(tl.zoom * 2, state.t); e.currentTarget.blur(); });
  $('zoom-out').addEventListener('click', (e) => { tl.set_zoom(tl.zoom / 2, state.t); e.currentTarget.blur(); });
  $('zoom-fit').addEventListener('click', (e) => { tl.set_zoom(1); e.currentTarget.blur(); });

  window.addEventListener('keydown', (e) => {
    if (e.ctrlKey || e.metaKey || e.altKey) return;
    const tag = e.target && e.target.tagName;
    if (tag === 'SELECT' || tag === 'INPUT') return;
    let handled = true;
    switch (e.key) {
      case ' ': set_playing(!state.playing); break;
      case 'ArrowRight': if (e.shiftKey) step_frame(1); else step_count(1); break;
      case 'ArrowLeft': if (e.shiftKey) step_frame(-1); else step_count(-1); break;
      case 'ArrowDown': step_segment(1); break;
      case 'ArrowUp': step_segment(-1); break;
      case 'l': case 'L': toggle_loop(); break;
      case 'f': case 'F': $('follow').click(); break;
      case 's': case 'S': if (dancers.length > 1) $('layout').click(); break;
      case '[': set_speed([0.25, 0.5, 0.75, 1, 1.5, 2].filter((v) => v < state.speed).pop() || 0.25); break;
      case ']': set_speed([0.25, 0.5, 0.75, 1, 1.5, 2].find((v) => v > state.speed) || 2); break;
      case '+': case '=': tl.set_zoom(tl.zoom * 2, state.t); break;
      case '-': tl.set_zoom(tl.zoom / 2, state.t); break;
      case '0': tl.set_zoom(1); break;
      case 'Home': seek(0); break;
      case 'End': seek(duration_s); break;
      default: handled = false;
    }
    if (handled) e.preventDefault();
  });
  window.addEventListener('resize', () => { view.resize(); tl.layout(); refresh(true); });

  // Display.
  function refresh(force) {
    const d = dancers[state.tab];
    const cur = dancers.map((dd) => segment_at(dd, state.t));
    const changed = force || cur.some((v, i) => v !== state.current[i]);
    state.current = cur;
    const ci = count_at(d, state.t);
    $('now-count').textContent = ci >= 0 ? d.counts.labels[ci] : '–';
    const si = cur[state.tab];
    if (si >= 0) {
      const s = d.segments[si];
      $('now-segment').textContent = `${dancers.length > 1 ? d.name + ' · ' : ''}segment ${si + 1} · ` +
        `${s.start_label}–${s.end_label} · ${(s.cues || []).join(', ') || 'no cue'}` +
        (state.loop ? ' · looping' : '');
    } else {
      $('now-segment').textContent = state.loop ? 'looping' : '';
    }
    const frame = Math.round(state.t / d.frame_time_s);
    $('clock').textContent = `${fmt_s(state.t)} / ${fmt_s(duration_s)} · frame ${frame}` +
      (ci >= 0 ? ` · count ${ci}` : '');
    tl.set_time(state.t, state.playing);
    if (changed) {
      tl.set_current(cur, state.loop);
      $('loop').classList.toggle('on', !!state.loop);
      const rows = $('segments').querySelector('tbody').children;
      [...rows].forEach((r, i) => {
        r.classList.toggle('current', i === si);
        r.classList.toggle('looping', !!state.loop && state.loop.dancer === state.tab && state.loop.index === i);
      });
      if (si >= 0 && si !== state.table_current && rows[si]) {
        const wrap = $('table-wrap');
        const r = rows[si];
        if (r.offsetTop < wrap.scrollTop + 24 || r.offsetTop + r.offsetHeight > wrap.scrollTop + wrap.clientHeight) {
          wrap.scrollTop = Math.max(0, r.offsetTop - 60);
        }
      }
      state.table_current = si;
    }
  }

  function frame_loop(ms) {
    if (state.playing) {
      if (audio_master && audio && !audio.paused) {
        state.t = audio.currentTime - song_offset_s;
      } else if (state.last_ms !== null) {
        state.t += ((ms - state.last_ms) / 1000) * state.speed;
      }
      state.last_ms = ms;
      if (state.loop && state.t >= state.loop.end_s) {
        state.t = state.loop.start_s;
        sync_audio(true);
      } else if (!state.loop && state.t >= duration_s) {
        state.t = duration_s;
        set_playing(false);
      } else {
        sync_audio(false);
      }
      refresh(false);
    }
    view.render(state.t);
    // What this frame showed, and where the song was when it was drawn (read by the browser test).
    state.drawn = { t: state.t, song_s: audio && !audio.paused ? audio.currentTime - song_offset_s : null,
                    clock: audio_master ? 'song' : 'timer' };
    requestAnimationFrame(frame_loop);
  }

  set_tab(0);
  // Start on the first segment (after any still lead-in) rather than on a T-pose.
  const first = d0.segments.length ? d0.segments[0].start_s : 0;
  seek(first);
  view.render(state.t);
  requestAnimationFrame(frame_loop);

  // Hooks for scripted checks (tests/browser): read-only views of the state and a few actions.
  window.dancecut_viewer = {
    ready: true,
    duration_s,
    renderer: view instanceof stage ? 'webgl' : '2d',
    time_s: () => state.t,
    playing: () => state.playing,
    loop: () => (state.loop ? { ...state.loop } : null),
    speed: () => state.speed,
    segments: (di = 0) => dancers[di].segments.map((s) => ({ ...s })),
    // The song element's clock (null without a song): its time, whether it is paused, the offset.
    audio: () => (audio ? { time_s: audio.currentTime, paused: audio.paused, offset_s: song_offset_s } : null),
    // The last drawn frame: its time, the song's time then (null when silent), and which clock led.
    drawn: () => (state.drawn ? { ...state.drawn } : null),
    counts: (di = 0) => [...dancers[di].counts.times_s],
    seek, play: () => set_playing(true), pause: () => set_playing(false), set_speed,
  };
}

try {
  start();
} catch (e) {
  const el = document.getElementById('no-webgl');
  if (el) { el.hidden = false; el.textContent = String(e.message || e); }
  throw e;
}
