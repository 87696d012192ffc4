// The counts a new user found disagreeing: on the noisy circle with CNCUR the status bar
// said "23 curves · 6 closed" and the score "12 pieces, 8 loops", and the results table
// showed Crust's "0 closed, 8 open" beside "2 loops". Curves, closed and open, pieces and
// loops are now defined once (model/shape.ts, model/format.ts), worded the same in the
// status bar, the score panel and the results table, explained in the About dialog, and
// the pieces that are not one curve (they branch) are said to be.
import assert from 'node:assert/strict';
import { test } from 'node:test';
import {
  clearDrawing,
  clickCircle,
  drag,
  openReadyPage,
  screenshot,
  useServerAndBrowser,
  waitForScore,
  waitForStats,
} from './harness.mjs';

const app = useServerAndBrowser();

const desktop = { width: 1366, height: 800 };
const phone = { width: 390, height: 844 };

/** The results table's cells of one row, once every row is done and fresh. */
async function settledRow(page, id) {
  await page.waitForFunction(
    () => {
      const rows = [...document.querySelectorAll('[data-testid^="results-row-"]')];
      return (
        rows.length > 0 &&
        rows.every((r) => ['done', 'skipped'].includes(r.getAttribute('data-state') ?? '')) &&
        rows.every((r) => !r.classList.contains('stale'))
      );
    },
    undefined,
    { timeout: 60_000 },
  );
  return page
    .getByTestId(`results-row-${id}`)
    .evaluate((tr) => [...tr.querySelectorAll('td')].map((td) => td.textContent ?? ''));
}

for (const [name, viewport] of [
  ['desktop', desktop],
  ['phone', phone],
]) {
  test(`the noisy circle with CNCUR: status, score and table say the same pieces and loops (${name})`, async () => {
    const { context, page, errors } = await openReadyPage(
      app.browser,
      `${app.server.url}#ex=noise`,
      {
        viewport,
        hasTouch: name === 'phone',
      },
    );
    await page.getByTestId('algorithm').selectOption('cncur');
    const stats = await waitForStats(page, (s) => / curves · /.test(s) && !/ 1 curve /.test(s));
    const curves = Number(stats.match(/(\d+) curves/)[1]);
    const detail = (await page.getByTestId('detail').textContent()) ?? '';
    // The score follows the result (auto's exact one was on show before).
    await waitForScore(page, (s) => /✗ not exact/.test(s));
    const topology = (await page.getByTestId('score-topology').textContent()) ?? '';
    // The score's pieces and loops, word for word in the status bar's detail.
    const shape = topology.match(/(\d+ pieces?, \d+ loops?)/)[1];
    assert.ok(detail.includes(shape), `detail "${detail}" lacks "${shape}" of "${topology}"`);
    assert.match(topology, /^✗ \d+ pieces, \d+ loops \(truth 1 piece, 1 loop\)$/);
    // More curves than pieces: the status bar says which pieces branch, and its closed and
    // open curves add up to the curves.
    const [closed, open] = detail
      .match(/^(\d+) closed, (\d+) open · /)
      .slice(1)
      .map(Number);
    assert.equal(closed + open, curves);
    assert.match(detail, / · \d+ pieces? branch(es)?( · |$)/);
    // Every count's tooltip says what it means.
    assert.match(
      (await page.getByTestId('detail').getAttribute('title')) ?? '',
      /loop: .*independent cycle/,
    );
    assert.match((await page.getByTestId('score-topology').getAttribute('title')) ?? '', /piece: /);
    await screenshot(page, `counts-noise-cncur-${name}`);

    // The results table words them the same way: CNCUR's row, and Crust's, whose curves
    // are all open but whose pieces have loops, because they branch.
    await page.getByTestId('results').click();
    const cncur = await settledRow(page, 'cncur');
    assert.equal(cncur[2], `${closed} closed, ${open} open`);
    assert.ok(cncur[3].startsWith(shape), `${cncur[3]} vs ${shape}`);
    assert.match(cncur[3], / · \d+ pieces? branch/);
    assert.match(cncur[8], /^✗ truth 1 piece, 1 loop$/);
    const crust = await settledRow(page, 'crust');
    assert.match(crust[2], /^0 closed, \d+ open$/);
    assert.match(crust[3], /^\d+ pieces?, [1-9]\d* loops? · \d+ pieces? branch/);
    const auto = await settledRow(page, 'auto');
    assert.deepEqual([auto[2], auto[3], auto[8]], ['1 closed, 0 open', '1 piece, 1 loop', '✓']);
    await screenshot(page, `counts-results-table-${name}`);
    assert.deepEqual(errors, []);
    await context.close();
  });
}

test('the About dialog explains curves, closed and open, pieces and loops', async () => {
  const { context, page, errors } = await openReadyPage(app.browser, app.server.url, {
    viewport: desktop,
  });
  await page.getByTestId('about').click();
  const counts = page.getByTestId('about-counts');
  await counts.waitFor({ state: 'visible' });
  const terms = await counts.locator('dt').allTextContents();
  assert.deepEqual(terms, ['curve', 'closed, open', 'piece', 'loop']);
  const text = (await counts.textContent()) ?? '';
  assert.match(text, /connected component/);
  assert.match(text, /independent cycle/);
  assert.match(text, /branches/);
  await counts.scrollIntoViewIfNeeded();
  await screenshot(page, 'about-counts');
  assert.deepEqual(errors, []);
  await context.close();
});

/**
 * Clicks a circle of n points, then lasso-erases all but the three around its right-most
 * point (at 0 degrees). Returns the status bar's stats and detail once they say 3 points.
 */
async function eraseToRemnant(page, algorithm, n = 16) {
  await page.getByTestId('algorithm').selectOption(algorithm);
  await clearDrawing(page);
  const [cx, cy] = await clickCircle(page, n, 200);
  await waitForStats(page, (s) => s.startsWith(`${n} points`) && / 1 curve /.test(s));
  await page.getByTestId('tool-erase').click();
  // Around everything but a notch at the right that holds the points at -1, 0, +1 steps.
  const a = (3 * Math.PI) / n;
  const x = cx + 200 * Math.cos(a) - 10;
  const y = 200 * Math.sin(a) + 5;
  await drag(page, [
    [x, cy - 260],
    [cx - 260, cy - 260],
    [cx - 260, cy + 260],
    [x, cy + 260],
    [x, cy + y],
    [cx + 150, cy + y],
    [cx + 150, cy - y],
    [x, cy - y],
    [x, cy - 255],
  ]);
  const text = await waitForStats(page, (s) => s.startsWith('3 points') && / curves? · /.test(s));
  return { text, detail: (await page.getByTestId('detail').textContent()) ?? '' };
}

test('a 3-point remnant of a lasso-erased circle is open with CNCUR (the live session path)', async () => {
  const { context, page, errors } = await openReadyPage(app.browser, app.server.url, {
    viewport: desktop,
  });
  const { text, detail } = await eraseToRemnant(page, 'cncur');
  assert.match(text, /^3 points · 2 edges · 1 curve · /);
  assert.match(detail, /^0 closed, 1 open · 1 piece, 0 loops/);
  await screenshot(page, 'remnant-cncur');
  assert.deepEqual(errors, []);
  await context.close();
});

// Auto's open-end caps cut the chord of a three-sample piece whose middle sample turns
// by at most 60 degrees, so what is left of a clicked circle is an open curve.
test('a 3-point remnant of a lasso-erased circle is open with auto', async () => {
  const { context, page, errors } = await openReadyPage(app.browser, app.server.url, {
    viewport: desktop,
  });
  const { text, detail } = await eraseToRemnant(page, 'auto');
  await screenshot(page, 'remnant-auto');
  assert.match(text, /^3 points · 2 edges · 1 curve · /);
  assert.match(detail, /^0 closed, 1 open · 1 piece, 0 loops/);
  assert.deepEqual(errors, []);
  await context.close();
});
