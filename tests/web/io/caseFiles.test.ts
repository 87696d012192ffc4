// Cases with ground truth in files: the app's JSON case file and the .xy + .gt pair that
// `recurve eval --truth` reads. Round trips, errors that name the file, line or entry,
// and agreement with the native CLI in both directions.
import { execFileSync } from 'node:child_process';
import { mkdtempSync, readFileSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { beforeAll, describe, expect, it } from 'vitest';
import type { Engine } from '../../../web/src/core/engine';
import type { Score } from '../../../web/src/core/types';
import {
  exportCaseJSON,
  exportTruthEdges,
  parseCaseJSON,
  parseCasePair,
  parseTruthFile,
} from '../../../web/src/io/caseFiles';
import { exportXY, FileFormatError } from '../../../web/src/io/files';
import { loadEngine } from '../helpers/wasmModule';

const root = fileURLToPath(new URL('../../..', import.meta.url));
// RECURVE_CLI names another build of the CLI (the mutation run's sandbox has none).
const cli = process.env.RECURVE_CLI ?? join(root, 'build/native/recurve');

let engine: Engine;
beforeAll(async () => {
  engine = await loadEngine();
});

/** A noisy open arc and a closed loop: a drawing whose reconstruction is not exact. */
function drawing(): Float64Array {
  const values: number[] = [];
  for (let k = 0; k < 60; ++k) {
    const t = (Math.PI * k) / 59;
    values.push(Math.cos(t) * (1 + 0.04 * Math.sin(37 * k)), Math.sin(t) + 0.03 * Math.cos(91 * k));
  }
  for (let k = 0; k < 30; ++k) {
    const t = (2 * Math.PI * k) / 30;
    values.push(3 + 0.5 * Math.cos(t), 0.5 * Math.sin(t));
  }
  return Float64Array.from(values);
}

/** Truth drawn by hand: the arc as a path, the loop as a cycle, given in any order. */
function truth(): Uint32Array {
  const pairs: number[] = [];
  for (let k = 59; k > 0; --k) pairs.push(k, k - 1);
  for (let k = 0; k < 30; ++k) pairs.push(60 + k, 60 + ((k + 1) % 30));
  return Uint32Array.from(pairs);
}

function sortedPairs(flat: Uint32Array): string[] {
  const out: string[] = [];
  for (let k = 0; k < flat.length; k += 2) {
    out.push(`${Math.min(flat[k], flat[k + 1])} ${Math.max(flat[k], flat[k + 1])}`);
  }
  return out.sort();
}

function thrown(run: () => unknown): FileFormatError {
  try {
    run();
  } catch (error) {
    if (error instanceof FileFormatError) return error;
    throw error;
  }
  throw new Error('nothing was thrown');
}

/** The message parseCaseJSON refuses a case file 'c.json' of these points and truth with. */
function caseError(points: unknown[][], truth: unknown[][]): string {
  const text = JSON.stringify({ format: 'recurve-case', version: 1, points, truth });
  return thrown(() => parseCaseJSON('c.json', text)).message;
}

const scoreFields = (s: Partial<Score>) => ({
  exact: s.exact,
  edges: s.edges,
  truthEdges: s.truthEdges,
  components: s.components,
  truthComponents: s.truthComponents,
  cycles: s.cycles,
  truthCycles: s.truthCycles,
  topologyCorrect: s.topologyCorrect,
});

describe('case files', () => {
  it('round-trip points and truth through JSON bit for bit', () => {
    const xy = drawing();
    const text = exportCaseJSON({ name: 'arc and loop', xy, truth: truth() });
    const back = parseCaseJSON('case.json', text);
    expect(back.name).toBe('arc and loop');
    expect(back.xy).toEqual(xy);
    expect(sortedPairs(back.truth)).toEqual(sortedPairs(truth()));
  });

  it('round-trip through the .xy + .gt pair, named after the points file', () => {
    const xy = drawing();
    const back = parseCasePair(
      { name: 'folder/arc.xy', text: exportXY(xy) },
      { name: 'arc.gt', text: exportTruthEdges(truth()) },
    );
    expect(back.name).toBe('arc');
    expect(back.xy).toEqual(xy);
    expect(sortedPairs(back.truth)).toEqual(sortedPairs(truth()));
  });

  it('read truth files as the CLI does: comments, blank lines, commas, CRLF', () => {
    const text = '# truth\r\n\r\n0 1\r\n2,1\r\n  3\t0  \r\n';
    expect(Array.from(parseTruthFile('t.gt', text, 4))).toEqual([0, 1, 1, 2, 0, 3]);
  });

  it('refuse truth that does not fit, naming file and line or entry', () => {
    expect(thrown(() => parseTruthFile('t.gt', '0 1\n1 7\n', 5)).message).toBe(
      't.gt:2: edge 1 7 names point 7, but there are 5 points',
    );
    expect(thrown(() => parseTruthFile('t.gt', '0 1\n2 2\n', 5)).message).toMatch(/^t\.gt:2: /);
    expect(thrown(() => parseTruthFile('t.gt', '0 1 2\n', 5)).message).toMatch(
      /^t\.gt:1: .*3 fields/,
    );
    expect(thrown(() => parseTruthFile('t.gt', '0 -1\n', 5)).message).toMatch(/^t\.gt:1: /);
    expect(
      caseError(
        [
          [0, 0],
          [1, 1],
        ],
        [[0, 2]],
      ),
    ).toBe('c.json: truth[0]: edge 0 2 names point 2, but there are 2 points');
    expect(
      caseError(
        [
          [0, 0],
          [1, '1'],
        ],
        [],
      ),
    ).toMatch(/points\[1\]/);
    expect(
      caseError(
        [
          [0, 0],
          [1, 1e151],
        ],
        [],
      ),
    ).toMatch(/points\[1\] .* beyond/);
    expect(thrown(() => parseCaseJSON('c.json', '{"format":"recurve-curves"}')).message).toMatch(
      /not a Recurve case file/,
    );
    expect(thrown(() => parseCaseJSON('c.json', '{')).message).toMatch(/^c\.json: not JSON/);
  });

  it('exported from the app, are scored by `recurve eval --truth` as the app scores them', () => {
    const dir = mkdtempSync(join(tmpdir(), 'recurve-case-'));
    const xy = drawing();
    writeFileSync(join(dir, 'case.xy'), exportXY(xy));
    writeFileSync(join(dir, 'case.gt'), exportTruthEdges(truth()));
    for (const algorithm of ['auto', 'cncur', 'crust']) {
      const output = execFileSync(
        cli,
        [
          'eval',
          '--truth',
          join(dir, 'case.gt'),
          '--algorithm',
          algorithm,
          '--format',
          'json',
          join(dir, 'case.xy'),
        ],
        { encoding: 'utf8' },
      );
      const fromCli = (JSON.parse(output) as { cases: Score[] }).cases[0];
      const result = engine.reconstruct(xy, { algorithm, params: {} });
      const inApp = engine.evaluate(xy, result.edges, truth());
      expect(scoreFields(fromCli), algorithm).toEqual(scoreFields(inApp));
      // The CLI prints ten significant digits.
      for (const field of ['precision', 'recall', 'f1', 'hausdorff'] as const) {
        expect(fromCli[field], `${algorithm} ${field}`).toBeCloseTo(inApp[field], 9);
      }
    }
  });

  it("from the CLI's dataset, open with the points, truth and score of the core's case", () => {
    const dir = mkdtempSync(join(tmpdir(), 'recurve-dataset-'));
    execFileSync(cli, ['dataset', dir, '--seed', '1']);
    const cases = engine.generateDataset(1);
    for (const name of ['open-spiral-sparse', 'corners-star5-dense', 'noise-high-annulus-dense']) {
      const expected = cases.find((c) => c.name === name);
      expect(expected, name).toBeDefined();
      const opened = parseCasePair(
        { name: `${name}.xy`, text: readFileSync(join(dir, `${name}.xy`), 'utf8') },
        { name: `${name}.gt`, text: readFileSync(join(dir, `${name}.gt`), 'utf8') },
      );
      expect(opened.xy, name).toEqual(expected!.xy);
      expect(sortedPairs(opened.truth), name).toEqual(sortedPairs(expected!.truth));
    }
  });
});
