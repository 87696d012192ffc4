// The errors layer's split of a result against the truth: correct, missing and extra
// edges, with the sizes of the core's score and independent of order and orientation.
import { beforeAll, describe, expect, it } from 'vitest';
import type { Engine } from '../../../web/src/core/engine';
import { classifyEdges } from '../../../web/src/model/edgeErrors';
import { findExample } from '../../../web/src/editor/examples';
import { loadEngine } from '../helpers/wasmModule';

let engine: Engine;
beforeAll(async () => {
  engine = await loadEngine();
});

/** Flat pairs as a set of "a-b" strings with a < b. */
const pairs = (edges: Uint32Array) => {
  const out = new Set<string>();
  for (let k = 0; k + 1 < edges.length; k += 2) {
    const [a, b] = [edges[k], edges[k + 1]].sort((x, y) => x - y);
    out.add(`${a}-${b}`);
  }
  return out;
};

describe('classifyEdges', () => {
  it('splits a square with one diagonal too many and one side missing', () => {
    const xy = Float64Array.from([0, 0, 1, 0, 1, 1, 0, 1]);
    const truth = Uint32Array.from([0, 1, 1, 2, 2, 3, 3, 0]);
    const result = Uint32Array.from([1, 0, 1, 2, 2, 3, 0, 2]);
    const e = classifyEdges(xy, result, truth);
    expect(pairs(e.correct)).toEqual(new Set(['0-1', '1-2', '2-3']));
    expect(pairs(e.missing)).toEqual(new Set(['0-3']));
    expect(pairs(e.extra)).toEqual(new Set(['0-2']));
  });

  it('counts an edge once whatever its direction or repetition, and a duplicate point as its first', () => {
    // Point 3 repeats point 0 (-0 equals 0): an edge to it is an edge to point 0.
    const xy = Float64Array.from([0, 0, 1, 0, 0, 1, -0, 0]);
    const truth = Uint32Array.from([0, 1, 1, 2, 2, 0]);
    const result = Uint32Array.from([1, 0, 0, 1, 2, 1, 2, 3]);
    const e = classifyEdges(xy, result, truth);
    expect(pairs(e.correct)).toEqual(new Set(['0-1', '1-2', '0-2']));
    expect(e.missing.length).toBe(0);
    expect(e.extra.length).toBe(0);
  });

  it('has the sizes of the core score for every algorithm on an example with truth', () => {
    const { xy, truth } = findExample('corners')!.build();
    for (const info of engine.algorithms()) {
      const r = engine.reconstruct(xy, { algorithm: info.id });
      const score = engine.evaluate(xy, r.edges, truth);
      const e = classifyEdges(xy, r.edges, truth, r.stats.duplicatesMerged > 0);
      expect(e.correct.length / 2, info.id).toBe(score.matchedEdges);
      expect(e.missing.length / 2, info.id).toBe(score.truthEdges - score.matchedEdges);
      expect(e.extra.length / 2, info.id).toBe(score.edges - score.matchedEdges);
    }
  });

  it('gives the same edges, renamed, when the points are given in another order', () => {
    const { xy, truth } = findExample('spiral')!.build();
    const r = engine.reconstruct(xy, { algorithm: 'cncur' }); // closes the spiral: extra edges
    const n = xy.length / 2;
    const order = Array.from({ length: n }, (_, i) => (i * 37) % n); // a permutation (n = 150)
    const where = new Uint32Array(n);
    order.forEach((old, k) => (where[old] = k));
    const xy2 = new Float64Array(2 * n);
    order.forEach((old, k) => xy2.set([xy[2 * old], xy[2 * old + 1]], 2 * k));
    const rename = (edges: Uint32Array) => edges.map((i) => where[i]);
    const a = classifyEdges(xy, r.edges, truth);
    const b = classifyEdges(xy2, rename(r.edges), rename(truth));
    expect(a.extra.length).toBeGreaterThan(0);
    expect(pairs(b.correct)).toEqual(pairs(rename(a.correct)));
    expect(pairs(b.missing)).toEqual(pairs(rename(a.missing)));
    expect(pairs(b.extra)).toEqual(pairs(rename(a.extra)));
  });

  it('leaves out loops and edges past the points, and lists each pair ascending, by its smaller end', () => {
    const xy = Float64Array.from([0, 0, 1, 0, 2, 0, 3, 0]);
    const truth = Uint32Array.from([3, 2, 1, 0, 2, 1, 0, 4, 4, 5]);
    const result = Uint32Array.from([2, 3, 3, 1, 1, 1, 0, 1, 9, 0, 2, 2]);
    const e = classifyEdges(xy, result, truth);
    expect([...e.correct]).toEqual([0, 1, 2, 3]);
    expect([...e.extra]).toEqual([1, 3]);
    expect([...e.missing]).toEqual([1, 2]);
  });

  it('agrees with a plain set comparison on random points with many duplicates', () => {
    let seed = 99;
    const next = () => (seed = (Math.imul(seed, 1103515245) + 12345) >>> 0) / 2 ** 32;
    for (let trial = 0; trial < 200; ++trial) {
      const n = 1 + Math.floor(next() * 40);
      // Coordinates from a 4 x 4 grid, some written as -0: duplicates are common.
      const xy = new Float64Array(2 * n);
      for (let k = 0; k < 2 * n; ++k) {
        const v = Math.floor(next() * 4);
        xy[k] = v === 0 && next() < 0.5 ? -0 : v;
      }
      const randomEdges = () => {
        const m = Math.floor(next() * 60);
        const out = new Uint32Array(2 * m);
        for (let k = 0; k < 2 * m; ++k) out[k] = Math.floor(next() * (n + 2));
        return out;
      };
      const result = randomEdges();
      const truth = randomEdges();
      const firstOf = (i: number) => {
        for (let j = 0; j < i; ++j)
          if (xy[2 * j] === xy[2 * i] && xy[2 * j + 1] === xy[2 * i + 1]) return j;
        return i;
      };
      const keyed = (edges: Uint32Array) => {
        const out = new Set<string>();
        for (let k = 0; k < edges.length; k += 2) {
          if (edges[k] >= n || edges[k + 1] >= n) continue;
          const a = firstOf(edges[k]);
          const b = firstOf(edges[k + 1]);
          if (a !== b) out.add(a < b ? `${a}-${b}` : `${b}-${a}`);
        }
        return out;
      };
      const mine = keyed(result);
      const theirs = keyed(truth);
      const e = classifyEdges(xy, result, truth);
      const context = `trial ${trial}`;
      expect(pairs(e.correct), context).toEqual(new Set([...mine].filter((k) => theirs.has(k))));
      expect(pairs(e.extra), context).toEqual(new Set([...mine].filter((k) => !theirs.has(k))));
      expect(pairs(e.missing), context).toEqual(new Set([...theirs].filter((k) => !mine.has(k))));
      expect(e.correct.length + e.extra.length, context).toBe(2 * mine.size);
      expect(e.correct.length + e.missing.length, context).toBe(2 * theirs.size);
    }
  });
});
