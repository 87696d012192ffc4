// The intermediate-graph layer: an algorithm that reports its graph (sig-connect2d's SIG
// initial graph) makes the layer available and it draws; one that does not disables it.
import assert from 'node:assert/strict';
import { test } from 'node:test';
import {
  openReadyPage,
  purplePixels,
  screenshot,
  useServerAndBrowser,
  waitForStats,
} from './harness.mjs';

const app = useServerAndBrowser();

test('sig-connect2d lights up the intermediate-graph layer', async () => {
  const { context, page, errors } = await openReadyPage(app.browser, app.server.url);
  await page.getByTestId('examples').click();
  await page.getByTestId('example-corners').click();
  await waitForStats(page, (s) => s.startsWith('160 points'));
  const box = page.getByTestId('layer-graph');
  assert.equal(await box.isDisabled(), true, 'auto reports no intermediate graph');

  await page.getByTestId('algorithm').selectOption('sig-connect2d');
  await page.locator('[data-testid="layers-menu"] summary').click();
  await page.waitForFunction(
    () =>
      !(
        /** @type {HTMLInputElement} */ (document.querySelector('[data-testid="layer-graph"]'))
          .disabled
      ),
    null,
    { timeout: 20_000 },
  );
  // The graph is drawn under the result curves, which may cover all of it: hide them.
  await page.getByTestId('layer-result').uncheck();
  const without = await purplePixels(page);
  await box.check();
  await page.locator('[data-testid="layers-menu"] summary').click();
  const withGraph = await purplePixels(page);
  assert.ok(withGraph > without + 500, `${without} → ${withGraph} graph-coloured pixels`);
  await screenshot(page, 'graph-layer');

  // The key toggles it off again; back on CNCUR the layer is unavailable.
  await page.keyboard.press('g');
  assert.ok((await purplePixels(page)) < withGraph);
  await page.getByTestId('algorithm').selectOption('cncur');
  await page.waitForFunction(
    () =>
      /** @type {HTMLInputElement} */ (document.querySelector('[data-testid="layer-graph"]'))
        .disabled,
    null,
    { timeout: 20_000 },
  );
  assert.deepEqual(errors, []);
  await context.close();
});
