// Touch input (pinch zoom): two fingers pinching zoom about
// their midpoint, and moving together pan; the drawing is unchanged.
import assert from 'node:assert/strict';
import { test } from 'node:test';
import {
  canvasBox,
  matchingPixels,
  openReadyPage,
  stats,
  useServerAndBrowser,
} from './harness.mjs';

const app = useServerAndBrowser();

/** The bounding box of the drawing's points (the light theme's near-black dots). */
async function curveBox(page) {
  const b = await matchingPixels(page, [[-1, -1, -1, -200]]);
  return {
    width: b.maxX - b.minX,
    height: b.maxY - b.minY,
    cx: (b.minX + b.maxX) / 2,
    cy: (b.minY + b.maxY) / 2,
  };
}

/** Two touch points moving from `from` to `to` ([[x, y], [x, y]] in page pixels). */
async function twoFingers(page, cdp, from, to, steps = 10) {
  const points = (pair) => pair.map(([x, y], id) => ({ x, y, id }));
  await cdp.send('Input.dispatchTouchEvent', { type: 'touchStart', touchPoints: points(from) });
  for (let k = 1; k <= steps; ++k) {
    const t = k / steps;
    const pair = from.map(([x, y], i) => [x + t * (to[i][0] - x), y + t * (to[i][1] - y)]);
    await cdp.send('Input.dispatchTouchEvent', { type: 'touchMove', touchPoints: points(pair) });
  }
  await cdp.send('Input.dispatchTouchEvent', { type: 'touchEnd', touchPoints: [] });
}

test('a pinch zooms about the fingers and a two-finger drag pans', async () => {
  const { context, page, errors } = await openReadyPage(app.browser, app.server.url, {
    hasTouch: true,
  });
  const before = await stats(page);
  const cdp = await context.newCDPSession(page);
  const box = await canvasBox(page);
  const start = await curveBox(page);
  // Fingers from 200 px apart to 100 px apart around the curve's centre: half the size
  // (zooming out keeps the whole curve on the canvas to be measured).
  const [mx, my] = [box.x + start.cx, box.y + start.cy];
  await twoFingers(
    page,
    cdp,
    [
      [mx - 100, my],
      [mx + 100, my],
    ],
    [
      [mx - 50, my],
      [mx + 50, my],
    ],
  );
  const zoomed = await curveBox(page);
  assert.ok(Math.abs(zoomed.width / start.width - 0.5) < 0.06, `${start.width} → ${zoomed.width}`);
  assert.ok(Math.abs(zoomed.cx - start.cx) < 20, `centre ${start.cx} → ${zoomed.cx}`);
  // Both fingers move 80 px down: the curve follows.
  await twoFingers(
    page,
    cdp,
    [
      [mx - 60, my - 100],
      [mx + 60, my - 100],
    ],
    [
      [mx - 60, my - 20],
      [mx + 60, my - 20],
    ],
  );
  const panned = await curveBox(page);
  assert.ok(Math.abs(panned.cy - zoomed.cy - 80) < 12, `centre y ${zoomed.cy} → ${panned.cy}`);
  assert.equal(await stats(page), before, 'touch gestures must not edit the drawing');
  assert.deepEqual(errors, []);
  await context.close();
});
