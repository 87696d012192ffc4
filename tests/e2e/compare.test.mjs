// Compare mode in the app: two algorithms side by side with pan and zoom in step, or
// overlaid in two colours; either side edited through the toolbar; the state in the link.
import assert from 'node:assert/strict';
import { test } from 'node:test';
import {
  drag,
  dropFile,
  matchingPixels,
  openPage,
  openReadyPage,
  screenshot,
  useServerAndBrowser,
  waitForStats,
  waitForPixels,
} from './harness.mjs';

const app = useServerAndBrowser();

/** Point pixels (dark grey on the light background). */
const dark = [[-1, -1, -1, -200]];
/** The overlay's sides: left blue (#2563eb), right orange (#ea580c). */
const blue = [
  [0, -1, 1, 90],
  [-1, 0, 1, 120],
];
const orange = [
  [1, -1, 0, 90],
  [1, 0, -1, 150],
];

async function caption(page, side) {
  return (await page.getByTestId(`compare-side-${side}`).textContent()) ?? '';
}

/** Waits until a side's caption satisfies the predicate; returns it. */
async function waitForCaption(page, side, predicate, timeout = 20_000) {
  const started = Date.now();
  let last = '';
  while (Date.now() - started < timeout) {
    last = await caption(page, side);
    if (predicate(last)) return last;
    await page.waitForTimeout(50);
  }
  throw new Error(`caption ${side} never matched; last: "${last}"`);
}

function assertSameBox(a, b, what) {
  assert.ok(a.count > 100 && b.count > 100, `${what}: points drawn on both sides`);
  for (const key of ['minX', 'maxX', 'minY', 'maxY']) {
    assert.ok(Math.abs(a[key] - b[key]) <= 2, `${what}: ${key} ${a[key]} vs ${b[key]}`);
  }
}

async function openCompare(page) {
  await page.getByTestId('compare').click();
  await page.getByTestId('compare-bar').waitFor();
  await page.getByTestId('compare-alg-1').selectOption('alpha');
  // Until its own run is back, a side shows its previous figures, marked as updating; its
  // score against the example's truth follows the figures.
  const settled = (name) => (s) =>
    s.includes(name) && / edges? /.test(s) && !/updating/.test(s) && /[✓✗]/.test(s);
  await waitForCaption(page, 1, settled('Alpha shape'));
  await waitForCaption(page, 0, settled('Auto'));
}

test('split view shows two algorithms on one view; pan and zoom on either side move both', async () => {
  const { context, page, errors } = await openReadyPage(app.browser, app.server.url);
  await openCompare(page);
  assert.ok(await page.getByTestId('canvas-right').isVisible());
  // The captions carry each side's figures and score against the truth.
  assert.match(await caption(page, 0), /✓ exact/);
  assert.match(await caption(page, 1), /✗ not exact/);
  const left = await matchingPixels(page, dark, 'canvas');
  const right = await matchingPixels(page, dark, 'canvas-right');
  assertSameBox(left, right, 'after opening');
  // The whole drawing fits in each half.
  const half = await page.getByTestId('canvas').boundingBox();
  assert.ok(left.maxX < half.width && left.minX > 0, JSON.stringify(left));

  // Pan by dragging on the right side.
  await page.getByTestId('tool-pan').click();
  const box = await page.getByTestId('canvas-right').boundingBox();
  const [cx, cy] = [box.x + box.width / 2, box.y + box.height / 2];
  await drag(page, [
    [cx, cy],
    [cx + 40, cy + 20],
    [cx + 80, cy + 40],
  ]);
  const leftPanned = await matchingPixels(page, dark, 'canvas');
  const rightPanned = await matchingPixels(page, dark, 'canvas-right');
  assertSameBox(leftPanned, rightPanned, 'after the pan');
  assert.ok(Math.abs(leftPanned.minX - left.minX - 80) <= 3, `${leftPanned.minX} ${left.minX}`);
  assert.ok(Math.abs(leftPanned.minY - left.minY - 40) <= 3, `${leftPanned.minY} ${left.minY}`);

  // Zoom out with the wheel over the left side.
  await page.mouse.move(half.x + half.width / 2, half.y + half.height / 2);
  await page.mouse.wheel(0, 400);
  const leftZoomed = await matchingPixels(page, dark, 'canvas');
  const rightZoomed = await matchingPixels(page, dark, 'canvas-right');
  assertSameBox(leftZoomed, rightZoomed, 'after the zoom');
  assert.ok(leftZoomed.maxX - leftZoomed.minX < leftPanned.maxX - leftPanned.minX - 20);
  await screenshot(page, 'compare-split-synced');
  assert.deepEqual(errors, []);
  await context.close();
});

test('either side is edited through the toolbar; an added point reaches both', async () => {
  const { context, page, errors } = await openReadyPage(app.browser, app.server.url);
  await openCompare(page);
  const algorithm = page.getByTestId('algorithm');
  assert.equal(await algorithm.inputValue(), 'auto');
  // Select the right side by its caption: the toolbar now shows and sets its algorithm.
  await page.getByTestId('compare-side-1').click();
  assert.equal(await algorithm.inputValue(), 'alpha');
  assert.equal(await page.getByTestId('compare-edit-1').getAttribute('aria-pressed'), 'true');
  await algorithm.selectOption('sigdt');
  await waitForCaption(page, 1, (s) => s.startsWith('Right · SIG ∩ Delaunay') && /✓ exact/.test(s));
  assert.match(await caption(page, 0), /^Left · Auto/);
  assert.equal(await page.getByTestId('compare-alg-1').inputValue(), 'sigdt');
  // And back to the left.
  await page.getByTestId('compare-edit-0').click();
  assert.equal(await algorithm.inputValue(), 'auto');

  // A point added on the right canvas is in the drawing both sides show.
  const before = await waitForStats(page, (s) => / curves? · /.test(s));
  const points = Number(before.match(/^([\d,]+) points/)[1].replaceAll(',', ''));
  const box = await page.getByTestId('canvas-right').boundingBox();
  await page.mouse.click(box.x + 30, box.y + box.height - 30);
  await waitForStats(page, (s) => s.startsWith(`${points + 1} points`));
  await waitForCaption(page, 1, (s) => !/✓ exact|✗ not exact/.test(s) && / edges? /.test(s));
  // C leaves compare mode (and enters it again).
  await page.keyboard.press('c');
  await page.getByTestId('compare-bar').waitFor({ state: 'hidden' });
  assert.equal(await page.getByTestId('canvas-right').isVisible(), false);
  await page.keyboard.press('c');
  await page.getByTestId('compare-bar').waitFor();
  assert.deepEqual(errors, []);
  await context.close();
});

test('overlay draws the two sides in their own colours on one canvas', async () => {
  const { context, page, errors } = await openReadyPage(app.browser, app.server.url);
  await openCompare(page);
  await page.getByTestId('compare-mode-overlay').click();
  assert.equal(await page.getByTestId('canvas-right').isVisible(), false);
  assert.ok(await page.getByTestId('compare-layer').isVisible());
  // The overlay keeps the split view's zoom; fitted to the whole canvas, the edges show
  // between the points.
  await page.getByTestId('fit').click();
  const right = await waitForPixels(page, orange, (b) => b.count > 200, 'compare-layer');
  const left = await waitForPixels(page, blue, (b) => b.count > 200, 'canvas');
  assert.ok(right.count > 200, `orange right side: ${right.count}`);
  assert.ok(left.count > 200, `blue left side: ${left.count}`);
  // The layer holds only the right side: no blue on it.
  assert.equal((await matchingPixels(page, blue, 'compare-layer')).count, 0);
  await screenshot(page, 'compare-overlay');
  assert.deepEqual(errors, []);
  await context.close();
});

test('the link keeps compare mode, both algorithms and the side being edited', async () => {
  const { context, page } = await openReadyPage(app.browser, app.server.url);
  await openCompare(page);
  await page.getByTestId('compare-side-1').click();
  await page.getByTestId('compare-mode-overlay').click();
  // The hash follows the state after a short pause.
  let hash = '';
  for (let k = 0; k < 100 && !hash.includes('cmp.edit=right'); ++k) {
    await page.waitForTimeout(50);
    hash = await page.evaluate(() => location.hash);
  }
  assert.match(hash, /alg=auto/);
  assert.match(hash, /cmp=overlay&cmp\.alg=alpha/);
  assert.match(hash, /cmp\.edit=right/);
  await context.close();

  const opened = await openPage(app.browser, `${app.server.url}${hash}`);
  const again = opened.page;
  await again.getByTestId('compare-bar').waitFor();
  assert.equal(await again.getByTestId('compare-alg-0').inputValue(), 'auto');
  assert.equal(await again.getByTestId('compare-alg-1').inputValue(), 'alpha');
  assert.equal(await again.getByTestId('algorithm').inputValue(), 'alpha');
  assert.equal(
    await again.getByTestId('compare-mode-overlay').getAttribute('aria-pressed'),
    'true',
  );
  await waitForCaption(again, 0, (s) => s.includes('Auto') && / edges? /.test(s));
  await waitForCaption(again, 1, (s) => s.includes('Alpha shape') && / edges? /.test(s));
  // Closing compare mode takes it out of the link; the edited side stays on show.
  await again.getByTestId('compare-close').click();
  assert.equal(await again.getByTestId('compare-bar').isVisible(), false);
  for (let k = 0; k < 100 && hash.includes('cmp'); ++k) {
    await again.waitForTimeout(50);
    hash = await again.evaluate(() => location.hash);
  }
  assert.doesNotMatch(hash, /cmp/);
  assert.match(hash, /alg=alpha/);
  assert.deepEqual(opened.errors, []);
  await opened.context.close();
});

/** An open chain whose first end is a near tie for CNCUR's δ = 1.8: its two shortest
 * edges are 9.6 and 17.46 long (dropped at 1.8), and 10 and 17.03 (kept) once rounded to
 * whole units. The drawing is 4,095 units wide, so 12 bits of precision are exactly whole
 * units; every other point lies on them, and δ = 5 is far from any tie. */
function nearTieChain() {
  const bend = [
    [27, 1],
    [37, 3],
    [47, 6],
    [57, 10],
    [66, 15],
    [75, 21],
  ];
  const far = [...bend, [85, 28], [95, 36]].map(([x, y]) => [x + 4000, y]);
  const xy = [[0, 0], [9.6, 0], [17.4, 1.4], ...bend, ...far];
  return xy.map(([x, y]) => `${x} ${y}`).join('\n') + '\n';
}

test('a compare link shows both sides as the sender saw them', async () => {
  const sender = await openReadyPage(
    app.browser,
    `${app.server.url}#ex=blob&alg=cncur&p.delta=5&cmp=split&cmp.alg=cncur&cmp.p.delta=1.8`,
  );
  const { page } = sender;
  await dropFile(page, 'chain.xy', nearTieChain());
  await waitForStats(page, (s) => s.startsWith('17 points') && / curves? · /.test(s));
  const figures = (s) => s.match(/\d+ edges? · \d+ closed, \d+ open/)?.[0] ?? '';
  const settled = (s) => figures(s) !== '' && !/updating|running/.test(s);
  const sent = [await waitForCaption(page, 0, settled), await waitForCaption(page, 1, settled)];
  // The hash follows the state after a short pause, once both sides are checked.
  await page.getByTestId('share').click();
  await page.waitForFunction(() =>
    /** @type {HTMLInputElement} */ (
      document.querySelector('[data-testid="share-link"]')
    ).value.includes('pts='),
  );
  const link = await page.getByTestId('share-link').inputValue();
  assert.match(link, /alg=cncur&p\.delta=5&.*cmp=split&cmp\.alg=cncur&cmp\.p\.delta=1\.8/);

  const receiver = await openPage(app.browser, link);
  const got = [
    await waitForCaption(receiver.page, 0, settled),
    await waitForCaption(receiver.page, 1, settled),
  ];
  assert.equal(figures(got[0]), figures(sent[0]), `left: ${sent[0]} vs ${got[0]}`);
  assert.equal(figures(got[1]), figures(sent[1]), `right: ${sent[1]} vs ${got[1]}`);
  assert.deepEqual(sender.errors, []);
  assert.deepEqual(receiver.errors, []);
  await sender.context.close();
  await receiver.context.close();
});

test('a compare link opens at the view the sender saw', async () => {
  const sender = await openReadyPage(app.browser, app.server.url);
  await sender.page.keyboard.press('c');
  await sender.page.getByTestId('compare-bar').waitFor();
  const half = await sender.page.getByTestId('canvas').boundingBox();
  await sender.page.mouse.move(half.x + half.width / 2, half.y + half.height / 2);
  // Zoomed out a little: the whole drawing stays on the canvas.
  await sender.page.mouse.wheel(0, 200);
  // The Share dialog's link is the state as it is now; the hash follows only after a
  // pause, so one written before the zoom would still hold the view before it.
  await sender.page.getByTestId('share').click();
  await sender.page.waitForFunction(() =>
    /** @type {HTMLInputElement} */ (
      document.querySelector('[data-testid="share-link"]')
    ).value.includes('view='),
  );
  const link = await sender.page.getByTestId('share-link').inputValue();
  assert.match(link, /cmp=split/);
  const view = link.match(/view=([^&]+)/)[1];
  const sent = await matchingPixels(sender.page, dark, 'canvas');

  const receiver = await openPage(app.browser, link);
  await waitForCaption(receiver.page, 1, (s) => / edges? /.test(s));
  const got = await waitForPixels(receiver.page, dark, (b) => b.count > 100, 'canvas');
  assertSameBox(got, sent, 'the receiver against the sender');
  // And its own link describes the same view.
  assert.equal((await receiver.page.evaluate(() => location.hash)).match(/view=([^&]+)/)[1], view);
  assert.deepEqual(receiver.errors, []);
  await sender.context.close();
  await receiver.context.close();
});

test('switching between split and overlay keeps the zoom and the centre', async () => {
  const { context, page, errors } = await openReadyPage(app.browser, app.server.url);
  await page.keyboard.press('c');
  await page.getByTestId('compare-bar').waitFor();
  const half = await page.getByTestId('canvas').boundingBox();
  await page.mouse.move(half.x + half.width / 3, half.y + half.height / 3);
  // Zoomed out about a point off the centre: the whole drawing stays on the canvas.
  await page.mouse.wheel(0, 300);
  const split = await matchingPixels(page, dark, 'canvas');
  const centre = (box, width) => (box.minX + box.maxX) / 2 - width / 2;
  await page.getByTestId('compare-mode-overlay').click();
  await page.getByTestId('canvas-right').waitFor({ state: 'hidden' });
  const full = await page.getByTestId('canvas').boundingBox();
  const overlay = await matchingPixels(page, dark, 'canvas');
  // The same size on screen, and the same world point at the canvas's centre.
  for (const [a, b] of [
    [overlay.maxX - overlay.minX, split.maxX - split.minX],
    [overlay.maxY - overlay.minY, split.maxY - split.minY],
    [centre(overlay, full.width), centre(split, half.width)],
    [overlay.minY, split.minY],
  ]) {
    assert.ok(
      Math.abs(a - b) <= 2,
      `overlay ${JSON.stringify(overlay)} vs split ${JSON.stringify(split)}`,
    );
  }
  await page.getByTestId('compare-mode-split').click();
  await page.getByTestId('canvas-right').waitFor();
  const back = await matchingPixels(page, dark, 'canvas');
  assertSameBox(back, split, 'back in the split view');
  assert.deepEqual(errors, []);
  await context.close();
});

/** The errors layer's extra edges (#e11d48) and missing edges (#c026d3, dashed). */
const extraRed = [
  [1, 0, 0, 180],
  [0, -1, 0, -70],
  [0, 0, 1, 40],
  [0, 0, -1, -120],
];
const missingMagenta = [
  [1, 0, 0, 150],
  [0, 0, 1, 170],
  [0, -1, 0, -80],
];

test('each half shows its own errors against the truth, whichever side is edited', async () => {
  const { context, page, errors } = await openReadyPage(app.browser, `${app.server.url}#ex=noise`);
  await page.keyboard.press('c');
  await page.getByTestId('compare-alg-1').selectOption('cncur');
  const settled = (s) => / edges? /.test(s) && !/updating|running/.test(s) && /[✓✗]/.test(s);
  assert.match(await waitForCaption(page, 0, settled), /✓ exact/);
  assert.match(await waitForCaption(page, 1, settled), /✗ not exact/);
  const wrong = async (which) => ({
    extra: (await matchingPixels(page, extraRed, which)).count,
    missing: (await matchingPixels(page, missingMagenta, which)).count,
  });
  const check = async (when) => {
    const right = await waitForPixels(page, extraRed, (b) => b.count > 30, 'canvas-right');
    assert.ok(right.count > 30, `${when}: the right half shows CNCUR's extra edges`);
    assert.deepEqual(
      await wrong('canvas'),
      { extra: 0, missing: 0 },
      `${when}: the left half is exact`,
    );
  };
  await check('editing the left side');
  // The right side edited: the editor's result is CNCUR's now, still on the right half.
  await page.getByTestId('compare-side-1').click();
  await waitForCaption(page, 0, settled);
  await waitForCaption(page, 1, settled);
  await check('editing the right side');
  await screenshot(page, 'compare-errors-right-edited');
  assert.deepEqual(errors, []);
  await context.close();
});
