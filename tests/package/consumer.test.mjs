// The npm package as a user gets it: `npm run pack`'s tarball installed into a throwaway
// project (tests/package/.consumer, from the files in consumer/), then used from that
// project alone by a Node script, a page built by Vite with no configuration, and a plain
// page with an import map, each reconstructing the same shuffled circle.
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import { cpSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { createServer } from 'node:http';
import path from 'node:path';
import { after, before, test } from 'node:test';
import { fileURLToPath, pathToFileURL } from 'node:url';
import { launchBrowser, resultsDir } from '../e2e/harness.mjs';

const repoRoot = fileURLToPath(new URL('../..', import.meta.url));
const project = fileURLToPath(new URL('.consumer', import.meta.url));
const circle = await import(
  pathToFileURL(path.join(repoRoot, 'tests/package/consumer/circle.mjs')).href
);

/** The circle's edges: each point joined to the next by angle, as sorted pairs i < j. */
function expectedEdges() {
  const { count, slotOfStep } = circle;
  const pairs = slotOfStep.map((slot, k) => {
    const next = slotOfStep[(k + 1) % count];
    return slot < next ? [slot, next] : [next, slot];
  });
  pairs.sort((a, b) => a[0] - b[0] || a[1] - b[1]);
  return pairs.flat();
}

function checkReport(report, where) {
  assert.equal(report.failed, undefined, `${where}: ${report.failed}`);
  const expected = expectedEdges();
  assert.deepEqual(report.syncEdges, expected, `${where}: reconstruct() of [x, y][]`);
  assert.deepEqual(report.flatEdges, expected, `${where}: reconstruct() of a Float64Array, cncur`);
  assert.deepEqual(report.workerEdges, expected, `${where}: createWorker().reconstruct()`);
  assert.deepEqual(report.curves, [{ closed: true, points: circle.count }], where);
  assert.ok(report.firstCurvePointsOnCircle, `${where}: polylinesAsPoints gives the input points`);
  assert.deepEqual(report.error, { name: 'RecurveError', isRecurveError: true, index: 3 }, where);
  assert.ok(report.algorithms.includes('auto') && report.algorithms.includes('cncur'), where);
}

const mimeTypes = {
  '.html': 'text/html',
  '.js': 'text/javascript',
  '.mjs': 'text/javascript',
  '.wasm': 'application/wasm',
};

/** A static file server over the project on a free loopback port. */
function serve(dir) {
  const server = createServer((request, response) => {
    const pathname = decodeURIComponent(new URL(request.url ?? '/', 'http://x').pathname);
    const file = path.join(dir, pathname.endsWith('/') ? `${pathname}index.html` : pathname);
    if (!file.startsWith(dir)) {
      response.writeHead(403).end();
      return;
    }
    try {
      const body = readFileSync(file);
      response.writeHead(200, {
        'content-type': mimeTypes[path.extname(file)] ?? 'application/octet-stream',
      });
      response.end(body);
    } catch {
      response.writeHead(404).end();
    }
  });
  return new Promise((resolve) => {
    server.listen(0, '127.0.0.1', () => {
      const address = /** @type {import('node:net').AddressInfo} */ (server.address());
      resolve({
        url: `http://127.0.0.1:${address.port}/`,
        close: () => new Promise((done) => server.close(done)),
      });
    });
  });
}

let server;
let browser;

before(async () => {
  const packed = execFileSync(process.execPath, [path.join(repoRoot, '.ci/pack.mjs')], {
    encoding: 'utf8',
  });
  const tarball = packed.trim().split('\n').at(-1);
  rmSync(project, { recursive: true, force: true });
  cpSync(path.join(repoRoot, 'tests/package/consumer'), project, { recursive: true });
  writeFileSync(
    path.join(project, 'package.json'),
    JSON.stringify({ name: 'recurve-consumer', private: true, type: 'module' }),
  );
  // A local tarball without dependencies installs offline.
  execFileSync(
    'npm',
    ['install', '--offline', '--no-audit', '--no-fund', '--loglevel=error', tarball],
    { cwd: project, stdio: 'inherit' },
  );
  execFileSync(
    process.execPath,
    [
      path.join(repoRoot, 'node_modules/vite/bin/vite.js'),
      'build',
      'vite',
      '--base',
      '/vite-dist/',
      '--outDir',
      '../vite-dist',
      '--emptyOutDir',
      '--logLevel',
      'warn',
    ],
    { cwd: project, stdio: 'inherit' },
  );
  server = await serve(project);
  browser = await launchBrowser();
});

after(async () => {
  await browser?.close();
  await server?.close();
});

test('a Node script imports the installed package and reconstructs the circle', () => {
  const output = execFileSync(process.execPath, ['node.mjs'], { cwd: project, encoding: 'utf8' });
  const report = JSON.parse(output);
  assert.ok(
    report.resolvedFrom.startsWith(pathToFileURL(path.join(project, 'node_modules/recurve')).href),
    report.resolvedFrom,
  );
  checkReport(report, 'node');
});

async function pageReport(url, name) {
  const context = await browser.newContext();
  const page = await context.newPage();
  const errors = [];
  page.on('pageerror', (error) => errors.push(String(error)));
  await page.goto(url);
  await page.waitForSelector('body[data-report]', { state: 'attached', timeout: 30_000 });
  const report = JSON.parse((await page.getAttribute('body', 'data-report')) ?? '{}');
  await page.screenshot({ path: `${resultsDir}/package-${name}.png` });
  await context.close();
  assert.deepEqual(errors, []);
  return report;
}

test('a page built by Vite reconstructs the circle in Chromium', async () => {
  const report = await pageReport(`${server.url}vite-dist/`, 'vite');
  checkReport(report, 'vite');
});

test('a plain page with an import map reconstructs the circle in Chromium', async () => {
  const report = await pageReport(`${server.url}plain/`, 'plain');
  checkReport(report, 'plain page');
});

test("a TypeScript consumer type-checks against the package's declarations", () => {
  const tsc = path.join(repoRoot, 'node_modules/typescript/bin/tsc');
  const flags = ['--noEmit', '--strict', '--module', 'nodenext', '--moduleResolution', 'nodenext'];
  const args = [tsc, ...flags, '--target', 'es2022', '--lib', 'es2022,dom', '--types', 'node'];
  try {
    execFileSync(process.execPath, [...args, 'typed.ts'], { cwd: project, encoding: 'utf8' });
  } catch (error) {
    assert.fail(`tsc found errors:\n${error.stdout}`);
  }
});

test("every example in the package's README runs in Node", () => {
  const readme = readFileSync(path.join(project, 'node_modules/recurve/README.md'), 'utf8');
  const examples = [...readme.matchAll(/```js\n([\s\S]*?)```/g)].map((m) => m[1]);
  assert.ok(examples.length >= 7, `${examples.length} examples`);
  examples.forEach((source, k) => {
    const file = path.join(project, `readme-example-${k + 1}.mjs`);
    writeFileSync(file, source);
    try {
      execFileSync(process.execPath, [file], { cwd: project, encoding: 'utf8', stdio: 'pipe' });
    } catch (error) {
      assert.fail(`README example ${k + 1} failed:\n${source}\n${error.stderr}`);
    }
  });
});
