// In the app: examples and benchmark cases with ground truth show a score panel
// (exact, edge F1, Hausdorff) that follows edits and the algorithm.
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { test } from 'node:test';
import {
  canvasBox,
  drag,
  openExample,
  openReadyPage,
  screenshot,
  useServerAndBrowser,
  waitForScore,
  waitForStats,
} from './harness.mjs';

const app = useServerAndBrowser();

const freshPage = () => openReadyPage(app.browser, app.server.url);

const f1Of = (text) => Number(text.match(/F1 ([\d.]+)/)?.[1] ?? NaN);

test('an example with truth scores exact by default and with CNCUR, not with the alpha shape', async () => {
  const { context, page, errors } = await freshPage();
  await openExample(page, 'blob');
  await waitForStats(page, (s) => s.startsWith('160 points'));
  const exact = await waitForScore(page, (s) => s.includes('✓ exact'));
  assert.equal(f1Of(exact), 1, exact);
  assert.match(exact, /F1 1\.000/);
  // The topology is shown in the panel itself, not only in a tooltip.
  assert.match(await page.getByTestId('score-topology').textContent(), /^✓ 1 piece, 1 loop$/);
  assert.match(exact, /Hausdorff 0\.00 %/);
  await screenshot(page, 'score-exact');

  await page.getByTestId('algorithm').selectOption('alpha');
  const failed = await waitForScore(page, (s) => s.includes('✗ not exact'));
  assert.ok(f1Of(failed) < 1, failed);
  assert.match(await page.getByTestId('score').getAttribute('title'), /true edges found/);
  await screenshot(page, 'score-alpha');

  await page.getByTestId('algorithm').selectOption('cncur');
  await waitForScore(page, (s) => s.includes('✓ exact'));
  assert.deepEqual(errors, []);
  await context.close();
});

test('moving a point keeps the truth; adding one turns the score off until undone', async () => {
  const { context, page } = await freshPage();
  await openExample(page, 'blob');
  await waitForScore(page, (s) => s.includes('✓ exact'));
  // Where the topmost point is on screen: read the points back and apply the fit.
  await page.locator('[data-testid="export-menu"] summary').click();
  const downloading = page.waitForEvent('download');
  await page.getByTestId('export-xy').click();
  const lines = readFileSync(await (await downloading).path(), 'utf8')
    .split('\n')
    .filter((l) => l && !l.startsWith('#'))
    .map((l) => l.split(' ').map(Number));
  const xs = lines.map((p) => p[0]);
  const ys = lines.map((p) => p[1]);
  const [minX, maxX] = [Math.min(...xs), Math.max(...xs)];
  const [minY, maxY] = [Math.min(...ys), Math.max(...ys)];
  const box = await canvasBox(page);
  const scale = Math.min((box.width - 80) / (maxX - minX), (box.height - 80) / (maxY - minY));
  const top = lines[ys.indexOf(maxY)];
  const sx = box.x + box.width / 2 + (top[0] - (minX + maxX) / 2) * scale;
  const sy = box.y + box.height / 2 - (top[1] - (minY + maxY) / 2) * scale;

  await page.getByTestId('tool-move').click();
  await drag(page, [
    [sx, sy],
    [sx + 4, sy - 6],
    [sx + 8, sy - 12],
  ]);
  const moved = await waitForScore(page, (s) => s.includes('points moved'));
  assert.match(moved, /F1 \d\.\d{3}/);
  await screenshot(page, 'score-moved');

  await page.getByTestId('tool-add').click();
  await page.mouse.click(box.x + box.width / 2, box.y + box.height / 2);
  await waitForStats(page, (s) => s.startsWith('161 points'));
  const off = await waitForScore(page, (s) => s.includes('not scored'));
  assert.match(off, /points were added or removed/);
  assert.match(await page.getByTestId('score').getAttribute('title'), /Undo/);
  await screenshot(page, 'score-off');

  // Undoing the add brings the truth back (still moved); undoing the move, the original.
  await page.getByTestId('undo').click();
  await waitForScore(page, (s) => s.includes('points moved') && /F1/.test(s));
  await page.getByTestId('undo').click();
  const back = await waitForScore(page, (s) => s.includes('✓ exact') && !s.includes('moved'));
  assert.equal(f1Of(back), 1);

  // Once all points are replaced the example is gone, and so is the panel; undoing the
  // clear brings both back.
  await page.getByTestId('clear').click();
  await waitForStats(page, (s) => s.startsWith('0 points'));
  await waitForScore(page, (s) => s === '(hidden)');
  await page.getByTestId('tool-add').click();
  await page.mouse.click(box.x + 100, box.y + 100);
  await waitForStats(page, (s) => s.startsWith('1 point '));
  await waitForScore(page, (s) => s === '(hidden)');
  await page.getByTestId('undo').click();
  await page.getByTestId('undo').click();
  await waitForScore(page, (s) => s.includes('✓ exact'));
  await context.close();
});

test('the gallery offers every benchmark class of the core, each case with its truth', async () => {
  const { context, page, errors } = await freshPage();
  await page.getByTestId('examples').click();
  const star = page.getByTestId('bench-corners-star5-sparse');
  await star.waitFor({ timeout: 20_000 });
  const classes = await page.$$eval('[data-testid="benchmark"] section', (sections) =>
    sections.map((s) => ({
      title: s.querySelector('h3')?.textContent,
      cases: s.querySelectorAll('button').length,
    })),
  );
  assert.equal(classes.length, 13, JSON.stringify(classes));
  // Each class has a section with its cases (the short junctions have the fewest, six).
  for (const c of classes) assert.ok(c.cases >= 6, JSON.stringify(c));
  assert.equal(
    classes.reduce((sum, c) => sum + c.cases, 0),
    272,
  );
  await screenshot(page, 'benchmark-gallery');
  await star.click();
  await waitForStats(page, (s) => !s.startsWith('210 points') && / curves? · /.test(s));
  const scored = await waitForScore(page, (s) => /F1 \d\.\d{3}/.test(s));
  assert.match(scored, /exact/);
  await screenshot(page, 'benchmark-case');
  // The case is one undo step away from the drawing before it.
  await page.getByTestId('undo').click();
  await waitForStats(page, (s) => s.startsWith('210 points'));
  assert.deepEqual(errors, []);
  await context.close();
});
