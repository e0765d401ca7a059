// Drives the page of `dancecut compose --view` in headless Chromium: the composed dance's units
// are the timeline's blocks, one per slot of the plan, each showing its unit's label (take and
// segment, "mirrored"), and the song is embedded. Run by view_browser_test.sh:
//
//   node compose_browser_test.mjs --chromium /usr/bin/chromium --page compose.html \
//        --playwright .../playwright-core/index.mjs --out DIR
//
// DIR/compose_plan.json is the plan written with the page.
import { join } from 'node:path';
import { readFileSync } from 'node:fs';
import { run_page_test } from './harness.mjs';

await run_page_test('compose', async ({ page, V, check, out_dir }) => {
  const plan = JSON.parse(readFileSync(join(out_dir, 'compose_plan.json'), 'utf8'));
  const blocks = await V(() => [...document.querySelectorAll('.segment-block[data-dancer="0"]')].map(
    (b) => ({ text: b.textContent, title: b.title, start: Number(b.dataset.startCount) })));
  check(blocks.length === plan.slots.length, 'one block per unit of the plan', `${blocks.length} vs ${plan.slots.length}`);
  check(blocks.every((b, i) => b.start === plan.slots[i].target_first_count), 'each block starts on its unit\'s count');
  const names = (b, i) => b.includes(`#${plan.slots[i].segment}`) && b.includes('mirrored') === plan.slots[i].mirrored;
  check(blocks.every((b, i) => names(b.title, i)), 'each tooltip names its unit: segment and mirror',
    blocks.slice(0, 3).map((b) => b.title).join(' | '));
  check(blocks.every((b, i) => b.text === '' || names(b.text, i)) && blocks.some((b) => b.text !== ''),
    'the blocks wide enough for text show their unit', blocks.slice(0, 3).map((b) => b.text).join(' | '));
  const song = await V(() => JSON.parse(document.getElementById('dancecut-data').textContent).audio);
  check(song && song.mime === 'audio/wav' && song.data_b64.length > 1000, 'the song is embedded');
  await page.screenshot({ path: join(out_dir, 'compose_view.png') });
});
