// Sharing links: a link opened in a fresh browser shows the same points,
// algorithm and curves; a big drawing fits; too big offers a file; a bad link is refused.
import assert from 'node:assert/strict';
import { test } from 'node:test';
import {
  clearDrawing,
  clickCircle,
  drawingFile,
  dropFile,
  messageText,
  openPage,
  openReadyPage,
  parseStats,
  screenshot,
  useServerAndBrowser,
  stats,
  waitForScore,
  waitForStats,
} from './harness.mjs';

const app = useServerAndBrowser();

const freshPage = (url = app.server.url) => openReadyPage(app.browser, url);

async function shareLink(page) {
  await page.getByTestId('share').click();
  const field = page.getByTestId('share-link');
  await field.waitFor({ state: 'visible' });
  // The link is encoded (compressed) asynchronously: wait for it to be filled in.
  await page.waitForFunction(() =>
    /** @type {HTMLInputElement} */ (
      document.querySelector('[data-testid="share-link"]')
    ).value.includes('#'),
  );
  return field.inputValue();
}

const shape = (s) => parseStats(s);

test('a shared drawing opens the same in a fresh browser', async () => {
  const a = await freshPage();
  await clearDrawing(a.page);
  await clickCircle(a.page, 24, 180);
  await clickCircle(a.page, 10, 60, [300, 300]);
  const complete = (s) => s.startsWith('34 points') && / curves? · /.test(s);
  await waitForStats(a.page, complete);
  await a.page.getByTestId('algorithm').selectOption('crust');
  // Crust's own result: its stats can read as auto's did, so wait for the text alternative
  // to name it.
  await a.page.waitForFunction(() =>
    document
      .querySelector('[data-testid="drawing-description"]')
      ?.textContent?.startsWith('Crust:'),
  );
  const original = await waitForStats(a.page, complete);
  const link = await shareLink(a.page);
  assert.match(link, /#v=1&alg=crust&/);
  await screenshot(a.page, 'share-dialog');

  const b = await openPage(app.browser, link);
  const restored = await waitForStats(b.page, (s) => s.startsWith('34 points'));
  assert.deepEqual(shape(restored), shape(original), `${original} vs ${restored}`);
  assert.equal(await b.page.getByTestId('algorithm').inputValue(), 'crust');
  await screenshot(b.page, 'share-opened');
  await a.context.close();
  await b.context.close();
});

test('a gallery example is shared by name, with its parameters', async () => {
  const a = await freshPage();
  await a.page.getByTestId('examples').click();
  await a.page.getByTestId('example-spiral').click();
  await waitForStats(a.page, (s) => s.startsWith('150 points'));
  assert.match(await shareLink(a.page), /#ex=spiral&alg=auto/);
  await a.page.keyboard.press('Escape');
  await a.page.getByTestId('algorithm').selectOption('cncur');
  const text = await waitForStats(a.page, (s) => s.startsWith('150 points'));
  const link = await shareLink(a.page);
  assert.match(link, /#ex=spiral&alg=cncur&p\.delta=1\.8/);
  const b = await openPage(app.browser, link);
  assert.deepEqual(
    shape(await waitForStats(b.page, (s) => s.startsWith('150 points'))),
    shape(text),
  );
  await b.context.close();

  // With δ switched off the link says so (left out, δ would take the app's 1.8), and the
  // curves change accordingly.
  await a.page.keyboard.press('Escape');
  await a.page.getByTestId('param-delta-on').uncheck();
  const closedOnly = await waitForStats(a.page, (s) => shape(s).edges !== shape(text).edges);
  const offLink = await shareLink(a.page);
  assert.match(offLink, /p\.delta=off/);
  const c = await openPage(app.browser, offLink);
  assert.deepEqual(
    shape(await waitForStats(c.page, (s) => s.startsWith('150 points'))),
    shape(closedOnly),
  );
  assert.equal(await c.page.getByTestId('param-delta-value').textContent(), 'off');
  await a.context.close();
  await c.context.close();
});

test('a 2,000-point drawing fits in a link under 8,000 characters', async () => {
  const a = await freshPage();
  await dropFile(a.page, 'drawing.xy', drawingFile(2000));
  const text = await waitForStats(a.page, (s) => s.startsWith('2,000 points'));
  const link = await shareLink(a.page);
  assert.ok(link.length < 8000, `link has ${link.length} characters`);
  const b = await openPage(app.browser, link);
  assert.deepEqual(
    shape(await waitForStats(b.page, (s) => s.startsWith('2,000 points'))),
    shape(text),
  );
  await a.context.close();
  await b.context.close();
});

test('a drawing too large for a link offers a file download instead', async () => {
  const a = await freshPage();
  await dropFile(a.page, 'big.xy', drawingFile(60_000));
  await waitForStats(a.page, (s) => s.startsWith('60,000 points'), 30_000);
  await a.page.getByTestId('share').click();
  const note = a.page.getByTestId('share-note');
  await note.waitFor({ state: 'visible' });
  assert.match(await note.textContent(), /too large for a link/);
  const downloading = a.page.waitForEvent('download');
  await a.page.getByTestId('share-download').click();
  const file = await downloading;
  assert.match(file.suggestedFilename(), /\.xy$/);
  await screenshot(a.page, 'share-too-large');
  await a.context.close();
});

test('a malformed or truncated link shows a message and keeps the drawing', async () => {
  const a = await freshPage();
  await clearDrawing(a.page);
  await clickCircle(a.page, 14);
  const before = await waitForStats(a.page, (s) => s.startsWith('14 points'));
  const good = await shareLink(a.page);
  await a.page.keyboard.press('Escape');
  // Truncate the payload: the same page receives it as a new hash.
  await a.page.goto(good.slice(0, good.length - 25));
  assert.match(await messageText(a.page), /damaged/);
  assert.deepEqual(shape(await stats(a.page)), shape(before));
  await screenshot(a.page, 'link-truncated');
  // The app is still usable.
  await clickCircle(a.page, 1, 50);
  await waitForStats(a.page, (s) => s.startsWith('15 points'));
  await a.context.close();

  // Opened fresh, a bad link leaves the app on its default drawing with the message.
  const b = await openPage(app.browser, `${app.server.url}#v=1&alg=cncur&pts=%3Cscript%3E`);
  assert.match(await messageText(b.page), /damaged/);
  await waitForStats(b.page, (s) => s.startsWith('210 points'));
  assert.equal(await b.page.locator('script:not([src])').count(), 0);
  await b.context.close();
});

test('a benchmark case link carries its truth: the receiver is scored the same', async () => {
  const a = await freshPage();
  await a.page.getByTestId('examples').click();
  const star = a.page.getByTestId('bench-corners-star5-sparse');
  await star.waitFor({ timeout: 20_000 });
  await star.click();
  await waitForStats(a.page, (s) => !s.startsWith('210 points') && / curves? · /.test(s));
  // The score panel, without the Hausdorff distance (the quantised points may move it).
  const figures = (s) => s.replace(/Hausdorff [\d.]+ ?%?/, '');
  const sent = await waitForScore(a.page, (s) => /F1 \d\.\d{3}/.test(s));
  const link = await shareLink(a.page);
  assert.match(link, /case=corners-star5-sparse&truth=/);

  const b = await openPage(app.browser, link);
  const got = await waitForScore(b.page, (s) => /F1 \d\.\d{3}/.test(s));
  assert.equal(figures(got), figures(sent));
  assert.equal(shape(await stats(b.page)).edges, shape(await stats(a.page)).edges);
  assert.deepEqual(b.errors, []);
  await a.context.close();
  await b.context.close();
});

test('a link naming an algorithm opens with its app preset, unless it turns it off', async () => {
  // CNCUR picked in the app: δ = 1.8.
  const picked = await freshPage(`${app.server.url}#ex=noise`);
  const before = await stats(picked.page);
  await picked.page.getByTestId('algorithm').selectOption('cncur');
  const inApp = await waitForStats(picked.page, (s) => s !== before && / curves? · /.test(s));
  const linked = await freshPage(`${app.server.url}#ex=noise&alg=cncur`);
  assert.equal(await linked.page.getByTestId('param-delta-on').isChecked(), true);
  assert.match((await linked.page.getByTestId('param-delta-value').textContent()) ?? '', /^1\.8$/);
  assert.equal(shape(await stats(linked.page)).edges, shape(inApp).edges);
  // Turned off, the link says so and the receiver has it off too.
  await linked.page.getByTestId('param-delta-on').uncheck();
  await waitForStats(linked.page, (s) => shape(s).edges !== shape(inApp).edges);
  const link = await shareLink(linked.page);
  assert.match(link, /p\.delta=off/);
  const off = await freshPage(link);
  assert.equal(await off.page.getByTestId('param-delta-on').isChecked(), false);
  assert.equal(shape(await stats(off.page)).edges, shape(await stats(linked.page)).edges);
  for (const p of [picked, linked, off]) {
    assert.deepEqual(p.errors, []);
    await p.context.close();
  }
});
