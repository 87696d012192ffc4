// The results table: every algorithm on the current drawing with its figures and score,
// following edits, a row click shows that algorithm, slow ones skipped on large inputs.
import assert from 'node:assert/strict';
import { test } from 'node:test';
import { openReadyPage, screenshot, useServerAndBrowser, waitForStats } from './harness.mjs';

const app = useServerAndBrowser();

/** The table's rows as { id, state, stale, cells }. */
async function rows(page) {
  return page.evaluate(() =>
    [...document.querySelectorAll('[data-testid^="results-row-"]')].map((tr) => ({
      id: tr.getAttribute('data-testid').slice('results-row-'.length),
      state: tr.getAttribute('data-state'),
      stale: tr.classList.contains('stale'),
      current: tr.classList.contains('current'),
      cells: [...tr.querySelectorAll('td')].map((td) => td.textContent),
    })),
  );
}

/**
 * Waits until every row is settled (done or skipped, not stale) and the predicate holds.
 * @param {import('playwright-core').Page} page
 * @param {(list: any[]) => boolean} [predicate]
 * @param {number} [timeout]
 */
async function waitForRows(page, predicate = () => true, timeout = 60_000) {
  const started = Date.now();
  let last = [];
  while (Date.now() - started < timeout) {
    last = await rows(page);
    const settled = last.every((r) => (r.state === 'done' || r.state === 'skipped') && !r.stale);
    if (last.length > 0 && settled && predicate(last)) return last;
    await page.waitForTimeout(100);
  }
  throw new Error(`rows never settled: ${JSON.stringify(last)}`);
}

const row = (list, id) => list.find((r) => r.id === id);
// Columns: algorithm, edges, curves, pieces and loops, time, exact, F1, Hausdorff, topology,
// note.

test('lists every algorithm with edges, curves, time and the score; a click shows one', async () => {
  const { context, page, errors } = await openReadyPage(app.browser, app.server.url);
  const options = await page
    .getByTestId('algorithm')
    .evaluate((s) => [...s.options].map((o) => o.value));
  await page.getByTestId('results').click();
  const list = await waitForRows(page);
  assert.deepEqual(
    list.map((r) => r.id),
    options,
  );
  // The default example has a truth: auto reconstructs it exactly, the alpha shape not.
  const auto = row(list, 'auto');
  assert.equal(auto.cells[5], '✓');
  assert.equal(auto.cells[6], '1.000');
  assert.match(auto.cells[2], /^1 closed, 1 open$/);
  assert.match(auto.cells[3], /^2 pieces, 1 loop$/);
  assert.match(auto.cells[4], /ms$/);
  assert.equal(auto.cells[8], '✓');
  assert.ok(auto.current);
  const alpha = row(list, 'alpha');
  assert.equal(alpha.cells[5], '✗');
  assert.ok(Number(alpha.cells[6]) < 1);
  // The auto row's edges are what the status bar shows for it.
  const shown = await waitForStats(page, (s) => / edges? /.test(s));
  assert.equal(`${auto.cells[1]} edges`, shown.match(/([\d,]+) edges/)[0]);
  await screenshot(page, 'results-table');

  await page.getByTestId('results-row-alpha').click();
  assert.equal(await page.getByTestId('algorithm').inputValue(), 'alpha');
  const after = await waitForRows(page, (l) => row(l, 'alpha').current);
  assert.equal(row(after, 'auto').current, false);
  assert.deepEqual(errors, []);
  await context.close();
});

test('follows the drawing: an added point makes the rows stale, then recomputed', async () => {
  const { context, page } = await openReadyPage(app.browser, app.server.url);
  await page.getByTestId('results').click();
  const before = await waitForRows(page);
  const box = await page.getByTestId('canvas').boundingBox();
  await page.mouse.click(box.x + 20, box.y + 20);
  // Once points are added the truth no longer applies: no score columns.
  const after = await waitForRows(page, (l) => row(l, 'auto').cells[5] === '—');
  assert.notEqual(row(after, 'cncur').cells[1], '');
  assert.equal(row(after, 'cncur').cells[6], '—');
  assert.ok(before.length === after.length);
  // Closing the table stops it following the drawing.
  await page.getByTestId('results-close').click();
  assert.equal(await page.getByTestId('results-table').isVisible(), false);
  await context.close();
});

test('skips an algorithm that would take minutes on 100,000 points, with a note', async () => {
  const { context, page, errors } = await openReadyPage(app.browser, app.server.url);
  await page.getByTestId('examples').click();
  await page.getByTestId('example-hundred-thousand').click();
  await waitForStats(page, (s) => s.startsWith('100,000 points') && / curves? · /.test(s), 60_000);
  await page.getByTestId('results').click();
  const list = await waitForRows(page, () => true, 120_000);
  const otr = row(list, 'otr');
  assert.equal(otr.state, 'skipped');
  assert.match(otr.cells[9], /skipped: about .* on 100,000 points/);
  assert.ok(await page.getByTestId('results-run-otr').isVisible());
  // The fast ones ran on every point.
  assert.equal(row(list, 'auto').state, 'done');
  assert.equal(row(list, 'cncur').state, 'done');
  await screenshot(page, 'results-table-large');
  assert.deepEqual(errors, []);
  await context.close();
});
