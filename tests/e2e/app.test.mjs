// The app opens on a reconstructed example, and points clicked along a circle
// reconstruct to one closed curve.
import assert from 'node:assert/strict';
import { test } from 'node:test';
import {
  canvasBox,
  openPage,
  openReadyPage,
  parseStats,
  screenshot,
  useServerAndBrowser,
  waitForStats,
} from './harness.mjs';

const app = useServerAndBrowser();

test('opens on the default example, already reconstructed', async () => {
  const { context, page, errors } = await openPage(app.browser, app.server.url);
  const text = await waitForStats(page, (s) => / curves? · /.test(s));
  const s = parseStats(text);
  assert.ok(s.points > 0 && s.curves >= 1, text);
  // The default algorithm is auto, which needs no parameter set.
  assert.equal(await page.getByTestId('algorithm').inputValue(), 'auto');
  assert.match(await page.getByTestId('param-denoise-value').textContent(), /^1$/);
  // CNCUR, when chosen, starts with the app's δ.
  await page.getByTestId('algorithm').selectOption('cncur');
  assert.match(await page.getByTestId('param-delta-value').textContent(), /^1\.8$/);
  await screenshot(page, 'app-default-light');
  assert.deepEqual(errors, []);
  await context.close();
});

test('clicking points along a circle gives one closed curve', async () => {
  const { context, page, errors } = await openReadyPage(app.browser, app.server.url);
  await page.getByTestId('clear').click();
  await waitForStats(page, (s) => s.startsWith('0 points'));
  const box = await canvasBox(page);
  const cx = box.x + box.width / 2;
  const cy = box.y + box.height / 2;
  const n = 40;
  for (let i = 0; i < n; ++i) {
    const t = (2 * Math.PI * i) / n;
    await page.mouse.click(cx + 220 * Math.cos(t), cy + 220 * Math.sin(t));
  }
  const text = await waitForStats(page, (s) => s.startsWith(`${n} points`));
  assert.deepEqual(parseStats(text), { points: n, edges: n, curves: 1 });
  assert.match(text, /^40 points · 40 edges · 1 curve · [\d.]+ m?s$/);
  await screenshot(page, 'clicked-circle');
  assert.deepEqual(errors, []);
  await context.close();
});

test('the dark theme follows the system', async () => {
  const { context, page } = await openReadyPage(app.browser, app.server.url, {
    colorScheme: 'dark',
  });
  const background = await page.evaluate(() => getComputedStyle(document.body).backgroundColor);
  assert.equal(background, 'rgb(18, 20, 26)');
  await screenshot(page, 'app-default-dark');
  await context.close();
});

test('a core that fails to load is reported on the page, not a blank page', async () => {
  const context = await app.browser.newContext();
  const page = await context.newPage();
  // Serve a corrupt WebAssembly binary.
  await context.route(/\.wasm$/, (route) =>
    route.fulfill({ status: 200, contentType: 'application/wasm', body: 'not wasm at all' }),
  );
  await page.goto(app.server.url);
  const fatal = page.getByTestId('fatal');
  await fatal.waitFor({ timeout: 20_000 });
  assert.match(await fatal.textContent(), /could not start/);
  await screenshot(page, 'app-core-failed');
  await context.close();
});
