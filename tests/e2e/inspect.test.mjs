// The select tool and the robustness menu: inspecting a curve (a panel of text, read out,
// and the curve ringed on the overlay), selecting points with a box or a lasso and
// dragging them as one undo step, and adding noise, outliers and resampling, each one
// undo step, autosaved, and repeated exactly by the same seed.
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { test } from 'node:test';
import {
  canvasBox,
  clearDrawing,
  clickCircle,
  drag,
  messageText,
  openReadyPage,
  parseStats,
  savedDrawings,
  screenshot,
  useServerAndBrowser,
  waitForPixels,
  waitForScore,
  waitForStats,
} from './harness.mjs';

const app = useServerAndBrowser();

const freshPage = (options) => openReadyPage(app.browser, app.server.url, options);

/** The drawing's points as the .xy export gives them, [[x, y], ...]. */
async function exportedPoints(page) {
  await page.locator('[data-testid="export-menu"] summary').click();
  const downloading = page.waitForEvent('download');
  await page.getByTestId('export-xy').click();
  const path = await (await downloading).path();
  return readFileSync(path, 'utf8')
    .trim()
    .split('\n')
    .filter((line) => line && !line.startsWith('#'))
    .map((line) => line.split(/[\s,]+/).map(Number));
}

/** Painted overlay pixels (any colour: the overlay is clear elsewhere). */
const overlayRules = [[1, 1, 1, 60]];

test('the select tool inspects a clicked curve in a panel, as text, until Esc', async () => {
  const { context, page, errors } = await freshPage();
  await clearDrawing(page);
  // An open stroke: one open curve whose two ends the clean rule leaves open.
  await page.getByTestId('tool-stroke').click();
  const box = await canvasBox(page);
  const path = [];
  for (let i = 0; i <= 40; ++i) {
    const t = i / 40;
    path.push([box.x + 250 + 600 * t, box.y + 300 + 100 * Math.sin(Math.PI * t)]);
  }
  await drag(page, path);
  const text = await waitForStats(page, (s) => / 1 curve /.test(s));
  const points = parseStats(text).points;
  await page.keyboard.press('v');
  assert.equal(await page.getByTestId('tool-select').getAttribute('aria-pressed'), 'true');
  const panel = page.getByTestId('inspector');
  assert.equal(await panel.isVisible(), false);
  // Click the middle of the stroke (on the curve, between points or on one).
  await page.mouse.click(box.x + 550, box.y + 400);
  await panel.waitFor({ state: 'visible' });
  const body = page.getByTestId('inspector-text');
  assert.equal(await body.getAttribute('aria-live'), 'polite');
  assert.equal(await panel.getAttribute('aria-label'), 'Inspected curve');
  // The rules come with the stages, asked for on the click.
  await page.waitForFunction(() =>
    /End at point \d+: an open end: /.test(
      document.querySelector('[data-testid="inspector-text"]')?.textContent ?? '',
    ),
  );
  const lines = await body.locator('p').allTextContents();
  assert.match(lines[0], new RegExp(`^Curve 1 of 1: open, ${points} points, length \\d`));
  assert.equal(
    lines.filter((l) => /^End at point \d+: an open end/.test(l)).length,
    2,
    lines.join('\n'),
  );
  // The curve is marked on the overlay along its length: a band of some thousand pixels.
  await page.mouse.move(box.x + 40, box.y + 40);
  await waitForPixels(
    page,
    overlayRules,
    (p) => p.count > 2000 && p.maxX - p.minX > 500,
    'overlay',
  );
  await screenshot(page, 'inspect-curve');
  // Esc ends the inspection (and the band goes); a click off every curve does too.
  await page.keyboard.press('Escape');
  await panel.waitFor({ state: 'hidden' });
  await waitForPixels(page, overlayRules, (p) => p.count < 200, 'overlay');
  await page.mouse.click(box.x + 550, box.y + 400);
  await panel.waitFor({ state: 'visible' });
  await page.mouse.click(box.x + 40, box.y + 40);
  await panel.waitFor({ state: 'hidden' });
  // Nothing was added by the clicks: the drawing is as it was.
  assert.equal(parseStats(await waitForStats(page, (s) => / 1 curve /.test(s))).points, points);
  assert.deepEqual(errors, []);
  await context.close();
});

test('on a phone the inspection fits the screen and its close button works', async () => {
  const { context, page } = await freshPage({ viewport: { width: 390, height: 844 } });
  await clearDrawing(page);
  const [cx, cy] = await clickCircle(page, 14, 120);
  await waitForStats(page, (s) => s.startsWith('14 points') && / 1 curve /.test(s));
  await page.getByTestId('tool-select').click();
  const panel = page.getByTestId('inspector');
  // On the circle, between two of its points.
  const t = Math.PI / 14;
  await page.mouse.click(cx + 120 * Math.cos(t), cy + 120 * Math.sin(t));
  await panel.waitFor({ state: 'visible' });
  await page.waitForFunction(() =>
    /Closed: the clean rule closed it/.test(
      document.querySelector('[data-testid="inspector-text"]')?.textContent ?? '',
    ),
  );
  const rect = await panel.boundingBox();
  assert.ok(rect.x >= 0 && rect.x + rect.width <= 390, JSON.stringify(rect));
  await screenshot(page, 'inspect-curve-phone');
  await page.getByTestId('inspector-close').click();
  await panel.waitFor({ state: 'hidden' });
  // The robustness menu's fields and buttons are on screen too.
  await page.locator('[data-testid="robustness-menu"] summary').click();
  for (const id of ['noise-sigma', 'add-noise', 'perturb-seed', 'resample']) {
    const r = await page.getByTestId(id).boundingBox();
    assert.ok(
      r && r.x >= 0 && r.x + r.width <= 390 && r.y + r.height <= 844,
      `${id}: ${JSON.stringify(r)}`,
    );
  }
  await screenshot(page, 'robustness-menu-phone');
  await context.close();
});

test('a box or a lasso selects points, and dragging them is one undo step', async () => {
  const { context, page, errors } = await freshPage();
  await clearDrawing(page);
  const [cx, cy] = await clickCircle(page, 16, 200);
  await waitForStats(page, (s) => s.startsWith('16 points') && / 1 curve /.test(s));
  const before = await exportedPoints(page);
  await page.getByTestId('tool-select').click();
  const remove = page.getByTestId('delete-selection');
  assert.equal(await remove.isDisabled(), true);
  // A box around the right half: the points at angles -67.5° to 67.5° (7 of them).
  await drag(page, [
    [cx + 50, cy - 220],
    [cx + 150, cy],
    [cx + 230, cy + 220],
  ]);
  assert.equal(await remove.isDisabled(), false);
  await screenshot(page, 'select-box');
  // Drag the selection by a point of it: 100 px left, 50 px down.
  await drag(page, [
    [cx + 200, cy],
    [cx + 150, cy + 25],
    [cx + 100, cy + 50],
  ]);
  await waitForStats(page, (s) => s.startsWith('16 points') && !s.startsWith('Editing'));
  const after = await exportedPoints(page);
  const moved = after.map((p, i) => [p[0] - before[i][0], p[1] - before[i][1]]);
  const shifted = moved.filter(([dx, dy]) => Math.abs(dx) > 1e-9 || Math.abs(dy) > 1e-9);
  assert.equal(shifted.length, 7, JSON.stringify(moved));
  // Each by the same offset, whatever the drawing's scale: left and down (y up).
  for (const [dx, dy] of shifted) {
    assert.ok(Math.abs(dx - shifted[0][0]) < 1e-9 && Math.abs(dy - shifted[0][1]) < 1e-9);
  }
  assert.ok(shifted[0][0] < 0 && shifted[0][1] < 0, JSON.stringify(shifted[0]));
  assert.ok(Math.abs(shifted[0][0] / shifted[0][1] - 2) < 0.01, JSON.stringify(shifted[0]));
  await screenshot(page, 'select-dragged');
  // One undo puts all seven back.
  await page.getByTestId('undo').click();
  await waitForStats(page, (s) => s.startsWith('16 points'));
  assert.deepEqual(await exportedPoints(page), before);
  // Alt + drag: a lasso around the top points only (angles 247.5° to 292.5°, three).
  await page.keyboard.press('Escape');
  assert.equal(await remove.isDisabled(), true);
  await page.keyboard.down('Alt');
  await drag(page, [
    [cx - 110, cy - 240],
    [cx + 110, cy - 240],
    [cx + 110, cy - 150],
    [cx - 110, cy - 150],
  ]);
  await page.keyboard.up('Alt');
  await remove.click();
  await waitForStats(page, (s) => s.startsWith('13 points'));
  assert.deepEqual(errors, []);
  await context.close();
});

test('noise, outliers and resampling are each one undo step, autosaved, repeated by their seed', async () => {
  const { context, page, errors } = await freshPage();
  // The default example has a truth: noise only moves points, so it still scores them.
  await waitForScore(page, (s) => /exact/i.test(s));
  const original = await exportedPoints(page);
  const menu = page.locator('[data-testid="robustness-menu"] summary');
  await menu.click();
  assert.equal(await page.getByTestId('perturb-seed').inputValue(), '1');
  await page.getByTestId('noise-sigma').fill('1');
  await page.getByTestId('add-noise').click();
  assert.match(await messageText(page), /Added gaussian noise, σ 1 % of the diagonal, seed 1/);
  await waitForScore(page, (s) => /points moved/.test(s));
  const noisy = await exportedPoints(page);
  assert.equal(noisy.length, 210);
  assert.notDeepEqual(noisy, original);
  // Autosaved: the person's drawing now.
  await page.waitForFunction(() =>
    Object.keys(localStorage).some((k) => k.startsWith('recurve.drawing.')),
  );
  assert.deepEqual(
    (await savedDrawings(page)).map((d) => d.n),
    [210],
  );
  // The seed moved on; the same seed again, after an undo, gives the same points.
  await menu.click();
  assert.equal(await page.getByTestId('perturb-seed').inputValue(), '2');
  await page.keyboard.press('Escape');
  await page.getByTestId('undo').click();
  assert.deepEqual(await exportedPoints(page), original);
  await menu.click();
  await page.getByTestId('perturb-seed').fill('1');
  await page.getByTestId('add-noise').click();
  assert.deepEqual(await exportedPoints(page), noisy);
  await page.getByTestId('undo').click();

  // Outliers: 5 % of 210 points, appended.
  await menu.click();
  await page.getByTestId('add-outliers').click();
  await waitForStats(page, (s) => s.startsWith('221 points'));
  await screenshot(page, 'robustness-outliers');
  await page.getByTestId('undo').click();
  await waitForStats(page, (s) => s.startsWith('210 points'));

  // Resample the curves on show at 5 % of the diagonal: far fewer points, one undo back.
  await menu.click();
  await page.getByTestId('resample-spacing').fill('5');
  await page.getByTestId('resample').click();
  assert.match(
    await messageText(page),
    /^Resampled 2 curves at 5 % of the diagonal: 210 points became \d+/,
  );
  const resampled = parseStats(
    await waitForStats(page, (s) => !s.startsWith('210 points') && / curves? · /.test(s)),
  );
  assert.ok(resampled.points > 10 && resampled.points < 100, JSON.stringify(resampled));
  await screenshot(page, 'robustness-resampled');
  await page.getByTestId('undo').click();
  await waitForStats(page, (s) => s.startsWith('210 points'));
  assert.deepEqual(await exportedPoints(page), original);

  // A bad setting is refused with a message naming it, and nothing changes.
  await menu.click();
  await page.getByTestId('noise-sigma').fill('-3');
  await page.getByTestId('add-noise').click();
  assert.match(await messageText(page), /^Add noise: σ must be above 0/);
  assert.deepEqual(await exportedPoints(page), original);
  assert.deepEqual(errors, []);
  await context.close();
});
