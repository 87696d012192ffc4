// A slow run: asked about first (in the page, not window.confirm), shown as running with
// the old result marked stale, and cancelled with a button, after which the app goes on.
import assert from 'node:assert/strict';
import { test } from 'node:test';
import { openReadyPage, screenshot, stats, useServerAndBrowser, waitForStats } from './harness.mjs';

const app = useServerAndBrowser();

async function openLarge(page) {
  await page.getByTestId('examples').click();
  await page.getByTestId('example-hundred-thousand').click();
  return waitForStats(page, (s) => s.startsWith('100,000 points') && / curves? · /.test(s), 60_000);
}

test('OTR on 100,000 points asks first; no keeps the algorithm on show', async () => {
  const { context, page, errors } = await openReadyPage(app.browser, app.server.url);
  page.on('dialog', () => errors.push('a browser dialog was opened'));
  const before = await openLarge(page);
  await page.getByTestId('algorithm').selectOption('otr');
  const dialog = page.getByTestId('slow-run-dialog');
  await dialog.waitFor({ state: 'visible', timeout: 5_000 });
  assert.match(await dialog.textContent(), /OTR is expected to take about .* on 100,000 points/);
  await screenshot(page, 'slow-run-asked');
  await page.getByTestId('slow-skip').click();
  await dialog.waitFor({ state: 'hidden', timeout: 5_000 });
  // Back to the algorithm whose result is on show; OTR never ran. (Auto is asked for
  // again, which on a busy machine can show its run status for a moment: wait it out.)
  assert.equal(await page.getByTestId('algorithm').inputValue(), 'auto');
  assert.match(await page.getByTestId('message').textContent(), /OTR was not run.*back to Auto/);
  await page.getByTestId('run-status').waitFor({ state: 'hidden', timeout: 60_000 });
  const counts = (text) => text.replace(/ · [\d.]+ m?s$/, '');
  const after = await waitForStats(page, (s) => / curves? · /.test(s), 60_000);
  assert.equal(counts(after), counts(before));
  // Esc answers no as well.
  await page.getByTestId('algorithm').selectOption('otr');
  await dialog.waitFor({ state: 'visible', timeout: 5_000 });
  await page.keyboard.press('Escape');
  await dialog.waitFor({ state: 'hidden', timeout: 5_000 });
  assert.equal(await page.getByTestId('algorithm').inputValue(), 'auto');
  assert.deepEqual(errors, []);
  await context.close();
});

test('a slow run shows it is running over a stale result, and Cancel stops it', async () => {
  const { context, page, errors } = await openReadyPage(app.browser, app.server.url);
  await openLarge(page);
  await page.getByTestId('algorithm').selectOption('otr');
  await page.getByTestId('slow-run').click();
  const status = page.getByTestId('run-status');
  await status.waitFor({ state: 'visible', timeout: 5_000 });
  assert.match(await status.textContent(), /Running OTR on 100,000 points… \d/);
  // The previous algorithm's result and score are marked stale, on the canvas and below.
  const stage = page.locator('main.stage');
  assert.equal(await stage.getAttribute('data-stale'), 'true');
  assert.equal(await page.locator('footer.statusbar').getAttribute('data-stale'), 'true');
  assert.equal(
    await page.getByTestId('canvas').evaluate((c) => getComputedStyle(c).opacity),
    '0.45',
  );
  await screenshot(page, 'slow-run-running');
  await page.getByTestId('run-cancel').click();
  assert.match(
    await page.getByTestId('message').textContent(),
    /Cancelled OTR after .*back to Auto/,
  );
  await status.waitFor({ state: 'hidden', timeout: 30_000 });
  assert.equal(await page.getByTestId('algorithm').inputValue(), 'auto');
  // A fresh worker answers: the next algorithm's result replaces Auto's (whose stats
  // already read the same way) and nothing is stale any more. Had the worker not been
  // restarted, it would still be running OTR for hours and this wait would fail.
  const autoStats = await stats(page);
  await page.getByTestId('algorithm').selectOption('cncur');
  const text = await waitForStats(
    page,
    (s) => s !== autoStats && s.startsWith('100,000 points') && / curves? · /.test(s),
    60_000,
  );
  assert.match(text, /100 curves/);
  await page.locator('main.stage[data-stale="false"]').waitFor({ timeout: 10_000 });
  await page.locator('footer.statusbar[data-stale="false"]').waitFor({ timeout: 10_000 });
  await screenshot(page, 'slow-run-cancelled');
  assert.deepEqual(errors, []);
  await context.close();
});

test('after Cancel on a million points, the counts and the run status agree', async () => {
  const { context, page, errors } = await openReadyPage(app.browser, app.server.url);
  await page.getByTestId('examples').click();
  await page.getByTestId('example-large').click();
  // Auto was the last algorithm to complete, so there is nothing to go back to.
  const status = page.getByTestId('run-status');
  await status.waitFor({ state: 'visible', timeout: 30_000 });
  assert.match(await status.textContent(), /Running Auto on 1,000,000 points…/);
  assert.match(await stats(page), /^Reconstructing 1,000,000 points…/);
  await page.getByTestId('run-cancel').click();
  await waitForStats(page, (s) => !s.startsWith('Reconstructing'), 5_000);
  assert.match(await status.textContent(), /Auto cancelled after/);
  assert.equal(await stats(page), '1,000,000 points · Auto cancelled');
  await screenshot(page, 'large-cancelled');
  assert.deepEqual(errors, []);
  await context.close();
});
