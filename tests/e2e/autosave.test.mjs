// The person's drawing is never lost: whatever they changed is autosaved, whichever link
// it started from, and a second tab editing the same drawing keeps its own version.
import assert from 'node:assert/strict';
import { test } from 'node:test';
import {
  clearDrawing,
  clickCircle,
  messageText,
  openReadyPage,
  parseStats,
  savedDrawings,
  stats,
  useServerAndBrowser,
  waitForSavedCounts,
  waitForStats,
} from './harness.mjs';

const app = useServerAndBrowser();

/** A new tab of the same profile at the bare address, once its first curves are shown. */
async function newTabAtHome(context) {
  const page = await context.newPage();
  await page.goto(app.server.url);
  await page.waitForSelector('body[data-ready="true"]', { timeout: 30_000 });
  await waitForStats(page, (s) => / curves? · /.test(s));
  return page;
}

test('after a link, a cleared and redrawn drawing is autosaved and opens in a new tab', async () => {
  const { context, page, errors } = await openReadyPage(app.browser, `${app.server.url}#ex=blob`);
  await clearDrawing(page);
  await clickCircle(page, 12);
  await waitForStats(page, (s) => s.startsWith('12 points'));
  await waitForSavedCounts(page, [12]);
  const next = await newTabAtHome(context);
  assert.match(await stats(next), /^12 points/);
  assert.deepEqual(errors, []);
  await context.close();
});

test('undo from a link back to the own drawing: its new points are saved into it', async () => {
  const { context, page, errors } = await openReadyPage(app.browser, app.server.url);
  await clearDrawing(page);
  await clickCircle(page, 14);
  await waitForSavedCounts(page, [14]);
  const [own] = await savedDrawings(page);
  // A link opened in the same tab, then Ctrl+Z back to the 14 points and 6 more.
  await page.evaluate(() => (location.hash = '#ex=blob&alg=cncur'));
  await page.getByTestId('restore').waitFor({ state: 'visible' });
  await page.keyboard.press('Control+z');
  await waitForStats(page, (s) => s.startsWith('14 points'));
  await clickCircle(page, 6, 80);
  await waitForStats(page, (s) => s.startsWith('20 points'));
  await waitForSavedCounts(page, [20]);
  assert.equal((await savedDrawings(page))[0].id, own.id, 'saved into the same drawing');
  assert.equal(await page.getByTestId('restore').isHidden(), true, 'nothing to restore');
  const next = await newTabAtHome(context);
  assert.match(await stats(next), /^20 points/);
  assert.deepEqual(errors, []);
  await context.close();
});

test('a malformed link over an edited link drawing keeps the drawing, the address and a reload', async () => {
  const { context, page, errors } = await openReadyPage(
    app.browser,
    `${app.server.url}#ex=blob&alg=cncur`,
  );
  const count = parseStats(await stats(page)).points;
  await clickCircle(page, 3, 30);
  const edited = await waitForStats(page, (s) => parseStats(s).points === count + 3);
  await waitForSavedCounts(page, [count + 3]);
  await page.evaluate(() => (location.hash = '#v=1&pts=@@not-a-link'));
  assert.match(await messageText(page), /drawing was left as it was/);
  // The address goes back to a link of what is on show.
  await page.waitForFunction(() => !location.hash.includes('not-a-link'));
  await page.reload();
  await page.waitForSelector('body[data-ready="true"]', { timeout: 30_000 });
  const back = await waitForStats(page, (s) => / curves? · /.test(s));
  assert.deepEqual(parseStats(back), parseStats(edited));
  assert.deepEqual(errors, []);
  await context.close();
});

test('two tabs editing one drawing each keep their own version, and are told', async () => {
  const first = await openReadyPage(app.browser, app.server.url);
  await clearDrawing(first.page);
  await clickCircle(first.page, 10);
  await waitForSavedCounts(first.page, [10]);
  // A second tab opens the newest drawing: the same one.
  const second = await newTabAtHome(first.context);
  assert.match(await stats(second), /^10 points/);

  await clickCircle(first.page, 2, 60);
  await waitForSavedCounts(first.page, [12]);
  // The second tab hears of it at once.
  await second.waitForFunction(() =>
    /changed in another tab/.test(
      document.querySelector('[data-testid="message"]')?.textContent ?? '',
    ),
  );
  await clickCircle(second, 3, 90);
  await waitForStats(second, (s) => s.startsWith('13 points'));
  // Both versions are kept: the first tab's 12 points and the second's 13.
  await waitForSavedCounts(first.page, [12, 13]);
  // The first tab finds the other version among its saved drawings, atop the examples,
  // and opens it (undoably).
  await first.page.getByTestId('examples').click();
  const rows = first.page.getByTestId('saved-open');
  await rows.first().waitFor({ state: 'visible' });
  assert.deepEqual(
    (await rows.allTextContents()).map((t) => t.replace(/ · (today|yesterday) .*?(?= · |$)/, '')),
    ['13 points · Auto', '12 points · Auto · on show'],
  );
  await rows.first().click();
  await waitForStats(first.page, (s) => s.startsWith('13 points'));
  await first.page.getByTestId('undo').click();
  await waitForStats(first.page, (s) => s.startsWith('12 points'));
  assert.deepEqual(first.errors, []);
  await first.context.close();
});
