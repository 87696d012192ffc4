// The native CLI and the wasm module must give identical edges on the same inputs: the
// same C++ core, two compilers and two standard libraries. Run on the vendored real point
// sets and on the generated benchmark cases, for every registered algorithm.
import { execFileSync } from 'node:child_process';
import { mkdtempSync, readdirSync, readFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { beforeAll, describe, expect, it } from 'vitest';
import type { Engine } from '../../../web/src/core/engine';
import { loadEngine } from '../helpers/wasmModule';

const root = fileURLToPath(new URL('../../..', import.meta.url));
// RECURVE_CLI names another build of the CLI (as in the other tests that run it).
const cli = process.env.RECURVE_CLI ?? join(root, 'build/native/recurve');
const realDir = join(root, 'tests/data/real');

let engine: Engine;
beforeAll(async () => {
  engine = await loadEngine();
});

/** Parses the CLI's text format (x y per line, whitespace or comma, # comments). */
function parseXY(text: string): Float64Array {
  const values: number[] = [];
  for (const line of text.split(/\r?\n/)) {
    const t = line.trim();
    if (!t || t.startsWith('#')) continue;
    const [x, y] = t.split(/[\s,]+/).map(Number);
    values.push(x, y);
  }
  return Float64Array.from(values);
}

function cliEdges(file: string, algorithm: string, params: Record<string, number>): string {
  const flags = Object.entries(params).flatMap(([k, v]) => [`--${k}`, String(v)]);
  return execFileSync(cli, ['reconstruct', '--algorithm', algorithm, ...flags, file], {
    encoding: 'utf8',
    maxBuffer: 64 << 20,
  });
}

function wasmEdges(xy: Float64Array, algorithm: string, params: Record<string, number>): string {
  const { edges } = engine.reconstruct(xy, { algorithm, params });
  let out = '';
  for (let k = 0; k < edges.length; k += 2) out += `${edges[k]} ${edges[k + 1]}\n`;
  return out;
}

function compareOn(file: string) {
  const xy = parseXY(readFileSync(file, 'utf8'));
  for (const { id, params, capabilities } of engine.algorithms()) {
    // An algorithm whose result depends on memory order does not give the same output in
    // the native and the wasm build (CGAL's optimal-transport simplification, seen on
    // bot.txt and Monitor0.txt); its results are checked for well-formedness elsewhere
    // (baselines_test).
    if (capabilities.dependsOnOrder) continue;
    const settings: Record<string, number>[] = [{}];
    // Optional parameters (e.g. CNCUR's delta) are also compared switched on.
    const optional = params.filter((p) => p.optional);
    if (optional.length)
      settings.push(Object.fromEntries(optional.map((p) => [p.name, p.defaultValue])));
    for (const p of settings) {
      const native = cliEdges(file, id, p);
      const web = wasmEdges(xy, id, p);
      const what = `${id} ${JSON.stringify(p)} on ${file}`;
      // Alpha included: its samples are scaled by a power of two (no libm call, whose last
      // bit differs between the builds) and inserted in an order of their own (not CGAL's
      // spatial sort, which differs between the standard libraries), so both builds
      // compute the same alpha values.
      expect(web, what).toBe(native);
    }
  }
}

describe('CLI and wasm agree', () => {
  it('on every vendored real point set, for every algorithm', () => {
    const files = readdirSync(realDir).filter((f) => /\.(txt|xy)$/.test(f));
    expect(files.length).toBeGreaterThan(10);
    for (const f of files) compareOn(join(realDir, f));
  }, 300_000);

  it('on generated benchmark cases (corners, crossings, noise), for every algorithm', () => {
    const dir = mkdtempSync(join(tmpdir(), 'recurve-parity-'));
    execFileSync(cli, ['dataset', dir, '--seed', '3']);
    const cases = readdirSync(dir).filter((f) => f.endsWith('.xy'));
    expect(cases.length).toBeGreaterThan(50);
    for (const f of cases) compareOn(join(dir, f));
  }, 300_000);
});
