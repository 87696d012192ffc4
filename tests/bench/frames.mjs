// Frame times in the app: headless Chromium on the built app with the
// 100,000-point example, recording requestAnimationFrame timestamps while the view pans
// and zooms, a stroke is drawn and a point is dragged. Pointer events arrive at about
// 60 per second, as from a person. Prints the distribution of frame intervals per
// gesture; at 60 fps every interval is about 16.7 ms, a dropped frame shows as ~33 ms.
// Usage: node tests/bench/frames.mjs [--example hundred-thousand] [--seconds 3]
//        [--algorithm cncur] (CNCUR by default: a local algorithm; auto, the app's default,
//        is updated by windows; both go through the live session; with a global one, such
//        as sigdt, each edit of a stroke or drag is a full reconstruction in the worker)
//        [--renderer webgl2|2d] [--json]   (default: the renderer the app picks)
// Needs a built dist/ (npm run build); npm run bench builds it.
import { launchBrowser, startServer } from '../e2e/harness.mjs';

const args = process.argv.slice(2);
const option = (name, fallback) => {
  const i = args.indexOf(`--${name}`);
  return i >= 0 ? args[i + 1] : fallback;
};
const example = option('example', 'hundred-thousand');
const seconds = Number(option('seconds', '3'));
const asJson = args.includes('--json');
const renderer = option('renderer', '');
const algorithm = option('algorithm', 'cncur');

const server = await startServer();
const browser = await launchBrowser();
const context = await browser.newContext({ viewport: { width: 1280, height: 800 } });
const page = await context.newPage();
const errors = [];
page.on('pageerror', (e) => errors.push(String(e)));

async function statsText() {
  return (await page.getByTestId('stats').textContent()) ?? '';
}

async function waitFor(predicate, what, timeout = 120_000) {
  const started = Date.now();
  while (Date.now() - started < timeout) {
    const text = await statsText();
    if (predicate(text)) return text;
    await page.waitForTimeout(50);
  }
  throw new Error(`timed out waiting for ${what}; stats: ${await statsText()}`);
}

/** Waits until the busy indicator is gone and the stats hold still; returns the points. */
async function quiet() {
  let last = '';
  for (let still = 0; still < 10;) {
    await page.getByTestId('busy').waitFor({ state: 'hidden', timeout: 120_000 });
    await page.waitForTimeout(50);
    const text = await statsText();
    still = text === last ? still + 1 : 0;
    last = text;
  }
  return Number(last.match(/^([\d,]+) points/)[1].replaceAll(',', ''));
}

await page.goto(renderer ? `${server.url}?renderer=${renderer}` : server.url);
await page.waitForSelector('body[data-ready="true"]', { timeout: 60_000 });
const before = await quiet();
await page.getByTestId('examples').click();
await page.getByTestId(`example-${example}`).click();
await waitFor((s) => !s.startsWith(`${before.toLocaleString('en-US')} points`), example);
await page.keyboard.press('Escape');
await quiet();
await page.getByTestId('algorithm').selectOption(algorithm);
const count = await quiet();

const box = await page.getByTestId('canvas').boundingBox();
const cx = box.x + box.width / 2;
const cy = box.y + box.height / 2;

async function record(name, gesture) {
  await page.evaluate(() => {
    const w = /** @type {any} */ (window);
    const frames = (w.__frames = []);
    const tick = (t) => {
      if (w.__frames !== frames) return;
      w.__frames.push(t);
      requestAnimationFrame(tick);
    };
    requestAnimationFrame(tick);
  });
  const started = Date.now();
  await gesture();
  const elapsed = Date.now() - started;
  const times = await page.evaluate(() => {
    const w = /** @type {any} */ (window);
    const frames = w.__frames;
    w.__frames = null;
    return frames;
  });
  const gaps = [];
  for (let i = 1; i < times.length; ++i) gaps.push(times[i] - times[i - 1]);
  return { name, seconds: elapsed / 1000, ...summarise(gaps) };
}

function summarise(gaps) {
  const sorted = [...gaps].sort((a, b) => a - b);
  const at = (q) => sorted[Math.min(sorted.length - 1, Math.floor(q * sorted.length))] ?? NaN;
  return {
    frames: gaps.length,
    median: at(0.5),
    p95: at(0.95),
    p99: at(0.99),
    max: sorted[sorted.length - 1] ?? NaN,
    // Intervals longer than 1.5 frames at 60 Hz: at least one frame was missed.
    late: gaps.filter((g) => g > 25).length,
  };
}

/** Calls step(t) for t in [0, 1) about 60 times a second for `seconds`. */
async function paced(step) {
  const frames = Math.round(seconds * 60);
  const started = Date.now();
  for (let k = 0; k < frames; ++k) {
    await step(k / frames);
    const wait = started + ((k + 1) * 1000) / 60 - Date.now();
    if (wait > 0) await page.waitForTimeout(wait);
  }
}

const rows = [];
await page.getByTestId('tool-pan').click();
rows.push(
  await record('pan', async () => {
    await page.mouse.move(cx, cy);
    await page.mouse.down();
    await paced((t) =>
      page.mouse.move(cx + 150 * Math.sin(2 * Math.PI * t), cy + 100 * Math.sin(4 * Math.PI * t)),
    );
    await page.mouse.up();
  }),
);
rows.push(
  await record('zoom', async () => {
    await page.mouse.move(cx, cy);
    await paced((t) => page.mouse.wheel(0, t < 0.5 ? -40 : 40));
  }),
);
await page.keyboard.press('f');
await page.waitForTimeout(300);

// A stroke through the middle of the drawing, then a drag of its first point.
await page.getByTestId('tool-stroke').click();
const strokeFrom = [cx - 200, cy - 150];
rows.push(
  await record('stroke', async () => {
    await page.mouse.move(strokeFrom[0], strokeFrom[1]);
    await page.mouse.down();
    await paced((t) => page.mouse.move(strokeFrom[0] + 400 * t, strokeFrom[1] + 300 * t * t));
    await page.mouse.up();
  }),
);
// The drag starts from a settled drawing, not while the stroke is still reconstructed.
await quiet();
await page.getByTestId('tool-move').click();
rows.push(
  await record('drag', async () => {
    await page.mouse.move(strokeFrom[0], strokeFrom[1]);
    await page.mouse.down();
    await paced((t) =>
      page.mouse.move(
        strokeFrom[0] + 60 * Math.sin(2 * Math.PI * t),
        strokeFrom[1] + 60 * (1 - Math.cos(2 * Math.PI * t)),
      ),
    );
    await page.mouse.up();
  }),
);
const used = await page.getByTestId('canvas').getAttribute('data-renderer');
await quiet();

await context.close();
await browser.close();
await server.close();
if (errors.length > 0) throw new Error(`page errors: ${errors.join('; ')}`);

if (asJson) {
  console.log(JSON.stringify({ example, points: count, renderer: used, rows }, null, 2));
} else {
  const ms = (v) => v.toFixed(1);
  console.log(
    `Frame intervals in headless Chromium (${used ?? 'unknown'} renderer), ${count.toLocaleString('en-US')} points (example ${example}, ${algorithm}), ${seconds} s per gesture, pointer events at 60 Hz:`,
  );
  console.log('');
  console.log(
    '| gesture | seconds | frames | median ms | p95 ms | p99 ms | max ms | late (>25 ms) |',
  );
  console.log('|---|---:|---:|---:|---:|---:|---:|---:|');
  for (const r of rows) {
    console.log(
      `| ${r.name} | ${r.seconds.toFixed(1)} | ${r.frames} | ${ms(r.median)} | ${ms(r.p95)} | ${ms(r.p99)} | ${ms(r.max)} | ${r.late} |`,
    );
  }
}
