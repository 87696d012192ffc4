// The Voronoi layer: off by default; on, the diagram of the points is drawn over the
// drawing (beside the Delaunay layer, which stays as it is), across the whole canvas as
// its rays run off the screen; off again, it is gone. A link names it.
import assert from 'node:assert/strict';
import { test } from 'node:test';
import {
  matchingPixels,
  openReadyPage,
  screenshot,
  useServerAndBrowser,
  waitForPixels,
} from './harness.mjs';

const app = useServerAndBrowser();

/** The Voronoi layer's teal on the overlay (its other marks are amber or red). */
const teal = [
  [-1, 1, 0, 80],
  [-1, 0, 1, 80],
];

test('the Voronoi layer draws the diagram of the points, and a link shows it', async () => {
  const { context, page, errors } = await openReadyPage(app.browser, `${app.server.url}#ex=blob`);
  assert.equal((await matchingPixels(page, teal, 'overlay')).count, 0, 'off by default');
  await page.locator('[data-testid="layers-menu"] summary').click();
  await page.getByTestId('layer-voronoi').check();
  await page.keyboard.press('Escape');
  const shown = await waitForPixels(page, teal, (b) => b.count > 500, 'overlay');
  // Its rays reach the canvas's edges, beyond the drawing.
  const box = await page.getByTestId('overlay').boundingBox();
  assert.ok(shown.minX <= 2 || shown.maxX >= box.width - 3, JSON.stringify(shown));
  assert.ok(shown.minY <= 2 || shown.maxY >= box.height - 3, JSON.stringify(shown));
  assert.equal(await page.getByTestId('layer-delaunay').isChecked(), false);
  await screenshot(page, 'voronoi-layer');
  await page.waitForFunction(() => /&layers=[a-z,]*voronoi/.test(location.hash), null, {
    timeout: 20_000,
  });
  const link = page.url();

  // The key turns it off.
  await page.keyboard.press('y');
  await waitForPixels(page, teal, (b) => b.count === 0, 'overlay');

  const receiver = await openReadyPage(app.browser, link);
  await waitForPixels(receiver.page, teal, (b) => b.count > 500, 'overlay');
  await receiver.page.locator('[data-testid="layers-menu"] summary').click();
  assert.equal(await receiver.page.getByTestId('layer-voronoi').isChecked(), true);
  assert.deepEqual(receiver.errors, []);
  await receiver.context.close();
  assert.deepEqual(errors, []);
  await context.close();
});
