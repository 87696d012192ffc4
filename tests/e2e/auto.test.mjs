// The default algorithm in the app: auto opens the gallery's noisy circle as one closed
// curve, offers its denoised proxy as a layer, and the score panel shows the topology.
import assert from 'node:assert/strict';
import { test } from 'node:test';
import {
  amberPixels,
  openReadyPage,
  parseStats,
  screenshot,
  useServerAndBrowser,
  waitForStats,
} from './harness.mjs';

const app = useServerAndBrowser();

test('the noisy circle is one closed curve by default, and its proxy can be shown', async () => {
  const { context, page, errors } = await openReadyPage(app.browser, app.server.url);
  assert.equal(await page.getByTestId('algorithm').inputValue(), 'auto');
  await page.getByTestId('examples').click();
  await page.getByTestId('example-noise').click();
  const text = await waitForStats(page, (s) => s.startsWith('120 points'));
  assert.equal(parseStats(text).curves, 1, text);
  assert.equal(parseStats(text).edges, 120, text);

  const box = page.getByTestId('layer-proxy');
  await page.locator('[data-testid="layers-menu"] summary').click();
  await page.waitForFunction(
    () =>
      !(
        /** @type {HTMLInputElement} */ (document.querySelector('[data-testid="layer-proxy"]'))
          .disabled
      ),
    null,
    { timeout: 20_000 },
  );
  const before = await amberPixels(page);
  await box.check();
  await page.locator('[data-testid="layers-menu"] summary').click();
  const shown = await amberPixels(page);
  assert.ok(shown > before + 300, `${before} → ${shown} proxy-coloured overlay pixels`);
  await screenshot(page, 'auto-noisy-circle-proxy');
  // The key toggles it off again.
  await page.keyboard.press('n');
  assert.ok((await amberPixels(page)) < shown / 4);

  // CNCUR breaks the same circle apart: the reason auto is the default.
  await page.getByTestId('algorithm').selectOption('cncur');
  const cncur = await waitForStats(page, (s) => s.startsWith('120 points') && s !== text);
  assert.ok(parseStats(cncur).curves > 1, cncur);
  assert.deepEqual(errors, []);
  await context.close();
});

test('a link that names no algorithm opens with the default one', async () => {
  const { context, page, errors } = await openReadyPage(app.browser, `${app.server.url}#ex=blob`);
  await waitForStats(page, (s) => s.startsWith('160 points'));
  assert.equal(await page.getByTestId('algorithm').inputValue(), 'auto');
  assert.equal(await page.getByTestId('message').isVisible(), false);
  assert.deepEqual(errors, []);
  await context.close();
});
