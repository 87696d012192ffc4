// The errors layer's split of a result against the truth: correct, missing and extra
// edges, with the sizes of the core's score and independent of order and orientation.
import { beforeAll, describe, expect, it } from 'vitest';
import type { Engine } from '../../web/src/core/engine';
import { classifyEdges } from '../../web/src/model/edgeErrors';
import { findExample } from '../../web/src/editor/examples';
import { loadEngine } from './wasmModule';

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
});
