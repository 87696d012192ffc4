// Regressions a new user hit: shortcuts after using a control, undo of an import, a link
// without an algorithm, slider values, the status while a large example loads, menus and
// dialogs, a steady toolbar, a phone-sized toolbar, touch select/delete, empty exports,
// Space on focused controls.
import assert from 'node:assert/strict';
import { test } from 'node:test';
import {
  canvasBox,
  countPixels,
  dropFile,
  messageText,
  openReadyPage,
  parseStats,
  screenshot,
  stats,
  useServerAndBrowser,
  waitForStats,
  waitForPixels,
  waitForSteadyPixels,
} from './harness.mjs';

const app = useServerAndBrowser();
const freshPage = (options) => openReadyPage(app.browser, app.server.url, options);

const pointsShown = async (page) => parseStats(await stats(page)).points;
const activeTestId = (page) =>
  page.evaluate(
    () => document.activeElement?.getAttribute('data-testid') ?? document.activeElement?.tagName,
  );

async function openExample(page, id) {
  await page.getByTestId('examples').click();
  await page.getByTestId(`example-${id}`).click();
}

test('shortcuts work after dragging a slider and clicking the canvas', async () => {
  const { context, page, errors } = await freshPage();
  await page.getByTestId('algorithm').selectOption('cncur');
  await waitForStats(page, (s) => / curves? · /.test(s));
  const slider = page.getByTestId('param-delta');
  const sb = await slider.boundingBox();
  await page.mouse.move(sb.x + sb.width * 0.2, sb.y + sb.height / 2);
  await page.mouse.down();
  await page.mouse.move(sb.x + sb.width * 0.4, sb.y + sb.height / 2, { steps: 4 });
  await page.mouse.up();
  assert.equal(await activeTestId(page), 'param-delta');
  await waitForStats(page, (s) => / curves? · /.test(s));
  const before = await pointsShown(page);
  const box = await canvasBox(page);
  await page.mouse.click(box.x + 60, box.y + 60);
  await waitForStats(page, (s) => parseStats(s).points === before + 1);
  // The click released the slider's focus.
  assert.equal(await activeTestId(page), 'BODY');
  await page.keyboard.press('Control+z');
  await waitForStats(page, (s) => parseStats(s).points === before && / curves? · /.test(s));
  await page.keyboard.press('d');
  assert.equal(await page.getByTestId('layer-delaunay').isChecked(), true);
  await page.keyboard.press('?');
  await page.getByTestId('help-overlay').waitFor({ state: 'visible' });
  await page.keyboard.press('Escape');
  await page.getByTestId('help-overlay').waitFor({ state: 'hidden' });
  // An algorithm chosen with the pointer leaves the focus to the page; one chosen with
  // the keyboard keeps it (letters then pick options).
  const select = page.getByTestId('algorithm');
  await select.dispatchEvent('pointerdown');
  await select.focus();
  await select.selectOption('nn-crust');
  assert.equal(await activeTestId(page), 'BODY');
  await page.keyboard.press('d');
  assert.equal(await page.getByTestId('layer-delaunay').isChecked(), false);
  await select.focus();
  await page.keyboard.press('ArrowUp');
  assert.equal(await activeTestId(page), 'algorithm');
  await page.keyboard.press('d');
  assert.equal(await page.getByTestId('layer-delaunay').isChecked(), false);
  await page.keyboard.press('Escape');
  await select.evaluate((s) => /** @type {HTMLSelectElement} */ (s).blur());
  await page.keyboard.press('d');
  assert.equal(await page.getByTestId('layer-delaunay').isChecked(), true);
  // Even with a slider focused (keyboard users), the shortcuts still apply.
  await page.getByTestId('algorithm').selectOption('cncur');
  await slider.focus();
  await page.keyboard.press('d');
  assert.equal(await page.getByTestId('layer-delaunay').isChecked(), false);
  assert.deepEqual(errors, []);
  await context.close();
});

test('undo after an import restores the example: truth, score, #ex= link and view', async () => {
  const { context, page, errors } = await freshPage();
  await openExample(page, 'blob');
  await waitForStats(page, (s) => s.startsWith('160 points') && / curves? · /.test(s));
  // Each zoom rewrites the link (after a pause): wait for each new view in turn, so that
  // the link read is the one after both.
  let before = await page.evaluate(() => location.hash);
  for (let k = 0; k < 2; ++k) {
    await page.keyboard.press('+');
    await page.waitForFunction(
      (previous) => /^#ex=blob&.*view=/.test(location.hash) && location.hash !== previous,
      before,
    );
    before = await page.evaluate(() => location.hash);
  }
  await screenshot(page, 'undo-import-before');
  await dropFile(page, 'square.xy', '0 0\n1 0\n1 1\n0 1\n');
  await waitForStats(page, (s) => s.startsWith('4 points') && / curves? · /.test(s));
  assert.equal(await page.getByTestId('score').isVisible(), false);
  await page.waitForFunction(() => location.hash.includes('pts='));
  await page.keyboard.press('Control+z');
  await waitForStats(page, (s) => s.startsWith('160 points') && / curves? · /.test(s));
  await page.getByTestId('score-exact').waitFor({ state: 'visible' });
  assert.match(await page.getByTestId('score').textContent(), /✓ exact/);
  await page
    .waitForFunction((hash) => location.hash === hash, before, { timeout: 5_000 })
    .catch(async () => {
      throw new Error(`link ${await page.evaluate(() => location.hash)}, before ${before}`);
    });
  await screenshot(page, 'undo-import-after');
  assert.deepEqual(errors, []);
  await context.close();
});

test("the README's #ex=hundred-thousand link opens with the default algorithm", async () => {
  const { context, page, errors } = await openReadyPage(
    app.browser,
    `${app.server.url}#ex=hundred-thousand`,
  ).catch(async () => {
    throw new Error('the page never showed a reconstruction');
  });
  await waitForStats(page, (s) => s.startsWith('100,000 points') && / curves? · /.test(s), 90_000);
  assert.equal(await page.getByTestId('message').isVisible(), false);
  assert.equal(await page.getByTestId('algorithm').inputValue(), 'auto');
  assert.match(await page.evaluate(() => location.hash), /^#ex=hundred-thousand&alg=auto/);
  assert.deepEqual(errors, []);
  await context.close();
});

test("sliders show the value in use: OTR's relevance reads 1", async () => {
  const { context, page } = await freshPage();
  await page.getByTestId('algorithm').selectOption('otr');
  assert.equal(await page.getByTestId('param-relevance-value').textContent(), '1');
  assert.equal(Number(await page.getByTestId('param-relevance').inputValue()), 1);
  await page.getByTestId('param-relevance').fill('2.5');
  assert.equal(await page.getByTestId('param-relevance-value').textContent(), '2.5');
  await screenshot(page, 'otr-relevance');
  await context.close();
});

// The open-end rings' colour (theme.ts openEnd, light).
const ringColour = [
  [1, 0, 0, 225],
  [0, 1, 0, 80],
  [0, -1, 0, -150],
  [0, 0, -1, -70],
];

test('while the million-point example loads, the old counts and open-end rings are gone', async () => {
  const { context, page } = await freshPage();
  // The default example has an open curve: its ends are ringed.
  await waitForPixels(page, ringColour, (b) => b.count > 20);
  const before = await stats(page);
  await openExample(page, 'large');
  const loading = await waitForStats(page, (s) => s !== before, 30_000);
  assert.match(loading, /^Reconstructing 1,000,000 points…$/);
  assert.equal(await countPixels(page, ringColour), 0);
  await screenshot(page, 'large-loading');
  await context.close();
});

test('the layers menu closes on Esc and on a canvas click, which adds no point', async () => {
  const { context, page } = await freshPage();
  const menu = page.getByTestId('layers-menu');
  const isOpen = () => menu.evaluate((d) => d.open);
  await menu.locator('summary').click();
  assert.equal(await isOpen(), true);
  await page.keyboard.press('Escape');
  assert.equal(await isOpen(), false);
  await menu.locator('summary').click();
  assert.equal(await isOpen(), true);
  await screenshot(page, 'layers-menu-open');
  const before = await pointsShown(page);
  const box = await canvasBox(page);
  await page.mouse.click(box.x + 80, box.y + box.height - 80);
  assert.equal(await isOpen(), false);
  // The next click adds a point as usual, and one undo takes the drawing back to the
  // points it had: the click that closed the menu added none.
  await page.mouse.click(box.x + 80, box.y + box.height - 80);
  await waitForStats(page, (s) => parseStats(s).points > before);
  await page.keyboard.press('Control+z');
  await waitForStats(page, (s) => parseStats(s).points === before && / curves? · /.test(s));
  await context.close();
});

test('the help dialog holds the focus and the page behind takes no keys', async () => {
  const { context, page } = await freshPage();
  await page.keyboard.press('?');
  const help = page.getByTestId('help-overlay');
  await help.waitFor({ state: 'visible' });
  assert.equal(await activeTestId(page), 'help-close');
  await page.keyboard.press('d');
  assert.equal(await page.getByTestId('layer-delaunay').isChecked(), false);
  // Tab never leaves the dialog: everything else is inert.
  for (let k = 0; k < 5; ++k) {
    await page.keyboard.press('Tab');
    const inside = await page.evaluate(
      () =>
        document.activeElement === document.body ||
        document.querySelector('[data-testid="help-overlay"]').contains(document.activeElement),
    );
    assert.ok(inside, `focus left the help after ${k + 1} tabs`);
  }
  await page
    .getByTestId('layer-delaunay')
    .click({ force: true, timeout: 1000 })
    .catch(() => {});
  assert.equal(await page.getByTestId('layer-delaunay').isChecked(), false);
  await screenshot(page, 'help-modal');
  await page.keyboard.press('Escape');
  await help.waitFor({ state: 'hidden' });
  await page.keyboard.press('d');
  assert.equal(await page.getByTestId('layer-delaunay').isChecked(), true);
  await context.close();
});

for (const width of [1200, 1000]) {
  test(`changing algorithm never reflows the toolbar or moves the drawing (${width} px)`, async () => {
    const { context, page } = await freshPage({ viewport: { width, height: 800 } });
    const layout = () =>
      page.evaluate(() => {
        const t = document.querySelector('.toolbar').getBoundingClientRect();
        const c = document.querySelector('[data-testid="canvas"]').getBoundingClientRect();
        const menus = document.querySelector('[data-testid="examples"]').getBoundingClientRect();
        return { toolbar: t.height, canvasTop: c.top, canvasHeight: c.height, menusX: menus.x };
      });
    const first = await layout();
    const ids = await page.$$eval('[data-testid="algorithm"] option', (o) => o.map((x) => x.value));
    for (const id of ids) {
      await page.getByTestId('algorithm').selectOption(id);
      assert.deepEqual(await layout(), first, id);
    }
    await screenshot(page, `toolbar-steady-${width}`);
    await context.close();
  });
}

test('on a phone (390 × 844) every tool is on screen, and touch can select all and delete', async () => {
  const { context, page } = await freshPage({
    viewport: { width: 390, height: 844 },
    hasTouch: true,
    deviceScaleFactor: 2,
  });
  const offscreen = await page.evaluate(() =>
    [
      ...document.querySelectorAll(
        '.toolbar button, .toolbar select, .toolbar summary, .toolbar input',
      ),
    ]
      .filter((e) => e.checkVisibility())
      .filter((e) => {
        const r = e.getBoundingClientRect();
        return r.left < 0 || r.right > innerWidth || r.top < 0 || r.bottom > innerHeight;
      })
      .map((e) => e.getAttribute('data-testid') ?? e.textContent),
  );
  assert.deepEqual(offscreen, []);
  for (const id of ['redo', 'select-all', 'delete-selection', 'examples', 'share', 'help']) {
    assert.ok(await page.getByTestId(id).isVisible(), id);
  }
  // The canvas keeps most of the screen.
  const box = await canvasBox(page);
  assert.ok(box.height > 844 / 2, `canvas height ${box.height}`);
  await screenshot(page, 'phone-toolbar');

  const before = await pointsShown(page);
  assert.ok(before > 0);
  assert.equal(await page.getByTestId('delete-selection').isDisabled(), true);
  await page.getByTestId('select-all').tap();
  assert.equal(await page.getByTestId('delete-selection').isDisabled(), false);
  await page.getByTestId('delete-selection').tap();
  await waitForStats(page, (s) => s.startsWith('0 points'));
  await page.getByTestId('undo').tap();
  await waitForStats(page, (s) => parseStats(s).points === before && / curves? · /.test(s));
  await context.close();
});

test('exporting an empty drawing says there is nothing to export', async () => {
  const { context, page } = await freshPage();
  await page.getByTestId('clear').click();
  await waitForStats(page, (s) => s.startsWith('0 points'));
  let downloads = 0;
  page.on('download', () => ++downloads);
  for (const id of ['export-xy', 'export-svg', 'export-json', 'export-png']) {
    await page.locator('[data-testid="export-menu"] summary').click();
    await page.getByTestId(id).click();
    assert.match(await messageText(page), /Nothing to export: the drawing has no points/, id);
  }
  await page.waitForTimeout(300);
  assert.equal(downloads, 0);
  await screenshot(page, 'export-empty');
  await context.close();
});

test('Space activates the focused control; it pans only from the canvas or the page', async () => {
  const { context, page, errors } = await freshPage();
  await page.getByTestId('algorithm').selectOption('cncur');
  const on = page.getByTestId('param-delta-on');
  await on.waitFor();
  // The δ check box, from the keyboard alone.
  await on.focus();
  await page.keyboard.press('Space');
  assert.equal(await on.isChecked(), false);
  assert.equal(await page.getByTestId('param-delta-value').textContent(), 'off');
  await page.keyboard.press('Space');
  assert.equal(await on.isChecked(), true);
  // A menu opens and a button acts.
  await page.locator('[data-testid="layers-menu"] summary').focus();
  await page.keyboard.press('Space');
  assert.equal(await page.getByTestId('layers-menu').getAttribute('open'), '');
  await page.keyboard.press('Escape');
  await page.getByTestId('compare').focus();
  await page.keyboard.press('Space');
  await page.getByTestId('compare-bar').waitFor();
  await page.getByTestId('compare-close').focus();
  await page.keyboard.press('Space');
  await page.getByTestId('compare-bar').waitFor({ state: 'hidden' });
  // A results table row shows its algorithm.
  const fullHeight = (await canvasBox(page)).height;
  await page.getByTestId('results').click();
  const row = page.getByTestId('results-row-crust');
  await page.locator('[data-testid="results-row-crust"][data-state="done"]').waitFor();
  await row.focus();
  await page.keyboard.press('Space');
  await page.waitForFunction(
    () =>
      /** @type {HTMLSelectElement} */ (document.querySelector('[data-testid="algorithm"]'))
        .value === 'crust',
  );
  await page.getByTestId('results-close').click();
  // The canvas has its room back, and the drawing its view, before the pan.
  await page.waitForFunction(
    (height) =>
      Math.abs(
        /** @type {HTMLElement} */ (
          document.querySelector('[data-testid="canvas"]')
        ).getBoundingClientRect().height - height,
      ) < 1,
    fullHeight,
  );

  // With nothing focused, Space and a drag pan the view (the add tool adds no point).
  const dark = [[-1, -1, -1, -200]];
  const points = await pointsShown(page);
  await page.evaluate(() => /** @type {HTMLElement} */ (document.activeElement)?.blur());
  const before = await waitForSteadyPixels(page, dark, (b) => b.count > 100);
  const box = await canvasBox(page);
  const [x, y] = [box.x + box.width / 2, box.y + box.height / 2];
  await page.keyboard.down('Space');
  await page.mouse.move(x, y);
  await page.mouse.down();
  await page.mouse.move(x + 30, y + 20, { steps: 3 });
  await page.mouse.move(x + 60, y + 40, { steps: 3 });
  await page.mouse.up();
  await page.keyboard.up('Space');
  const after = await waitForPixels(page, dark, (b) => Math.abs(b.minX - before.minX - 60) <= 3);
  assert.ok(Math.abs(after.minY - before.minY - 40) <= 3, `${after.minY} vs ${before.minY}`);
  assert.equal(await pointsShown(page), points);
  assert.deepEqual(errors, []);
  await context.close();
});
