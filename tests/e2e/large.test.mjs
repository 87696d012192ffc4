// Large inputs and autosave: a million points keep the page responsive while
// the worker runs; a reload finds the autosaved drawing.
import assert from 'node:assert/strict';
import { test } from 'node:test';
import {
  canvasBox,
  clearDrawing,
  clickCircle,
  openReadyPage,
  parseStats,
  screenshot,
  useServerAndBrowser,
  waitForSavedCounts,
  waitForStats,
} from './harness.mjs';

const app = useServerAndBrowser();

test('with a million points the page answers input while the worker runs', async () => {
  const { context, page, errors } = await openReadyPage(app.browser, app.server.url);
  await page.getByTestId('examples').click();
  await page.getByTestId('example-large').click();
  const busy = page.getByTestId('busy');
  await busy.waitFor({ state: 'visible', timeout: 30_000 });
  // While the core works, a click on a button is handled at once.
  await page.getByTestId('help').click();
  await page.getByTestId('help-overlay').waitFor({ state: 'visible', timeout: 2_000 });
  assert.equal(await busy.isVisible(), true, 'the reconstruction should still be running');
  await screenshot(page, 'large-busy');
  await page.keyboard.press('Escape');
  const text = await waitForStats(page, (s) => s.startsWith('1,000,000 points'), 120_000);
  assert.equal(parseStats(text).curves, 1, text);
  await busy.waitFor({ state: 'hidden' });
  // Zooming redraws the million points.
  const box = await canvasBox(page);
  await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
  await page.mouse.wheel(0, -400);
  await page.waitForTimeout(300);
  await screenshot(page, 'large-done');
  assert.deepEqual(errors, []);
  await context.close();
});

test('a reload finds the autosaved drawing', async () => {
  const { context, page } = await openReadyPage(app.browser, app.server.url);
  await clearDrawing(page);
  await clickCircle(page, 17);
  const text = await waitForStats(page, (s) => s.startsWith('17 points'));
  await waitForSavedCounts(page, [17]);
  // Open the bare address (no link in the hash), in the same browser profile.
  await page.goto(app.server.url);
  await page.waitForSelector('body[data-ready="true"]');
  const restored = await waitForStats(page, (s) => s.startsWith('17 points'));
  assert.deepEqual(parseStats(restored), parseStats(text));
  await screenshot(page, 'autosave-restored');
  await context.close();
});
