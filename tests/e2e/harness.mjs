// Shared set-up for the browser tests: the built dist/ served by Vite's preview server on
// a free loopback port, Debian's Chromium through playwright-core, and a fresh browser
// context (own storage) per test.
import { mkdirSync } from 'node:fs';
import { after, before } from 'node:test';
import { fileURLToPath } from 'node:url';
import { chromium } from 'playwright-core';
import { preview } from 'vite';

const repoRoot = fileURLToPath(new URL('../..', import.meta.url));
export const resultsDir = `${repoRoot}test-results`;
mkdirSync(resultsDir, { recursive: true });

export async function startServer() {
  const server = await preview({
    configFile: `${repoRoot}web/vite.config.ts`,
    logLevel: 'warn',
    preview: { host: '127.0.0.1', port: 0, strictPort: false, open: false },
  });
  // Listening on a TCP port, so the address is an AddressInfo (a string only for pipes).
  const address = /** @type {import('node:net').AddressInfo} */ (server.httpServer.address());
  const url = `http://127.0.0.1:${address.port}/`;
  return { url, close: () => new Promise((resolve) => server.httpServer.close(resolve)) };
}

export async function launchBrowser() {
  return chromium.launch({
    executablePath: '/usr/bin/chromium',
    args: [
      '--headless',
      '--no-sandbox',
      '--disable-gpu',
      '--disable-background-networking',
      '--disable-component-update',
      '--disable-sync',
      '--no-first-run',
      '--disable-quic',
    ],
  });
}

/** A fresh context and page; collects page errors so tests can assert there were none. */
/**
 * Starts the preview server and the browser before a test file's tests and closes both
 * after them. The returned object's `server` and `browser` are set once `before` ran.
 */
export function useServerAndBrowser() {
  const app = { server: undefined, browser: undefined };
  before(async () => {
    app.server = await startServer();
    app.browser = await launchBrowser();
  });
  after(async () => {
    await app.browser?.close();
    await app.server?.close();
  });
  return app;
}

export async function openPage(browser, url, options = {}) {
  const context = await browser.newContext({
    viewport: options.viewport ?? { width: 1200, height: 800 },
    colorScheme: options.colorScheme ?? 'light',
    deviceScaleFactor: options.deviceScaleFactor ?? 1,
    hasTouch: options.hasTouch ?? false,
  });
  const page = await context.newPage();
  const errors = [];
  page.on('pageerror', (error) => errors.push(String(error)));
  page.on('console', (message) => {
    // CSP violations and WebGL errors only show as console messages.
    if (/Content Security Policy|GL_INVALID/i.test(message.text())) errors.push(message.text());
  });
  await page.goto(url);
  await page.waitForSelector('body[data-ready="true"]', { timeout: 30_000 });
  return { context, page, errors };
}

/** openPage, then waits until the app shows its first reconstruction. */
export async function openReadyPage(browser, url, options = {}) {
  const opened = await openPage(browser, url, options);
  await waitForStats(opened.page, (s) => / curves? · /.test(s));
  return opened;
}

export async function stats(page) {
  return (await page.getByTestId('stats').textContent()) ?? '';
}

/** Waits until the stats text satisfies the predicate; returns it. */
export async function waitForStats(page, predicate, timeout = 20_000) {
  const started = Date.now();
  let last = '';
  while (Date.now() - started < timeout) {
    last = await stats(page);
    if (predicate(last)) return last;
    await page.waitForTimeout(50);
  }
  throw new Error(`stats never matched; last: "${last}"`);
}

export function parseStats(text) {
  const number = (label) => {
    const m = text.match(new RegExp(`([\\d,]+) ${label}`));
    return m ? Number(m[1].replaceAll(',', '')) : NaN;
  };
  return { points: number('points?'), edges: number('edges?'), curves: number('curves?') };
}

/** The canvas pixels that satisfy every rule [wr, wg, wb, t]: wr*r + wg*g + wb*b > t, as
 * their count and bounding box (device pixels). Works for the 2D and the WebGL2 renderer
 * alike (the canvas is copied onto a 2D one). `which` names the canvas by test id: the
 * drawing, or the overlay above it. */
export async function matchingPixels(page, rules, which = 'canvas') {
  await page.waitForTimeout(150);
  return readPixels(page, rules, which);
}

/** Reads the matching pixels (see matchingPixels) until `predicate` holds for them, and
 * returns them: a frame drawn later on a busy machine is waited for, not missed. */
export async function waitForPixels(page, rules, predicate, which = 'canvas', timeout = 20_000) {
  const started = Date.now();
  let last = await readPixels(page, rules, which);
  while (!predicate(last)) {
    if (Date.now() - started > timeout) {
      throw new Error(`${which} pixels never matched; last count ${last.count}`);
    }
    await page.waitForTimeout(50);
    last = await readPixels(page, rules, which);
  }
  return last;
}

/** Like waitForPixels, then reads on until two reads in a row give the same count and
 * bounding box: the frame has settled. A canvas that has just taken its size back draws
 * once more when its view is restored or refitted, and a gesture measured from the frame
 * before would be measured from the wrong view. */
export async function waitForSteadyPixels(
  page,
  rules,
  predicate,
  which = 'canvas',
  timeout = 20_000,
) {
  const started = Date.now();
  const same = (a, b) =>
    a.count === b.count &&
    a.minX === b.minX &&
    a.minY === b.minY &&
    a.maxX === b.maxX &&
    a.maxY === b.maxY;
  let last = await waitForPixels(page, rules, predicate, which, timeout);
  for (;;) {
    // Two animation frames: a redraw the last one scheduled has been painted.
    await page.evaluate(
      () => new Promise((done) => requestAnimationFrame(() => requestAnimationFrame(done))),
    );
    const next = await readPixels(page, rules, which);
    if (predicate(next) && same(next, last)) return next;
    if (Date.now() - started > timeout) {
      throw new Error(`${which} pixels never settled; last count ${next.count}`);
    }
    last = next;
  }
}

function readPixels(page, rules, which) {
  return page.evaluate(([rules, which]) => {
    const canvas = /** @type {HTMLCanvasElement} */ (
      document.querySelector(`[data-testid="${which}"]`)
    );
    const copy = document.createElement('canvas');
    copy.width = canvas.width;
    copy.height = canvas.height;
    const ctx = copy.getContext('2d');
    ctx.drawImage(canvas, 0, 0);
    const data = ctx.getImageData(0, 0, copy.width, copy.height).data;
    const box = { count: 0, minX: Infinity, minY: Infinity, maxX: -Infinity, maxY: -Infinity };
    for (let i = 0; i < data.length; i += 4) {
      if (
        rules.every(([wr, wg, wb, t]) => wr * data[i] + wg * data[i + 1] + wb * data[i + 2] > t)
      ) {
        const x = (i / 4) % copy.width;
        const y = Math.floor(i / 4 / copy.width);
        ++box.count;
        box.minX = Math.min(box.minX, x);
        box.maxX = Math.max(box.maxX, x);
        box.minY = Math.min(box.minY, y);
        box.maxY = Math.max(box.maxY, y);
      }
    }
    return box;
  }, /** @type {[number[][], string]} */ ([rules, which]));
}

/** How many canvas pixels satisfy the rules (see matchingPixels). */
export async function countPixels(page, rules, which = 'canvas') {
  return (await matchingPixels(page, rules, which)).count;
}

export async function screenshot(page, name) {
  await page.screenshot({ path: `${resultsDir}/${name}.png` });
}

/** The canvas's position, for clicking at canvas-relative coordinates. */
export async function canvasBox(page) {
  return page.getByTestId('canvas').boundingBox();
}

/** Clears the drawing and waits for the empty result. */
export async function clearDrawing(page) {
  await page.getByTestId('clear').click();
  await waitForStats(page, (s) => s.startsWith('0 points'));
}

/** Clicks n points on a circle of radius r (CSS px) around the canvas centre. */
export async function clickCircle(page, n, r = 200, centre = null) {
  const box = await canvasBox(page);
  const [cx, cy] = centre ?? [box.x + box.width / 2, box.y + box.height / 2];
  for (let i = 0; i < n; ++i) {
    const t = (2 * Math.PI * i) / n;
    await page.mouse.click(cx + r * Math.cos(t), cy + r * Math.sin(t));
  }
  return [cx, cy];
}

/** Drags the mouse through the given page points with the left button held. */
export async function drag(page, path) {
  await page.mouse.move(path[0][0], path[0][1]);
  await page.mouse.down();
  for (const [x, y] of path.slice(1)) await page.mouse.move(x, y, { steps: 2 });
  await page.mouse.up();
}

export async function messageText(page) {
  const message = page.getByTestId('message');
  await message.waitFor({ state: 'visible', timeout: 10_000 });
  return (await message.textContent()) ?? '';
}

/** Drops a file with the given name and text onto the canvas, as a person would. */
export async function dropFile(page, name, text) {
  await dropFiles(page, [{ name, text }]);
}

/** Drops several files at once, as a person dragging a selection from a file manager. */
export async function dropFiles(page, files) {
  const dataTransfer = await page.evaluateHandle((files) => {
    const dt = new DataTransfer();
    for (const { name, text } of files)
      dt.items.add(new File([text], name, { type: 'text/plain' }));
    return dt;
  }, files);
  await page.dispatchEvent('[data-testid="canvas"]', 'dragenter', { dataTransfer });
  await page.dispatchEvent('[data-testid="canvas"]', 'dragover', { dataTransfer });
  await page.dispatchEvent('[data-testid="canvas"]', 'drop', { dataTransfer });
}

/** Text of n points along a few smooth curves, in drawing order, one `x y` per line. */
export function drawingFile(n) {
  const lines = [];
  const perCurve = Math.ceil(n / 4);
  for (let k = 0; k < n; ++k) {
    const c = Math.floor(k / perCurve);
    const t = (k % perCurve) / perCurve;
    const x = 3 * c + 1.2 * Math.cos(2 * Math.PI * t) * (1 + 0.2 * Math.sin(5 * 2 * Math.PI * t));
    const y = 1.2 * Math.sin(2 * Math.PI * t) * (1 + 0.2 * Math.sin(5 * 2 * Math.PI * t));
    lines.push(`${x} ${y}`);
  }
  return lines.join('\n') + '\n';
}

/** Opens the gallery and picks an example card. */
export async function openExample(page, id) {
  await page.getByTestId('examples').click();
  await page.getByTestId(`example-${id}`).click();
}

/** Waits until the score panel's text satisfies the predicate; returns it. */
export async function waitForScore(page, predicate, timeout = 20_000) {
  const panel = page.getByTestId('score');
  const started = Date.now();
  let last = '';
  while (Date.now() - started < timeout) {
    last = (await panel.isVisible()) ? ((await panel.textContent()) ?? '') : '(hidden)';
    if (predicate(last)) return last;
    await page.waitForTimeout(50);
  }
  throw new Error(`score never matched; last: "${last}"`);
}

/** Canvas pixels in the graph layer's purple (light theme), which no other layer uses
 * (stages are drawn in it too). */
export const purplePixels = (page) =>
  countPixels(page, [
    [1, -1, 0, 25],
    [0, -1, 1, 40],
  ]);

/** Overlay pixels in the amber (light theme) of the proxy and of a stage's circles and
 * points: strong red, some green, little blue. */
export const amberPixels = (page) =>
  countPixels(
    page,
    [
      [1, 0, -1, 120],
      [0, 1, 0, 60],
    ],
    'overlay',
  );

/** The autosaved drawings of the page's origin, each as its id, revision and point count. */
export function savedDrawings(page) {
  return page.evaluate(() =>
    Object.keys(localStorage)
      .filter((key) => key.startsWith('recurve.drawing.'))
      .map((key) => {
        const entry = JSON.parse(localStorage.getItem(key) ?? '{}');
        return { id: key.slice('recurve.drawing.'.length), rev: entry.rev, n: entry.n ?? 0 };
      })
      .sort((a, b) => a.n - b.n),
  );
}

/** Waits until the autosaved drawings' point counts, smallest first, are `counts`. */
export async function waitForSavedCounts(page, counts, timeout = 10_000) {
  await page.waitForFunction(
    (want) =>
      JSON.stringify(
        Object.keys(localStorage)
          .filter((key) => key.startsWith('recurve.drawing.'))
          .map((key) => JSON.parse(localStorage.getItem(key) ?? '{}').n ?? 0)
          .sort((a, b) => a - b),
      ) === JSON.stringify(want),
    counts,
    { timeout },
  );
}
