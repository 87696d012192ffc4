// The stage bar: off by default; on, it steps through every stage of sig-connect2d on the
// gallery's noisy circle, each with its caption and edge count, the edges drawn on the
// canvas in place of the result and the spheres of influence on the overlay; the last
// stage is the result, the stages follow an edit, and off brings the result back.
import assert from 'node:assert/strict';
import { test } from 'node:test';
import {
  amberPixels,
  canvasBox,
  openReadyPage,
  parseStats,
  purplePixels,
  screenshot,
  stats,
  useServerAndBrowser,
  waitForStats,
} from './harness.mjs';

const app = useServerAndBrowser();

/** What the bar shows: stage id, caption, "k / n", and the edge count. */
async function barState(page) {
  const bar = page.getByTestId('stage-bar');
  const position = (await page.getByTestId('stage-position').textContent()) ?? '';
  const counts = (await page.getByTestId('stage-counts').textContent()) ?? '';
  const [index, count] = position.split(' / ').map(Number);
  return {
    id: await bar.getAttribute('data-stage'),
    caption: (await page.getByTestId('stage-caption').textContent()) ?? '',
    index,
    count,
    edges: Number((counts.match(/([\d,]+) edges?/) ?? ['', 'NaN'])[1].replaceAll(',', '')),
    circles: Number((counts.match(/([\d,]+) circles?/) ?? ['', '0'])[1].replaceAll(',', '')),
  };
}

/**
 * Waits until the bar shows stages and the predicate holds; returns what it shows.
 * @param {import('playwright-core').Page} page
 * @param {(state: Awaited<ReturnType<typeof barState>>) => boolean} [predicate]
 */
async function waitForStages(page, predicate = () => true) {
  const started = Date.now();
  let last = null;
  while (Date.now() - started < 20_000) {
    last = await barState(page);
    if (last.count > 0 && last.id && predicate(last)) return last;
    await page.waitForTimeout(50);
  }
  throw new Error(`the stage bar never showed the stages; last: ${JSON.stringify(last)}`);
}

test('the stage bar steps through every stage of sig-connect2d', async () => {
  const { context, page, errors } = await openReadyPage(app.browser, app.server.url);
  const bar = page.getByTestId('stage-bar');
  assert.equal(await bar.isVisible(), false, 'off by default');
  await page.getByTestId('examples').click();
  await page.getByTestId('example-noise').click();
  await waitForStats(page, (s) => s.startsWith('120 points'));
  await page.getByTestId('algorithm').selectOption('sig-connect2d');
  const resultText = await waitForStats(
    page,
    (s) => s.startsWith('120 points') && parseStats(s).curves === 1,
  );
  const resultEdges = parseStats(resultText).edges;
  const resultPurple = await purplePixels(page);

  await page.keyboard.press('b');
  assert.equal(await bar.isVisible(), true);
  assert.equal(await page.getByTestId('stages').getAttribute('aria-pressed'), 'true');
  const first = await waitForStages(page);
  assert.equal(first.index, 1);
  assert.equal(first.id, 'delaunay');
  assert.match(first.caption, /Delaunay triangulation/);

  const seen = [];
  for (let k = 1; k <= first.count; ++k) {
    const state = await barState(page);
    assert.equal(state.index, k);
    assert.ok(state.caption.length > 20, `caption of ${state.id}: "${state.caption}"`);
    const purple = await purplePixels(page);
    const amber = await amberPixels(page);
    seen.push({ ...state, purple, amber });
    await screenshot(page, `stages-${String(k).padStart(2, '0')}-${state.id}`);
    if (k < first.count) {
      await page.getByTestId('stage-next').click();
      await waitForStages(page, (s) => s.index === k + 1);
    }
  }
  const byId = Object.fromEntries(seen.map((s) => [s.id, s]));
  const ids = seen.map((s) => s.id);
  // The paper's steps in order, then a few snapshots of inflating and sculpting.
  assert.deepEqual(ids.slice(0, 8), [
    'delaunay',
    'spheres',
    'sig',
    'leaves',
    'degrees',
    'connect',
    'close',
    'region',
  ]);
  assert.equal(ids.at(-1), 'sculpt');
  assert.ok(ids.includes('inflate'));
  const snapshots = ids.filter((id) => /^(inflate|sculpt)-\d$/.test(id));
  assert.ok(snapshots.length >= 1 && snapshots.length <= 6, ids.join(' '));

  // Edge counts change as each step says, and the canvas draws them.
  const n = 120;
  assert.ok(byId.delaunay.edges >= 2 * n - 3 && byId.delaunay.edges <= 3 * n - 6);
  assert.equal(byId.spheres.edges, 0);
  assert.equal(byId.spheres.circles, n);
  assert.ok(byId.spheres.amber > 500, `${byId.spheres.amber} circle pixels on the overlay`);
  assert.ok(byId.spheres.purple < 50, `${byId.spheres.purple} purple pixels without edges`);
  assert.ok(byId.sig.edges > 0 && byId.sig.edges < byId.delaunay.edges);
  assert.ok(byId.leaves.edges >= byId.sig.edges);
  assert.ok(byId.degrees.edges <= byId.leaves.edges);
  assert.ok(byId.connect.edges >= byId.degrees.edges);
  assert.ok(byId.close.edges >= byId.connect.edges);
  assert.ok(byId.delaunay.purple > byId.sig.purple, 'fewer edges, fewer pixels');
  assert.ok(byId.sig.purple > 1000);
  assert.equal(byId.sig.amber, 0, 'no circles after the spheres stage');
  // The last stage is the result.
  assert.equal(seen.at(-1).edges, resultEdges);
  assert.match(seen.at(-1).caption, /one polygon through all of them/);
  assert.equal(await page.getByTestId('stage-next').isDisabled(), true);

  // Keys step back and forth; the slider jumps.
  await page.keyboard.press(',');
  await waitForStages(page, (s) => s.index === first.count - 1);
  await page.keyboard.press('.');
  await waitForStages(page, (s) => s.index === first.count);
  await page.getByTestId('stage-slider').fill('2');
  const sig = await waitForStages(page, (s) => s.index === 3);
  assert.equal(sig.id, 'sig');

  // Play moves on by itself, and pauses.
  await page.getByTestId('stage-play').click();
  await waitForStages(page, (s) => s.index === 4);
  await page.getByTestId('stage-play').click();
  assert.equal(await page.getByTestId('stage-play').textContent(), 'Play');

  // An edit while stepping: the stages follow the drawing (one more point, more edges).
  const box = await canvasBox(page);
  await page.getByTestId('stage-slider').fill('0');
  await waitForStages(page, (s) => s.id === 'delaunay');
  const before = (await barState(page)).edges;
  await page.mouse.click(box.x + box.width / 2, box.y + box.height / 2);
  await waitForStats(page, (s) => s.startsWith('121 points'));
  const after = await waitForStages(page, (s) => s.id === 'delaunay' && s.edges !== before);
  assert.ok(after.edges > before, `${before} → ${after.edges} Delaunay edges`);
  await screenshot(page, 'stages-after-edit');

  // Off (the button; B does the same): the bar goes and the result curves are back.
  await page.getByTestId('stages').click();
  assert.equal(await page.getByTestId('stages').getAttribute('aria-pressed'), 'false');
  assert.equal(await bar.isVisible(), false);
  await page.keyboard.press('Control+z');
  await waitForStats(page, (s) => s === resultText || s.startsWith('120 points'));
  assert.ok((await purplePixels(page)) <= resultPurple + 50, 'no stage edges drawn when off');
  assert.equal(await amberPixels(page), 0);
  assert.ok((await stats(page)).startsWith('120 points'));
  assert.deepEqual(errors, []);
  await context.close();
});

test('the help lists the stage bar keys', async () => {
  const { context, page } = await openReadyPage(app.browser, app.server.url);
  await page.keyboard.press('?');
  const help = page.getByTestId('help-overlay');
  await help.waitFor({ state: 'visible' });
  const text = (await help.textContent()) ?? '';
  for (const expected of ['Show or hide the stage bar', 'Previous stage', 'Next stage'])
    assert.ok(text.includes(expected), expected);
  await context.close();
});

test('a link shares the stage on show and the layers on: the receiver opens at that stage', async () => {
  const sender = await openReadyPage(app.browser, app.server.url);
  const { page } = sender;
  await page.getByTestId('examples').click();
  await page.getByTestId('example-noise').click();
  await waitForStats(page, (s) => s.startsWith('120 points'));
  await page.getByTestId('algorithm').selectOption('sig-connect2d');
  await page.locator('[data-testid="layers-menu"] summary').click();
  await page.getByTestId('layer-delaunay').check();
  await page.keyboard.press('Escape');
  await page.getByTestId('stages').click();
  await waitForStages(page);
  await page.getByTestId('stage-next').click();
  await page.getByTestId('stage-next').click();
  const shown = await waitForStages(page, (s) => s.index === 3);
  // The address follows what is on show once it has rested.
  await page.waitForFunction(() => /&stage=3(&|$)/.test(location.hash), null, { timeout: 20_000 });
  const link = page.url();
  assert.match(link, /&layers=[a-z,]*delaunay/);
  await sender.context.close();

  const receiver = await openReadyPage(app.browser, link);
  const opened = await waitForStages(receiver.page, (s) => s.index === 3);
  assert.equal(opened.id, shown.id);
  assert.equal(opened.count, shown.count);
  assert.equal(opened.edges, shown.edges);
  assert.equal(await receiver.page.getByTestId('stages').getAttribute('aria-pressed'), 'true');
  await receiver.page.locator('[data-testid="layers-menu"] summary').click();
  assert.equal(await receiver.page.getByTestId('layer-delaunay').isChecked(), true);
  assert.equal(await receiver.page.getByTestId('layer-points').isChecked(), true);
  await screenshot(receiver.page, 'stages-opened-from-link');
  assert.deepEqual(receiver.errors, []);
  await receiver.context.close();
});
