// Files: import by drag-and-drop and by picker, errors that name file and
// line and keep the drawing, and every export.
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { test } from 'node:test';
import {
  dropFile,
  messageText,
  openReadyPage,
  parseStats,
  screenshot,
  useServerAndBrowser,
  stats,
  waitForStats,
} from './harness.mjs';

const app = useServerAndBrowser();

const freshPage = () => openReadyPage(app.browser, app.server.url);

function circleText(n, format = 'xy') {
  const rows = Array.from({ length: n }, (_, i) => [
    Math.cos((2 * Math.PI * i) / n),
    Math.sin((2 * Math.PI * i) / n),
  ]);
  if (format === 'csv') return 'x,y\n' + rows.map(([x, y]) => `${x},${y}`).join('\n');
  if (format === 'indexed')
    return `${n} 2 0 0\n` + rows.map(([x, y], i) => `${i + 1} ${x} ${y}`).join('\n');
  return rows.map(([x, y]) => `${x} ${y}`).join('\n');
}

test('a file dropped on the page is imported', async () => {
  const { context, page, errors } = await freshPage();
  await dropFile(page, 'circle.xy', circleText(64));
  const text = await waitForStats(page, (s) => s.startsWith('64 points'));
  assert.deepEqual(parseStats(text), { points: 64, edges: 64, curves: 1 });
  assert.match(await messageText(page), /Imported 64 points from circle.xy/);
  await screenshot(page, 'dropped-file');
  // Undo brings back the drawing from before the import.
  await page.getByTestId('undo').click();
  await waitForStats(page, (s) => s.startsWith('210 points'));
  assert.deepEqual(errors, []);
  await context.close();
});

test('the picker imports CSV with a header and the N 2 0 0 format', async () => {
  const { context, page } = await freshPage();
  const input = page.getByTestId('import-input');
  await input.setInputFiles({
    name: 'ring.csv',
    mimeType: 'text/csv',
    buffer: Buffer.from(circleText(40, 'csv')),
  });
  await waitForStats(page, (s) => s.startsWith('40 points'));
  await input.setInputFiles({
    name: 'ring.node',
    mimeType: 'text/plain',
    buffer: Buffer.from(circleText(30, 'indexed')),
  });
  await waitForStats(page, (s) => s.startsWith('30 points'));
  await context.close();
});

test('a real point set (vendored fixture) imports and reconstructs', async () => {
  const { context, page } = await freshPage();
  const text = readFileSync(new URL('../data/real/vase.txt', import.meta.url), 'utf8');
  const lines = text.trim().split('\n').length;
  await dropFile(page, 'vase.txt', text);
  await waitForStats(page, (s) => s.startsWith(`${lines.toLocaleString('en')} points`));
  await screenshot(page, 'real-vase');
  await context.close();
});

test('a malformed file shows file and line, and keeps the previous drawing', async () => {
  const { context, page } = await freshPage();
  const before = await stats(page);
  await dropFile(page, 'broken.csv', 'x,y\n1,2\n3,4\n5,oops\n');
  assert.match(await messageText(page), /broken\.csv:4: y “oops” is not a number/);
  assert.deepEqual(parseStats(await stats(page)), parseStats(before));
  await screenshot(page, 'malformed-file');
  await dropFile(page, 'photo.png', '\u0089PNG\r\n\u001a\n\u0000\u0000\u0000\rIHDR');
  assert.match(await messageText(page), /photo\.png: this is a binary file/);
  assert.deepEqual(parseStats(await stats(page)), parseStats(before));
  await context.close();
});

test('points, SVG, JSON and PNG exports download', async () => {
  const { context, page } = await freshPage();
  const grab = async (action) => {
    await page.locator('[data-testid="export-menu"] summary').click();
    const downloading = page.waitForEvent('download');
    await page.getByTestId(action).click();
    const d = await downloading;
    const path = await d.path();
    return { name: d.suggestedFilename(), bytes: readFileSync(path) };
  };
  const xy = await grab('export-xy');
  assert.equal(xy.name, 'recurve-points.xy');
  assert.equal(
    xy.bytes
      .toString()
      .trim()
      .split('\n')
      .filter((l) => !l.startsWith('#')).length,
    210,
  );
  const svg = await grab('export-svg');
  const svgText = svg.bytes.toString();
  assert.match(svgText, /^<svg xmlns="http:\/\/www.w3.org\/2000\/svg"/);
  assert.equal(svgText.match(/<polygon /g)?.length, 1);
  assert.equal(svgText.match(/<polyline /g)?.length, 1);
  const json = JSON.parse((await grab('export-json')).bytes.toString());
  assert.equal(json.polylines.length, 2);
  assert.equal(json.points.length, 210);
  const png = await grab('export-png');
  assert.deepEqual([...png.bytes.subarray(1, 4)], [...Buffer.from('PNG')]);
  await context.close();
});
