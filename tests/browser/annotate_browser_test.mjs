// Drives `dancecut view --annotate NAME` in headless Chromium: nothing automatic is shown, M marks
// the count under the playhead while the dance plays, the review pass toggles marks by click, and
// Save downloads a truth file tagged with the annotator and the take's content hash (kept in DIR,
// its path in DIR/annotation.txt, for the shell part to merge with dancecut eval).
//
//   node annotate_browser_test.mjs --chromium PATH --page HTML --playwright INDEX_MJS --out DIR
import { join } from 'node:path';
import { writeFileSync, readFileSync } from 'node:fs';
import { run_page_test, truth_counts } from './harness.mjs';

await run_page_test('annotate', async ({ page, V, check, out_dir }) => {
  check((await V(() => window.dancecut_viewer.mode)) === 'annotate', 'the page is in annotation mode');
  const shown = await V(() => ({ segs: window.dancecut_viewer.segments(0).length, marks: window.dancecut_viewer.boundaries(0),
                                 meta: document.getElementById('meta').textContent }));
  check(shown.marks.length === 0 && shown.segs === 1 && !/method/.test(shown.meta),
        'nothing automatic is shown: no marks, one block for the whole take, no method', JSON.stringify(shown));
  const counts = await V(() => window.dancecut_viewer.counts(0));
  // Pass 1: play, and press M on two counts as they go by.
  await V((t) => window.dancecut_viewer.seek(t), counts[2] - 0.05);
  await V(() => window.dancecut_viewer.play());
  await page.waitForFunction((t) => window.dancecut_viewer.time_s() >= t, counts[3] - 0.05);
  await page.keyboard.press('m');
  await page.waitForFunction((t) => window.dancecut_viewer.time_s() >= t, counts[7] - 0.05);
  await V(() => window.dancecut_viewer.pause());
  await page.keyboard.press('m');
  await page.keyboard.press('m');   // twice on one count: still one mark (pass 1 only adds)
  const watched = await V(() => window.dancecut_viewer.boundaries(0));
  check(watched.length === 2 && watched[0] >= 3 && watched[0] <= 5 && watched[1] >= 7 && watched[1] <= 9,
        'M while watching marks the count under the playhead (twice on a count keeps one mark)', `${watched}`);
  // Pass 2: review; a click removes the first mark and adds count 10.
  await page.click('#review');
  await page.click(`.count-cell[data-dancer="0"][data-count="${watched[0]}"]`);
  await page.click('.count-cell[data-dancer="0"][data-count="10"]');
  const reviewed = await V(() => window.dancecut_viewer.boundaries(0));
  check(!reviewed.includes(watched[0]) && reviewed.includes(10) && reviewed.includes(watched[1]),
        'in review a click toggles a mark', `${reviewed}`);
  const segs = await V(() => window.dancecut_viewer.segments(0).map((s) => s.start_count));
  check(segs.includes(10) && segs.includes(watched[1]), 'the blocks follow the marks', `${segs}`);
  const dl = page.waitForEvent('download');
  await page.click('#save');
  const d = await dl;
  const path = join(out_dir, d.suggestedFilename());
  await d.saveAs(path);
  const text = readFileSync(path, 'utf8');
  const lines = truth_counts(text);
  check(/^# annotator: tester$/m.test(text) && /^# content_hash: xxh3_64:[0-9a-f]{16}$/m.test(text),
        'the truth file names the annotator and the take\'s content hash');
  check(/^# passes: watch 2 marks, review \+1 -1$/m.test(text), 'it records the two passes', text.split('\n').slice(0, 8).join(' | '));
  check(JSON.stringify(lines) === JSON.stringify(reviewed), 'it lists the reviewed marks, one count a line', `${lines}`);
  writeFileSync(join(out_dir, 'annotation.txt'), `${path}\n${reviewed.join(' ')}\n`);
});
