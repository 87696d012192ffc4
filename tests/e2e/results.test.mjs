// The results table: every algorithm on the current drawing with its figures and score,
// following edits, a row click shows that algorithm, slow ones skipped on large inputs; the
// drawing refitted to the area the table leaves free and put back when it closes, and on
// a phone the columns scroll sideways with the algorithm's name kept in view.
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { test } from 'node:test';
import {
  matchingPixels,
  openReadyPage,
  screenshot,
  useServerAndBrowser,
  waitForStats,
} from './harness.mjs';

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

/** The canvas pixels of the points (the light theme's near-black), with the canvas's size
 * in device pixels. */
async function drawnPoints(page) {
  const box = await matchingPixels(page, [[-1, -1, -1, -250]]);
  const size = await page
    .getByTestId('canvas')
    .evaluate((c) => [
      /** @type {HTMLCanvasElement} */ (c).width,
      /** @type {HTMLCanvasElement} */ (c).height,
    ]);
  return { ...box, width: size[0], height: size[1] };
}

/** Whether every point is drawn inside the canvas, clear of its edges. */
const inside = (p, margin = 8) =>
  p.count > 0 &&
  p.minX >= margin &&
  p.minY >= margin &&
  p.maxX <= p.width - 1 - margin &&
  p.maxY <= p.height - 1 - margin;

/** Polls drawnPoints until the predicate holds; returns the last reading. */
async function waitForPoints(page, predicate, timeout = 10_000) {
  const started = Date.now();
  let last = await drawnPoints(page);
  while (!predicate(last) && Date.now() - started < timeout) {
    await page.waitForTimeout(100);
    last = await drawnPoints(page);
  }
  return last;
}

for (const [name, viewport] of [
  ['desktop', { width: 1366, height: 800 }],
  ['phone', { width: 390, height: 844 }],
]) {
  test(`the table refits the drawing to the area it leaves, and puts it back on closing (${name})`, async () => {
    const { context, page, errors } = await openReadyPage(app.browser, app.server.url, {
      viewport,
      hasTouch: name === 'phone',
    });
    const before = await waitForPoints(page, (p) => inside(p));
    assert.ok(inside(before), JSON.stringify(before));
    await page.getByTestId('results').click();
    await page.getByTestId('results-table').waitFor({ state: 'visible' });
    // The canvas gave the table its room, and the drawing was fitted to what is left:
    // every point drawn, none under the table or cut at an edge.
    const fitted = await waitForPoints(
      page,
      (p) => p.height < before.height && inside(p) && p.count > 0.8 * before.count,
    );
    assert.ok(fitted.height < before.height, `canvas ${fitted.height} of ${before.height}`);
    assert.ok(inside(fitted), JSON.stringify(fitted));
    assert.ok(fitted.count > 0.8 * before.count, `${fitted.count} of ${before.count} pixels`);
    const [canvasBox, tableBox] = await Promise.all([
      page.getByTestId('canvas').boundingBox(),
      page.getByTestId('results-table').boundingBox(),
    ]);
    assert.ok(
      canvasBox.y + canvasBox.height <= tableBox.y + 1,
      JSON.stringify([canvasBox, tableBox]),
    );
    await screenshot(page, `results-table-refit-${name}`);

    if (name === 'phone') {
      // The columns scroll sideways inside the panel: its title and Close stay put, the
      // algorithm's name stays in view, and Exact, F1 and Hausdorff come on screen.
      await waitForRows(page);
      const scroller = page.getByTestId('results-scroll');
      const widths = await scroller.evaluate((e) => [e.scrollWidth, e.clientWidth]);
      assert.ok(widths[0] > widths[1], `the table fits (${widths}): nothing to scroll`);
      // Scrolled as far as it goes the last columns show; scrolled to Exact, the score's.
      await scroller.evaluate((e) => (e.scrollLeft = e.scrollWidth));
      await page.waitForTimeout(100);
      const last = await page.evaluate(() => {
        const heads = document.querySelectorAll('[data-testid="results-table"] th');
        return heads[heads.length - 2].getBoundingClientRect().right;
      });
      assert.ok(last <= 390, `the last column ends at ${last}`);
      await scroller.evaluate((e) => {
        const heads = [...e.querySelectorAll('th')];
        const exact = heads.find((h) => h.textContent === 'Exact');
        e.scrollLeft += exact.getBoundingClientRect().left - heads[0].getBoundingClientRect().right;
      });
      await page.waitForTimeout(100);
      const seen = await page.evaluate(() => {
        const heads = [...document.querySelectorAll('[data-testid="results-table"] th')];
        const box = (e) => e.getBoundingClientRect().toJSON();
        const panel = document.querySelector('[data-testid="results-table"]');
        return {
          heads: Object.fromEntries(heads.map((h) => [h.textContent, box(h)])),
          name: box(document.querySelector('[data-testid="results-row-auto"] td')),
          close: box(document.querySelector('[data-testid="results-close"]')),
          panelScrolls: panel.scrollWidth > panel.clientWidth + 1,
        };
      });
      for (const column of ['Exact', 'F1', 'Hausdorff']) {
        const h = seen.heads[column];
        const clear = h.left >= seen.name.right - 1 && h.right <= 390;
        assert.ok(clear, `${column}: ${JSON.stringify(h)}, name ${JSON.stringify(seen.name)}`);
      }
      assert.ok(seen.name.left >= 0 && seen.name.left < 20, JSON.stringify(seen.name));
      assert.ok(seen.close.right <= 390 && seen.close.left >= 0, JSON.stringify(seen.close));
      assert.equal(seen.panelScrolls, false);
      assert.equal(
        await page
          .getByTestId('results-row-auto')
          .evaluate((tr) => tr.querySelectorAll('td')[5].textContent),
        '✓',
      );
      await screenshot(page, 'results-table-phone-scrolled');
    }

    // Closed: the view is as it was before the table opened.
    await page.getByTestId('results-close').click();
    const after = await waitForPoints(
      page,
      (p) =>
        p.height === before.height &&
        Math.abs(p.minX - before.minX) <= 2 &&
        Math.abs(p.maxY - before.maxY) <= 2,
    );
    assert.deepEqual(
      [after.width, after.height, after.minX, after.minY, after.maxX, after.maxY].map(Math.round),
      [before.width, before.height, before.minX, before.minY, before.maxX, before.maxY].map(
        Math.round,
      ),
    );
    await screenshot(page, `results-table-closed-${name}`);
    assert.deepEqual(errors, []);
    await context.close();
  });
}

test('the table sorts by a column from the keyboard, exports as CSV, and sweeps CNCUR’s δ', async () => {
  const { context, page, errors } = await openReadyPage(app.browser, `${app.server.url}#ex=noise`);
  await page.getByTestId('results').click();
  await waitForRows(page, (list) => list.every((r) => r.state === 'done'));
  const f1 = (list) => list.map((r) => Number(r.cells[6]));

  // Sorting: the heading's button, from the keyboard; aria-sort says how.
  const sortF1 = page.getByTestId('results-sort-f1');
  const heading = page.locator('th', { has: sortF1 });
  assert.equal(await heading.getAttribute('aria-sort'), 'none');
  await sortF1.focus();
  await page.keyboard.press('Enter');
  assert.equal(await heading.getAttribute('aria-sort'), 'ascending');
  const ascending = f1(await rows(page));
  assert.deepEqual(
    ascending,
    [...ascending].sort((a, b) => a - b),
  );
  assert.notDeepEqual(ascending, [...ascending].reverse(), 'the F1 values differ');
  await page.keyboard.press('Enter');
  assert.equal(await heading.getAttribute('aria-sort'), 'descending');
  const shown = await rows(page);
  assert.deepEqual(
    f1(shown),
    [...ascending].sort((a, b) => b - a),
  );
  assert.equal(
    await page.getByTestId('results-sort-edges').locator('..').getAttribute('aria-sort'),
    'none',
  );

  // CSV: a header and one row per algorithm, in the order shown, with the same figures.
  const downloading = page.waitForEvent('download');
  await page.getByTestId('results-csv').click();
  const file = await downloading;
  assert.equal(file.suggestedFilename(), 'recurve-results.csv');
  const lines = readFileSync(await file.path(), 'utf8')
    .trimEnd()
    .split('\r\n');
  assert.match(lines[0], /^algorithm,id,state,edges,.*,f1,hausdorff,/);
  const header = lines[0].split(',');
  const records = lines.slice(1).map((line) => line.split(','));
  assert.deepEqual(
    records.map((r) => r[1]),
    shown.map((r) => r.id),
  );
  for (const [k, r] of records.entries()) {
    assert.equal(Number(r[header.indexOf('f1')]).toFixed(3), shown[k].cells[6]);
    assert.equal(r[header.indexOf('edges')], shown[k].cells[1]);
  }

  // The sweep: CNCUR's δ from 1 to 3 in five values, F1 plotted against it.
  await page.getByTestId('sweep-open').click();
  await page.getByTestId('sweep-algorithm').selectOption('cncur');
  assert.equal(await page.getByTestId('sweep-param').inputValue(), 'delta');
  await page.getByTestId('sweep-from').fill('0');
  await page.getByTestId('sweep-run').click();
  assert.match(
    await page.getByTestId('sweep-problem').textContent(),
    /^From \(0\) lies outside δ \(open curves\)’s range, 1 to 10\.$/,
  );
  await page.getByTestId('sweep-from').fill('1');
  await page.getByTestId('sweep-to').fill('3');
  await page.getByTestId('sweep-count').fill('5');
  await page.getByTestId('sweep-measure').selectOption('f1');
  await page.getByTestId('sweep-run').click();
  await page
    .getByTestId('sweep-status')
    .filter({ hasText: /^CNCUR: 5 of 5$/ })
    .waitFor();
  assert.equal(await page.getByTestId('sweep-problem').isVisible(), false);
  const plot = page.getByTestId('sweep-plot');
  assert.equal(await plot.getAttribute('aria-label'), 'Edge F1 against δ (open curves)');
  assert.equal(await plot.locator('[data-testid="sweep-dot"]').count(), 5);
  const labels = await plot.locator('text').allTextContents();
  assert.ok(labels.includes('δ (open curves)') && labels.includes('Edge F1'), String(labels));
  const sweepRows = await page
    .getByTestId('sweep-row')
    .evaluateAll((trs) => trs.map((tr) => [...tr.children].map((td) => td.textContent)));
  assert.deepEqual(
    sweepRows.map((r) => r[0]),
    ['1', '1.5', '2', '2.5', '3'],
  );
  // The dots rise with F1: higher on the plot for a higher score.
  const dots = await plot
    .locator('[data-testid="sweep-dot"]')
    .evaluateAll((cs) => cs.map((c) => Number(c.getAttribute('cy'))));
  const scores = sweepRows.map((r) => Number(r[1]));
  for (let i = 0; i < 5; ++i) {
    for (let j = 0; j < 5; ++j) if (scores[i] > scores[j]) assert.ok(dots[i] < dots[j]);
  }
  await screenshot(page, 'results-sorted-and-swept');

  // At the app's δ, the sweep and the table agree.
  await page.getByTestId('sweep-from').fill('1.8');
  await page.getByTestId('sweep-count').fill('2');
  await page.getByTestId('sweep-run').click();
  await page
    .getByTestId('sweep-status')
    .filter({ hasText: /^CNCUR: 2 of 2$/ })
    .waitFor();
  const atPreset = await page.getByTestId('sweep-row').first().locator('td').nth(1).textContent();
  const tableF1 = Number(row(await rows(page), 'cncur').cells[6]);
  assert.equal(Number(atPreset).toFixed(2), tableF1.toFixed(2));
  assert.deepEqual(errors, []);
  await context.close();
});

test('on a phone the sweep and its plot fit the screen’s width', async () => {
  const { context, page, errors } = await openReadyPage(app.browser, `${app.server.url}#ex=noise`, {
    viewport: { width: 390, height: 844 },
    hasTouch: true,
  });
  await page.getByTestId('results').click();
  await page.getByTestId('sweep-open').click();
  assert.equal(await page.getByTestId('sweep-open').getAttribute('aria-expanded'), 'true');
  await page.getByTestId('sweep-algorithm').selectOption('cncur');
  await page.getByTestId('sweep-to').fill('3');
  await page.getByTestId('sweep-count').fill('3');
  await page.getByTestId('sweep-run').click();
  await page
    .getByTestId('sweep-status')
    .filter({ hasText: /^CNCUR: 3 of 3$/ })
    .waitFor();
  await page.getByTestId('sweep-plot').scrollIntoViewIfNeeded();
  for (const id of ['sweep-plot', 'sweep-run', 'sweep-measure', 'sweep-count']) {
    const box = await page.getByTestId(id).boundingBox();
    assert.ok(box.x >= 0 && box.x + box.width <= 390, `${id}: ${JSON.stringify(box)}`);
  }
  await screenshot(page, 'results-sweep-phone');
  assert.deepEqual(errors, []);
  await context.close();
});
