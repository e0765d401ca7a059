// Drives a `dancecut view` page in headless Chromium (playwright-core, the system's Chromium) and
// checks what a user would see and do. Run by view_browser_test.sh, which makes the page:
//
//   node view_browser_test.mjs --chromium /usr/bin/chromium --page view.html \
//        --playwright .../playwright-core/index.mjs --out DIR
//
// Checks (each printed as "ok: ..." or "FAIL: ..."; exit 1 if any failed):
//  - the page opens from file:// and asks for nothing over the network,
//  - no console error and no uncaught exception,
//  - the 3D view is WebGL and not blank (the figures' pixels differ from the background) and
//    changes when the time changes (the dancers move),
//  - the timeline has one lane per dancer, one block per segment, and a count grid,
//  - a real mouse click on a segment block moves the playhead (state and drawn line) to its start
//    and loops it: playing keeps the time inside the segment and wraps back to its start,
//  - keys: space pauses, ArrowRight steps to the next count, ArrowDown to the next segment, L
//    toggles the loop, ] doubles the speed,
//  - the embedded song decodes and plays in sync with the motion clock,
//  - clicking a row of the segment table jumps there too.
// Screenshots are kept in DIR (view_browser.png, segment_clicked.png).
import { join } from 'node:path';
import { pathToFileURL } from 'node:url';

const args = process.argv.slice(2);
const opt = (name) => { const i = args.indexOf(name); return i >= 0 ? args[i + 1] : undefined; };
const chromium_path = opt('--chromium');
const page_path = opt('--page');
const out_dir = opt('--out');
const pw_path = opt('--playwright');
if (!chromium_path || !page_path || !out_dir || !pw_path) {
  console.error('usage: node view_browser_test.mjs --chromium PATH --page HTML --playwright INDEX_MJS --out DIR');
  process.exit(2);
}
const { chromium } = await import(pathToFileURL(pw_path).href);

let failures = 0;
const ok = (what) => console.log(`ok: ${what}`);
const fail = (what) => { console.log(`FAIL: ${what}`); failures++; };
const check = (cond, what, detail = '') => (cond ? ok(what) : fail(detail ? `${what} (${detail})` : what));
const sleep = (ms) => new Promise((r) => setTimeout(r, ms));

const browser = await chromium.launch({
  executablePath: chromium_path,
  headless: true,
  // SwiftShader gives WebGL without a GPU; autoplay so the song can start from a scripted click.
  args: ['--no-sandbox', '--use-angle=swiftshader', '--enable-unsafe-swiftshader', '--ignore-gpu-blocklist',
         '--autoplay-policy=no-user-gesture-required', '--mute-audio'],
});
let exit_code = 0;
try {
  const context = await browser.newContext({ viewport: { width: 1400, height: 860 } });
  const page = await context.newPage();
  // Software WebGL on a loaded 2-core machine (ctest -j2 next to the other tests) can take well
  // over Playwright's default 30 s to load and first render; the checks are about behaviour.
  page.setDefaultTimeout(120000);
  const console_errors = [];
  const outside = [];
  page.on('console', (m) => { if (m.type() === 'error') console_errors.push(m.text()); });
  page.on('pageerror', (e) => console_errors.push(`uncaught: ${e.message}`));
  await page.route('**/*', (route) => {
    const u = route.request().url();
    if (u.startsWith('file:') || u.startsWith('data:') || u.startsWith('blob:')) return route.continue();
    outside.push(u);
    return route.abort();
  });

  await page.goto(pathToFileURL(page_path).href, { waitUntil: 'load' });
  await page.waitForFunction(() => window.dancecut_viewer && window.dancecut_viewer.ready, null, { timeout: 120000 });
  await sleep(600);   // a few animation frames
  const V = (expr) => page.evaluate(expr);

  check(outside.length === 0, 'the page makes no network request', outside.slice(0, 3).join(', '));
  const renderer = await V(() => window.dancecut_viewer.renderer);
  check(renderer === 'webgl', 'the 3D view uses WebGL', `renderer ${renderer}`);

  // ---- the 3D view is not blank, and it moves ----------------------------------------------------
  const canvas_stats = () => page.evaluate(() => {
    const src = document.getElementById('scene');
    const c = document.createElement('canvas');
    c.width = src.width; c.height = src.height;
    const g = c.getContext('2d');
    g.drawImage(src, 0, 0);
    const px = g.getImageData(0, 0, c.width, c.height).data;
    // The background, the floor and the grid are dark and grey; the figures are lit and coloured.
    let figure = 0, hash = 0;
    for (let i = 0; i < px.length; i += 4) {
      const r = px[i], gg = px[i + 1], b = px[i + 2];
      const bright = Math.max(r, gg, b), spread = bright - Math.min(r, gg, b);
      if (bright > 110 && (spread > 40 || bright > 200)) {
        figure++;
        hash = (hash * 31 + i) % 1000000007;
      }
    }
    return { w: c.width, h: c.height, figure, hash };
  });
  const s0 = await canvas_stats();
  const share0 = s0.figure / (s0.w * s0.h);
  check(s0.w > 300 && s0.h > 200, 'the 3D canvas has a real size', `${s0.w} x ${s0.h}`);
  check(share0 > 0.002, 'the 3D canvas is not blank: the dancers are drawn',
        `${s0.figure} figure pixels of ${s0.w * s0.h} (${(100 * share0).toFixed(2)} %)`);
  console.log(`  figure pixels: ${s0.figure} (${(100 * share0).toFixed(2)} % of ${s0.w} x ${s0.h})`);

  // ---- timeline ---------------------------------------------------------------------------------
  const tl = await V(() => ({
    lanes: document.querySelectorAll('#lanes .lane').length,
    blocks: [0, 1].map((d) => document.querySelectorAll(`.segment-block[data-dancer="${d}"]`).length),
    segs: [0, 1].map((d) => window.dancecut_viewer.segments(d).length),
    ruler_w: document.getElementById('ruler').width,
  }));
  check(tl.lanes === 2, 'two dancers: two lanes on the one timeline', `${tl.lanes} lanes`);
  check(tl.segs[0] >= 3 && tl.blocks[0] === tl.segs[0] && tl.blocks[1] === tl.segs[1],
        'one coloured block per segment', `blocks ${tl.blocks}, segments ${tl.segs}`);
  // The ruler draws one line per count (they reach its bottom row): lit columns next to every count.
  const ruler = await V(() => {
    const c = document.getElementById('ruler');
    const g = c.getContext('2d');
    const k = c.width / c.getBoundingClientRect().width;
    const row = g.getImageData(0, c.height - 2, c.width, 1).data;
    const lit = [];
    for (let x = 0; x < c.width; x++) if (row[x * 4 + 3] > 0 && row[x * 4] > 50) lit.push(x / k);
    const blocks = [...document.querySelectorAll('.segment-block[data-dancer="0"]')];
    const x0 = blocks[0].getBoundingClientRect().left - c.getBoundingClientRect().left;
    const s0 = window.dancecut_viewer.segments(0)[0];
    const b1 = blocks[blocks.length - 1].getBoundingClientRect();
    const s1 = window.dancecut_viewer.segments(0)[blocks.length - 1];
    const px_per_s = (b1.right - c.getBoundingClientRect().left - x0) / (s1.end_s - s0.start_s);
    return { lit, counts: window.dancecut_viewer.counts(0).map((t) => x0 + (t - s0.start_s) * px_per_s) };
  });
  const missing = ruler.counts.filter((x) => !ruler.lit.some((l) => Math.abs(l - x) <= 2.5));
  check(ruler.counts.length >= 16 && missing.length === 0, 'the ruler draws a line at every count',
        `${ruler.counts.length} counts, ${missing.length} without a line (first at x ${missing[0]})`);
  check(ruler.lit.length <= ruler.counts.length * 3, 'the ruler draws nothing else on its count row',
        `${ruler.lit.length} lit pixels for ${ruler.counts.length} counts`);

  await page.screenshot({ path: join(out_dir, 'view_browser.png') });

  // ---- click a segment block --------------------------------------------------------------------
  const segs = await V(() => window.dancecut_viewer.segments(0));
  const target = Math.min(2, segs.length - 1);
  const seg = segs[target];
  // The click starts the segment playing: by the time the page is read, its time has moved on by
  // at most the wall time since the click (more than 0.1 s on a loaded machine).
  const clicked_at = Date.now();
  await page.click(`.segment-block[data-dancer="0"][data-index="${target}"]`);
  const after_click = await V(() => ({
    t: window.dancecut_viewer.time_s(),
    playing: window.dancecut_viewer.playing(),
    loop: window.dancecut_viewer.loop(),
    playhead_t: Number(document.getElementById('playhead').dataset.timeS),
    playhead_x: document.getElementById('playhead').getBoundingClientRect().left,
  }));
  const played_s = (Date.now() - clicked_at) / 1000;
  const block = await page.evaluate((i) => {
    const r = document.querySelector(`.segment-block[data-dancer="0"][data-index="${i}"]`).getBoundingClientRect();
    return { left: r.left, width: r.width };
  }, target);
  const block_x = block.left;
  const px_per_s = block.width / (seg.end_s - seg.start_s);
  const from_start = (t) => t - seg.start_s;  // within [-0.05, played_s + 0.05] s
  const near_start = (t) => from_start(t) >= -0.05 && from_start(t) <= played_s + 0.05;
  check(near_start(after_click.t), 'clicking a segment moves the time to its start',
        `time ${after_click.t.toFixed(3)} s, segment starts at ${seg.start_s.toFixed(3)} s, ${played_s.toFixed(3)} s since the click`);
  const drawn_dx = after_click.playhead_x + 1 - block_x - from_start(after_click.playhead_t) * px_per_s;
  check(near_start(after_click.playhead_t) && Math.abs(drawn_dx) < 4,
        'the drawn playhead sits at the segment block\'s left edge (plus the time played since)',
        `playhead ${after_click.playhead_t} s at x ${after_click.playhead_x.toFixed(1)}, block at x ${block_x.toFixed(1)}, ${played_s.toFixed(3)} s since the click`);
  check(after_click.loop && after_click.loop.dancer === 0 && after_click.loop.index === target && after_click.playing,
        'the clicked segment plays in a loop', JSON.stringify(after_click.loop));
  await sleep(300);
  await page.screenshot({ path: join(out_dir, 'segment_clicked.png') });

  // The song plays in sync (song time = motion time + offset): each drawn frame shows the pose of
  // the song's time when it was drawn.
  const sync = [];
  for (let i = 0; i < 8; i++) {
    await sleep(200);
    sync.push(await V(() => ({ a: window.dancecut_viewer.audio(), drawn: window.dancecut_viewer.drawn() })));
  }
  check(sync[0].a !== null, 'the song is embedded in the page');
  const playing_audio = sync.filter((s) => s.a && !s.a.paused && s.drawn && s.drawn.song_s !== null);
  check(playing_audio.length >= 4, 'the song plays while the dance plays',
        `${playing_audio.length} of ${sync.length} samples with the song playing; ${JSON.stringify(sync[sync.length - 1])}`);
  const led = playing_audio.filter((s) => s.drawn.clock === 'song').length;
  check(led >= playing_audio.length - 1, 'the song\'s clock drives the dance while it plays',
        `${led} of ${playing_audio.length} frames`);
  const worst = Math.max(0, ...playing_audio.map((s) => Math.abs(s.drawn.song_s - s.drawn.t)));
  check(playing_audio.length > 0 && worst < 0.05, 'the song keeps in sync with the dance',
        `largest difference ${worst.toFixed(3)} s`);
  console.log(`  song vs drawn frame: largest difference ${worst.toFixed(3)} s over ${playing_audio.length} samples`);
  // (The loop may wrap during the samples: add up the forward steps.)
  let moved = 0;
  for (let i = 1; i < playing_audio.length; i++) moved += Math.max(0, playing_audio[i].drawn.t - playing_audio[i - 1].drawn.t);
  check(moved > 0.3, 'the dance advances while the song plays', `${moved.toFixed(3)} s over the samples`);

  // Loop: at double speed the time stays inside the segment and wraps to its start.
  await page.keyboard.press(']');
  const speed = await V(() => window.dancecut_viewer.speed());
  check(speed > 1, '] speeds playback up', `speed ${speed}`);
  const seg_len = seg.end_s - seg.start_s;
  const samples = [];
  const t_end = Date.now() + Math.min(9000, (seg_len / speed) * 1000 * 1.6 + 800);
  while (Date.now() < t_end) {
    samples.push(await V(() => window.dancecut_viewer.time_s()));
    await sleep(60);
  }
  const inside = samples.every((t) => t >= seg.start_s - 1e-6 && t <= seg.end_s + 0.1);
  let wrapped = false;
  for (let i = 1; i < samples.length; i++) if (samples[i] < samples[i - 1] - 0.2) wrapped = true;
  check(inside, 'while looping the time stays inside the segment',
        `range ${Math.min(...samples).toFixed(2)}-${Math.max(...samples).toFixed(2)} s, segment ${seg.start_s}-${seg.end_s}`);
  check(wrapped, 'the loop wraps back to the segment start', `${samples.length} samples`);

  // ---- keys -------------------------------------------------------------------------------------
  await page.keyboard.press(' ');
  check(!(await V(() => window.dancecut_viewer.playing())), 'space pauses');
  await page.keyboard.press('l');
  check((await V(() => window.dancecut_viewer.loop())) === null, 'L turns the loop off');
  const c0 = await V(() => window.dancecut_viewer.time_s());
  await page.keyboard.press('ArrowRight');
  const c1 = await V(() => window.dancecut_viewer.time_s());
  const count_s = 0.5;   // 120 BPM
  check(c1 > c0 && c1 - c0 <= count_s + 0.03, 'ArrowRight steps to the next count',
        `${c0.toFixed(3)} -> ${c1.toFixed(3)} s`);
  await page.keyboard.press('ArrowDown');
  const c2 = await V(() => window.dancecut_viewer.time_s());
  const next_seg = segs.find((s) => s.start_s > c1 + 1e-6);
  check(next_seg && Math.abs(c2 - next_seg.start_s) < 1e-3, 'ArrowDown jumps to the next segment',
        `${c1.toFixed(3)} -> ${c2.toFixed(3)} s, next segment at ${next_seg ? next_seg.start_s : 'none'}`);
  await page.keyboard.press('l');
  check((await V(() => window.dancecut_viewer.loop())) !== null, 'L loops the current segment');
  await page.keyboard.press('l');

  // The figures move: a later time draws different pixels.
  await V(() => window.dancecut_viewer.seek(window.dancecut_viewer.segments(0)[1].start_s + 0.3));
  await sleep(250);
  const s1 = await canvas_stats();
  await V(() => window.dancecut_viewer.seek(window.dancecut_viewer.segments(0)[3 % window.dancecut_viewer.segments(0).length].start_s + 0.8));
  await sleep(250);
  const s2 = await canvas_stats();
  check(s1.hash !== s2.hash && s2.figure > 0, 'the 3D view changes with the time (the dancers move)');

  // Segment table: a click on a row of the second dancer's tab jumps to that segment.
  await page.click('#tabs button[data-dancer="1"]');
  const segs1 = await V(() => window.dancecut_viewer.segments(1));
  const row = Math.min(1, segs1.length - 1);
  await page.click(`#segments tbody tr[data-index="${row}"]`);
  const t_row = await V(() => window.dancecut_viewer.time_s());
  const loop_row = await V(() => window.dancecut_viewer.loop());
  check(Math.abs(t_row - segs1[row].start_s) < 0.1 && loop_row && loop_row.dancer === 1,
        'a click on a table row jumps to that segment of that dancer', `time ${t_row}, loop ${JSON.stringify(loop_row)}`);

  await sleep(200);
  check(console_errors.length === 0, 'no console errors', console_errors.slice(0, 5).join(' | '));
  await context.close();
} catch (e) {
  fail(`the test itself failed: ${e && e.stack ? e.stack : e}`);
} finally {
  await browser.close();
}
if (failures) {
  console.log(`${failures} check(s) failed`);
  exit_code = 1;
} else {
  console.log('all browser checks passed');
}
process.exit(exit_code);
