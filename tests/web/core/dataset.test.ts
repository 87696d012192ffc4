// The ground-truth dataset and metrics through the wasm module: the generator must give
// the app exactly the cases `recurve dataset` writes natively (libc++ and libstdc++ builds
// agree bit for bit), and evaluate() must score reconstructions as the CLI does.
import { execFileSync } from 'node:child_process';
import { existsSync, mkdtempSync, readFileSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { beforeAll, describe, expect, it } from 'vitest';
import type {
  DatasetCase,
  RawError as ModuleError,
  Score as Metrics,
} from '../../../web/src/core/types';
import { loadNodeModule } from '../helpers/wasmModule';

// The benchmark's part of the module, as these tests call it (raw replies, no wrapper).
interface BenchmarkModule {
  datasetClasses(): string[];
  generateDataset(seed: number): DatasetCase[] | ModuleError;
  evaluate(
    xy: Float64Array,
    edges: ArrayLike<number>,
    truth: ArrayLike<number>,
  ): Metrics | ModuleError;
  reconstruct(
    xy: Float64Array,
    algorithm: string,
    params: object,
  ): { edges: Uint32Array } | ModuleError;
}

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../../..');
// RECURVE_CLI names another build of the CLI (the mutation run's sandbox has none).
const cli = process.env.RECURVE_CLI ?? path.join(root, 'build/native/recurve');

let wasm: BenchmarkModule;
beforeAll(async () => {
  wasm = await loadNodeModule();
});

function cases(seed: number): DatasetCase[] {
  const out = wasm.generateDataset(seed);
  if (!Array.isArray(out)) throw new Error(out.error);
  return out;
}

function numbers(file: string): number[] {
  return readFileSync(file, 'utf8').trim().split(/\s+/).map(Number);
}

describe('dataset generator in wasm', () => {
  it('lists the feature classes', () => {
    expect(wasm.datasetClasses()).toEqual([
      'smooth',
      'open',
      'components',
      'corners',
      'crossings',
      'density',
      'noise',
      'outliers',
      'crossings-between',
      'crossings-uneven',
      'junctions-short',
      'crossings-noisy',
      'crossings-between-noisy',
    ]);
  });

  it.skipIf(!existsSync(cli))('matches the native CLI bit for bit', () => {
    const seed = 4;
    const dir = mkdtempSync(path.join(tmpdir(), 'recurve-dataset-'));
    try {
      execFileSync(cli, ['dataset', dir, '--seed', String(seed)], { stdio: 'ignore' });
      const index = JSON.parse(readFileSync(path.join(dir, 'index.json'), 'utf8')) as {
        cases: { name: string }[];
      };
      const generated = cases(seed);
      expect(generated.map((c) => c.name)).toEqual(index.cases.map((c) => c.name));
      for (const c of generated) {
        // The files hold the shortest decimal that reads back as the same double.
        expect(Array.from(c.xy), c.name).toEqual(numbers(path.join(dir, `${c.name}.xy`)));
        expect(Array.from(c.truth), c.name).toEqual(numbers(path.join(dir, `${c.name}.gt`)));
      }
    } finally {
      rmSync(dir, { recursive: true, force: true });
    }
  });

  it('is deterministic for a seed and rejects a bad seed', () => {
    const a = cases(9);
    const b = cases(9);
    expect(a.length).toBeGreaterThan(100);
    expect(a[10].xy).toEqual(b[10].xy);
    expect(cases(10)[10].xy).not.toEqual(a[10].xy);
    expect(wasm.generateDataset(-1)).toHaveProperty('error');
    expect(wasm.generateDataset(1.5)).toHaveProperty('error');
  });
});

describe('evaluate in wasm', () => {
  it('scores the truth itself as exact and a reconstruction of a dense circle', () => {
    const circle = cases(1).find((c) => c.name === 'smooth-circle-dense')!;
    const self = wasm.evaluate(circle.xy, circle.truth, circle.truth) as Metrics;
    expect(self).toMatchObject({ exact: true, f1: 1, hausdorff: 0, rms: 0, manifold: true });
    const result = wasm.reconstruct(circle.xy, 'cncur', {});
    if ('error' in result) throw new Error(result.error);
    expect((wasm.evaluate(circle.xy, result.edges, circle.truth) as Metrics).exact).toBe(true);
  });

  it('gives the known recall for a missing edge and reports bad indices', () => {
    const square = new Float64Array([0, 0, 1, 0, 1, 1, 0, 1]);
    const m = wasm.evaluate(square, [1, 2, 2, 3, 0, 3], [0, 1, 1, 2, 2, 3, 0, 3]) as Metrics;
    expect(m.exact).toBe(false);
    expect(m.recall).toBe(0.75);
    expect(m.precision).toBe(1);
    expect(m.openEnds).toBe(2);
    expect(wasm.evaluate(square, [0, 9], [0, 1])).toHaveProperty('error');
  });
});
