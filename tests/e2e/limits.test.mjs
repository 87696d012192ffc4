// Input at and past the core's limits, as the page meets it: links with views no viewport
// can show or points the core refuses, files with such points, several files dropped at
// once, and a link opened beside the user's own autosaved drawing.
import assert from 'node:assert/strict';
import { test } from 'node:test';
import { deflateRawSync } from 'node:zlib';
import {
  dropFile,
  dropFiles,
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

/** A points link, built byte by byte as the app's encoder lays it out: version 1, 16 bits,
 * the count, the box (minX, minY, extent), then zigzag varint deltas of the levels. */
function pointsHash(minX, minY, extent, levels) {
  const box = Buffer.from(new Float64Array([minX, minY, extent]).buffer);
  const deltas = [];
  let px = 0;
  let py = 0;
  for (const [qx, qy] of levels) {
    for (const d of [qx - px, qy - py]) {
      let z = d >= 0 ? 2 * d : -2 * d - 1;
      while (z >= 0x80) {
        deltas.push((z & 0x7f) | 0x80);
        z >>>= 7;
      }
      deltas.push(z);
    }
    px = qx;
    py = qy;
  }
  const raw = Buffer.concat([Buffer.from([1, 16, levels.length]), box, Buffer.from(deltas)]);
  return `#v=1&alg=cncur&pts=${deflateRawSync(raw).toString('base64url')}`;
}

const square = [
  [0, 0],
  [65535, 0],
  [65535, 65535],
  [0, 65535],
];

test('links with views no viewport can show are refused, and Share still works', async () => {
  for (const view of ['0,0,1e-320', '1e308,1e308,1']) {
    const { context, page, errors } = await openReadyPage(
      app.browser,
      `${app.server.url}#ex=blob&alg=cncur&view=${view}`,
    );
    assert.match(await messageText(page), /view's (size|centre)/);
    // The app fell back to the autosave or the default example, drawn and reconstructed.
    assert.equal(parseStats(await stats(page)).points, 210);
    await page.getByTestId('share').click();
    const field = page.getByTestId('share-link');
    await field.waitFor({ state: 'visible' });
    // The fallback keeps the default algorithm and its parameters; the view is a real one.
    assert.match(
      await field.inputValue(),
      /#ex=[^&]+&alg=[a-z0-9-]+(&p\.[a-z]+=[\d.e+-]+)*&view=[-\d.e,+]+$/,
    );
    // The fallback is not the person's drawing: nothing of it is saved.
    assert.deepEqual(await savedDrawings(page), []);
    assert.deepEqual(errors, []);
    await context.close();
  }
});

test('links and files past the coordinate limit leave the drawing, its stats and result', async () => {
  const { context, page, errors } = await openReadyPage(app.browser, app.server.url);
  const before = await stats(page);
  // By a hash change, as when a link is pasted into the address bar of an open page.
  await page.evaluate((hash) => (location.hash = hash), pointsHash(1e200, 0, 1, square));
  assert.match(await messageText(page), /point 0 of field pts lies at \(1e\+200, 0\)/);
  await page.evaluate((hash) => (location.hash = hash), pointsHash(1e308, 0, 1e308, square));
  await page.waitForFunction(() =>
    /point 0 of field pts lies at \(1e\+308, 0\)/.test(
      document.querySelector('[data-testid="message"]')?.textContent ?? '',
    ),
  );
  await page.waitForTimeout(300);
  assert.equal(await stats(page), before);

  await dropFile(page, 'far.xy', '0 0\n1e151 0\n2 2\n');
  assert.match(
    await messageText(page),
    /far\.xy:2: point 1 \(1e\+151, 0\) lies beyond ±1e\+150.*The drawing was left as it was/,
  );
  await page.waitForTimeout(300);
  assert.equal(await stats(page), before);
  assert.equal(await page.getByTestId('undo').isDisabled(), true, 'nothing to undo');
  assert.deepEqual(errors, []);
  await context.close();
});

test('two files dropped at once: the first is imported and the message names the other', async () => {
  const { context, page, errors } = await openReadyPage(app.browser, app.server.url);
  const ring = (n) =>
    Array.from({ length: n }, (_, i) => {
      const t = (2 * Math.PI * i) / n;
      return `${Math.cos(t)} ${Math.sin(t)}`;
    }).join('\n');
  await dropFiles(page, [
    { name: 'a.xy', text: ring(40) },
    { name: 'b.xy', text: ring(30) },
  ]);
  await waitForStats(page, (s) => s.startsWith('40 points'));
  assert.match(
    await messageText(page),
    /^2 files dropped: imported 40 points from a\.xy; ignored b\.xy/,
  );
  assert.deepEqual(errors, []);
  await context.close();
});

test('a link opened in a new tab keeps the autosaved drawing, and Restore brings it back', async () => {
  const own = await openReadyPage(app.browser, app.server.url);
  await dropFile(own.page, 'mine.xy', '0 0\n4 0\n4 3\n1 4\n-1 2\n');
  await waitForStats(own.page, (s) => s.startsWith('5 points'));
  await waitForSavedCounts(own.page, [5]);
  const ownEntry = await savedDrawings(own.page);
  assert.equal(
    await own.page.getByTestId('restore').isHidden(),
    true,
    "nothing to restore while the drawing is the user's own",
  );

  // A second tab of the same browser, opened on someone's link.
  const tab = own.context;
  const page = await tab.newPage();
  const errors = [];
  page.on('pageerror', (error) => errors.push(String(error)));
  await page.goto(`${app.server.url}${pointsHash(0, 0, 1, square)}`);
  await waitForStats(page, (s) => s.startsWith('4 points') && / curves? · /.test(s));
  const restore = page.getByTestId('restore');
  await restore.waitFor({ state: 'visible' });
  assert.deepEqual(await savedDrawings(page), ownEntry, 'the own drawing is kept as it was');
  await restore.click();
  await waitForStats(page, (s) => s.startsWith('5 points'));
  assert.match(await messageText(page), /Your drawing is back/);
  assert.equal(await restore.isHidden(), true);
  // Undo returns to the link's points.
  await page.getByTestId('undo').click();
  await waitForStats(page, (s) => s.startsWith('4 points'));
  assert.deepEqual(errors, []);
  await tab.close();
});

test('a file of 4,000,001 points is refused before it replaces the drawing', async () => {
  const { context, page, errors } = await openReadyPage(app.browser, app.server.url);
  const before = await stats(page);
  // Built in the page: 16 MB of text would be slow to send through the protocol.
  const dataTransfer = await page.evaluateHandle(() => {
    const dt = new DataTransfer();
    dt.items.add(new File(['0 0\n'.repeat(4_000_001)], 'many.xy', { type: 'text/plain' }));
    return dt;
  });
  for (const type of ['dragenter', 'dragover', 'drop'])
    await page.dispatchEvent('[data-testid="canvas"]', type, { dataTransfer });
  assert.match(
    await messageText(page),
    /^many\.xy:4000001: more than 4,000,000 points, the most the core takes\. The drawing was left as it was\.$/,
  );
  assert.equal(await stats(page), before);
  assert.equal(await page.getByTestId('undo').isDisabled(), true, 'nothing to undo');
  assert.deepEqual(errors, []);
  await context.close();
});
