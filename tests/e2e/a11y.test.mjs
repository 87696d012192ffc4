// Accessibility: axe-core checks the app's main views (the drawing, compare mode, the
// gallery, the results table and an embed) in light and dark, on a desktop and a phone,
// with no serious or critical violation; each view is saved as a screenshot on the way.
// Then what keyboard and screen-reader users rely on: the drawing area takes the focus
// and has a text alternative, points are added, moved and erased from the keyboard (each
// change one undo step, and autosaved), points can be typed in, the grid layer shows, and
// the toolbar folds on a phone and stays folded.
import assert from 'node:assert/strict';
import { mkdirSync } from 'node:fs';
import { test } from 'node:test';
import AxeBuilder from '@axe-core/playwright';
import {
  clearDrawing,
  matchingPixels,
  openPage,
  openReadyPage,
  resultsDir,
  stats,
  useServerAndBrowser,
  waitForPixels,
  waitForSavedCounts,
  waitForStats,
} from './harness.mjs';

const app = useServerAndBrowser();

const screenshots = `${resultsDir}/screenshots`;
mkdirSync(screenshots, { recursive: true });

const sizes = {
  desktop: { width: 1366, height: 800 },
  phone: { width: 390, height: 844 },
};

/** Runs axe over the page as it is; fails on serious and critical violations, naming each
 * with the elements it found. Saves a screenshot named after the view. */
async function check(page, view) {
  await page.screenshot({ path: `${screenshots}/${view}.png` });
  const { violations } = await new AxeBuilder({ page }).analyze();
  const bad = violations.filter((v) => v.impact === 'serious' || v.impact === 'critical');
  assert.deepEqual(
    bad.map(
      (v) => `${v.id} (${v.impact}): ${v.help} at ${v.nodes.map((n) => n.target).join(', ')}`,
    ),
    [],
    `${view}: axe violations`,
  );
}

for (const [size, viewport] of Object.entries(sizes)) {
  for (const colorScheme of ['light', 'dark']) {
    const name = `${size}-${colorScheme}`;
    test(`axe finds no serious violation in the main views (${name})`, async () => {
      const { context, page, errors } = await openReadyPage(app.browser, app.server.url, {
        viewport,
        colorScheme,
      });
      await check(page, `main-${name}`);

      await page.getByTestId('compare').click();
      await page.getByTestId('compare-bar').waitFor();
      for (const side of [0, 1]) {
        await page
          .getByTestId(`compare-side-${side}`)
          .filter({ hasText: / edges? /, hasNotText: /updating/ })
          .waitFor();
      }
      await check(page, `compare-${name}`);
      await page.getByTestId('compare').click();
      await page.getByTestId('compare-bar').waitFor({ state: 'hidden' });

      await page.getByTestId('examples').click();
      await page.getByTestId('gallery').waitFor();
      await check(page, `gallery-${name}`);
      await page.keyboard.press('Escape');
      await page.getByTestId('gallery').waitFor({ state: 'hidden' });

      await page.getByTestId('results').click();
      await page.getByTestId('results-row-auto').filter({ hasText: /ms/ }).waitFor();
      await check(page, `results-table-${name}`);

      const embed = await openPage(app.browser, `${app.server.url}?embed=1#ex=spiral`, {
        viewport,
        colorScheme,
      });
      await waitForStats(embed.page, (s) => / curves? · /.test(s));
      await check(embed.page, `embed-${name}`);
      assert.deepEqual(embed.errors, []);
      await embed.context.close();

      assert.deepEqual(errors, []);
      await context.close();
    });
  }
}

/** The drawing's dark point dots (light theme). */
const dark = [
  [-1, 0, 0, -90],
  [0, -1, 0, -90],
  [0, 0, -1, -90],
];
const darkDots = (page) => matchingPixels(page, dark);

async function announced(page, pattern) {
  await page.getByTestId('canvas-announcer').filter({ hasText: pattern }).waitFor();
}

test('the drawing takes the focus from the keyboard, and points are added, moved and erased with keys', async () => {
  const { context, page, errors } = await openReadyPage(app.browser, `${app.server.url}#ex=blob`);
  await clearDrawing(page);
  // The drawing area follows the toolbar in the tab order, named and described.
  const canvas = page.getByTestId('canvas');
  assert.equal(await canvas.getAttribute('role'), 'application');
  assert.equal(await canvas.getAttribute('aria-label'), 'Drawing');
  await page.getByTestId('help').focus();
  await page.keyboard.press('Tab');
  assert.equal(
    await page.evaluate(() => document.activeElement?.getAttribute('data-testid')),
    'canvas',
  );
  await announced(page, /^Cursor at .*Enter adds a point/);

  // Add: Enter adds a point at the cursor, which the arrows move (Shift: bigger steps).
  await page.keyboard.press('Enter');
  await waitForStats(page, (s) => s.startsWith('1 point '));
  for (let k = 0; k < 3; ++k) {
    await page.keyboard.press('Shift+ArrowRight');
    await page.keyboard.press('Enter');
  }
  await waitForStats(page, (s) => s.startsWith('4 points'));
  await announced(page, /^Point added at .*; 4 points$/);
  const added = await darkDots(page);
  // Three steps of 50 CSS pixels between the first point and the last.
  assert.ok(Math.abs(added.maxX - added.minX - 150) <= 8, `dots span ${added.maxX - added.minX}`);
  // Each point is one undo step, and autosaved.
  await waitForSavedCounts(page, [4]);
  await page.keyboard.press('Control+z');
  await waitForStats(page, (s) => s.startsWith('3 points'));
  await page.keyboard.press('Control+Shift+z');
  await waitForStats(page, (s) => s.startsWith('4 points'));

  // Move: Enter picks up the point under the cursor, the arrows nudge it, Enter puts it
  // down; a held arrow key moves it in one undo step.
  await page.keyboard.press('m');
  await page.keyboard.press('Enter');
  await announced(page, /^Holding the point/);
  const before = await darkDots(page);
  await page.keyboard.press('Shift+ArrowDown');
  for (let k = 0; k < 4; ++k) await page.keyboard.down('ArrowDown');
  await page.keyboard.up('ArrowDown');
  await page.keyboard.press('Enter');
  await announced(page, /^Point put down/);
  const moved = await waitForPixels(page, dark, (b) => b.maxY > before.maxY + 80);
  assert.ok(Math.abs(moved.maxY - before.maxY - 90) <= 4, `moved ${moved.maxY - before.maxY}`);
  assert.match(await stats(page), /^4 points/);
  // Two undo steps: the held key's repeats, then the Shift step.
  await page.keyboard.press('Control+z');
  await waitForPixels(page, dark, (b) => Math.abs(b.maxY - before.maxY - 50) <= 4);
  await page.keyboard.press('Control+z');
  await waitForPixels(page, dark, (b) => Math.abs(b.maxY - before.maxY) <= 2);
  await page.keyboard.press('Control+Shift+z');
  await page.keyboard.press('Control+Shift+z');

  // Erase: Enter deletes the point under the cursor.
  await page.keyboard.press('e');
  await page.keyboard.press('Enter');
  await waitForStats(page, (s) => s.startsWith('3 points'));
  await announced(page, /^Point deleted; 3 points$/);
  await waitForSavedCounts(page, [3]);

  // The canvas's description says what the keys do.
  assert.equal(await canvas.getAttribute('aria-describedby'), 'drawing-description canvas-keys');
  assert.match(
    (await page.locator('#canvas-keys').textContent()) ?? '',
    /Enter does what a click does with the current tool/,
  );
  assert.deepEqual(errors, []);
  await context.close();
});

test('the drawing has a text alternative: the curves of the result with their counts', async () => {
  const { context, page, errors } = await openReadyPage(app.browser, app.server.url);
  const description = page.getByTestId('drawing-description');
  await description.filter({ hasText: /Curve 2/ }).waitFor({ state: 'attached' });
  // The default example: a closed star and an open wave, in the status bar's words.
  assert.equal(
    await description.textContent(),
    'Auto: 210 points, 2 curves (1 closed, 1 open), 2 pieces, 1 loop. Curve 1: open, 70 points. Curve 2: closed, 140 points.',
  );
  const ids = (await page.getByTestId('canvas').getAttribute('aria-describedby')) ?? '';
  assert.ok(ids.split(' ').includes(await description.getAttribute('id')));
  // It follows the algorithm.
  await page.getByTestId('algorithm').selectOption('crust');
  await description.filter({ hasText: /^Crust: / }).waitFor({ state: 'attached' });
  assert.deepEqual(errors, []);
  await context.close();
});

test('points typed as x y lines are added in one undo step; a bad line is named and adds nothing', async () => {
  const { context, page, errors } = await openReadyPage(app.browser, `${app.server.url}#ex=blob`);
  await clearDrawing(page);
  await page.getByTestId('type-points').click();
  const dialog = page.getByTestId('typed-points-dialog');
  await dialog.waitFor();
  const text = page.getByTestId('typed-points-text');
  assert.equal(
    await page.evaluate(() => document.activeElement?.getAttribute('data-testid')),
    'typed-points-text',
  );
  await text.fill('0 0\n1 0\n1 one\n');
  await page.getByTestId('typed-points-add').click();
  assert.match(
    (await page.getByTestId('typed-points-error').textContent()) ?? '',
    /^typed points:3: /,
  );
  assert.equal(await text.getAttribute('aria-invalid'), 'true');
  assert.ok(await dialog.isVisible());
  assert.match(await stats(page), /^0 points/);
  await page.screenshot({ path: `${screenshots}/typed-points-error.png` });

  await text.fill('0 0\n1 0\n1 1\n0 1\n');
  await text.press('Control+Enter');
  await dialog.waitFor({ state: 'hidden' });
  await waitForStats(page, (s) => s.startsWith('4 points'));
  await waitForSavedCounts(page, [4]);
  await page.keyboard.press('Control+z');
  await waitForStats(page, (s) => s.startsWith('0 points'));
  assert.deepEqual(errors, []);
  await context.close();
});

/** Overlay pixels in the axes' grey (light theme). */
const axisGrey = [
  [1, 0, 0, 90],
  [0, 0, -1, -150],
  [-1, 0, 1, 15],
];

test('the grid layer draws a grid with its axes in drawing coordinates', async () => {
  const { context, page, errors } = await openReadyPage(app.browser, app.server.url);
  assert.equal((await matchingPixels(page, axisGrey, 'overlay')).count, 0);
  await page.keyboard.press('l');
  assert.ok(await page.getByTestId('layer-grid').isChecked());
  // The default example is centred near the origin: both axes cross the view.
  const axes = await waitForPixels(page, axisGrey, (b) => b.count > 500, 'overlay');
  const box = await page.getByTestId('canvas').boundingBox();
  assert.ok(axes.maxX - axes.minX > box.width * 0.9, 'the x axis spans the view');
  assert.ok(axes.maxY - axes.minY > box.height * 0.9, 'the y axis spans the view');
  await page.screenshot({ path: `${screenshots}/grid-desktop-light.png` });
  await page.keyboard.press('l');
  await waitForPixels(page, axisGrey, (b) => b.count === 0, 'overlay');
  assert.deepEqual(errors, []);
  await context.close();
});

test('on a phone the toolbar folds down to the tools, and stays folded after a reload', async () => {
  const { context, page, errors } = await openReadyPage(app.browser, app.server.url, {
    viewport: sizes.phone,
  });
  const toolbar = page.locator('header.toolbar');
  const toggle = page.getByTestId('toolbar-toggle');
  const unfolded = (await toolbar.boundingBox()).height;
  assert.ok(unfolded > 0.25 * sizes.phone.height, `unfolded ${unfolded} px`);
  assert.equal(await toggle.getAttribute('aria-expanded'), 'true');
  await toggle.click();
  const folded = (await toolbar.boundingBox()).height;
  assert.ok(folded < 0.13 * sizes.phone.height, `folded ${folded} px`);
  assert.equal(await toggle.getAttribute('aria-expanded'), 'false');
  for (const id of ['tool-add', 'tool-move', 'undo', 'redo'])
    assert.ok(await page.getByTestId(id).isVisible(), `${id} stays`);
  for (const id of ['algorithm', 'examples', 'share', 'clear'])
    assert.ok(!(await page.getByTestId(id).isVisible()), `${id} is folded away`);
  await page.screenshot({ path: `${screenshots}/main-phone-folded.png` });

  await page.reload();
  await page.waitForSelector('body[data-ready="true"]');
  assert.equal(await toggle.getAttribute('aria-expanded'), 'false');
  assert.ok(!(await page.getByTestId('algorithm').isVisible()));
  await toggle.click();
  assert.ok(await page.getByTestId('algorithm').isVisible());
  assert.deepEqual(errors, []);
  await context.close();

  // A desktop shows every control, with no button to fold them.
  const desktop = await openPage(app.browser, app.server.url, { viewport: sizes.desktop });
  assert.ok(!(await desktop.page.getByTestId('toolbar-toggle').isVisible()));
  await desktop.context.close();
});
