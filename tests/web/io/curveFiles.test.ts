// Curves as JSON between the CLI and the app, with the real CLI: what
// `recurve reconstruct --format json` writes opens in the app with the point file it was
// made from (its edges as the drawing's truth), and the app's "Curves (JSON)" export is
// the CLI's document for the same points with the points and options added, so whatever
// reads the one reads the other. The app's reader refuses what it cannot place, naming
// the file and the entry.
import { execFileSync, spawnSync } from 'node:child_process';
import { mkdtempSync, readFileSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { beforeAll, describe, expect, it } from 'vitest';
import type { Engine } from '../../../web/src/core/engine';
import {
  exportCurvesJSON,
  parseCurvesJSON,
  parseCurvesPair,
  parseJSONDrawing,
} from '../../../web/src/io/curveFiles';
import { exportCaseJSON } from '../../../web/src/io/caseFiles';
import { exportXY, FileFormatError, parsePointFile } from '../../../web/src/io/files';
import { loadEngine } from '../helpers/wasmModule';

const root = fileURLToPath(new URL('../../..', import.meta.url));
// RECURVE_CLI names another build of the CLI (as in the other tests that run it).
const cli = process.env.RECURVE_CLI ?? join(root, 'build/native/recurve');
const real = (name: string) => join(root, 'tests/data/real', name);

let engine: Engine;
beforeAll(async () => {
  engine = await loadEngine();
});

function run(args: string[]): string {
  return execFileSync(cli, args, { encoding: 'utf8', maxBuffer: 64 << 20 });
}

/** The CLI's `i j` edge lines as flat pairs. */
function edgeLines(text: string): number[] {
  return text
    .trim()
    .split('\n')
    .flatMap((line) => line.split(' ').map(Number));
}

function thrown(call: () => unknown): FileFormatError {
  try {
    call();
  } catch (error) {
    if (error instanceof FileFormatError) return error;
    throw error;
  }
  throw new Error('nothing was thrown');
}

interface CliDocument {
  edges: [number, number][];
  polylines: { closed: boolean; indices: number[] }[];
  outliers: number[];
  stats: Record<string, number>;
  warnings: string[];
}

/** A noisy ring with two stray points, on which auto orders along a proxy and leaves the
 * strays out. */
function noisyRing(): Float64Array {
  const xy: number[] = [];
  for (let k = 0; k < 300; ++k) {
    const t = (2 * Math.PI * k) / 300;
    const r = 1 + 0.02 * Math.sin(37 * k);
    xy.push(r * Math.cos(t), r * Math.sin(t));
  }
  xy.push(0.1, 0.2, -0.2, 0.05);
  return Float64Array.from(xy);
}

describe("the CLI's JSON in the app", () => {
  it('opens with its point file: the points of the file, the edges of the CLI', () => {
    const dir = mkdtempSync(join(tmpdir(), 'recurve-curves-'));
    writeFileSync(join(dir, 'ring.xy'), exportXY(noisyRing()));
    const inputs = [real('Keyboard0.txt'), real('apple_2percent_noise.txt'), join(dir, 'ring.xy')];
    for (const file of inputs) {
      for (const extra of [[], ['--stages'], ['--algorithm', 'cncur', '--delta', '1.8']]) {
        const json = run(['reconstruct', '--format', 'json', ...extra, file]);
        const edges = run(['reconstruct', ...extra.filter((a) => a !== '--stages'), file]);
        const text = readFileSync(file, 'utf8');
        const opened = parseCurvesPair({ name: file, text }, { name: 'curves.json', text: json });
        const what = `${file} ${extra.join(' ')}`;
        expect([...opened.xy], what).toEqual([...parsePointFile(file, text).xy]);
        expect([...opened.truth], what).toEqual(edgeLines(edges));
        expect(opened.truth.length, what).toBeGreaterThan(0);
      }
    }
    // The noisy apple's document carries a proxy, the ring's outliers: the reader passes
    // over both.
    const documentOf = (file: string) =>
      JSON.parse(run(['reconstruct', '--format', 'json', file])) as CliDocument & {
        proxy?: unknown;
      };
    expect(documentOf(real('apple_2percent_noise.txt')).proxy).toBeDefined();
    expect(documentOf(join(dir, 'ring.xy')).outliers.length).toBeGreaterThan(0);
  });

  it('alone, or with the wrong points, is refused saying what it needs', () => {
    const file = real('Cup0.txt');
    const json = run(['reconstruct', '--format', 'json', file]);
    expect(thrown(() => parseJSONDrawing('cup.json', json)).message).toMatch(
      /^cup\.json: holds curves over point indices but not the points .*: import it together with the point file/,
    );
    const other = readFileSync(real('Circle0.txt'), 'utf8');
    expect(
      thrown(() =>
        parseCurvesPair({ name: 'circle.txt', text: other }, { name: 'cup.json', text: json }),
      ).message,
    ).toMatch(
      /^cup\.json: the curves were reconstructed from \d+ points, but circle\.txt holds \d+$/,
    );
  });
});

describe("the app's curves export and the CLI", () => {
  it("is the CLI's document for the same points, with the points and options added", () => {
    const dir = mkdtempSync(join(tmpdir(), 'recurve-export-'));
    const inputs: [string, Float64Array][] = [
      ['keyboard', parsePointFile('k.txt', readFileSync(real('Keyboard0.txt'), 'utf8')).xy],
      ['ring', noisyRing()],
    ];
    for (const [name, xy] of inputs) {
      for (const [algorithm, params] of [
        ['auto', {}],
        ['cncur', { delta: 1.8 }],
      ] as [string, Record<string, number>][]) {
        const file = join(dir, `${name}.xy`);
        writeFileSync(file, exportXY(xy));
        const flags = Object.entries(params).flatMap(([k, v]) => [`--${k}`, String(v)]);
        const fromCli = JSON.parse(
          run(['reconstruct', '--format', 'json', '--algorithm', algorithm, ...flags, file]),
        ) as CliDocument;
        const result = engine.reconstruct(xy, { algorithm, params });
        const exported = JSON.parse(
          exportCurvesJSON(xy, result, { algorithm, params }),
        ) as CliDocument & { points: [number, number][]; algorithm: string };
        const what = `${name} ${algorithm}`;
        const timeless = (stats: Record<string, number>) => ({ ...stats, milliseconds: 0 });
        expect(exported.edges, what).toEqual(fromCli.edges);
        expect(
          exported.polylines.map(({ closed, indices }) => ({ closed, indices })),
          what,
        ).toEqual(fromCli.polylines);
        expect(exported.outliers, what).toEqual(fromCli.outliers);
        expect(timeless(exported.stats), what).toEqual(timeless(fromCli.stats));
        expect(exported.warnings, what).toEqual(fromCli.warnings);
        // Every field of the CLI's is there, so a reader of the CLI's JSON reads this.
        for (const key of Object.keys(fromCli).filter((k) => k !== 'proxy'))
          expect(exported, `${what}: ${key}`).toHaveProperty(key);
        // And it reopens in the app as the same points with its curves as the truth.
        const reopened = parseJSONDrawing(`${name}.json`, JSON.stringify(exported));
        expect([...reopened.xy]).toEqual([...xy]);
        expect([...reopened.truth]).toEqual([...result.edges]);
      }
    }
  });

  it('reads back in the CLI: `recurve reconstruct` of the export gives the same curves', () => {
    const dir = mkdtempSync(join(tmpdir(), 'recurve-readback-'));
    const xy = parsePointFile('m.txt', readFileSync(real('Mouse0.txt'), 'utf8')).xy;
    for (const [algorithm, params] of [
      ['auto', {}],
      ['cncur', { delta: 1.8 }],
      ['crust', {}],
    ] as [string, Record<string, number>][]) {
      const result = engine.reconstruct(xy, { algorithm, params });
      const file = join(dir, `${algorithm}.json`);
      writeFileSync(file, exportCurvesJSON(xy, result, { algorithm, params }));
      const flags = Object.entries(params).flatMap(([k, v]) => [`--${k}`, String(v)]);
      const edges = run(['reconstruct', '--algorithm', algorithm, ...flags, file]);
      expect(edgeLines(edges), algorithm).toEqual([...result.edges]);
      // `recurve eval --truth` reads it as the points too: its own curves score exact.
      if (flags.length > 0) continue;
      writeFileSync(join(dir, 'truth.gt'), edges);
      const args = ['eval', '--truth', join(dir, 'truth.gt'), '--algorithm', algorithm];
      const scored = JSON.parse(run([...args, '--format', 'json', file])) as {
        cases: { exact: boolean }[];
      };
      expect(scored.cases[0].exact, algorithm).toBe(true);
    }
    // The CLI's own JSON has no points: it says what it needs, naming the file.
    const own = join(dir, 'cli.json');
    writeFileSync(own, run(['reconstruct', '--format', 'json', real('Mouse0.txt')]));
    const refused = spawnSync(cli, ['reconstruct', own], { encoding: 'utf8' });
    expect(refused.status).toBe(2);
    expect(refused.stderr).toBe(
      `${own}:1: a JSON point file needs "points": [[x, y], ...], as the app writes them\n`,
    );
  });

  it('reads an export from before it wrote "edges", by the polylines', () => {
    const xy = Float64Array.of(0, 0, 1, 0, 1, 1, 0, 1, 5, 5, 6, 5);
    const old = {
      format: 'recurve-curves',
      version: 1,
      algorithm: 'cncur',
      params: {},
      points: [...Array(6).keys()].map((i) => [xy[2 * i], xy[2 * i + 1]]),
      polylines: [
        { closed: true, indices: [0, 1, 2, 3], points: [] },
        { closed: false, indices: [4, 5], points: [] },
      ],
      stats: { points: 6, duplicatesMerged: 0, edges: 5, curves: 2, milliseconds: 1 },
    };
    const opened = parseCurvesJSON('old.json', JSON.stringify(old));
    expect([...opened.truth]).toEqual([0, 1, 1, 2, 2, 3, 0, 3, 4, 5]);
    // A case file still opens as a case.
    const c = parseJSONDrawing(
      'c.json',
      exportCaseJSON({ name: 'c', xy, truth: Uint32Array.of(0, 1) }),
    );
    expect([...c.truth]).toEqual([0, 1]);
  });

  it('refuses curves that do not fit their points, naming the entry', () => {
    const doc = (fields: object) =>
      JSON.stringify({
        format: 'recurve-curves',
        version: 1,
        points: [
          [0, 0],
          [1, 1],
        ],
        ...fields,
      });
    const error = (fields: object) => thrown(() => parseJSONDrawing('d.json', doc(fields))).message;
    expect(error({ polylines: [], edges: [[0, 2]] })).toMatch(
      /^d\.json: edges\[0\]: edge 0 2 names point 2, but there are 2 points/,
    );
    expect(error({ polylines: [{ closed: true, indices: [0, 7] }] })).toMatch(
      /^d\.json: polylines\[0\]\.indices\[1\]: 7 is not the index of one of the 2 points/,
    );
    expect(error({ polylines: [{ indices: [0] }] })).toMatch(
      /polylines\[0\] must be \{closed, indices\}/,
    );
    expect(error({ version: 2, polylines: [] })).toMatch(/curves file version 2 is not 1/);
    expect(thrown(() => parseJSONDrawing('e.json', '[1, 2]')).message).toBe(
      'e.json: not a JSON object',
    );
  });
});
