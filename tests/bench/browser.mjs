// The core and the app in headless Chromium, on the built dist/ served on 127.0.0.1:
// - reconstruct() in the app's own worker: cold (the first request of a fresh worker in a
//   fresh browser context, sent as soon as the worker exists, and sent one and three
//   seconds after the worker said it is ready, as the app's client does, asked to warm up)
//   and warm (the best later run of the same points), at each
//   size, with the native CLI's time on the same points in the same run;
// - page opened -> first curves drawn, for example links and a share link of a 2,000-point
//   drawing (each in a fresh context), and the warm reconstruction of the same drawing;
// - gallery pick -> curves drawn.
// Times are the core's own (stats.milliseconds, as the status bar shows) unless named
// "round trip" (postMessage to reply, packing and transfers included).
// Usage: node tests/bench/browser.mjs [--sizes 10000,100000,1000000] [--algorithm cncur]
//        [--cold-runs 2] [--open-runs 3] [--no-pages]
// Needs a built dist/ (npm run build) and build/native/recurve.
import { execFileSync } from 'node:child_process';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { drawingFile, launchBrowser, startServer } from '../e2e/harness.mjs';

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../..');

/** n points along a closed five-lobed curve, shuffled (seeded), as flat x, y. */
export function curvePoints(n, seed = 1) {
  const xy = new Float64Array(2 * n);
  for (let k = 0; k < n; ++k) {
    const t = (2 * Math.PI * k) / n;
    const r = 1 + 0.25 * Math.sin(5 * t);
    xy[2 * k] = r * Math.cos(t);
    xy[2 * k + 1] = r * Math.sin(t);
  }
  let state = seed >>> 0;
  const random = () => {
    state = (state + 0x6d2b79f5) >>> 0;
    let z = state;
    z = Math.imul(z ^ (z >>> 15), z | 1);
    z ^= z + Math.imul(z ^ (z >>> 7), z | 61);
    return ((z ^ (z >>> 14)) >>> 0) / 4294967296;
  };
  for (let i = n - 1; i > 0; --i) {
    const j = Math.floor(random() * (i + 1));
    for (const o of [0, 1]) [xy[2 * i + o], xy[2 * j + o]] = [xy[2 * j + o], xy[2 * i + o]];
  }
  return xy;
}

/** The native CLI's reconstruct time (its stats.milliseconds) on the points, best of runs. */
function nativeMilliseconds(nativeCli, xy, algorithm, runs) {
  const file = path.join(os.tmpdir(), `recurve-bench-${process.pid}-${xy.length / 2}.xy`);
  const lines = [];
  for (let k = 0; k < xy.length; k += 2) lines.push(`${xy[k]} ${xy[k + 1]}`);
  fs.writeFileSync(file, lines.join('\n') + '\n');
  let best = Infinity;
  try {
    for (let r = 0; r < runs; ++r) {
      const out = execFileSync(
        nativeCli,
        ['reconstruct', '--algorithm', algorithm, '--format', 'json', file],
        { encoding: 'utf8', maxBuffer: 1 << 30 },
      );
      const m = out.match(/"stats":\{[^}]*"milliseconds":([\d.eE+-]+)/);
      if (!m) throw new Error('no stats.milliseconds in the CLI output');
      best = Math.min(best, Number(m[1]));
    }
  } finally {
    fs.rmSync(file, { force: true });
  }
  return best;
}

function workerAsset() {
  const dir = path.join(root, 'dist/assets');
  const name = fs.readdirSync(dir).find((f) => /^worker-.*\.js$/.test(f));
  if (!name) throw new Error('no worker asset in dist/assets: build the app first');
  return `/assets/${name}`;
}

/**
 * In a fresh context: starts the app's worker, sends `plan` requests (each
 * { algorithm, waitMs }: waitMs after 'ready', or null to send at once), returns per
 * request the core's and the round-trip milliseconds.
 */
async function runWorker(browser, url, asset, xy, plan) {
  const context = await browser.newContext();
  // The points reach the page as raw bytes (not as a 2e6-number argument).
  await context.route('**/__bench/points', (route) =>
    route.fulfill({
      body: Buffer.from(xy.buffer, xy.byteOffset, xy.byteLength),
      contentType: 'application/octet-stream',
    }),
  );
  const page = await context.newPage();
  // A same-origin page that does not start the app (whose own worker would compete).
  await page.goto(new URL(asset, url).href);
  const out = await page.evaluate(async ([asset, plan]) => {
    const xy = new Float64Array(await (await fetch('/__bench/points')).arrayBuffer());
    const worker = new Worker(asset, { type: 'module' });
    const replies = new Map();
    let ready;
    const readyPromise = new Promise((resolve) => (ready = resolve));
    worker.onmessage = (e) => {
      if (e.data.kind === 'ready') {
        // As the app's client does: the module warms up while the worker is idle.
        worker.postMessage({ kind: 'warm-up' });
        ready();
      } else replies.get(e.data.id)?.(e.data);
    };
    const send = (id, algorithm) => {
      const started = performance.now();
      const done = new Promise((resolve) => replies.set(id, resolve));
      worker.postMessage({
        kind: 'reconstruct',
        id,
        xy: xy.slice(),
        options: { algorithm, params: {} },
        delaunay: false,
        truth: null,
      });
      return done.then((reply) => {
        if (reply.kind !== 'result') throw new Error(reply.message ?? reply.kind);
        return {
          algorithm,
          core: reply.result.stats.milliseconds,
          roundTrip: performance.now() - started,
        };
      });
    };
    const results = [];
    for (let id = 0; id < plan.length; ++id) {
      const { algorithm, waitMs } = plan[id];
      if (waitMs !== null) {
        await readyPromise;
        await new Promise((resolve) => setTimeout(resolve, waitMs));
      }
      results.push(await send(id + 1, algorithm));
    }
    worker.terminate();
    return results;
  }, /** @type {[string, {algorithm: string, waitMs: number | null}[]]} */ ([asset, plan]));
  await context.close();
  return out;
}

/** Core times of the worker rows: cold at once, cold after idle, warm; with native. */
async function workerRows(browser, url, options) {
  const asset = workerAsset();
  const rows = [];
  for (const n of options.sizes) {
    const xy = curvePoints(n);
    const native = nativeMilliseconds(options.nativeCli, xy, options.algorithm, n >= 1e6 ? 1 : 3);
    const coldNow = [];
    const coldIdle = [];
    const coldLater = [];
    const warm = [];
    for (let run = 0; run < options.coldRuns; ++run) {
      // A fresh worker gets the points at once (a share link) ...
      const a = await runWorker(browser, url, asset, xy, [
        { algorithm: options.algorithm, waitMs: null },
        { algorithm: 'nn-crust', waitMs: 0 },
        { algorithm: options.algorithm, waitMs: 0 },
        { algorithm: options.algorithm, waitMs: 0 },
      ]);
      coldNow.push(a[0]);
      warm.push(a[2], a[3]);
      // ... or a second after it is ready (a gallery pick, a drawing that arrives later),
      // or three, when the warm-up the worker starts on ready has finished.
      const b = await runWorker(browser, url, asset, xy, [
        { algorithm: options.algorithm, waitMs: 1000 },
      ]);
      coldIdle.push(b[0]);
      const c = await runWorker(browser, url, asset, xy, [
        { algorithm: options.algorithm, waitMs: 3000 },
      ]);
      coldLater.push(c[0]);
    }
    const median = (list, key) => {
      const s = list.map((r) => r[key]).sort((p, q) => p - q);
      return s[Math.floor((s.length - 1) / 2)];
    };
    const best = (list, key) => Math.min(...list.map((r) => r[key]));
    const row = {
      n,
      native,
      coldNow: median(coldNow, 'core'),
      coldNowRoundTrip: median(coldNow, 'roundTrip'),
      coldIdle: median(coldIdle, 'core'),
      coldLater: median(coldLater, 'core'),
      warm: best(warm, 'core'),
      warmRoundTrip: best(warm, 'roundTrip'),
      coldSamples: [...coldNow, ...coldIdle, ...coldLater].map((r) => r.core),
    };
    rows.push(row);
    console.error(
      `chromium ${options.algorithm} n=${n}: native ${row.native.toFixed(1)} ms, cold ${row.coldNow.toFixed(1)} / 1 s after ready ${row.coldIdle.toFixed(1)} / 3 s after ${row.coldLater.toFixed(1)}, warm ${row.warm.toFixed(1)} ms`,
    );
  }
  return rows;
}

/** A fresh context that marks (performance.now) when the stats first match `pattern`,
 * one animation frame later (the curves are on the canvas by then). */
async function watchedContext(browser) {
  const context = await browser.newContext({ viewport: { width: 1280, height: 800 } });
  await context.addInitScript(() => {
    const w = /** @type {any} */ (window);
    w.__expect = null;
    w.__marks = [];
    new MutationObserver((records) => {
      const stats = document.querySelector('[data-testid="stats"]');
      // Only a write to the status bar counts (it may write the same text again).
      if (!w.__expect || !stats || !records.some((r) => stats.contains(r.target))) return;
      const text = stats.textContent ?? '';
      if (!new RegExp(w.__expect).test(text)) return;
      w.__expect = null;
      requestAnimationFrame(() => w.__marks.push({ text, at: performance.now() }));
    }).observe(document, { subtree: true, childList: true, characterData: true });
  });
  return context;
}

/** In the page: the next status bar text matching `pattern` is marked. */
function expectStats(pattern) {
  const w = /** @type {any} */ (window);
  w.__expect = pattern;
}

const curvesShown = (points) => `^${points.toLocaleString('en-US')} points · .* curves? · `;

async function waitForMark(page, timeout = 180_000) {
  await page.waitForFunction(() => /** @type {any} */ (window).__marks.length > 0, null, {
    timeout,
  });
  return page.evaluate(() => {
    const w = /** @type {any} */ (window);
    return w.__marks.shift();
  });
}

/** The core time shown in the status bar: "… · 123 ms" or "… · 12.3 s". */
function shownMilliseconds(text) {
  const m = text.match(/· ([\d,.]+) (ms|s)$/);
  if (!m) return NaN;
  const v = Number(m[1].replaceAll(',', ''));
  return m[2] === 's' ? 1000 * v : v;
}

/** Opens url + hash in a fresh context and times navigation start -> curves drawn; then
 * the warm reconstruction of the same drawing (another algorithm, then back). */
async function openToCurves(browser, url, hash, points) {
  const context = await watchedContext(browser);
  const page = await context.newPage();
  await page.addInitScript(expectStats, curvesShown(points));
  await page.goto(url + hash);
  const first = await waitForMark(page);
  const algorithm = await page.getByTestId('algorithm').inputValue();
  const again = async (id) => {
    await page.evaluate(expectStats, curvesShown(points));
    await page.getByTestId('algorithm').selectOption(id);
    return waitForMark(page);
  };
  await again(algorithm === 'nn-crust' ? 'cncur' : 'nn-crust');
  const warm = await again(algorithm);
  await context.close();
  return {
    hash: hash.length > 40 ? `${hash.slice(0, 24)}… (share link)` : hash,
    points,
    algorithm,
    openToCurves: first.at,
    firstCore: shownMilliseconds(first.text),
    warmCore: shownMilliseconds(warm.text),
  };
}

/** Several fresh pages of one link: the median open -> curves and first reconstruction,
 * the best warm one. */
function medianOpen(runs) {
  const median = (values) => {
    const s = [...values].sort((a, b) => a - b);
    return s.length % 2 ? s[(s.length - 1) / 2] : (s[s.length / 2 - 1] + s[s.length / 2]) / 2;
  };
  return {
    ...runs[0],
    openToCurves: median(runs.map((o) => o.openToCurves)),
    firstCore: median(runs.map((o) => o.firstCore)),
    warmCore: Math.min(...runs.map((o) => o.warmCore)),
    runs: runs.length,
  };
}

/** A share link of a 2,000-point drawing, made by the app (dropped file, Share). */
async function shareLinkOf(browser, url, points) {
  const context = await browser.newContext({ viewport: { width: 1280, height: 800 } });
  const page = await context.newPage();
  await page.goto(url);
  await page.waitForSelector('body[data-ready="true"]', { timeout: 60_000 });
  const dataTransfer = await page.evaluateHandle((text) => {
    const dt = new DataTransfer();
    dt.items.add(new File([text], 'drawing.xy', { type: 'text/plain' }));
    return dt;
  }, drawingFile(points));
  for (const type of ['dragenter', 'dragover', 'drop'])
    await page.dispatchEvent('[data-testid="canvas"]', type, { dataTransfer });
  await page.waitForFunction(
    (p) => document.querySelector('[data-testid="stats"]')?.textContent?.startsWith(p),
    `${points.toLocaleString('en-US')} points`,
    { timeout: 60_000 },
  );
  await page.getByTestId('share').click();
  const field = page.getByTestId('share-link');
  await field.waitFor({ state: 'visible' });
  const link = await field.inputValue();
  await context.close();
  return new URL(link).hash;
}

/** The app opened on its default drawing, then a gallery pick: click -> curves drawn. */
async function galleryPick(browser, url, id, points) {
  const context = await watchedContext(browser);
  const page = await context.newPage();
  await page.goto(url);
  await page.waitForSelector('body[data-ready="true"]', { timeout: 60_000 });
  await page.waitForFunction(() =>
    / curves? · /.test(document.querySelector('[data-testid="stats"]')?.textContent ?? ''),
  );
  await page.waitForTimeout(1000);
  await page.getByTestId('examples').click();
  const card = page.getByTestId(`example-${id}`);
  await card.waitFor({ state: 'visible' });
  const clickedAt = await page.evaluate(
    ([pattern, id]) => {
      const w = /** @type {any} */ (window);
      w.__expect = pattern;
      const at = performance.now();
      /** @type {HTMLElement} */ (document.querySelector(`[data-testid="example-${id}"]`)).click();
      return at;
    },
    [curvesShown(points), id],
  );
  const mark = await waitForMark(page);
  await context.close();
  return { id, points, pickToCurves: mark.at - clickedAt, core: shownMilliseconds(mark.text) };
}

export async function browserBenchmark(options) {
  const server = await startServer();
  const browser = await launchBrowser();
  const lines = [];
  const fmt = (v) => (v < 10 ? v.toFixed(2) : v < 100 ? v.toFixed(1) : v.toFixed(0));
  try {
    const version = browser.version();
    const rows = await workerRows(browser, server.url, options);
    lines.push(
      `Chromium ${version} (headless), the app's worker on dist/, ${options.algorithm}; cold = first request of a fresh worker (median of ${options.coldRuns}), warm = best of ${2 * options.coldRuns} later runs; native = the CLI on the same points (best of 3, 1 at 1e6):`,
      '',
      '| points | native ms | cold ms (sent at once) | cold ms (sent 1 s after ready) | cold ms (sent 3 s after ready) | warm ms | cold / warm (at once, 1 s, 3 s) | cold / native (at once) | warm / native | round trip cold / warm ms |',
      '|---:|---:|---:|---:|---:|---:|---|---:|---:|---:|',
    );
    for (const r of rows) {
      lines.push(
        `| ${r.n.toExponential(0).replace('+', '')} | ${fmt(r.native)} | ${fmt(r.coldNow)} | ${fmt(r.coldIdle)} | ${fmt(r.coldLater)} | ${fmt(r.warm)} | ` +
          `${[r.coldNow, r.coldIdle, r.coldLater].map((c) => (c / r.warm).toFixed(2)).join(', ')} | ${(r.coldNow / r.native).toFixed(2)} | ${(r.warm / r.native).toFixed(2)} | ` +
          `${fmt(r.coldNowRoundTrip)} / ${fmt(r.warmRoundTrip)} |`,
      );
    }
    if (options.pages) {
      const opened = [];
      const links = options.examples.map(([id, points]) => [`#ex=${id}`, points]);
      links.push([await shareLinkOf(browser, server.url, 2000), 2000]);
      for (const [hash, points] of links) {
        const runs = [];
        for (let r = 0; r < options.openRuns; ++r)
          runs.push(await openToCurves(browser, server.url, hash, points));
        opened.push(medianOpen(runs));
        console.error(
          `chromium open ${opened.at(-1).hash}: ${runs.map((o) => o.openToCurves.toFixed(0)).join(', ')} ms`,
        );
      }
      lines.push(
        '',
        `Page opened -> first curves drawn (navigation start to the frame after the status bar shows the curves; median of ${options.openRuns} fresh contexts); warm = the best of the same drawing reconstructed again in each page after another algorithm:`,
        '',
        '| link | points | algorithm | open -> curves ms | first reconstruction ms | warm reconstruction ms | open / warm |',
        '|---|---:|---|---:|---:|---:|---:|',
      );
      for (const o of opened) {
        lines.push(
          `| \`${o.hash}\` | ${o.points.toLocaleString('en-US')} | ${o.algorithm} | ${fmt(o.openToCurves)} | ${fmt(o.firstCore)} | ${fmt(o.warmCore)} | ${(o.openToCurves / o.warmCore).toFixed(2)} |`,
        );
      }
      const picks = [];
      for (const [id, points] of options.examples) {
        picks.push(await galleryPick(browser, server.url, id, points));
        console.error(`chromium pick ${id}: ${picks.at(-1).pickToCurves.toFixed(0)} ms`);
      }
      lines.push(
        '',
        'Gallery pick -> curves drawn (click on the card to the frame after the status bar shows the curves; the page open for a second on its default drawing first):',
        '',
        '| example | points | pick -> curves ms | reconstruction ms (status bar) |',
        '|---|---:|---:|---:|',
      );
      for (const p of picks) {
        lines.push(
          `| ${p.id} | ${p.points.toLocaleString('en-US')} | ${fmt(p.pickToCurves)} | ${fmt(p.core)} |`,
        );
      }
    }
  } finally {
    await browser.close();
    await server.close();
  }
  return lines;
}

if (process.argv[1] === fileURLToPath(import.meta.url)) {
  const args = process.argv.slice(2);
  const option = (name, fallback) => {
    const i = args.indexOf(`--${name}`);
    return i >= 0 ? args[i + 1] : fallback;
  };
  const lines = await browserBenchmark({
    nativeCli: path.join(root, 'build/native/recurve'),
    sizes: option('sizes', '10000,100000,1000000').split(',').map(Number),
    algorithm: option('algorithm', 'cncur'),
    coldRuns: Number(option('cold-runs', '2')),
    pages: !args.includes('--no-pages'),
    openRuns: Number(option('open-runs', '3')),
    examples: [
      ['blob', 160],
      ['hundred-thousand', 100_000],
      ['large', 1_000_000],
    ],
  });
  for (const line of lines) console.log(line);
}
