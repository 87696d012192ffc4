// npm run bench: reconstruct() and the Delaunay triangulation alone on points along a
// closed curve, native (the CLI's `bench`) and wasm (the module in Node), in one run.
// Usage: node tests/bench/run.mjs [--sizes 1000,10000] [--algorithms cncur,sigdt]
// [--json FILE]: also records the main table's rows, with the machine and the command, as
// JSON (docs/figures/speed.json is such a record; `npm run docs` plots it).
import { execFileSync } from 'node:child_process';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../..');
const args = process.argv.slice(2);
const option = (name, fallback) => {
  const i = args.indexOf(`--${name}`);
  return i >= 0 ? args[i + 1] : fallback;
};
// The 1-minute load average before and after, recorded with --json: other work on the
// machine slows every row.
const loadBefore = os.loadavg()[0];
const sizes = option('sizes', '1000,10000,100000,1000000').split(',').map(Number);
// Slow global baselines stop at the size given here; the rest run at every size.
const limits = { otr: 1e4, crust: 1e5, alpha: 1e5 };

const { default: createModule } = await import(
  path.join(root, 'web/src/core/generated/recurve.mjs')
);
const wasm = await createModule({
  wasmBinary: fs.readFileSync(path.join(root, 'web/src/core/generated/recurve.wasm')),
});
const known = wasm.algorithms().map((a) => a.id);
const algorithms = option('algorithms', known.join(',')).split(',');
for (const id of algorithms) if (!known.includes(id)) throw new Error(`unknown algorithm ${id}`);

// Warm up: V8 compiles wasm lazily (baseline tier first), which would bias the small sizes.
for (const id of algorithms)
  wasm.benchmark(Math.min(2e4, (limits[id] ?? Infinity) / 10), id, {}, 2);

const rows = [];
for (const n of sizes) {
  for (const id of algorithms) {
    if (n > (limits[id] ?? Infinity)) continue;
    const repeats = n >= 1e6 ? 1 : 3;
    const nativeLine = execFileSync(
      path.join(root, 'build/native/recurve'),
      ['bench', '--sizes', String(n), '--algorithms', id, '--repeats', String(repeats)],
      { encoding: 'utf8' },
    );
    const native = JSON.parse(nativeLine.trim());
    const web = wasm.benchmark(n, id, {}, repeats);
    if (web.error) throw new Error(`${id} at ${n}: ${web.error}`);
    rows.push({ n, id, native, web });
    const ms = (v) => (v < 10 ? v.toFixed(2) : v.toFixed(0));
    console.error(
      `${id} n=${n}: native ${ms(native.reconstructMilliseconds)} ms, wasm ${ms(web.reconstructMilliseconds)} ms`,
    );
  }
}

const fmt = (v) => (v < 10 ? v.toFixed(2) : v < 100 ? v.toFixed(1) : v.toFixed(0));
const cpu = (os.cpus()[0]?.model ?? 'unknown CPU').trim();
console.log(
  `Machine: ${cpu}, ${os.cpus().length} cores, ${os.type()} ${os.release()}, Node ${process.version}; ${new Date().toISOString().slice(0, 10)}`,
);
console.log(
  `Command: npm run bench${args.length ? ' -- ' + args.join(' ') : ''} (best of 3 runs, 1 at 1e6)`,
);
console.log('');
console.log(
  '| algorithm | points | native ms | wasm ms | wasm/native | Delaunay-only native ms | algorithm/Delaunay (native) | algorithm/Delaunay (wasm) |',
);
console.log('|---|---:|---:|---:|---:|---:|---:|---:|');
for (const { n, id, native, web } of rows) {
  console.log(
    `| ${id} | ${n.toExponential(0).replace('+', '')} | ${fmt(native.reconstructMilliseconds)} | ${fmt(web.reconstructMilliseconds)} | ` +
      `${(web.reconstructMilliseconds / native.reconstructMilliseconds).toFixed(2)} | ${fmt(native.delaunayMilliseconds)} | ` +
      `${(native.reconstructMilliseconds / native.delaunayMilliseconds).toFixed(2)} | ${(web.reconstructMilliseconds / web.delaunayMilliseconds).toFixed(2)} |`,
  );
}

// The default algorithm against CNCUR and the Delaunay floor, per size, in wasm (what the
// app runs): auto's budget is 1.5x CNCUR and 1.8x the triangulation alone.
const byKey = new Map(rows.map((r) => [`${r.id}@${r.n}`, r]));
const jsonOut = option('json');
if (jsonOut) {
  const record = {
    machine: `${cpu}, ${os.cpus().length} cores, ${os.type()} ${os.release()}`,
    node: process.version,
    date: new Date().toISOString().slice(0, 10),
    command: `node tests/bench/run.mjs ${args.join(' ')}`,
    repeats: 'best of 3 runs, 1 at 1e6',
    loadAverage: [loadBefore, os.loadavg()[0]].map((v) => Math.round(v * 10) / 10),
    rows: rows.map(({ n, id, native, web }) => ({
      algorithm: id,
      points: n,
      nativeMilliseconds: native.reconstructMilliseconds,
      wasmMilliseconds: web.reconstructMilliseconds,
      nativeDelaunayMilliseconds: native.delaunayMilliseconds,
      wasmDelaunayMilliseconds: web.delaunayMilliseconds,
    })),
  };
  fs.mkdirSync(path.dirname(path.resolve(jsonOut)), { recursive: true });
  fs.writeFileSync(jsonOut, JSON.stringify(record, null, 1) + '\n');
  console.error(`bench: wrote ${jsonOut}`);
}

const autoLines = rows
  .filter((r) => r.id === 'auto' && byKey.has(`cncur@${r.n}`))
  .map((r) => {
    const cncur = byKey.get(`cncur@${r.n}`).web.reconstructMilliseconds;
    const ms = r.web.reconstructMilliseconds;
    return `- ${r.n.toExponential(0).replace('+', '')} points: auto ${fmt(ms)} ms in wasm = ${(ms / cncur).toFixed(2)}x CNCUR, ${(ms / r.web.delaunayMilliseconds).toFixed(2)}x Delaunay-only`;
  });
if (autoLines.length) {
  console.log('');
  console.log('auto against CNCUR and the Delaunay-only time, wasm:');
  for (const line of autoLines) console.log(line);
}

// Degenerate input at a million points: exactly collinear points (built without CGAL's
// dimension-1 insertion) and a 1000 x 1000 integer grid (exact ties everywhere), each
// against the curve of the same size. --degenerate-algorithms cncur,sigdt;
// --degenerate-size N; --no-degenerate skips it.
if (!args.includes('--no-degenerate')) {
  const n = Number(option('degenerate-size', '1000000'));
  const ids = option('degenerate-algorithms', 'cncur,sigdt').split(',');
  const degenerate = [];
  for (const id of ids) {
    for (const shape of ['curve', 'collinear', 'grid']) {
      const nativeLine = execFileSync(
        path.join(root, 'build/native/recurve'),
        ['bench', '--sizes', String(n), '--algorithms', id, '--repeats', '1', '--shape', shape],
        { encoding: 'utf8' },
      );
      const native = JSON.parse(nativeLine.trim());
      const web = wasm.benchmarkShape(shape, n, id, {}, 1);
      if (web.error) throw new Error(`${id} on ${shape} at ${n}: ${web.error}`);
      degenerate.push({ id, shape, native, web });
      console.error(
        `${id} ${shape} n=${n}: native ${fmt(native.reconstructMilliseconds)} ms, wasm ${fmt(web.reconstructMilliseconds)} ms`,
      );
    }
  }
  console.log('');
  console.log(`Degenerate input, ${n.toExponential(0).replace('+', '')} points (1 run each):`);
  console.log('');
  console.log('| algorithm | input | native ms | wasm ms | native / curve | wasm / curve |');
  console.log('|---|---|---:|---:|---:|---:|');
  for (const { id, shape, native, web } of degenerate) {
    const curve = degenerate.find((r) => r.id === id && r.shape === 'curve');
    console.log(
      `| ${id} | ${shape} | ${fmt(native.reconstructMilliseconds)} | ${fmt(web.reconstructMilliseconds)} | ` +
        `${(native.reconstructMilliseconds / curve.native.reconstructMilliseconds).toFixed(2)} | ` +
        `${(web.reconstructMilliseconds / curve.web.reconstructMilliseconds).toFixed(2)} |`,
    );
  }
}

// Stray points: auto on a curve of N samples, alone and with N / 20 stray points over its
// box (the shape curve-outliers), native and wasm, best of 3. --stray-size N (1e5 by
// default); --no-stray skips it.
if (!args.includes('--no-stray')) {
  const n = Number(option('stray-size', '100000'));
  const rows = [];
  for (const shape of ['curve', 'curve-outliers']) {
    const nativeLine = execFileSync(
      path.join(root, 'build/native/recurve'),
      ['bench', '--sizes', String(n), '--algorithms', 'auto', '--repeats', '3', '--shape', shape],
      { encoding: 'utf8' },
    );
    const web = wasm.benchmarkShape(shape, n, 'auto', {}, 3);
    if (web.error) throw new Error(`auto on ${shape} at ${n}: ${web.error}`);
    rows.push({ shape, native: JSON.parse(nativeLine.trim()), web });
  }
  const [alone, strays] = rows;
  console.log('');
  console.log(`Stray points, auto at ${n} curve samples (best of 3):`);
  console.log('');
  console.log('| input | native ms | wasm ms |');
  console.log('|---|---:|---:|');
  for (const { shape, native, web } of rows)
    console.log(
      `| ${shape} | ${fmt(native.reconstructMilliseconds)} | ${fmt(web.reconstructMilliseconds)} |`,
    );
  console.log(
    `| with strays / alone | ${(strays.native.reconstructMilliseconds / alone.native.reconstructMilliseconds).toFixed(2)} | ` +
      `${(strays.web.reconstructMilliseconds / alone.web.reconstructMilliseconds).toFixed(2)} |`,
  );
}

// The edit benchmark (tests/bench/edits.mjs): Session moves, inserts and removes
// against reconstruct() from scratch. Options: --edit-sizes 10000,100000,1000000
// --edit-algorithms cncur,nn-crust,auto --edits 1000, or --no-edits to skip it.
if (!args.includes('--no-edits')) {
  const { editBenchmark } = await import('./edits.mjs');
  const lines = editBenchmark({
    wasm,
    native: path.join(root, 'build/native/recurve'),
    sizes: option('edit-sizes', '10000,100000,1000000').split(',').map(Number),
    algorithms: option('edit-algorithms', 'cncur,nn-crust,auto').split(','),
    edits: Number(option('edits', '1000')),
  });
  console.log('');
  for (const line of lines) console.log(line);
}

// The app in headless Chromium on a fresh build: the core in its worker (cold and warm,
// against native on the same points), page opened and gallery pick to curves
// (tests/bench/browser.mjs; --no-browser skips it, --browser-sizes 10000,100000,1000000),
// then frame times (below).
const browserSection = !args.includes('--no-browser');
if (browserSection || !args.includes('--no-frames')) {
  execFileSync('npx', ['vite', 'build', '--config', 'web/vite.config.ts', '--logLevel', 'error'], {
    cwd: root,
    stdio: 'inherit',
  });
}
if (browserSection) {
  const { browserBenchmark } = await import('./browser.mjs');
  const lines = await browserBenchmark({
    nativeCli: path.join(root, 'build/native/recurve'),
    sizes: option('browser-sizes', '10000,100000,1000000').split(',').map(Number),
    algorithm: 'cncur',
    coldRuns: 2,
    pages: true,
    openRuns: 3,
    examples: [
      ['blob', 160],
      ['hundred-thousand', 100_000],
      ['large', 1_000_000],
    ],
  });
  console.log('');
  for (const line of lines) console.log(line);
}

// Frame times in the app (tests/bench/frames.mjs): headless Chromium on the build,
// panning, zooming, stroking and dragging on 100,000 points. --no-frames skips it.
// Then the same on the million-point example (--frames-examples to choose), each with
// CNCUR and with the default, auto (--frames-algorithms to choose).
if (!args.includes('--no-frames')) {
  for (const example of option('frames-examples', 'hundred-thousand,large').split(','))
    for (const algorithm of option('frames-algorithms', 'cncur,auto').split(',')) {
      const table = execFileSync(
        'node',
        [path.join(root, 'tests/bench/frames.mjs'), '--example', example, '--algorithm', algorithm],
        { cwd: root, encoding: 'utf8' },
      );
      console.log('');
      console.log(table.trimEnd());
    }
}
