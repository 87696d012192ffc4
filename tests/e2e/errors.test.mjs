// In the app: seeing the error against a truth (the errors layer in both renderers and
// the counts in the score panel), "About this algorithm", and the gallery's thumbnails,
// scores and always-visible Close.
import assert from 'node:assert/strict';
import { test } from 'node:test';
import {
  countPixels,
  openExample,
  openReadyPage,
  screenshot,
  useServerAndBrowser,
  waitForStats,
} from './harness.mjs';

const app = useServerAndBrowser();

// The errors layer's colours (render/theme.ts), as pixel rules for countPixels.
const extraLight = [
  [1, 0, 0, 180],
  [0, -1, 0, -80],
  [0, 0, 1, 40],
  [0, 0, -1, -110],
];
const missingLight = [
  [1, 0, 0, 150],
  [0, -1, 0, -90],
  [0, 0, 1, 170],
];
const extraDark = [
  [1, 0, 0, 220],
  [0, 1, 0, 80],
  [0, -1, 0, -150],
  [0, 0, 1, 100],
  [0, 0, -1, -170],
];

async function scoreText(page, predicate) {
  const started = Date.now();
  let last = '';
  while (Date.now() - started < 20_000) {
    last = (await page.getByTestId('score').textContent()) ?? '';
    if (predicate(last)) return last;
    await page.waitForTimeout(50);
  }
  throw new Error(`score never matched; last: "${last}"`);
}

const countOf = (text, kind) => Number(text.match(new RegExp(`([\\d,]+) ${kind}`))?.[1] ?? NaN);

for (const renderer of ['2d', 'webgl2']) {
  test(`the errors layer colours missing and extra edges (${renderer} renderer)`, async () => {
    const { context, page, errors } = await openReadyPage(
      app.browser,
      `${app.server.url}?renderer=${renderer}`,
    );
    assert.equal(await page.getByTestId('canvas').getAttribute('data-renderer'), renderer);
    await openExample(page, 'spiral');
    await waitForStats(page, (s) => s.startsWith('150 points') && / curves? · /.test(s));
    // SIG-Connect2D closes the open spiral into one polygon through every point: many
    // truth edges missing and many extra ones.
    await page.getByTestId('algorithm').selectOption('sig-connect2d');
    const text = await scoreText(page, (s) => s.includes('✗ not exact'));
    const missing = countOf(text, 'missing');
    const extra = countOf(text, 'extra');
    const correct = countOf(text, 'correct');
    assert.ok(missing > 0 && extra > 0 && correct > 50, text);
    assert.match(text, /precision 0\.\d{3}/);
    assert.match(text, /recall 0\.\d{3}/);
    // The counts add up to the truth's 149 edges.
    assert.equal(correct + missing, 149, text);
    assert.equal(await page.getByTestId('layer-errors').isChecked(), true);
    const red = await countPixels(page, extraLight);
    const magenta = await countPixels(page, missingLight);
    assert.ok(red > 50, `extra-edge pixels: ${red}`);
    assert.ok(magenta > 20, `missing-edge pixels: ${magenta}`);
    await screenshot(page, `errors-layer-${renderer}`);

    // W turns the layer off: the curves are back in their own colours.
    await page.keyboard.press('w');
    assert.equal(await page.getByTestId('layer-errors').isChecked(), false);
    assert.ok((await countPixels(page, missingLight)) < magenta / 10);
    assert.ok((await countPixels(page, extraLight)) < red / 2);
    await page.keyboard.press('w');
    assert.ok((await countPixels(page, extraLight)) > 50);

    // Without a truth the layer is unavailable.
    await page.getByTestId('clear').click();
    await waitForStats(page, (s) => s.startsWith('0 points'));
    assert.equal(await page.getByTestId('layer-errors').isDisabled(), true);
    assert.deepEqual(errors, []);
    await context.close();
  });
}

/** Waits until the gallery's last benchmark case shows its score. */
function lastCaseScored(page) {
  return page.waitForFunction(
    () => {
      const last = [...document.querySelectorAll('.case-score')].at(-1);
      return last && !last.classList.contains('pending');
    },
    null,
    { timeout: 30_000 },
  );
}

test('the errors layer in dark mode, with the counts shown as text', async () => {
  const { context, page } = await openReadyPage(app.browser, app.server.url, {
    colorScheme: 'dark',
  });
  await openExample(page, 'spiral');
  await waitForStats(page, (s) => s.startsWith('150 points') && / curves? · /.test(s));
  await page.getByTestId('algorithm').selectOption('sig-connect2d');
  await scoreText(page, (s) => s.includes('✗ not exact'));
  assert.ok((await countPixels(page, extraDark)) > 50);
  assert.ok(await page.getByTestId('score-missing').isVisible());
  assert.ok(await page.getByTestId('score-precision').isVisible());
  await screenshot(page, 'errors-layer-dark');
  await context.close();
});

test('About this algorithm: from beside the selector, on the algorithm shown, Esc closes it', async () => {
  const { context, page, errors } = await openReadyPage(app.browser, app.server.url);
  await page.getByTestId('algorithm').selectOption('otr');
  await page.getByTestId('about').click();
  const dialog = page.getByRole('dialog', { name: 'About OTR' });
  await dialog.waitFor({ state: 'visible' });
  const text = (await page.getByTestId('about-body').textContent()) ?? '';
  assert.match(text, /Tolerance/);
  assert.match(text, /Relevance/);
  assert.match(text, /optimal transport approach/i);
  // Focus is in the dialog, and the page behind cannot be reached.
  assert.equal(
    await page.evaluate(() => document.activeElement?.getAttribute('data-testid')),
    'about-close',
  );
  assert.equal(
    await page.evaluate(
      () => /** @type {HTMLElement} */ (document.querySelector('.toolbar')).inert,
    ),
    true,
  );
  await screenshot(page, 'about-otr');
  await page.keyboard.press('Escape');
  await dialog.waitFor({ state: 'hidden' });
  // Focus returns to the button that opened it.
  assert.equal(
    await page.evaluate(() => document.activeElement?.getAttribute('data-testid')),
    'about',
  );
  await page.getByTestId('algorithm').selectOption('sig-connect2d');
  await page.getByTestId('about').click();
  assert.match(await page.getByTestId('about-body').textContent(), /no parameters/);
  await page.getByTestId('about-close').click();
  assert.equal(await page.getByTestId('about-body').isVisible(), false);
  assert.deepEqual(errors, []);
  await context.close();
});

test('the gallery: thumbnails painted as they come into view, case scores, Close always visible', async () => {
  const { context, page, errors } = await openReadyPage(app.browser, app.server.url, {
    viewport: { width: 1000, height: 700 },
  });
  const opened = Date.now();
  await page.getByTestId('examples').click();
  await page.getByTestId('gallery').waitFor({ state: 'visible' });
  await page.locator('[data-testid="thumb-blob"][data-painted="true"]').waitFor({
    timeout: 5_000,
  });
  console.log(`first thumbnail painted after ${Date.now() - opened} ms`);
  // Even the million-point example's thumbnail comes quickly once in view (from its
  // preview), and then every example has one.
  await page.getByTestId('thumb-large').scrollIntoViewIfNeeded();
  await page.locator('[data-testid="thumb-large"][data-painted="true"]').waitFor({
    timeout: 5_000,
  });
  const exampleThumbs = await page.locator('.card canvas.thumb[data-painted="true"]').count();
  assert.equal(exampleThumbs, await page.locator('.card').count());
  // The thumbnail shows the shape: dark pixels of the points on a light background.
  const inked = await page.evaluate(() => {
    const c = /** @type {HTMLCanvasElement} */ (
      document.querySelector('[data-testid="thumb-blob"]')
    );
    const d = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
    let n = 0;
    for (let i = 0; i < d.length; i += 4) if (d[i] + d[i + 1] + d[i + 2] < 300) ++n;
    return n;
  });
  assert.ok(inked > 50, `inked pixels: ${inked}`);

  // The benchmark cases arrive, each with a thumbnail and, once scored, its score.
  const firstCase = page.locator('.chip.case').first();
  await firstCase.waitFor({ timeout: 30_000 });
  const cases = await page.locator('.chip.case').count();
  assert.equal(cases, 272);
  await firstCase.scrollIntoViewIfNeeded();
  await page.waitForFunction(
    () => document.querySelectorAll('.case-score.exact, .case-score.inexact').length >= 5,
    null,
    { timeout: 30_000 },
  );
  // Lazily: far fewer than all the cases are painted while most are out of view.
  const painted = await page.locator('.chip.case canvas[data-painted="true"]').count();
  assert.ok(painted > 0 && painted < cases, `painted ${painted} of ${cases}`);
  // Close stays in view when the sheet is scrolled to the bottom.
  await page.locator('.chip.case').last().scrollIntoViewIfNeeded();
  const close = page.getByTestId('gallery-close');
  const box = await close.boundingBox();
  assert.ok(box && box.y >= 0 && box.y + box.height <= 700, JSON.stringify(box));
  await lastCaseScored(page);
  await screenshot(page, 'gallery-scrolled');
  const shownUnderAuto = await page.locator('.case-score').last().textContent();
  await close.click();
  await page.getByTestId('gallery').waitFor({ state: 'hidden' });

  // Under another algorithm the scores are recomputed (the old ones are not shown).
  await page.getByTestId('algorithm').selectOption('alpha');
  await page.getByTestId('examples').click();
  await page.locator('.chip.case').last().scrollIntoViewIfNeeded();
  await lastCaseScored(page);
  console.log(
    `last case: auto ${shownUnderAuto}, alpha ${await page.locator('.case-score').last().textContent()}`,
  );
  await page.locator('.chip.case').first().scrollIntoViewIfNeeded();
  await screenshot(page, 'gallery-top');
  assert.deepEqual(errors, []);
  await context.close();
});
