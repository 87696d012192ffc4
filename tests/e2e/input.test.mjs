// Input the toolbar does not show: points pasted from the clipboard, the hint over an
// empty canvas, and the coordinates under the pointer in the status bar.
import assert from 'node:assert/strict';
import { test } from 'node:test';
import {
  canvasBox,
  clearDrawing,
  clickCircle,
  messageText,
  openPage,
  openReadyPage,
  parseStats,
  savedDrawings,
  stats,
  useServerAndBrowser,
  waitForSavedCounts,
  waitForStats,
} from './harness.mjs';

const app = useServerAndBrowser();

const freshPage = (options) => openReadyPage(app.browser, app.server.url, options);

/** Pastes `text` where the focus is (or at `selector`), as Ctrl+V does: a paste event
 * carrying the text, which is what the page reads. */
async function paste(page, text, selector = null) {
  await page.evaluate(
    ([text, selector]) => {
      const data = new DataTransfer();
      data.setData('text/plain', text);
      const target = selector ? document.querySelector(selector) : document.activeElement;
      const event = new ClipboardEvent('paste', {
        clipboardData: data,
        bubbles: true,
        cancelable: true,
      });
      (target ?? document.body).dispatchEvent(event);
    },
    [text, selector],
  );
}

async function waitForCursor(page, predicate, timeout = 10_000) {
  const readout = page.getByTestId('cursor');
  const started = Date.now();
  let last = '';
  while (Date.now() - started < timeout) {
    last = (await readout.textContent()) ?? '';
    if (predicate(last)) return last;
    await page.waitForTimeout(50);
  }
  throw new Error(`cursor readout never matched; last: "${last}"`);
}

test('pasted x y lines add their points as one undo step', async () => {
  const { context, page, errors } = await freshPage();
  await clearDrawing(page);
  await clickCircle(page, 3);
  await waitForStats(page, (s) => s.startsWith('3 points'));
  // The point-file rules: a comment, a header, commas, tabs and a blank line.
  await paste(page, '# a square\nx y\n0 0\n1,0\n\n1\t1\n0 1\n');
  await waitForStats(page, (s) => s.startsWith('7 points'));
  assert.match(await messageText(page), /Pasted 4 points/);
  await page.keyboard.press('Control+z');
  await waitForStats(page, (s) => s.startsWith('3 points'));
  await page.keyboard.press('Control+Shift+z');
  await waitForStats(page, (s) => s.startsWith('7 points'));
  assert.deepEqual(errors, []);
  await context.close();
});

test('points pasted onto an example make it the person’s drawing, autosaved', async () => {
  const { context, page } = await freshPage();
  const before = parseStats(await stats(page)).points;
  // The example as it opened is not saved: it is not the person's yet.
  assert.deepEqual(await savedDrawings(page), []);
  await paste(page, '0 0\n0.5 0.5\n');
  await waitForStats(page, (s) => parseStats(s).points === before + 2);
  await waitForSavedCounts(page, [before + 2]);
  await context.close();
});

test('a malformed paste names its line and leaves the drawing as it was', async () => {
  const { context, page } = await freshPage();
  await clearDrawing(page);
  await clickCircle(page, 5);
  await waitForStats(page, (s) => s.startsWith('5 points'));
  await paste(page, '0 0\n1 2 3\n4 5\n');
  assert.match(
    await messageText(page),
    /^pasted text:2: expected two numbers “x y”, found 3 values/,
  );
  await paste(page, '0 0\n1 zero\n');
  assert.match(await messageText(page), /^pasted text:2: y “zero” is not a number/);
  await waitForStats(page, (s) => s.startsWith('5 points'));
  // Nothing was added, so one undo takes away the last click, not a paste.
  await page.getByTestId('undo').click();
  await waitForStats(page, (s) => s.startsWith('4 points'));
  await context.close();
});

test('a paste into a form control is the control’s, not the drawing’s', async () => {
  const { context, page } = await freshPage();
  await clearDrawing(page);
  await clickCircle(page, 2);
  await waitForStats(page, (s) => s.startsWith('2 points'));
  await paste(page, '0 0\n1 1\n', '[data-testid="algorithm"]');
  // A paste on the page right after it is taken, so the first one was seen and ignored.
  await paste(page, '5 5\n');
  await waitForStats(page, (s) => s.startsWith('3 points'));
  await context.close();
});

test('the empty canvas says how to start, until it has a point and again after Clear', async () => {
  const { context, page } = await freshPage();
  const hint = page.getByTestId('empty-hint');
  // The default example has points.
  assert.equal(await hint.isVisible(), false);
  await clearDrawing(page);
  await hint.waitFor({ state: 'visible' });
  assert.match((await hint.textContent()) ?? '', /Click to add points.*draw a stroke.*paste/i);
  // A click on the hint reaches the canvas below it.
  const box = await canvasBox(page);
  await page.mouse.click(box.x + box.width / 2, box.y + box.height / 2);
  await waitForStats(page, (s) => s.startsWith('1 point'));
  await hint.waitFor({ state: 'hidden' });
  await page.getByTestId('clear').click();
  await hint.waitFor({ state: 'visible' });
  // Undoing the clear brings the point back and the hint goes.
  await page.keyboard.press('Control+z');
  await hint.waitFor({ state: 'hidden' });
  await context.close();
});

test('a view-only embed shows no hint', async () => {
  const { context, page } = await openPage(app.browser, `${app.server.url}?embed=1#ex=spiral`);
  await waitForStats(page, (s) => / curves? · /.test(s));
  assert.equal(await page.getByTestId('empty-hint').count(), 0);
  await context.close();
});

test('the status bar reads the world coordinates under the pointer, to the zoom’s precision', async () => {
  const { context, page } = await freshPage();
  await clearDrawing(page);
  await paste(page, '0 0\n10 10\n');
  await waitForStats(page, (s) => s.startsWith('2 points'));
  await page.keyboard.press('f');
  const box = await canvasBox(page);
  // Fit shows the box 0..10 with 40 px around it, centred.
  const scale = Math.min((box.width - 80) / 10, (box.height - 80) / 10);
  const decimals = Math.ceil(Math.log10(scale));
  const [sx, sy] = [Math.round(box.width / 2 - 3 * scale), Math.round(box.height / 2 - 2 * scale)];
  const world = [5 + (sx - box.width / 2) / scale, 5 - (sy - box.height / 2) / scale];
  const cursor = page.getByTestId('cursor');
  await page.mouse.move(box.x + sx, box.y + sy);
  const expected = `${world[0].toFixed(decimals)}, ${world[1].toFixed(decimals)}`;
  await waitForCursor(page, (t) => t === expected);
  assert.ok(await cursor.isVisible());
  // Zoomed in 20 times over the same point, a pixel needs one digit more.
  for (let i = 0; i < 14; ++i) await page.mouse.wheel(0, -100);
  const zoomed = await waitForCursor(page, (t) => {
    const digits = t.split(', ')[0].split('.')[1]?.length ?? 0;
    return digits > decimals;
  });
  const [x, y] = zoomed.split(', ').map(Number);
  assert.ok(Math.abs(x - world[0]) < 1 / scale && Math.abs(y - world[1]) < 1 / scale, zoomed);
  // Off the canvas, no reading.
  await page.mouse.move(box.x + box.width / 2, box.y + box.height + 200);
  await waitForCursor(page, (t) => t === '');
  await context.close();
});
