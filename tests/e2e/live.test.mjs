// In the app: a drag goes through the incremental session (the curves follow the
// point while the full reconstruction waits for the release), and the WebGL2 renderer
// draws the same layers as the 2D canvas.
import assert from 'node:assert/strict';
import { test } from 'node:test';
import {
  canvasBox,
  clearDrawing,
  clickCircle,
  countPixels,
  openReadyPage,
  parseStats,
  screenshot,
  stats,
  useServerAndBrowser,
  waitForStats,
  waitForPixels,
} from './harness.mjs';

const app = useServerAndBrowser();

/** Pixels in the light theme's closed-curve blues. */
const bluePixels = (page) =>
  countPixels(page, [
    [-1, 0, 1, 80],
    [0, -1, 1, 30],
  ]);

test('dragging a point updates the curve live, then settles to the full result', async () => {
  const { context, page, errors } = await openReadyPage(app.browser, app.server.url);
  // CNCUR is local: its session patches the edges while a point is dragged.
  await page.getByTestId('algorithm').selectOption('cncur');
  await clearDrawing(page);
  const [cx, cy] = await clickCircle(page, 24, 150);
  await waitForStats(page, (s) => s.startsWith('24 points · 24 edges · 1 curve'));
  await page.getByTestId('tool-move').click();
  await page.mouse.move(cx + 150, cy);
  await page.mouse.down();
  const seen = new Set();
  for (let k = 1; k <= 20; ++k) {
    await page.mouse.move(cx + 150 + k, cy + k / 2);
    await page.waitForTimeout(20);
    seen.add((await stats(page)).split(' · ')[0]);
  }
  // While the drag goes on, the session's edges are what the status bar counts.
  const during = await waitForStats(page, (s) => s.startsWith('Editing · 24 points · 24 edges'));
  await screenshot(page, 'live-drag');
  assert.ok(seen.has('Editing'), [...seen].join(', '));
  await page.mouse.up();
  const after = await waitForStats(page, (s) => s.startsWith('24 points'));
  assert.deepEqual(parseStats(after), { points: 24, edges: 24, curves: 1 }, `${during} → ${after}`);
  // Undo puts the point back in one step, through the session as well.
  await page.keyboard.press('Control+z');
  await waitForStats(page, (s) => s.startsWith('24 points · 24 edges · 1 curve'));
  assert.deepEqual(errors, []);
  await context.close();
});

/** The light theme's translucent slate of the Delaunay layer, as pixel rules. */
const slate = [
  [-1, 0, 1, 6],
  [1, 0, -1, -25],
  [1, 0, 0, 170],
  [-1, 0, 0, -238],
];
const slatePixels = (page) => countPixels(page, slate);

test('the Delaunay layer stays on screen while a point is dragged', async () => {
  const { context, page, errors } = await openReadyPage(app.browser, app.server.url);
  // CNCUR is local: its session patches the edges while a point is dragged.
  await page.getByTestId('algorithm').selectOption('cncur');
  await clearDrawing(page);
  const [cx, cy] = await clickCircle(page, 30, 180);
  await clickCircle(page, 12, 60);
  await waitForStats(page, (s) => s.startsWith('42 points'));
  await page.keyboard.press('d');
  const settled = (await waitForPixels(page, slate, (b) => b.count > 2000)).count;
  await page.getByTestId('tool-move').click();
  await page.mouse.move(cx + 60, cy);
  await page.mouse.down();
  for (let k = 1; k <= 10; ++k) await page.mouse.move(cx + 60 + 4 * k, cy + 3 * k);
  await waitForStats(page, (s) => s.startsWith('Editing'));
  const dragging = await slatePixels(page);
  await screenshot(page, 'live-delaunay');
  await page.mouse.up();
  assert.ok(
    dragging > settled / 2,
    `${settled} Delaunay pixels before the drag, ${dragging} during it`,
  );
  await waitForStats(page, (s) => s.startsWith('42 points'));
  assert.deepEqual(errors, []);
  await context.close();
});

test('headless Chromium (software GL) gets the 2D canvas; WebGL2 can be forced and draws', async () => {
  const auto = await openReadyPage(app.browser, app.server.url);
  assert.equal(await auto.page.getByTestId('canvas').getAttribute('data-renderer'), '2d');
  const autoBlue = await bluePixels(auto.page);
  await auto.context.close();

  const { context, page, errors } = await openReadyPage(
    app.browser,
    `${app.server.url}?renderer=webgl2`,
  );
  assert.equal(await page.getByTestId('canvas').getAttribute('data-renderer'), 'webgl2');
  const withCurves = await bluePixels(page);
  await screenshot(page, 'webgl2');
  // The default example's closed curve: about as many blue pixels as the 2D canvas draws.
  assert.ok(
    withCurves > 0.5 * autoBlue && withCurves < 2 * autoBlue,
    `${withCurves} vs ${autoBlue}`,
  );
  await page.keyboard.press('r');
  const without = await bluePixels(page);
  assert.ok(without < withCurves / 10, `${withCurves} → ${without} with the result layer off`);
  await page.keyboard.press('r');
  // Live editing draws through WebGL2 too: a stroke across the drawing.
  await page.getByTestId('tool-stroke').click();
  const box = await canvasBox(page);
  await page.mouse.move(box.x + 200, box.y + 150);
  await page.mouse.down();
  for (let k = 1; k <= 15; ++k) await page.mouse.move(box.x + 200 + 20 * k, box.y + 150 + 5 * k);
  await page.mouse.up();
  const after = await waitForStats(page, (s) => /^2\d\d points/.test(s) && !s.startsWith('210 '));
  assert.ok(parseStats(after).points > 215, after);
  await screenshot(page, 'webgl2-stroke');
  assert.deepEqual(errors, []);
  await context.close();
});
