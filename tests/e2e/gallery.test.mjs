// The gallery a new user found wanting: card text cut at the sheet's edge ran on into the
// status bar beneath, the benchmark labels were cut short so the three noise levels of a
// shape read the same, and the thumbnails were blurry on a 2x screen (drawn at 96 x 64 and
// scaled up). Now the sheet's body scrolls inside a band of the sheet, each label says its
// sampling and noise level in full, and each thumbnail is drawn at its laid-out size times
// devicePixelRatio.
import assert from 'node:assert/strict';
import { test } from 'node:test';
import { openReadyPage, screenshot, useServerAndBrowser } from './harness.mjs';

const app = useServerAndBrowser();

/** @type {[string, { width: number, height: number }, number][]} */
const screens = [
  ['desktop', { width: 1366, height: 800 }, 1],
  ['desktop-2x', { width: 1366, height: 800 }, 2],
  ['phone', { width: 390, height: 844 }, 2],
];

/** The gallery's geometry: the sheet, the part that scrolls, and any card or case whose
 * content overflows its own box. */
function layout(page) {
  return page.evaluate(() => {
    const rect = (e) => e.getBoundingClientRect().toJSON();
    const sheet = document.querySelector('.gallery-sheet');
    const body = document.querySelector('[data-testid="gallery-body"]');
    const overflowing = [...document.querySelectorAll('.card, .chip.case')]
      .filter((e) => e.scrollHeight > e.clientHeight + 1 || e.scrollWidth > e.clientWidth + 1)
      .map((e) => e.getAttribute('data-testid'));
    return { sheet: rect(sheet), body: rect(body), overflowing };
  });
}

/** The painted thumbnails whose backing store is not their laid-out size times the
 * pixel ratio (blurry), and how many were painted; waits a little for those being drawn
 * again after a change of layout. */
async function thumbnailSizes(page) {
  let sizes = await readThumbnailSizes(page);
  for (let k = 0; k < 40 && sizes.blurry.length > 0; ++k) {
    await page.waitForTimeout(50);
    sizes = await readThumbnailSizes(page);
  }
  return sizes;
}

function readThumbnailSizes(page) {
  return page.evaluate(() => {
    const ratio = window.devicePixelRatio;
    const painted = [...document.querySelectorAll('canvas.thumb[data-painted="true"]')].map(
      (c) => /** @type {HTMLCanvasElement} */ (c),
    );
    const blurry = painted
      .map((c) => {
        const r = c.getBoundingClientRect();
        const want = [Math.round(r.width * ratio), Math.round(r.height * ratio)];
        return { id: c.getAttribute('title'), have: [c.width, c.height], want };
      })
      .filter((t) => Math.abs(t.have[0] - t.want[0]) > 1 || Math.abs(t.have[1] - t.want[1]) > 1);
    return { painted: painted.length, blurry };
  });
}

for (const [name, viewport, deviceScaleFactor] of screens) {
  test(`the gallery keeps its text inside, labels each noise level, and draws sharp thumbnails (${name})`, async () => {
    const { context, page, errors } = await openReadyPage(app.browser, app.server.url, {
      viewport,
      deviceScaleFactor,
      hasTouch: name === 'phone',
    });
    await page.getByTestId('examples').click();
    await page.getByTestId('gallery').waitFor({ state: 'visible' });
    await page.locator('[data-testid="thumb-blob"][data-painted="true"]').waitFor();

    // The part that scrolls ends a band above the sheet's border, inside the window: what
    // it cuts off is cut inside the sheet, never at its edge over the status bar.
    const top = await layout(page);
    assert.ok(top.sheet.bottom <= viewport.height, JSON.stringify(top.sheet));
    assert.ok(top.body.bottom <= top.sheet.bottom - 8, JSON.stringify(top));
    assert.ok(top.body.top >= top.sheet.top, JSON.stringify(top));
    assert.deepEqual(top.overflowing, []);
    await screenshot(page, `gallery-examples-${name}`);

    // Example thumbnails fill their cards at the screen's resolution.
    await page.getByTestId('thumb-large').scrollIntoViewIfNeeded();
    await page.locator('[data-testid="thumb-large"][data-painted="true"]').waitFor();
    const cards = await thumbnailSizes(page);
    assert.ok(cards.painted >= 3, `painted ${cards.painted}`);
    assert.deepEqual(cards.blurry, []);
    const blob = await page
      .getByTestId('thumb-blob')
      .evaluate((c) => ({ width: c.width, css: c.getBoundingClientRect().width }));
    assert.ok(blob.width > 96, `the blob's thumbnail is ${blob.width} pixels wide`);

    // The noise cases: for each shape and sampling, three labels that differ and show in
    // full (no ellipsis, nothing cut).
    const first = page.locator('[data-testid="bench-noise-low-circle-dense"]');
    await first.waitFor({ timeout: 30_000 });
    await first.scrollIntoViewIfNeeded();
    await page
      .locator('[data-testid="bench-noise-high-circle-sparse"] canvas[data-painted="true"]')
      .waitFor();
    const labels = await page.evaluate(() =>
      [...document.querySelectorAll('[data-testid^="bench-noise-"]')].map((b) => {
        const parts = [...b.querySelectorAll('.case-name, .case-detail')];
        return {
          id: b.getAttribute('data-testid').slice('bench-'.length),
          text: parts.map((p) => p.textContent).join(' · '),
          cut: parts.some((p) => p.scrollWidth > p.clientWidth + 1),
        };
      }),
    );
    assert.equal(labels.length, 48);
    assert.deepEqual(
      labels.filter((l) => l.cut).map((l) => l.id),
      [],
    );
    const byCase = Object.fromEntries(labels.map((l) => [l.id, l.text]));
    assert.equal(byCase['noise-low-circle-dense'], 'circle · dense · σ 0.3 %');
    assert.equal(byCase['noise-mid-circle-dense'], 'circle · dense · σ 1 %');
    assert.equal(byCase['noise-high-circle-sparse'], 'circle · sparse · σ 3 %');
    assert.equal(new Set(labels.map((l) => l.text)).size, labels.length);
    const cases = await thumbnailSizes(page);
    assert.deepEqual(cases.blurry, []);
    const bench = await layout(page);
    assert.deepEqual(bench.overflowing, []);
    assert.ok(bench.body.bottom <= bench.sheet.bottom - 8, JSON.stringify(bench));
    await screenshot(page, `gallery-noise-cases-${name}`);
    assert.deepEqual(errors, []);
    await context.close();
  });
}
