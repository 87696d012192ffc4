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

/** Clicks an export and returns its downloads ({name, bytes}), `count` of them. */
async function grabAll(page, action, count = 1) {
  await page.locator('[data-testid="export-menu"] summary').click();
  const downloads = [];
  const done = new Promise((resolve) => {
    const take = (d) => {
      downloads.push(d);
      if (downloads.length === count) {
        page.off('download', take);
        resolve();
      }
    };
    page.on('download', take);
  });
  await page.getByTestId(action).click();
  await done;
  return Promise.all(
    downloads.map(async (d) => ({
      name: d.suggestedFilename(),
      bytes: readFileSync(await d.path()),
    })),
  );
}

const grabOne = async (page, action) => (await grabAll(page, action))[0];

test('points, SVG, JSON and PNG exports download', async () => {
  const { context, page } = await freshPage();
  const grab = (action) => grabOne(page, action);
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
  assert.equal(svg.name, 'recurve-curves.svg');
  const svgText = svg.bytes.toString();
  assert.match(svgText, /^<svg xmlns="http:\/\/www.w3.org\/2000\/svg"/);
  assert.equal(svgText.match(/<polygon /g)?.length, 1);
  assert.equal(svgText.match(/<polyline /g)?.length, 1);
  assert.equal(svgText.match(/<circle /g)?.length, 210);
  assert.doesNotMatch(svgText, /<text/);
  // The legend names the algorithm on show and its parameters.
  const legend = (await grab('export-svg-legend')).bytes.toString();
  assert.match(
    legend,
    /<text [^>]*>Recurve: Auto \(auto\) on 210 points, 2 curves \(1 closed, 1 open\)<\/text>/,
  );
  assert.match(legend, /<text [^>]*>Parameters: [^<]+<\/text>/);
  const json = JSON.parse((await grab('export-json')).bytes.toString());
  assert.equal(json.polylines.length, 2);
  assert.equal(json.points.length, 210);
  const png = await grab('export-png');
  assert.deepEqual([...png.bytes.subarray(1, 4)], [...Buffer.from('PNG')]);
  await context.close();
});

test('every export, the PNG too, reads back in as the same points', async () => {
  const { context, page, errors } = await freshPage();
  const input = page.getByTestId('import-input');
  const original = (await grabOne(page, 'export-xy')).bytes.toString();
  /** @type {{ action: string, count: number }[]} */
  const exports = [
    { action: 'export-svg', count: 1 },
    { action: 'export-svg-legend', count: 1 },
    { action: 'export-json', count: 1 },
    { action: 'export-png', count: 1 },
    { action: 'export-case-json', count: 1 },
    { action: 'export-case-xy', count: 2 },
    { action: 'export-xy', count: 1 },
  ];
  for (const { action, count } of exports) {
    const files = await grabAll(page, action, count);
    await page.getByTestId('clear').click();
    await waitForStats(page, (s) => s.startsWith('0 points'));
    await input.setInputFiles(
      files.map((f) => ({ name: f.name, mimeType: 'application/octet-stream', buffer: f.bytes })),
    );
    await page
      .getByTestId('message')
      .filter({ hasText: `from ${files[0].name}` })
      .waitFor();
    assert.match(await messageText(page), /^Imported 210 points/, action);
    // Curves are drawn for the imported points before the next export asks for them.
    await waitForStats(page, (s) => s.startsWith('210 points') && / curves? · /.test(s));
    assert.equal((await grabOne(page, 'export-xy')).bytes.toString(), original, action);
  }
  await screenshot(page, 'exports-read-back');

  // A picture from elsewhere says what it is and what to import instead.
  const [png] = await grabAll(page, 'export-png');
  const plain = Buffer.concat([
    png.bytes.subarray(0, 33),
    Buffer.from('0000000049454e44ae426082', 'hex'),
  ]);
  await input.setInputFiles({ name: 'photo.png', mimeType: 'image/png', buffer: plain });
  await page.getByTestId('message').filter({ hasText: 'photo.png' }).waitFor();
  assert.match(await messageText(page), /photo\.png: this is a PNG picture without points in it/);
  assert.equal(parseStats(await stats(page)).points, 210);
  assert.deepEqual(errors, []);
  await context.close();
});

test('an SVG drawn elsewhere imports its points; one with curves is refused by name', async () => {
  const { context, page } = await freshPage();
  const before = parseStats(await stats(page));
  await dropFile(
    page,
    'curvy.svg',
    '<svg xmlns="http://www.w3.org/2000/svg">\n<path d="M 0 0 C 10 10 20 10 30 0"/>\n</svg>\n',
  );
  assert.match(
    await messageText(page),
    /curvy\.svg:2: path command “C” \(a curve or arc\) is not read/,
  );
  assert.deepEqual(parseStats(await stats(page)), before);
  const ring = Array.from({ length: 24 }, (_, i) => {
    const a = (2 * Math.PI * i) / 24;
    return `${(100 + 80 * Math.cos(a)).toFixed(3)},${(100 + 80 * Math.sin(a)).toFixed(3)}`;
  });
  await dropFile(
    page,
    'ring.svg',
    `<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 200 200">\n<polygon points="${ring.join(' ')}"/>\n</svg>\n`,
  );
  await waitForStats(page, (s) => s.startsWith('24 points') && / curves? · /.test(s));
  assert.deepEqual(parseStats(await stats(page)), { points: 24, edges: 24, curves: 1 });
  assert.match(
    await messageText(page),
    /Imported 24 points from ring\.svg \(the vertices of its lines\)/,
  );
  await context.close();
});
