// Editing: strokes, undo/redo, dragging points, erasing, layers, the gallery,
// help, and a phone-sized screen.
import assert from 'node:assert/strict';
import { test } from 'node:test';
import {
  canvasBox,
  clearDrawing,
  clickCircle,
  drag,
  openReadyPage,
  parseStats,
  screenshot,
  useServerAndBrowser,
  stats,
  waitForStats,
} from './harness.mjs';

const app = useServerAndBrowser();

const freshPage = (options) => openReadyPage(app.browser, app.server.url, options);

test('drawing a stroke gives one open curve', async () => {
  const { context, page, errors } = await freshPage();
  await clearDrawing(page);
  await page.getByTestId('tool-stroke').click();
  const box = await canvasBox(page);
  const path = [];
  for (let i = 0; i <= 60; ++i) {
    const t = i / 60;
    path.push([box.x + 200 + 700 * t, box.y + 350 + 120 * Math.sin(2 * Math.PI * t)]);
  }
  await drag(page, path);
  const text = await waitForStats(page, (s) => !s.startsWith('0 points') && / 1 curve /.test(s));
  const s = parseStats(text);
  assert.ok(s.points > 30, text);
  assert.equal(s.edges, s.points - 1, text);
  assert.match(await page.getByTestId('detail').textContent(), /0 closed, 1 open/);
  await screenshot(page, 'stroke-open-curve');
  // The whole stroke is one undo step.
  await page.getByTestId('undo').click();
  await waitForStats(page, (t) => t.startsWith('0 points'));
  assert.deepEqual(errors, []);
  await context.close();
});

test('undo and redo restore point counts (buttons and keys)', async () => {
  const { context, page } = await freshPage();
  await clearDrawing(page);
  await clickCircle(page, 12);
  await waitForStats(page, (s) => s.startsWith('12 points'));
  await page.getByTestId('undo').click();
  await waitForStats(page, (s) => s.startsWith('11 points'));
  await page.getByTestId('undo').click();
  await waitForStats(page, (s) => s.startsWith('10 points'));
  await page.getByTestId('redo').click();
  await waitForStats(page, (s) => s.startsWith('11 points'));
  await page.keyboard.press('Control+z');
  await waitForStats(page, (s) => s.startsWith('10 points'));
  await page.keyboard.press('Control+Shift+z');
  await waitForStats(page, (s) => s.startsWith('11 points'));
  // Undo reaches back through the clear to the example.
  for (let i = 0; i < 11; ++i) await page.keyboard.press('Control+z');
  await waitForStats(page, (s) => s.startsWith('0 points'));
  await page.keyboard.press('Control+z');
  await waitForStats(page, (s) => s.startsWith('210 points'));
  await screenshot(page, 'undo-redo');
  await context.close();
});

test('dragging a point updates the stats', async () => {
  const { context, page } = await freshPage();
  await clearDrawing(page);
  const [cx, cy] = await clickCircle(page, 16, 200);
  const before = await waitForStats(page, (s) => s.startsWith('16 points'));
  assert.equal(parseStats(before).curves, 1);
  await page.getByTestId('tool-move').click();
  // Drag the point at angle 0 to the centre; the curves update while the button is held.
  const shape = (s) => JSON.stringify(parseStats(s));
  await page.mouse.move(cx + 200, cy);
  await page.mouse.down();
  for (const x of [150, 100, 50, 0]) await page.mouse.move(cx + x, cy, { steps: 3 });
  const during = await waitForStats(page, (s) => shape(s) !== shape(before));
  assert.equal(parseStats(during).points, 16);
  await page.mouse.up();
  await screenshot(page, 'dragged-point');
  // One drag is one undo step.
  await page.keyboard.press('Control+z');
  await waitForStats(page, (s) => parseStats(s).curves === 1 && s.startsWith('16 points'));
  await context.close();
});

test('erase removes a clicked point and a lasso of points; select-all deletes everything', async () => {
  const { context, page } = await freshPage();
  await clearDrawing(page);
  const [cx, cy] = await clickCircle(page, 20, 200);
  await waitForStats(page, (s) => s.startsWith('20 points'));
  await page.getByTestId('tool-erase').click();
  await page.mouse.click(cx + 200, cy);
  await waitForStats(page, (s) => s.startsWith('19 points'));
  // A lasso around the left half of the circle.
  await drag(page, [
    [cx - 260, cy - 260],
    [cx - 20, cy - 260],
    [cx - 20, cy + 260],
    [cx - 260, cy + 260],
    [cx - 262, cy - 250],
  ]);
  const text = await waitForStats(page, (s) => parseStats(s).points < 19);
  assert.ok(parseStats(text).points <= 11, text);
  await page.keyboard.press('Control+a');
  await page.keyboard.press('Delete');
  await waitForStats(page, (s) => s.startsWith('0 points'));
  await context.close();
});

test('every gallery example loads with one click', async () => {
  const { context, page, errors } = await freshPage();
  const ids = await page.$$eval('[data-testid^="example-"]', (cards) =>
    cards.map((c) => c.dataset.testid.slice('example-'.length)),
  );
  assert.ok(ids.length >= 8, ids.join(','));
  for (const id of ids.filter((i) => i !== 'large')) {
    const previous = await stats(page);
    await page.getByTestId('examples').click();
    await page.getByTestId(`example-${id}`).click();
    const text = await waitForStats(page, (s) => s !== previous || id === 'closed-and-open');
    assert.ok(parseStats(text).points > 50, `${id}: ${text}`);
    const score = page.getByTestId('score');
    await score.waitFor({ state: 'visible' });
    assert.match(await score.textContent(), /Ground truth.*exact.*F1 \d\.\d{3}/, id);
    await screenshot(page, `example-${id}`);
  }
  assert.deepEqual(errors, []);
  await context.close();
});

test('layers toggle, including the Delaunay triangulation', async () => {
  const { context, page } = await freshPage();
  await page.locator('[data-testid="layers-menu"] summary').click();
  await page.getByTestId('layer-delaunay').check();
  await page.getByTestId('layer-truth').check();
  await page.locator('[data-testid="layers-menu"] summary').click();
  await page.waitForTimeout(300);
  await screenshot(page, 'layers-delaunay');
  // The layer state is what the boxes say, and keys toggle them too.
  await page.keyboard.press('d');
  assert.equal(await page.getByTestId('layer-delaunay').isChecked(), false);
  await context.close();
});

test('the help overlay opens with ? and lists the shortcuts', async () => {
  const { context, page } = await freshPage({ colorScheme: 'dark' });
  await page.keyboard.press('?');
  const help = page.getByTestId('help-overlay');
  await help.waitFor({ state: 'visible' });
  const text = await help.textContent();
  for (const expected of ['Undo', 'Redo', 'Stroke tool', 'Delaunay', 'Fit'])
    assert.ok(text.includes(expected), expected);
  await screenshot(page, 'help-dark');
  await page.keyboard.press('Escape');
  await help.waitFor({ state: 'hidden' });
  await context.close();
});

test('parameters update live and show their value', async () => {
  const { context, page } = await freshPage();
  await page.getByTestId('algorithm').selectOption('cncur');
  await waitForStats(page, (s) => / curves? · /.test(s));
  const before = await stats(page);
  const slider = page.getByTestId('param-delta');
  await slider.fill('3');
  assert.equal(await page.getByTestId('param-delta-value').textContent(), '3');
  await waitForStats(page, (s) => s !== before);
  await page.getByTestId('param-delta-on').uncheck();
  assert.equal(await page.getByTestId('param-delta-value').textContent(), 'off');
  // Every algorithm from the core is offered and reconstructs.
  const algorithms = await page.$$eval('[data-testid="algorithm"] option', (o) =>
    o.map((x) => x.value),
  );
  assert.ok(algorithms.includes('cncur'));
  for (const id of algorithms) {
    await page.getByTestId('algorithm').selectOption(id);
    await waitForStats(page, (s) => / curves? · /.test(s));
  }
  await context.close();
});

test('pan, zoom and fit keep the drawing reachable', async () => {
  const { context, page } = await freshPage();
  const box = await canvasBox(page);
  await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
  await page.mouse.wheel(0, -600);
  await page.keyboard.down(' ');
  await drag(page, [
    [box.x + 600, box.y + 400],
    [box.x + 400, box.y + 300],
  ]);
  await page.keyboard.up(' ');
  await screenshot(page, 'zoomed');
  await page.getByTestId('fit').click();
  await page.waitForTimeout(200);
  await screenshot(page, 'fit');
  await context.close();
});

test('a phone-sized screen can draw with touch', async () => {
  const { context, page } = await freshPage({
    viewport: { width: 390, height: 760 },
    hasTouch: true,
    deviceScaleFactor: 2,
  });
  await screenshot(page, 'phone');
  await clearDrawing(page);
  const box = await canvasBox(page);
  for (let i = 0; i < 10; ++i) {
    const t = (2 * Math.PI * i) / 10;
    await page.touchscreen.tap(
      box.x + box.width / 2 + 120 * Math.cos(t),
      box.y + box.height / 2 + 120 * Math.sin(t),
    );
  }
  await waitForStats(page, (s) => s.startsWith('10 points'));
  await screenshot(page, 'phone-drawn');
  await context.close();
});
