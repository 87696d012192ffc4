// The default algorithm in the app: auto opens the gallery's noisy circle as one closed
// curve, offers its denoised proxy as a layer, and the score panel shows the topology.
import assert from 'node:assert/strict';
import { test } from 'node:test';
import {
  amberPixels,
  canvasBox,
  openReadyPage,
  parseStats,
  screenshot,
  useServerAndBrowser,
  waitForPixels,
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

test('a stray click beside a drawing is left out, counted, and ringed on its own layer', async () => {
  const { context, page, errors } = await openReadyPage(app.browser, `${app.server.url}#ex=blob`);
  const before = await waitForStats(page, (s) => s.startsWith('160 points'));
  // The rings' grey (#8b93a3): mid-bright, a little bluer than red.
  const grey = [
    [1, 0, 0, 100],
    [-1, 0, 0, -175],
    [-1, 0, 1, 8],
    [1, 0, -1, -45],
  ];
  // Antialiased curves have some pixels of that colour too: the ring adds to them.
  const { count: base } = await waitForPixels(page, grey, () => true);
  const box = await canvasBox(page);
  await page.mouse.click(box.x + 30, box.y + 30);
  const after = await waitForStats(page, (s) => s.startsWith('161 points'));
  assert.equal(parseStats(after).edges, parseStats(before).edges, after);
  assert.match((await page.getByTestId('detail').textContent()) ?? '', /1 outlier left out/);
  await waitForPixels(page, grey, (p) => p.count > base + 25);
  await screenshot(page, 'auto-stray-point-ringed');
  // O hides the layer; the point stays left out, as its dot.
  await page.keyboard.press('o');
  await waitForPixels(page, grey, (p) => p.count < base + 12);
  assert.deepEqual(errors, []);
  await context.close();
});
