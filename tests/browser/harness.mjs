// What the edit and annotation browser tests share: arguments, a headless Chromium (playwright-core,
// SwiftShader WebGL), a page opened from file:// and waited for, console errors collected, checks
// printed as "ok: ..." / "FAIL: ...", and the exit code.
//
//   await run_page_test('edit', async ({ page, V, check, out_dir, errors, dialogs }) => { ... });
//
// The test is run as: node TEST.mjs --chromium PATH --page HTML --playwright INDEX_MJS --out DIR
import { pathToFileURL } from 'node:url';

export const sleep = (ms) => new Promise((r) => setTimeout(r, ms));
export const same = (a, b) => JSON.stringify(a) === JSON.stringify(b);
// The counts of a truth file's lines (one count a line, comments after '#').
export const truth_counts = (text) => text.split('\n').filter((l) => /^\d/.test(l)).map((l) => Number(l.split(/\s/)[0]));

export async function run_page_test(name, body) {
  const args = process.argv.slice(2);
  const opt = (o) => { const i = args.indexOf(o); return i >= 0 ? args[i + 1] : undefined; };
  const [chromium_path, page_path, out_dir, pw_path] = ['--chromium', '--page', '--out', '--playwright'].map(opt);
  if (!chromium_path || !page_path || !out_dir || !pw_path) {
    console.error(`usage: node ${name}_browser_test.mjs --chromium PATH --page HTML --playwright INDEX_MJS --out DIR`);
    process.exit(2);
  }
  const { chromium } = await import(pathToFileURL(pw_path).href);
  let failures = 0;
  const check = (cond, what, detail = '') => {
    if (cond) console.log(`ok: ${what}`);
    else { console.log(`FAIL: ${what}${detail ? ` (${detail})` : ''}`); failures++; }
  };
  const browser = await chromium.launch({
    executablePath: chromium_path, headless: true,
    args: ['--no-sandbox', '--use-angle=swiftshader', '--enable-unsafe-swiftshader', '--ignore-gpu-blocklist', '--mute-audio'],
  });
  try {
    const context = await browser.newContext({ viewport: { width: 1400, height: 860 }, acceptDownloads: true });
    const page = await context.newPage();
    // Software WebGL on a loaded 2-core machine can take well over Playwright's default 30 s.
    page.setDefaultTimeout(120000);
    const errors = [];
    const dialogs = [];
    page.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
    page.on('pageerror', (e) => errors.push(`uncaught: ${e.message}`));
    page.on('dialog', (d) => { dialogs.push(d.message()); d.dismiss(); });   // a confirm answered "no"
    await page.goto(pathToFileURL(page_path).href, { waitUntil: 'load' });
    await page.waitForFunction(() => window.dancecut_viewer && window.dancecut_viewer.ready, null, { timeout: 120000 });
    const V = (f, a) => page.evaluate(f, a);
    await body({ page, V, check, out_dir, errors, dialogs });
    check(errors.length === 0, 'no console errors', errors.slice(0, 5).join(' | '));
    await context.close();
  } catch (e) {
    check(false, `the test itself failed: ${e && e.stack ? e.stack : e}`);
  } finally {
    await browser.close();
  }
  console.log(failures ? `${failures} check(s) failed` : `all ${name} checks passed`);
  process.exit(failures ? 1 : 0);
}
