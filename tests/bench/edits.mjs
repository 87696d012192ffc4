// The edit benchmark: points along a closed curve (the core's benchmarkCurve)
// loaded into an incremental Session, then many rounds of a small move, a single-point
// insert and the removal of that point, each followed by changes(), against reconstruct()
// from scratch on the same points. Native (`recurve bench-edits`), wasm with the timing
// loop inside the module, and wasm driven from JS through the same module functions the
// TS Session wrapper calls (so the embind crossing and the typed-array copies count).
//
// Called by run.mjs (npm run bench) or on its own:
//   node tests/bench/edits.mjs [--edit-sizes 10000,100000,1000000] [--edit-algorithms cncur,auto]
//                              [--edits 1000] [--native build/native/recurve]
import { execFileSync } from 'node:child_process';
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { seededRandom } from '../../web/src/core/random.js';

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../..');

function distribution(samples) {
  const sorted = Float64Array.from(samples).sort();
  const rank = (q) =>
    sorted[Math.min(sorted.length, Math.max(1, Math.ceil(q * sorted.length))) - 1];
  return {
    median: rank(0.5),
    p99: rank(0.99),
    max: sorted[sorted.length - 1],
    samples: sorted.length,
  };
}

/** Moves and single inserts driven from JS through the module's session functions. */
function timeThroughJs(wasm, n, algorithm, edits, spacing) {
  const throwIf = (value) => {
    if (value && typeof value === 'object' && 'error' in value) throw new Error(value.error);
    return value;
  };
  // benchmarkCurve(n)'s points, in curve order rather than shuffled: the module does not
  // expose them, and a session spatially sorts a large insert anyway.
  const xy = new Float64Array(2 * n);
  for (let i = 0; i < n; ++i) {
    const t = (2 * Math.PI * i) / n;
    const r = 1 + 0.25 * Math.sin(5 * t);
    xy[2 * i] = r * Math.cos(t);
    xy[2 * i + 1] = r * Math.sin(t);
  }
  const handle = throwIf(wasm.sessionCreate(algorithm, {}));
  try {
    const ids = throwIf(wasm.sessionInsert(handle, xy));
    throwIf(wasm.sessionChanges(handle));
    const rand = seededRandom(7);
    const offset = (x, y) => {
      const r = 0.3 * spacing * Math.sqrt(rand());
      const a = 2 * Math.PI * rand();
      return [x + r * Math.cos(a), y + r * Math.sin(a)];
    };
    const at = Float64Array.from(xy);
    const moves = [];
    const inserts = [];
    for (let k = 0; k < edits; ++k) {
      const i = Math.floor(rand() * n);
      const [x, y] = offset(at[2 * i], at[2 * i + 1]);
      let t0 = performance.now();
      throwIf(wasm.sessionMove(handle, ids[i], x, y));
      throwIf(wasm.sessionChanges(handle));
      moves.push(performance.now() - t0);
      at[2 * i] = x;
      at[2 * i + 1] = y;

      const j = Math.floor(rand() * n);
      const point = Float64Array.from(offset(at[2 * j], at[2 * j + 1]));
      t0 = performance.now();
      const added = throwIf(wasm.sessionInsert(handle, point));
      throwIf(wasm.sessionChanges(handle));
      inserts.push(performance.now() - t0);
      throwIf(wasm.sessionRemove(handle, added));
      throwIf(wasm.sessionChanges(handle));
    }
    return { move: distribution(moves), insert: distribution(inserts) };
  } finally {
    wasm.sessionDelete(handle);
  }
}

/**
 * Runs the benchmark and returns the report as lines of Markdown.
 * @param {object} o
 * @param {object} o.wasm the loaded module
 * @param {string} o.native path of the native CLI
 * @param {number[]} o.sizes
 * @param {string[]} o.algorithms local algorithms (a global one is timed with few edits)
 * @param {number} o.edits rounds per size
 * @param {(line: string) => void} [o.log] progress output
 */
export function editBenchmark({ wasm, native, sizes, algorithms, edits, log = console.error }) {
  wasm.benchmarkEdits(2e4, algorithms[0], {}, 200, 1); // warm-up: V8 tiers wasm up lazily
  const incremental = new Set(
    wasm
      .algorithms()
      .filter((a) => a.incremental)
      .map((a) => a.id),
  );
  const rows = [];
  for (const n of sizes) {
    for (const id of algorithms) {
      // A global algorithm recomputes everything per edit: a few rounds show it.
      const rounds = incremental.has(id) ? edits : Math.min(edits, 5);
      const repeats = n >= 1e6 ? 1 : 3;
      const line = execFileSync(
        native,
        [
          'bench-edits',
          '--sizes',
          String(n),
          '--algorithms',
          id,
          '--edits',
          String(rounds),
          '--repeats',
          String(repeats),
        ],
        { encoding: 'utf8' },
      );
      const nat = JSON.parse(line.trim());
      const web = wasm.benchmarkEdits(n, id, {}, rounds, repeats);
      if (web.error) throw new Error(`${id} at ${n}: ${web.error}`);
      const js = timeThroughJs(wasm, n, id, rounds, web.spacing);
      rows.push({ n, id, nat, web, js });
      log(
        `edits ${id} n=${n}: move median native ${nat.move.median.toFixed(4)} ms, wasm ${web.move.median.toFixed(4)} ms, via JS ${js.move.median.toFixed(4)} ms; from scratch wasm ${web.reconstructMilliseconds.toFixed(0)} ms`,
      );
    }
  }
  const f = (v) =>
    v >= 100 ? v.toFixed(0) : v >= 10 ? v.toFixed(1) : v >= 1 ? v.toFixed(2) : v.toFixed(3);
  const out = [
    `Edit benchmark: ${edits} rounds of (move by up to 0.3 spacing, insert one point within 0.3 spacing of a point, remove it) per size, each timed with its changes() call; from scratch = best reconstruct() of ${sizes.some((n) => n < 1e6) ? '3 runs (1 at 1e6)' : '1 run'}.`,
    '',
    '| algorithm | points | where | from scratch ms | load ms | move median ms | move p99 ms | insert median ms | insert p99 ms | remove median ms | remove p99 ms | from scratch / move median |',
    '|---|---:|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|',
  ];
  for (const { n, id, nat, web, js } of rows) {
    const size = n.toExponential(0).replace('+', '');
    const row = (where, t, scratch, load) =>
      `| ${id} | ${size} | ${where} | ${scratch === null ? '' : f(scratch)} | ${load === null ? '' : f(load)} | ` +
      `${f(t.move.median)} | ${f(t.move.p99)} | ${f(t.insert.median)} | ${f(t.insert.p99)} | ` +
      `${t.remove ? f(t.remove.median) : ''} | ${t.remove ? f(t.remove.p99) : ''} | ` +
      `${scratch === null ? '' : Math.round(scratch / t.move.median).toLocaleString('en-US')} |`;
    out.push(row('native', nat, nat.reconstructMilliseconds, nat.loadMilliseconds));
    out.push(
      row('wasm (loop in the module)', web, web.reconstructMilliseconds, web.loadMilliseconds),
    );
    out.push(row('wasm (calls from JS)', js, null, null));
  }
  // The default algorithm against the local one, per size: edit medians as a multiple of
  // CNCUR's (target 3x), p99 (target 16 ms at 1e5) and the load against one reconstruct()
  // (target 1.3x).
  const [first] = wasm.algorithms();
  for (const n of sizes) {
    const of = (id) => rows.find((r) => r.n === n && r.id === id);
    const auto = of(first.id);
    const local = of('cncur');
    if (!auto || !local || auto.id === local.id) continue;
    const size = n.toExponential(0).replace('+', '');
    for (const [where, a, c] of [
      ['native', auto.nat, local.nat],
      ['wasm', auto.web, local.web],
    ])
      out.push(
        '',
        `${first.id} against cncur at ${size}, ${where}: move ${(a.move.median / c.move.median).toFixed(1)}x, ` +
          `insert ${(a.insert.median / c.insert.median).toFixed(1)}x, remove ${(a.remove.median / c.remove.median).toFixed(1)}x ` +
          `its median; p99 move ${f(a.move.p99)} ms, insert ${f(a.insert.p99)} ms, remove ${f(a.remove.p99)} ms; ` +
          `load ${(a.loadMilliseconds / a.reconstructMilliseconds).toFixed(2)}x one reconstruct()`,
      );
  }
  return out;
}

// Standalone use.
if (process.argv[1] && path.resolve(process.argv[1]) === fileURLToPath(import.meta.url)) {
  const args = process.argv.slice(2);
  const option = (name, fallback) => {
    const i = args.indexOf(`--${name}`);
    return i >= 0 ? args[i + 1] : fallback;
  };
  const { default: createModule } = await import(
    path.join(root, 'web/src/core/generated/recurve.mjs')
  );
  const wasm = await createModule({
    wasmBinary: fs.readFileSync(path.join(root, 'web/src/core/generated/recurve.wasm')),
  });
  const lines = editBenchmark({
    wasm,
    native: path.resolve(root, option('native', 'build/native/recurve')),
    sizes: option('edit-sizes', '10000,100000,1000000').split(',').map(Number),
    algorithms: option('edit-algorithms', 'cncur,nn-crust,auto').split(','),
    edits: Number(option('edits', '1000')),
  });
  for (const line of lines) console.log(line);
}
