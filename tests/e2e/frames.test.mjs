// Partial frames: while a stroke or a drag edits a large drawing through the live session,
// the 2D canvas repaints only around the edit. What it shows must be what a full redraw
// of the same state paints.
import assert from 'node:assert/strict';
import { test } from 'node:test';
import {
  canvasBox,
  openReadyPage,
  screenshot,
  stats,
  useServerAndBrowser,
  waitForStats,
} from './harness.mjs';

const app = useServerAndBrowser();

/** The drawing canvas's RGBA pixels. */
async function canvasPixels(page) {
  const base64 = await page.evaluate(() => {
    const canvas = /** @type {HTMLCanvasElement} */ (
      document.querySelector('[data-testid="canvas"]')
    );
    const copy = document.createElement('canvas');
    copy.width = canvas.width;
    copy.height = canvas.height;
    const ctx = copy.getContext('2d');
    ctx.drawImage(canvas, 0, 0);
    const data = ctx.getImageData(0, 0, copy.width, copy.height).data;
    let text = '';
    for (let i = 0; i < data.length; i += 0x8000)
      text += String.fromCharCode(...data.subarray(i, i + 0x8000));
    return btoa(text);
  });
  return Buffer.from(base64, 'base64');
}

/** Pixels whose colour differs by more than `tolerance` in some channel. */
function differingPixels(a, b, tolerance = 40) {
  assert.equal(a.length, b.length);
  let count = 0;
  for (let i = 0; i < a.length; i += 4) {
    if (
      Math.abs(a[i] - b[i]) > tolerance ||
      Math.abs(a[i + 1] - b[i + 1]) > tolerance ||
      Math.abs(a[i + 2] - b[i + 2]) > tolerance
    )
      ++count;
  }
  return count;
}

/** Waits until the live session's counts in the status bar hold still. */
async function settledWhileEditing(page) {
  let last = '';
  for (let still = 0; still < 8;) {
    await page.waitForTimeout(100);
    const text = await stats(page);
    still = text === last && text.startsWith('Editing') ? still + 1 : 0;
    last = text;
  }
  return last;
}

/** Toggles the points layer off and on, each in its own frame: both are full redraws. */
async function redrawInFull(page) {
  for (let k = 0; k < 2; ++k) {
    await page.evaluate(
      () =>
        new Promise((resolve) => {
          /** @type {HTMLInputElement} */ (
            document.querySelector('[data-testid="layer-points"]')
          ).click();
          requestAnimationFrame(() => requestAnimationFrame(resolve));
        }),
    );
  }
}

/** Opens the 100,000-point example with CNCUR (local: edits go through the live session)
 * and waits until its curves are shown. */
async function openHundredThousand(page) {
  await page.getByTestId('examples').click();
  await page.getByTestId('example-hundred-thousand').click();
  await waitForStats(page, (s) => s.startsWith('100,000 points'), 120_000);
  await page.keyboard.press('Escape');
  await page.getByTestId('algorithm').selectOption('cncur');
  await page.getByTestId('busy').waitFor({ state: 'hidden', timeout: 120_000 });
  await waitForStats(page, (s) => /^100,000 points · .* curves? · /.test(s), 120_000);
}

/** The canvas as shown (saved as a screenshot), then after a full redraw of the same state. */
async function shownAndRedrawn(page, name) {
  const shown = await canvasPixels(page);
  await screenshot(page, name);
  await redrawInFull(page);
  return { shown, full: await canvasPixels(page) };
}

test('a stroke and a drag on 100,000 live points show what a full redraw paints', async () => {
  const { context, page, errors } = await openReadyPage(app.browser, app.server.url);
  await openHundredThousand(page);
  const box = await canvasBox(page);
  const cx = box.x + box.width / 2;
  const cy = box.y + box.height / 2;

  // A stroke across several of the example's curves, the button still held at its end.
  await page.getByTestId('tool-stroke').click();
  await page.mouse.move(cx - 250, cy - 120);
  await page.mouse.down();
  for (let k = 1; k <= 40; ++k) {
    await page.mouse.move(cx - 250 + 12 * k, cy - 120 + 6 * k);
    await page.waitForTimeout(16);
  }
  await settledWhileEditing(page);
  // The stroke's frames were partial ones (the comparison below is of those).
  const partial = await page
    .getByTestId('canvas')
    .evaluate((c) => Number(c.dataset.partialFrames ?? 0));
  assert.ok(partial > 0, 'no partial frame was drawn during the stroke');
  const { shown: afterStroke, full: strokeFull } = await shownAndRedrawn(
    page,
    'partial-frames-stroke',
  );
  const strokeDiff = differingPixels(afterStroke, strokeFull);
  await page.mouse.up();
  assert.ok(
    strokeDiff <= 20,
    `${strokeDiff} pixels differ between the partial frames and a full redraw after a stroke`,
  );

  // A drag of the stroke's first point around a loop, the button still held.
  await page.getByTestId('busy').waitFor({ state: 'hidden', timeout: 120_000 });
  await page.getByTestId('tool-move').click();
  await page.mouse.move(cx - 250, cy - 120);
  await page.mouse.down();
  for (let k = 1; k <= 40; ++k) {
    const t = (2 * Math.PI * k) / 40;
    await page.mouse.move(cx - 250 + 50 * Math.sin(t), cy - 120 + 50 * (1 - Math.cos(t)) + k);
    await page.waitForTimeout(16);
  }
  await settledWhileEditing(page);
  const { shown: afterDrag, full: dragFull } = await shownAndRedrawn(page, 'partial-frames-drag');
  const dragDiff = differingPixels(afterDrag, dragFull);
  await page.mouse.up();
  assert.ok(
    dragDiff <= 20,
    `${dragDiff} pixels differ between the partial frames and a full redraw after a drag`,
  );
  // Something was drawn where the stroke went: the comparison is not of two empty canvases.
  assert.ok(differingPixels(afterStroke, afterDrag) > 0, 'the drag changed nothing');
  assert.deepEqual(errors, []);
  await context.close();
});

/** Frames the 2D renderer drew from its cached frame so far. */
const cachedFrames = (page) =>
  page.getByTestId('canvas').evaluate((c) => Number(c.dataset.cachedFrames ?? 0));

/** Runs a gesture that moves the view, lets the view rest, and checks that the gesture
 * drew frames from the cached frame and that the frame shown at rest is a full redraw's
 * (the pixels of both, named `name`, are returned). */
async function movedThenRested(page, name, gesture) {
  const before = await cachedFrames(page);
  const release = await gesture();
  const during = await cachedFrames(page);
  await release?.();
  await afterRest(page);
  const { shown, full } = await shownAndRedrawn(page, `cached-frames-${name}`);
  assert.ok(during > before, `no frame of the ${name} was drawn from the cached frame`);
  const diff = differingPixels(shown, full, 0);
  assert.equal(diff, 0, `${diff} pixels differ from a full redraw after the ${name} rested`);
  return { shown, full };
}

/** Waits a while with no input, then two animation frames: the view has rested. */
async function afterRest(page) {
  await page.waitForTimeout(400);
  await page.evaluate(
    () => new Promise((resolve) => requestAnimationFrame(() => requestAnimationFrame(resolve))),
  );
}

test('a pan and a wheel zoom of 100,000 points move the last frame, then redraw it in full', async () => {
  const { context, page, errors } = await openReadyPage(
    app.browser,
    `${app.server.url}?renderer=2d`,
  );
  await openHundredThousand(page);
  await afterRest(page);
  // Cached frames are drawn only while a full frame takes 8 ms or more, which a fast idle
  // machine may not need at 1e5 points: slow the page's CPU fourfold, so that the gesture
  // meets that condition on any machine (a busier one only makes full frames slower).
  const cdp = await context.newCDPSession(page);
  await cdp.send('Emulation.setCPUThrottlingRate', { rate: 4 });
  const box = await canvasBox(page);
  const cx = box.x + box.width / 2;
  const cy = box.y + box.height / 2;
  const before = await canvasPixels(page);

  // A zoom in and a little out with the wheel, about the pointer: more of the drawing
  // than the canvas holds.
  const zoom = await movedThenRested(page, 'zoom', async () => {
    await page.mouse.move(cx - 100, cy + 50);
    for (let k = 0; k < 16; ++k) {
      await page.mouse.wheel(0, k < 12 ? -60 : 40);
      await page.waitForTimeout(16);
    }
  });
  assert.ok(differingPixels(before, zoom.shown) > 0, 'the zoom changed nothing');

  // Then a pan with the pan tool, 200 px right and 80 px down in 20 steps: it brings
  // into view what the zoom left outside.
  await page.getByTestId('tool-pan').click();
  const pan = await movedThenRested(page, 'pan', async () => {
    await page.mouse.move(cx, cy);
    await page.mouse.down();
    for (let k = 1; k <= 20; ++k) {
      await page.mouse.move(cx + 10 * k, cy + 4 * k);
      await page.waitForTimeout(16);
    }
    // The button goes up after the count is read: the pan's frames are the moving ones.
    return () => page.mouse.up();
  });
  assert.ok(differingPixels(zoom.full, pan.shown) > 0, 'the pan moved nothing');
  assert.deepEqual(errors, []);
  await context.close();
});

test('a small drawing is redrawn in full on every frame of a pan', async () => {
  const { context, page, errors } = await openReadyPage(
    app.browser,
    `${app.server.url}?renderer=2d`,
  );
  const box = await canvasBox(page);
  await page.getByTestId('tool-pan').click();
  await page.mouse.move(box.x + 300, box.y + 300);
  await page.mouse.down();
  for (let k = 1; k <= 10; ++k) {
    await page.mouse.move(box.x + 300 + 10 * k, box.y + 300);
    await page.waitForTimeout(16);
  }
  await page.mouse.up();
  assert.equal(await cachedFrames(page), 0);
  assert.deepEqual(errors, []);
  await context.close();
});
