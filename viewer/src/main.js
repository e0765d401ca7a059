// dancecut view: the page's controller. Playback clock (the song's clock when a song is embedded and
// playing), transport, keyboard shortcuts, segment table, the edit and annotation modes, and the
// hooks the browser test reads (window.dancecut_viewer). `start` runs the named steps below on one
// `app` object (data, state, and the functions each step adds).
import { load_data, base64_bytes, segment_at, count_at, segment_colour } from './data.js';
import { stage, flat_stage, webgl_available } from './scene.js';
import { timeline } from './timeline.js';
import { boundary_set, segments_from_counts, edited_document, truth_text, download, automatic_boundaries } from './edit.js';

const $ = (id) => document.getElementById(id);
const k_resync_s = 0.08;   // re-seek the song when it drifts further than this from the motion clock
const k_speeds = [0.25, 0.5, 0.75, 1, 1.5, 2];

function fmt_s(t) { return `${t.toFixed(2)} s`; }

// The count of dancer `d` nearest to `t_s` (-1 without counts).
function nearest_count(d, t_s) {
  const c = d.counts.times_s;
  let best = -1;
  for (let k = 0; k < c.length; k++) if (best < 0 || Math.abs(c[k] - t_s) < Math.abs(c[best] - t_s)) best = k;
  return best;
}

function show_header(app) {
  const { data, dancers } = app;
  $('title-text').textContent = dancers.map((d) => d.name).join(' · ');
  const d0 = dancers[0];
  const tempo = d0.tempo ? `${d0.tempo.bpm.toFixed(1)} BPM (${d0.tempo.source})` : 'no tempo';
  const mode = data.mode === 'edit' ? 'editing the cuts' : data.mode === 'annotate' ? `annotating as ${data.annotator}` : '';
  $('meta').textContent = [mode, `${dancers.length} dancer${dancers.length > 1 ? 's' : ''}`,
    `${(1 / d0.frame_time_s).toFixed(0)} fps`, fmt_s(app.duration_s), tempo,
    d0.method && app.show_automatic ? `method ${d0.method}` : '', data.audio ? `song: ${data.audio.name}` : 'no song',
    data.generator || ''].filter(Boolean).join(' · ');
  $('meta').title = $('meta').textContent;
  $('title').title = $('title-text').textContent;
}

// The song element and its sync with the motion clock: app.sync_audio(force), app.audio_master().
function make_song(app) {
  const { data, state } = app;
  let audio = null;
  if (data.audio) {
    const blob = new Blob([base64_bytes(data.audio.data_b64)], { type: data.audio.mime });
    audio = new Audio(URL.createObjectURL(blob));
    audio.preload = 'auto';
    audio.preservesPitch = true;
    audio.addEventListener('error', () => { $('meta').textContent += ' · the song could not be decoded'; audio = null; });
  }
  const song_offset_s = data.audio ? data.audio.offset_s || 0 : 0;   // song time = motion time + offset
  let master = false;
  const in_range = (t) => audio && Number.isFinite(audio.duration) &&
    t + song_offset_s >= 0 && t + song_offset_s < audio.duration;
  app.sync_audio = (force) => {
    if (!audio) return;
    if (!state.playing || !in_range(state.t)) {
      if (!audio.paused) audio.pause();
      master = false;
      return;
    }
    const want = state.t + song_offset_s;
    if (force || Math.abs(audio.currentTime - want) > k_resync_s) audio.currentTime = want;
    audio.playbackRate = state.speed;
    if (audio.paused) {
      const p = audio.play();
      if (p && p.catch) p.catch(() => { master = false; });
    }
  };
  if (audio) {
    audio.addEventListener('playing', () => { master = true; });
    audio.addEventListener('pause', () => { master = false; });
    audio.addEventListener('waiting', () => { master = false; });
  }
  app.audio = () => audio;
  app.song_offset_s = song_offset_s;
  app.audio_master = () => master && audio && !audio.paused;
}

function make_stage(app) {
  const canvas = $('scene');
  if (webgl_available()) {
    app.view = new stage(canvas, app.data);
    return;
  }
  app.view = new flat_stage(canvas, app.data);
  const note = $('no-webgl');
  note.hidden = false;
  note.style.alignItems = 'flex-end';
  note.textContent = 'WebGL is not available in this browser: showing a flat front view.';
}

// The segment table (one tab per dancer): app.build_table(), app.set_tab(di).
function make_table(app) {
  const { dancers, state } = app;
  const tabs = $('tabs');
  app.build_table = () => {
    const d = dancers[state.tab];
    const thead = $('segments').querySelector('thead');
    const tbody = $('segments').querySelector('tbody');
    thead.innerHTML = '<tr><th>#</th><th>counts</th><th>time (s)</th><th>len</th><th>cues</th></tr>';
    tbody.innerHTML = '';
    d.segments.forEach((s, si) => {
      const tr = document.createElement('tr');
      tr.dataset.index = String(si);
      const cells = [
        `<span class="swatch" style="background:${segment_colour(si)}"></span>${si + 1}`,
        `${s.start_label}–${s.end_label} <span class="cues">c${s.start_count}–${s.end_count}</span>`,
        `${s.start_s.toFixed(2)}–${s.end_s.toFixed(2)}`,
        String(s.end_count - s.start_count),
        `<span class="cues">${(s.cues || []).join(', ')}</span>`,
      ];
      for (const html of cells) {
        const td = document.createElement('td');
        td.innerHTML = html;
        tr.appendChild(td);
      }
      tr.addEventListener('click', () => app.select_segment(state.tab, si, true));
      tbody.appendChild(tr);
    });
    if (!d.segments.length) tbody.innerHTML = '<tr><td colspan="5">no segments</td></tr>';
    state.table_current = -1;
  };
  if (dancers.length > 1) {
    dancers.forEach((d, di) => {
      const b = document.createElement('button');
      b.textContent = d.name;
      b.dataset.dancer = String(di);
      b.addEventListener('click', () => { app.set_tab(di); b.blur(); });
      tabs.appendChild(b);
    });
  }
  app.set_tab = (di) => {
    state.tab = di;
    [...tabs.children].forEach((b, i) => b.classList.toggle('on', i === di));
    app.build_table();
    app.refresh(true);
  };
}

// Seeking, playing, looping and stepping.
function make_transport(app) {
  const { dancers, state } = app;
  const loop_of = (di, si) => {
    const s = dancers[di].segments[si];
    return { dancer: di, index: si, start_s: s.start_s, end_s: s.end_s };
  };
  app.seek = (t) => {
    state.t = Math.min(Math.max(t, 0), app.duration_s);
    if (state.loop && (state.t < state.loop.start_s - 1e-9 || state.t > state.loop.end_s + 1e-9)) state.loop = null;
    app.sync_audio(true);
    app.view.snap(state.t);
    app.refresh(true);
  };
  app.set_playing = (p) => {
    if (p && !state.loop && state.t >= app.duration_s - 1e-6) state.t = 0;
    state.playing = p;
    state.last_ms = null;
    $('play').innerHTML = p ? '&#10074;&#10074;' : '&#9654;';
    app.sync_audio(true);
  };
  app.select_segment = (di, si, play) => {
    if (!dancers[di].segments[si]) return;
    if (di !== state.tab) app.set_tab(di);
    state.loop = loop_of(di, si);
    state.t = state.loop.start_s;
    app.view.snap(state.t);
    if (play) app.set_playing(true); else app.sync_audio(true);
    app.refresh(true);
  };
  // After the segments of dancer di changed: the loop follows to the segment now holding its start.
  app.follow_loop = (di) => {
    if (!state.loop || state.loop.dancer !== di) return;
    const si = segment_at(dancers[di], Math.max(state.loop.start_s, Math.min(state.t, state.loop.end_s)));
    state.loop = si >= 0 ? loop_of(di, si) : null;
  };
  app.toggle_loop = () => {
    if (state.loop) { state.loop = null; app.refresh(true); return; }
    const si = segment_at(dancers[state.tab], state.t);
    if (si >= 0) state.loop = loop_of(state.tab, si);
    app.refresh(true);
  };
  app.set_speed = (v) => {
    state.speed = v;
    $('speed').value = String(v);
    const audio = app.audio();
    if (audio) audio.playbackRate = v;
  };
  app.step_frame = (n) => {
    const d = dancers[state.tab];
    app.seek((Math.round(state.t / d.frame_time_s) + n) * d.frame_time_s);
  };
  app.step_count = (dir) => {
    const d = dancers[state.tab];
    const c = d.counts.times_s;
    if (!c.length) { app.step_frame(dir * Math.round(0.5 / d.frame_time_s)); return; }
    const i = count_at(d, state.t);
    const on_count = i >= 0 && Math.abs(c[i] - state.t) < 1e-3;
    const j = dir > 0 ? i + 1 : (on_count ? i - 1 : i);
    app.seek(c[Math.min(Math.max(j, 0), c.length - 1)]);
  };
  app.step_segment = (dir) => {
    const d = dancers[state.tab];
    if (!d.segments.length) return;
    let si = segment_at(d, state.t);
    if (si < 0) si = dir > 0 ? -1 : d.segments.length;
    const next = Math.min(Math.max(si + dir, 0), d.segments.length - 1);
    if (next === si) return;   // already in the first / last segment
    if (state.loop) app.select_segment(state.tab, next, state.playing);
    else app.seek(d.segments[next].start_s);
  };
}

function bind_buttons(app) {
  const { state, tl } = app;
  const on = (id, f) => $(id).addEventListener('click', (e) => { f(e); e.currentTarget.blur(); });
  on('play', () => app.set_playing(!state.playing));
  $('speed').addEventListener('change', (e) => { app.set_speed(Number(e.target.value)); e.target.blur(); });
  on('loop', () => app.toggle_loop());
  on('follow', (e) => {
    state.follow = !state.follow; app.view.follow = state.follow;
    e.currentTarget.classList.toggle('on', state.follow);
  });
  on('layout', (e) => {
    state.side_by_side = !state.side_by_side;
    app.view.set_layout(state.side_by_side);
    app.view.snap(state.t);
    e.currentTarget.classList.toggle('on', state.side_by_side);
    e.currentTarget.textContent = state.side_by_side ? 'side by side' : 'as captured';
  });
  if (app.dancers.length < 2) $('layout').hidden = true;
  on('zoom-in', () => tl.set_zoom(tl.zoom * 2, state.t));
  on('zoom-out', () => tl.set_zoom(tl.zoom / 2, state.t));
  on('zoom-fit', () => tl.set_zoom(1));
}

function bind_keys(app) {
  const { state, tl } = app;
  window.addEventListener('keydown', (e) => {
    const tag = e.target && e.target.tagName;
    if (tag === 'SELECT' || tag === 'INPUT') return;
    if (app.edit_key && app.edit_key(e)) { e.preventDefault(); return; }
    if (e.ctrlKey || e.metaKey || e.altKey) return;
    let handled = true;
    switch (e.key) {
      case ' ': app.set_playing(!state.playing); break;
      case 'ArrowRight': if (e.shiftKey) app.step_frame(1); else app.step_count(1); break;
      case 'ArrowLeft': if (e.shiftKey) app.step_frame(-1); else app.step_count(-1); break;
      case 'ArrowDown': app.step_segment(1); break;
      case 'ArrowUp': app.step_segment(-1); break;
      case 'l': case 'L': app.toggle_loop(); break;
      case 'f': case 'F': $('follow').click(); break;
      case 's': case 'S': if (app.dancers.length > 1) $('layout').click(); break;
      case '[': app.set_speed(k_speeds.filter((v) => v < state.speed).pop() || 0.25); break;
      case ']': app.set_speed(k_speeds.find((v) => v > state.speed) || 2); break;
      case '+': case '=': tl.set_zoom(tl.zoom * 2, state.t); break;
      case '-': tl.set_zoom(tl.zoom / 2, state.t); break;
      case '0': tl.set_zoom(1); break;
      case 'Home': app.seek(0); break;
      case 'End': app.seek(app.duration_s); break;
      default: handled = false;
    }
    if (handled) e.preventDefault();
  });
  window.addEventListener('resize', () => { app.view.resize(); tl.layout(); app.refresh(true); });
}

// The overlay, the clock, the playhead, the current block and table row: app.refresh(force).
function make_refresh(app) {
  const { dancers, state } = app;
  app.refresh = (force) => {
    const d = dancers[state.tab];
    const cur = dancers.map((dd) => segment_at(dd, state.t));
    const changed = force || cur.some((v, i) => v !== state.current[i]);
    state.current = cur;
    const ci = count_at(d, state.t);
    $('now-count').textContent = ci >= 0 ? d.counts.labels[ci] : '–';
    const si = cur[state.tab];
    if (si >= 0 && app.show_automatic) {
      const s = d.segments[si];
      $('now-segment').textContent = `${dancers.length > 1 ? d.name + ' · ' : ''}segment ${si + 1} · ` +
        `${s.start_label}–${s.end_label} · ${(s.cues || []).join(', ') || 'no cue'}` +
        (state.loop ? ' · looping' : '');
    } else {
      $('now-segment').textContent = state.loop ? 'looping' : (app.status_line ? app.status_line() : '');
    }
    const frame = Math.round(state.t / d.frame_time_s);
    $('clock').textContent = `${fmt_s(state.t)} / ${fmt_s(app.duration_s)} · frame ${frame}` +
      (ci >= 0 ? ` · count ${ci}` : '');
    app.tl.set_time(state.t, state.playing);
    if (!changed) return;
    app.tl.set_current(cur, state.loop);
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
  };
}

// The animation loop: advances the clock (the song's while it plays), wraps loops, draws.
function run_frames(app) {
  const { state } = app;
  function frame_loop(ms) {
    const audio = app.audio();
    if (state.playing) {
      if (app.audio_master()) {
        state.t = audio.currentTime - app.song_offset_s;
      } else if (state.last_ms !== null) {
        state.t += ((ms - state.last_ms) / 1000) * state.speed;
      }
      state.last_ms = ms;
      if (state.loop && state.t >= state.loop.end_s) {
        state.t = state.loop.start_s;
        app.sync_audio(true);
      } else if (!state.loop && state.t >= app.duration_s) {
        state.t = app.duration_s;
        app.set_playing(false);
      } else {
        app.sync_audio(false);
      }
      app.refresh(false);
    }
    app.view.render(state.t);
    // What this frame showed, and where the song was when it was drawn (read by the browser test).
    state.drawn = { t: state.t, song_s: audio && !audio.paused ? audio.currentTime - app.song_offset_s : null,
                    clock: app.audio_master() ? 'song' : 'timer' };
    requestAnimationFrame(frame_loop);
  }
  requestAnimationFrame(frame_loop);
}

// Shows the edit tools (undo, redo, save, review) of the modes that use them.
function show_tools(ids, keys) {
  for (const id of ids) $(id).hidden = false;
  $('keys').innerHTML = keys;
}

// Edit mode: the boundaries of each dancer as an undoable set on its counts (app.editors).
function make_editor(app) {
  const { dancers, state, tl } = app;
  app.editors = dancers.map((d) => new boundary_set(
    d.segments_document ? d.segments_document.boundaries.map((b) => b.count) : d.segments.map((s) => s.start_count)));
  const cues_of = (d) => {
    const doc = d.segments_document;
    const all = doc ? [...automatic_boundaries(doc), ...doc.boundaries] : [];
    return (k) => all.find((b) => b.count === k);
  };
  const apply = (di) => {
    const d = dancers[di];
    d.segments = segments_from_counts(d, app.editors[di].counts, cues_of(d));
    tl.build_blocks(di);
    app.follow_loop(di);
    if (di === state.tab) app.build_table();
    app.refresh(true);
    $('undo').disabled = !app.editors[state.tab].done.length;
    $('redo').disabled = !app.editors[state.tab].undone.length;
  };
  // A boundary on a phrase start goes only deliberately: with shift, or after a confirm.
  const may_remove = (di, k, shift) => {
    const d = dancers[di];
    if (!d.counts.phrase_start[k] || shift) return true;
    return window.confirm(`Count ${d.counts.labels[k]} starts a phrase. Remove the boundary there? ` +
                          '(Shift does it without asking.)');
  };
  app.edit = {
    toggle(di, k, shift) {
      const ed = app.editors[di];
      if (k < 0 || k >= dancers[di].counts.times_s.length) return false;
      if (ed.has(k) && !may_remove(di, k, shift)) return false;
      ed.toggle(k);
      apply(di);
      return true;
    },
    move(di, from, to, shift) {
      const ed = app.editors[di];
      if (!ed.has(from) || !may_remove(di, from, shift) || !ed.move(from, to)) return false;
      apply(di);
      return true;
    },
    undo() { if (app.editors[state.tab].undo()) apply(state.tab); },
    redo() { if (app.editors[state.tab].redo()) apply(state.tab); },
    save() {
      const d = dancers[state.tab];
      const counts = app.editors[state.tab].counts;
      const doc = edited_document(d, counts, app.data.generator);
      download(`${d.name}.segments.json`, JSON.stringify(doc, null, 2) + '\n', 'application/json');
      download(`${d.name}.truth.txt`, truth_text(d, counts, { source: 'edited', method: doc.method }), 'text/plain');
    },
  };
  tl.enable_editing((e) => (e.kind === 'toggle' ? app.edit.toggle(e.dancer, e.count, e.shift)
    : app.edit.move(e.dancer, e.from, e.to, e.shift)), (di) => app.editors[di].counts);
  app.edit_key = (e) => {
    const z = e.key === 'z' || e.key === 'Z';
    if ((e.ctrlKey || e.metaKey) && z) { if (e.shiftKey) app.edit.redo(); else app.edit.undo(); return true; }
    if ((e.ctrlKey || e.metaKey) && (e.key === 'y' || e.key === 'Y')) { app.edit.redo(); return true; }
    if (!e.ctrlKey && !e.metaKey && !e.altKey && (e.key === 'b' || e.key === 'B')) {
      app.edit.toggle(state.tab, nearest_count(dancers[state.tab], state.t), e.shiftKey);
      return true;
    }
    return false;
  };
  $('undo').addEventListener('click', (e) => { app.edit.undo(); e.currentTarget.blur(); });
  $('redo').addEventListener('click', (e) => { app.edit.redo(); e.currentTarget.blur(); });
  $('save').addEventListener('click', (e) => { app.edit.save(); e.currentTarget.blur(); });
  show_tools(['undo', 'redo', 'save'], 'click a count: boundary (shift on a phrase start) &middot; drag an edge &middot; ' +
    'B boundary at the current count &middot; ctrl+Z / ctrl+shift+Z undo / redo');
  $('undo').disabled = true;
  $('redo').disabled = true;
}

// Annotation mode: the annotator's own marks ("a new unit starts here"), first while watching
// (M marks the count nearest the playhead; nothing is removed), then in a review pass over the
// counts (M or a click toggles). Nothing automatic is shown unless the page was made with
// --show-segments. Save downloads a truth file tagged with the name and the take's content hash.
function make_annotator(app) {
  const { dancers, state, tl, data } = app;
  app.editors = dancers.map(() => new boundary_set([]));
  app.pass = 'watch';
  const watched = dancers.map(() => []);
  const apply = (di) => {
    const d = dancers[di];
    if (!app.show_automatic) {
      d.segments = segments_from_counts(d, app.editors[di].counts, () => null);
      tl.build_blocks(di);
      app.follow_loop(di);
      if (di === state.tab) app.build_table();
    }
    tl.mark_edit_row(di);
    app.refresh(true);
  };
  app.status_line = () => `${app.pass === 'watch' ? 'pass 1: watch and mark (M)' : 'pass 2: review the counts'} · ` +
    `${app.editors[state.tab].counts.length} marks`;
  app.annotate = {
    mark(di, k) {
      if (k < 0 || k >= dancers[di].counts.times_s.length) return false;
      const ed = app.editors[di];
      if (app.pass === 'watch') { if (ed.has(k)) return false; ed.toggle(k); } else { ed.toggle(k); }
      apply(di);
      return true;
    },
    review() {
      app.pass = 'review';
      dancers.forEach((d, di) => { watched[di] = [...app.editors[di].counts]; });
      $('review').classList.add('on');
      app.set_playing(false);
      app.seek(dancers[state.tab].counts.times_s[0] || 0);
    },
    undo() { if (app.editors[state.tab].undo()) apply(state.tab); },
    redo() { if (app.editors[state.tab].redo()) apply(state.tab); },
    save() {
      const d = dancers[state.tab];
      const counts = app.editors[state.tab].counts;
      const w = app.pass === 'review' ? watched[state.tab] : counts;
      const passes = app.pass === 'review'
        ? `watch ${w.length} marks, review +${counts.filter((k) => !w.includes(k)).length} ` +
          `-${w.filter((k) => !counts.includes(k)).length}`
        : `watch ${w.length} marks, no review`;
      download(`${d.name}.${data.annotator}.truth.txt`, truth_text(d, counts, {
        source: 'annotated', annotator: data.annotator, passes, tempo: d.tempo ? d.tempo.source : '',
        date: new Date().toISOString() }), 'text/plain');
    },
  };
  tl.enable_editing((e) => (e.kind === 'toggle' ? app.annotate.mark(e.dancer, e.count) : false),
                    (di) => app.editors[di].counts);
  if (!app.show_automatic) dancers.forEach((d, di) => apply(di));
  app.edit_key = (e) => {
    const z = e.key === 'z' || e.key === 'Z';
    if ((e.ctrlKey || e.metaKey) && z) { if (e.shiftKey) app.annotate.redo(); else app.annotate.undo(); return true; }
    if (!e.ctrlKey && !e.metaKey && !e.altKey && (e.key === 'm' || e.key === 'M' || e.key === 'Enter')) {
      app.annotate.mark(state.tab, nearest_count(dancers[state.tab], state.t));
      return true;
    }
    return false;
  };
  $('review').addEventListener('click', (e) => { app.annotate.review(); e.currentTarget.blur(); });
  $('save').addEventListener('click', (e) => { app.annotate.save(); e.currentTarget.blur(); });
  show_tools(['review', 'save'], 'space play &middot; M (or Enter) a new unit starts at this count &middot; ' +
    'then review: &larr;&rarr; count, M or a click toggles &middot; ctrl+Z undo');
}

// Hooks for scripted checks (tests/browser): read-only views of the state and a few actions.
function expose_hooks(app) {
  const { dancers, state } = app;
  const audio = () => app.audio();
  window.dancecut_viewer = {
    ready: true,
    mode: app.data.mode || 'view',
    duration_s: app.duration_s,
    renderer: app.view instanceof stage ? 'webgl' : '2d',
    time_s: () => state.t,
    playing: () => state.playing,
    loop: () => (state.loop ? { ...state.loop } : null),
    speed: () => state.speed,
    segments: (di = 0) => dancers[di].segments.map((s) => ({ ...s })),
    // The song element's clock (null without a song): its time, whether it is paused, the offset.
    audio: () => (audio() ? { time_s: audio().currentTime, paused: audio().paused, offset_s: app.song_offset_s } : null),
    // The last drawn frame: its time, the song's time then (null when silent), and which clock led.
    drawn: () => (state.drawn ? { ...state.drawn } : null),
    counts: (di = 0) => [...dancers[di].counts.times_s],
    phrase_starts: (di = 0) => dancers[di].counts.phrase_start.map((p, k) => (p ? k : -1)).filter((k) => k >= 0),
    // Edit / annotation modes: the boundaries (or marks) chosen so far.
    boundaries: (di = 0) => (app.editors ? [...app.editors[di].counts] : dancers[di].segments.map((s) => s.start_count)),
    seek: app.seek, play: () => app.set_playing(true), pause: () => app.set_playing(false), set_speed: app.set_speed,
  };
}

function start() {
  const data = load_data(document);
  const dancers = data.dancers;
  const app = {
    data, dancers,
    duration_s: Math.max(...dancers.map((d) => d.duration_s)),
    show_automatic: data.show_automatic !== false,
    state: { t: 0, playing: false, speed: 1, loop: null, tab: 0, follow: true, side_by_side: true,
             last_ms: null, current: dancers.map(() => -1) },
  };
  if (!app.show_automatic) for (const d of dancers) d.segments = [];
  show_header(app);
  make_song(app);
  make_stage(app);
  app.tl = new timeline($('timeline'), data, app.duration_s, (t) => app.seek(t), (di, si) => app.select_segment(di, si, true));
  make_refresh(app);
  make_table(app);
  make_transport(app);
  bind_buttons(app);
  bind_keys(app);
  if (data.mode === 'edit') make_editor(app);
  if (data.mode === 'annotate') make_annotator(app);
  app.set_tab(0);
  // Start on the first segment (after any still lead-in) rather than on a T-pose.
  const d0 = dancers[0];
  app.seek(d0.segments.length ? d0.segments[0].start_s : (d0.counts.times_s[0] || 0));
  app.view.render(app.state.t);
  run_frames(app);
  expose_hooks(app);
}

try {
  start();
} catch (e) {
  const el = document.getElementById('no-webgl');
  if (el) { el.hidden = false; el.textContent = String(e.message || e); }
  throw e;
}
