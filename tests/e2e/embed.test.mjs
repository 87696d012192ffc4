// The embeddable viewer: a shared example embedded with the Share dialog's code in a page
// from another origin (a second server on another port) shows the same stats, pans and
// zooms, and its "Open in Recurve" link opens the full editor on the same drawing. The
// full editor itself refuses to run in a frame.
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { createServer } from 'node:http';
import { after, before, test } from 'node:test';
import {
  openReadyPage,
  screenshot,
  stats,
  useServerAndBrowser,
  waitForPixels,
  waitForStats,
} from './harness.mjs';

const app = useServerAndBrowser();

/** The embedding site: serves whatever page the test sets, from its own origin. */
const host = { html: '', url: '', server: /** @type {import('node:http').Server} */ (null) };
before(async () => {
  host.server = createServer((request, response) => {
    response.writeHead(200, { 'content-type': 'text/html; charset=utf-8' });
    response.end(host.html);
  });
  await new Promise((resolve) => host.server.listen(0, '127.0.0.1', () => resolve(undefined)));
  const address = /** @type {import('node:net').AddressInfo} */ (host.server.address());
  host.url = `http://127.0.0.1:${address.port}/post.html`;
});
after(() => new Promise((resolve) => host.server.close(resolve)));

const page = (body) =>
  `<!doctype html><html lang="en"><head><meta charset="utf-8"><title>A post</title></head>` +
  `<body><h1>A post about curves</h1>${body}</body></html>`;

async function exportedPoints(p) {
  await p.locator('[data-testid="export-menu"] summary').click();
  const downloading = p.waitForEvent('download');
  await p.getByTestId('export-xy').click();
  return readFileSync(await (await downloading).path(), 'utf8');
}

/** The stats without the time they took, which varies between runs. */
const withoutTime = (text) => text.replace(/ · [\d.,]+ (ms|s)$/, '');

/** Polls the embed's stats until they equal `expected` (times aside). */
async function waitForFrameStats(frame, expected, timeout = 30_000) {
  const started = Date.now();
  let last = '';
  while (Date.now() - started < timeout) {
    last =
      (await frame
        .getByTestId('stats')
        .textContent()
        .catch(() => '')) ?? '';
    if (withoutTime(last) === withoutTime(expected)) return last;
    await new Promise((resolve) => setTimeout(resolve, 100));
  }
  throw new Error(`embed stats never became "${expected}"; last: "${last}"`);
}

test('a shared example embedded on another origin shows the same stats and opens in the editor', async () => {
  const a = await openReadyPage(app.browser, app.server.url);
  await a.page.getByTestId('examples').click();
  await a.page.getByTestId('example-spiral').click();
  await waitForStats(a.page, (s) => s.startsWith('150 points'));
  await a.page.waitForTimeout(300);
  const editorStats = await stats(a.page);
  assert.notEqual(withoutTime(editorStats), editorStats, 'the stats end with a time');
  const algorithmName = await a.page
    .locator('[data-testid="algorithm"] option:checked')
    .textContent();
  const points = await exportedPoints(a.page);
  await a.page.getByTestId('share').click();
  const snippet = await a.page.getByTestId('share-embed').inputValue();
  assert.match(
    snippet,
    /^<iframe src="http:\/\/127\.0\.0\.1:\d+\/\?embed=1#ex=spiral&amp;alg=auto/,
  );
  assert.match(snippet, / width="\d+" height="\d+" /);
  assert.match(snippet, / title="Recurve: curves reconstructed from 150 points"/);
  await a.context.close();

  host.html = page(snippet);
  const context = await app.browser.newContext({ viewport: { width: 900, height: 700 } });
  const post = await context.newPage();
  const errors = [];
  post.on('pageerror', (error) => errors.push(String(error)));
  await post.goto(host.url);
  const src = await post.locator('iframe').getAttribute('src');
  assert.notEqual(new URL(src).origin, new URL(host.url).origin);
  const frame = post.frameLocator('iframe');
  await waitForFrameStats(frame, editorStats);
  assert.equal(await frame.getByTestId('embed-algorithm').textContent(), algorithmName);
  assert.equal(await frame.locator('.toolbar').isVisible(), false);
  await screenshot(post, 'embed-on-another-origin');

  // Pan and zoom: the view, and with it the frame's address and the link, follows the
  // wheel and a drag.
  const embedded = post.frames().find((f) => f.url().includes('embed=1'));
  assert.ok(embedded, 'the embed frame');
  const address = () => embedded.evaluate(() => location.href);
  const before = await address();
  const box = await post.locator('iframe').boundingBox();
  await post.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
  await post.mouse.wheel(0, -400);
  await post.mouse.down();
  await post.mouse.move(box.x + box.width / 2 + 60, box.y + box.height / 2 + 20, { steps: 5 });
  await post.mouse.up();
  // The address follows the view once it has rested: wait for it to change.
  let after = before;
  for (const started = Date.now(); after === before && Date.now() - started < 20_000;) {
    await post.waitForTimeout(50);
    after = await address();
  }
  assert.notEqual(after, before);
  assert.match(after, /&view=/);
  assert.equal(
    withoutTime(await frame.getByTestId('stats').textContent()),
    withoutTime(editorStats),
  );

  const opening = context.waitForEvent('page');
  // The bar sets its link from the frame's address when the pointer enters or presses it.
  const open = frame.getByTestId('embed-open');
  await open.hover();
  assert.doesNotMatch((await open.getAttribute('href')) ?? '', /embed=/);
  await open.click();
  const editor = await opening;
  await editor.waitForSelector('body[data-ready="true"]', { timeout: 30_000 });
  assert.equal(new URL(editor.url()).searchParams.get('embed'), null);
  assert.equal(new URL(editor.url()).hash, await embedded.evaluate(() => location.hash));
  await waitForStats(editor, (s) => withoutTime(s) === withoutTime(editorStats));
  assert.ok(await editor.locator('.toolbar').isVisible());
  assert.equal(await exportedPoints(editor), points);
  await screenshot(editor, 'embed-opened-in-editor');
  assert.deepEqual(errors, []);
  await context.close();
});

test('embed=edit keeps the tools in dark mode; the full editor refuses to run in a frame', async () => {
  const link = `${app.server.url}#ex=spiral&alg=cncur`;
  const editUrl = `${app.server.url}?embed=edit#ex=spiral&alg=cncur`;
  host.html = page(
    `<iframe id="edit" src="${editUrl}" width="600" height="400" title="edit"></iframe>` +
      `<iframe id="full" src="${link}" width="600" height="300" title="full"></iframe>`,
  );
  const context = await app.browser.newContext({ colorScheme: 'dark' });
  const post = await context.newPage();
  await post.goto(host.url);
  const edit = post.frameLocator('#edit');
  await edit
    .getByTestId('stats')
    .filter({ hasText: /^150 points/ })
    .waitFor({ timeout: 30_000 });
  assert.ok(await edit.getByTestId('tool-add').isVisible());
  assert.equal(await edit.getByTestId('share').isVisible(), false);
  assert.equal(await edit.getByTestId('embed-algorithm').textContent(), 'CNCUR');
  const background = await edit
    .locator('body')
    .evaluate((b) => getComputedStyle(b).backgroundColor);
  const [r, g, b] = background.match(/\d+/g).map(Number);
  assert.ok(r + g + b < 150, `dark background, got ${background}`);
  const full = post.frameLocator('#full');
  await full.getByTestId('framed').waitFor({ timeout: 30_000 });
  assert.equal(await full.getByTestId('canvas').count(), 0);
  await screenshot(post, 'embed-edit-and-framed-editor');
  await context.close();
});

/** Visible elements in a frame that a person could use to change something. */
const visibleControls = (frame) =>
  frame.evaluate(() =>
    [...document.querySelectorAll('button, select, input, textarea, summary, [role="button"]')]
      .filter((e) => e.getClientRects().length > 0 && getComputedStyle(e).visibility !== 'hidden')
      .map((e) => e.getAttribute('data-testid') ?? e.tagName),
  );

test('a view-only embed of a compare link shows both sides, offers no control, and fits a 320x200 frame', async () => {
  const link = '#ex=spiral&alg=auto&cmp=split&cmp.alg=cncur';
  host.html = page(
    `<iframe src="${app.server.url}?embed=1${link}" width="320" height="200" title="small"` +
      ` style="border: 0"></iframe>`,
  );
  const context = await app.browser.newContext({ viewport: { width: 600, height: 400 } });
  const post = await context.newPage();
  const errors = [];
  post.on('pageerror', (error) => errors.push(String(error)));
  await post.goto(host.url);
  const frame = post.frameLocator('iframe');
  const settled = (name) => (text) => text.includes(name) && /[✓✗]/.test(text);
  for (const [side, name] of [
    [0, 'Auto'],
    [1, 'CNCUR'],
  ]) {
    await frame
      .getByTestId(`compare-side-${side}`)
      .filter({ hasText: new RegExp(`${name}.*[✓✗]`) })
      .waitFor({ timeout: 30_000 });
    assert.ok(settled(name)(await frame.getByTestId(`compare-side-${side}`).textContent()));
  }
  const embedded = post.frames().find((f) => f.url().includes('embed=1'));
  assert.ok(embedded, 'the embed frame');
  // What the link shows: both sides, each with the drawing.
  assert.ok(await frame.getByTestId('canvas-right').isVisible());
  // View only: no compare bar, and nothing else that changes the drawing, the algorithm or
  // the compare setup (the captions are figures, not buttons that pick a side).
  assert.equal(await frame.getByTestId('compare-bar').isVisible(), false);
  assert.deepEqual(await visibleControls(embedded), []);
  await frame.getByTestId('compare-side-1').click();
  assert.doesNotMatch(await embedded.evaluate(() => location.hash), /cmp\.edit/);

  // The canvases take most of the 200 px frame, side by side across its width.
  const left = await frame.getByTestId('canvas').boundingBox();
  const right = await frame.getByTestId('canvas-right').boundingBox();
  const frameBox = await post.locator('iframe').boundingBox();
  assert.ok(left.height >= 0.7 * frameBox.height, `canvas ${left.height} px of ${frameBox.height}`);
  assert.equal(right.height, left.height);
  assert.ok(Math.abs(left.width + right.width - frameBox.width) <= 1);
  // The drawing is fitted on each side: all of it inside the canvas, and filling most of it.
  const dark = [[-1, -1, -1, -200]];
  for (const which of ['canvas', 'canvas-right']) {
    const box = which === 'canvas' ? left : right;
    const ink = await waitForPixels(embedded, dark, (b) => b.count > 100, which);
    const where = `${which}: ${JSON.stringify(ink)} in ${box.width}x${box.height}`;
    assert.ok(ink.minX > 0 && ink.minY > 0, where);
    assert.ok(ink.maxX < box.width - 1 && ink.maxY < box.height - 1, where);
    assert.ok(Math.max(ink.maxX - ink.minX, ink.maxY - ink.minY) >= 0.6 * box.height, where);
  }
  await screenshot(post, 'embed-320x200-compare');
  assert.deepEqual(errors, []);
  await context.close();
});

test('a 320x200 embed of one algorithm gives the canvas most of the frame, the drawing fitted', async () => {
  host.html = page(
    `<iframe src="${app.server.url}?embed=1#ex=spiral&alg=auto" width="320" height="200"` +
      ` title="small" style="border: 0"></iframe>`,
  );
  const context = await app.browser.newContext({ viewport: { width: 600, height: 400 } });
  const post = await context.newPage();
  await post.goto(host.url);
  const frame = post.frameLocator('iframe');
  // Once the score is in, the status bar is as tall as it gets.
  await frame.getByTestId('score-exact').waitFor({ timeout: 30_000 });
  const embedded = post.frames().find((f) => f.url().includes('embed=1'));
  const canvas = await frame.getByTestId('canvas').boundingBox();
  assert.ok(canvas.height >= 0.7 * 200, `canvas ${canvas.height} px of 200`);
  assert.equal(canvas.width, 320);
  const ink = await waitForPixels(embedded, [[-1, -1, -1, -200]], (b) => b.count > 100);
  const where = `${JSON.stringify(ink)} in ${canvas.width}x${canvas.height}`;
  assert.ok(ink.minX > 0 && ink.minY > 0, where);
  assert.ok(ink.maxX < canvas.width - 1 && ink.maxY < canvas.height - 1, where);
  assert.ok(ink.maxY - ink.minY >= 0.6 * canvas.height, where);
  // The score's headline stays in the bar.
  assert.ok(await frame.getByTestId('score-exact').isVisible());
  await screenshot(post, 'embed-320x200');
  await context.close();
});
