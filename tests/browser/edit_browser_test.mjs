// Drives `dancecut view --edit` in headless Chromium (playwright-core, the system's Chromium):
// the boundaries of a shipped take edited the way a user does it. Run by edit_browser_test.sh:
//
//   node edit_browser_test.mjs --chromium /usr/bin/chromium --page edit.html \
//        --playwright .../playwright-core/index.mjs --out DIR
//
// Checks (each "ok: ..." or "FAIL: ..."; exit 1 if any failed): a click on a count cell adds a
// boundary and the segment blocks and table follow; a click on a boundary removes it; a drag of a
// boundary moves it to another count; undo and redo (buttons and ctrl+Z); a phrase start is not
// removed by a plain click (the confirm is dismissed) but is with shift; B toggles the current
// count; the loop follows an edit; Save downloads the segments JSON ("source": "edited", the
// automatic boundaries kept) and the truth file, kept in DIR with the expected boundaries
// (DIR/expected_counts.txt) for the shell part to read back with dancecut eval and cut.
import { join } from 'node:path';
import { writeFileSync, readFileSync } from 'node:fs';
import { run_page_test, sleep, same, truth_counts } from './harness.mjs';

await run_page_test('edit', async ({ page, V, check, out_dir, dialogs }) => {
  const bounds = () => V(() => window.dancecut_viewer.boundaries(0));
  const starts = () => V(() => window.dancecut_viewer.segments(0).map((s) => s.start_count));
  const ui = () => V(() => ({
    blocks: [...document.querySelectorAll('.segment-block[data-dancer="0"]')].map((b) => Number(b.dataset.startCount)),
    rows: document.querySelectorAll('#segments tbody tr[data-index]').length,
    marked: [...document.querySelectorAll('.count-cell.boundary[data-dancer="0"]')].map((c) => Number(c.dataset.count)),
  }));
  const cell = (k) => `.count-cell[data-dancer="0"][data-count="${k}"]`;

  check((await V(() => window.dancecut_viewer.mode)) === 'edit', 'the page is in edit mode');
  const counts = await V(() => window.dancecut_viewer.counts(0));
  const phrases = await V(() => window.dancecut_viewer.phrase_starts(0));
  const auto = await bounds();
  const last = counts.length - 1;
  check(counts.length >= 12 && (await page.locator('.count-cell[data-dancer="0"]').count()) === counts.length,
        'one clickable cell per count', `${counts.length} counts`);
  const u0 = await ui();
  check(same(u0.marked, auto), 'the automatic boundaries are marked on the count row', `${u0.marked} vs ${auto}`);

  // Toggle on: a count that is neither a boundary nor a phrase start.
  const free = [...Array(last).keys()].filter((k) => k > 1 && !auto.includes(k) && !phrases.includes(k) &&
                                                      !auto.includes(k + 2) && k + 2 < last && !phrases.includes(k + 2));
  const k = free[0];
  await page.click(cell(k));
  let b = await bounds();
  let u = await ui();
  check(b.includes(k) && b.length === auto.length + 1, `a click on count ${k} adds a boundary there`, `${b}`);
  check((await starts()).includes(k) && u.blocks.includes(k) && u.rows === u.blocks.length && u.marked.includes(k),
        'the segment blocks, the table and the count row follow', JSON.stringify(u));
  // Move it by a drag from its cell to two counts later.
  const box = async (kk) => page.locator(cell(kk)).boundingBox();
  const from = await box(k), to = await box(k + 2);
  await page.mouse.move(from.x + from.width / 2, from.y + from.height / 2);
  await page.mouse.down();
  await page.mouse.move(from.x + from.width, from.y + from.height / 2, { steps: 3 });
  await page.mouse.move(to.x + to.width / 2, to.y + to.height / 2, { steps: 5 });
  await page.mouse.up();
  b = await bounds();
  check(!b.includes(k) && b.includes(k + 2) && b.length === auto.length + 1, `a drag moves the boundary from ${k} to ${k + 2}`, `${b}`);
  // Undo (button) and redo (ctrl+shift+Z), then undo twice with ctrl+Z: back to the automatic cut.
  await page.click('#undo');
  b = await bounds();
  check(b.includes(k) && !b.includes(k + 2), 'undo puts the boundary back where it was', `${b}`);
  await page.keyboard.press('Control+Shift+Z');
  b = await bounds();
  check(b.includes(k + 2) && !b.includes(k), 'redo moves it again', `${b}`);
  await page.keyboard.press('Control+Z');
  await page.keyboard.press('Control+Z');
  check(same(await bounds(), auto), 'undo twice gives the automatic boundaries back', `${await bounds()}`);

  // A phrase start is removed only deliberately.
  const p = phrases.find((pp) => pp > 0 && pp < last && auto.includes(pp));
  if (p !== undefined) {
    await page.click(cell(p));
    check((await bounds()).includes(p) && dialogs.length === 1, `a plain click on phrase start ${p} asks and, dismissed, keeps it`,
          `dialogs ${dialogs.length}`);
    await page.click(cell(p), { modifiers: ['Shift'] });
    check(!(await bounds()).includes(p), 'shift-click removes the phrase start boundary');
  } else {
    check(false, 'the take has a phrase start boundary inside the dance to test', `${phrases} / ${auto}`);
  }
  // Remove a plain automatic boundary by a click.
  const plain = auto.find((a) => a > 0 && a < last && !phrases.includes(a));
  if (plain !== undefined) {
    await page.click(cell(plain));
    check(!(await bounds()).includes(plain), `a click on boundary ${plain} removes it`);
  }
  // B toggles the count under the playhead.
  const j = free[1] !== undefined ? free[1] : free[0];
  await V((t) => window.dancecut_viewer.seek(t), counts[j]);
  await page.keyboard.press('b');
  check((await bounds()).includes(j), `B adds a boundary at the current count ${j}`);
  // The loop follows: loop a segment of 2 counts or more, add a boundary inside it.
  const segs = await V(() => window.dancecut_viewer.segments(0));
  const si = segs.findIndex((s) => s.end_count - s.start_count >= 2);
  check(si >= 0, 'a segment of 2 counts or more to loop', JSON.stringify(segs.map((s) => s.start_count)));
  if (si >= 0) {
    const seg = segs[si];
    await page.click(`.segment-block[data-dancer="0"][data-index="${si}"]`, { position: { x: 12, y: 10 } });
    await V(() => window.dancecut_viewer.pause());
    const before = await V(() => window.dancecut_viewer.loop());
    await page.click(cell(seg.start_count + 1));
    const loop = await V(() => window.dancecut_viewer.loop());
    check(before && before.index === si && loop && Math.abs(loop.start_s - counts[seg.start_count]) < 1e-6 &&
          Math.abs(loop.end_s - counts[seg.start_count + 1]) < 1e-6,
          'the loop follows the edit (it now ends at the new boundary)', `${JSON.stringify(before)} -> ${JSON.stringify(loop)}`);
  }
  const final = await bounds();
  writeFileSync(join(out_dir, 'expected_counts.txt'), final.join(' ') + '\n');
  writeFileSync(join(out_dir, 'automatic_counts.txt'), auto.join(' ') + '\n');
  await page.screenshot({ path: join(out_dir, 'edit_browser.png') });

  // Save: two downloads.
  const got = [];
  const waiting = new Promise((resolve) => {
    page.on('download', async (d) => {
      const path = join(out_dir, d.suggestedFilename());
      await d.saveAs(path);
      got.push(path);
      if (got.length === 2) resolve();
    });
  });
  await page.click('#save');
  await Promise.race([waiting, sleep(20000)]);
  check(got.length === 2, 'Save downloads two files', got.join(', '));
  const json_path = got.find((g) => g.endsWith('.segments.json'));
  const truth_path = got.find((g) => g.endsWith('.truth.txt'));
  if (json_path && truth_path) {
    const doc = JSON.parse(readFileSync(json_path, 'utf8'));
    check(doc.format === 'dancecut-segments' && doc.version === 1 && doc.source === 'edited',
          'the download is a dancecut-segments version 1 document, source edited');
    check(same(doc.boundaries.map((x) => x.count), final), 'its boundaries are the edited ones');
    check(same(doc.automatic_boundaries.map((x) => x.count), auto), 'the automatic boundaries are kept beside them');
    check(doc.input && doc.input.content_hash && doc.tempo.count_times_s.length === counts.length,
          'it keeps the take\'s content hash and count grid');
    const tl = truth_counts(readFileSync(truth_path, 'utf8'));
    check(same(tl, final), 'the truth file lists the edited counts, one a line', `${tl}`);
    writeFileSync(join(out_dir, 'downloads.txt'), `${json_path}\n${truth_path}\n`);
  }
});
