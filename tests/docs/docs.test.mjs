// The docs build: every picture that README.md and docs/*.md show exists and is one that
// `npm run docs` draws (none drawn by hand), the SVGs come out the same bytes twice and
// parse as XML in Chromium, and the app's picture is taken from the built dist/. Uses the
// recorded benchmark data (docs/figures/*.json): no benchmark runs here.
import assert from 'node:assert/strict';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { after, test } from 'node:test';
import { launchBrowser } from '../e2e/harness.mjs';
import { figuresDir, root, writeSvgFigures } from './build.mjs';
import { appViewport, writeAppScreenshot } from './screenshot.mjs';

const cli = process.env.RECURVE_CLI ?? path.join(root, 'build/native/recurve');
const temporary = fs.mkdtempSync(path.join(os.tmpdir(), 'recurve-docs-test-'));
after(() => fs.rmSync(temporary, { recursive: true, force: true }));

/** The local images a Markdown file shows (`![alt](path)` and `<img src>`), resolved. */
function referencedImages(markdownFile) {
  const text = fs.readFileSync(markdownFile, 'utf8');
  const targets = [
    ...[...text.matchAll(/!\[[^\]]*\]\(([^)\s]+)[^)]*\)/g)].map((m) => m[1]),
    ...[...text.matchAll(/<img\b[^>]*\bsrc="([^"]+)"/g)].map((m) => m[1]),
  ];
  return targets
    .filter((t) => !/^[a-z]+:/i.test(t))
    .map((t) => path.resolve(path.dirname(markdownFile), decodeURIComponent(t.split('#')[0])));
}

const markdownFiles = [
  path.join(root, 'README.md'),
  ...fs
    .readdirSync(path.join(root, 'docs'))
    .filter((f) => f.endsWith('.md'))
    .map((f) => path.join(root, 'docs', f)),
];
const shown = markdownFiles.flatMap((file) =>
  referencedImages(file).map((image) => ({ file: path.relative(root, file), image })),
);

test('README.md, docs/auto.md and docs/benchmark.md each show pictures, and every one exists', () => {
  for (const name of ['README.md', 'docs/auto.md', 'docs/benchmark.md'])
    assert.ok(
      shown.some((s) => s.file === name),
      `${name} shows no picture`,
    );
  const missing = shown.filter((s) => !fs.existsSync(s.image));
  assert.deepEqual(
    missing.map((s) => `${s.file}: ${path.relative(root, s.image)}`),
    [],
    'pictures that the docs show but the repository lacks',
  );
});

test('every SVG is drawn by npm run docs, the same bytes twice, and parses', async () => {
  const first = writeSvgFigures(path.join(temporary, 'first'), cli);
  const second = writeSvgFigures(path.join(temporary, 'second'), cli);
  const names = first.map((f) => path.basename(f));
  assert.deepEqual(
    second.map((f) => path.basename(f)),
    names,
  );
  first.forEach((file, i) =>
    assert.ok(
      fs.readFileSync(file).equals(fs.readFileSync(second[i])),
      `${names[i]} differs between two runs`,
    ),
  );
  const handDrawn = shown
    .filter((s) => s.image.endsWith('.svg'))
    .filter((s) => path.dirname(s.image) !== figuresDir || !names.includes(path.basename(s.image)));
  assert.deepEqual(
    handDrawn.map((s) => `${s.file}: ${path.relative(root, s.image)}`),
    [],
    'SVGs shown in the docs that npm run docs does not draw into docs/figures',
  );

  const browser = await launchBrowser();
  try {
    const page = await browser.newPage();
    const texts = first.map((f) => fs.readFileSync(f, 'utf8'));
    const parsed = await page.evaluate(
      (svgs) =>
        svgs.map((text) => {
          const doc = new DOMParser().parseFromString(text, 'image/svg+xml');
          const error = doc.querySelector('parsererror');
          return error ? `error: ${error.textContent}` : doc.documentElement.localName;
        }),
      texts,
    );
    parsed.forEach((result, i) => assert.equal(result, 'svg', `${names[i]}: ${result}`));
  } finally {
    await browser.close();
  }
});

test("the app's picture is a PNG of the built app at its window size", async () => {
  const file = path.join(temporary, 'app.png');
  await writeAppScreenshot(file);
  const png = fs.readFileSync(file);
  assert.equal(png.subarray(1, 4).toString('latin1'), 'PNG');
  // IHDR: width and height as big-endian 32-bit integers at bytes 16 and 20.
  assert.deepEqual(
    [png.readUInt32BE(16), png.readUInt32BE(20)],
    [appViewport.width, appViewport.height],
  );
});
