// The one definition of the counts (model/shape.ts): curves closed and open, pieces (lone
// points included, outliers and merged duplicates not), loops as the cycle rank, and the
// pieces that branch. On real results the pieces and loops are the core's score's, so the
// status bar, the score panel and the results table can no longer disagree (the noisy
// circle with CNCUR said "23 curves · 6 closed" beside "12 pieces, 8 loops").
import { beforeAll, describe, expect, it } from 'vitest';
import type { Engine } from '../../../web/src/core/engine';
import { findExample } from '../../../web/src/editor/examples';
import { describeResult, formatScore } from '../../../web/src/model/format';
import { curveCounts, shapeOf, type ShapeSource } from '../../../web/src/model/shape';
import { presetParams } from '../helpers/registry';
import { loadEngine } from '../helpers/wasmModule';

function graph(points: number, edges: number[], closed: boolean[] = []): ShapeSource {
  return {
    edges: Uint32Array.from(edges),
    polylines: closed.map((c) => ({ closed: c })),
    stats: { points, duplicatesMerged: 0 },
  };
}

describe('shapeOf', () => {
  it('counts a path and a cycle as one piece each, with no loop and one', () => {
    expect(shapeOf(graph(3, [0, 1, 1, 2], [false]))).toMatchObject({
      curves: 1,
      closed: 0,
      open: 1,
      pieces: 1,
      loops: 0,
      paths: 1,
      cycles: 0,
      branching: 0,
      lonePoints: 0,
    });
    expect(shapeOf(graph(3, [0, 1, 0, 2, 1, 2], [true]))).toMatchObject({
      pieces: 1,
      loops: 1,
      paths: 0,
      cycles: 1,
      branching: 0,
    });
  });

  it('counts a theta as one branching piece with two loops and three open curves', () => {
    // Junctions 0 and 1, joined three ways: directly, through 2, through 3 and 4.
    const theta = shapeOf(graph(5, [0, 1, 0, 2, 1, 2, 0, 3, 3, 4, 1, 4], [false, false, false]));
    expect(theta).toMatchObject({ curves: 3, closed: 0, open: 3 });
    expect(theta).toMatchObject({ pieces: 1, loops: 2, paths: 0, cycles: 0, branching: 1 });
  });

  it('counts a point with no edge as a lone piece, but not an outlier or a merged copy', () => {
    const r = graph(6, [0, 1], [false]);
    expect(shapeOf(r)).toMatchObject({ pieces: 5, lonePoints: 4 });
    expect(shapeOf({ ...r, outliers: Uint32Array.of(4, 5) })).toMatchObject({
      pieces: 3,
      lonePoints: 2,
    });
    expect(
      shapeOf({ ...r, outliers: Uint32Array.of(5), stats: { points: 6, duplicatesMerged: 2 } }),
    ).toMatchObject({ pieces: 2, lonePoints: 1 });
    expect(shapeOf(graph(0, []))).toMatchObject({ curves: 0, pieces: 0, loops: 0 });
  });

  it('adds up: each piece is a path, a cycle, a branching piece or a lone point', () => {
    const r = shapeOf(graph(9, [0, 1, 1, 2, 3, 4, 4, 5, 3, 5, 5, 6, 7, 5], [false, true, false]));
    expect(r.paths + r.cycles + r.branching + r.lonePoints).toBe(r.pieces);
    expect(r).toMatchObject({ pieces: 3, loops: 1, paths: 1, branching: 1, lonePoints: 1 });
  });

  it('counts closed and open curves from the polylines', () => {
    expect(curveCounts([{ closed: true }, { closed: false }, { closed: true }])).toEqual({
      curves: 3,
      closed: 2,
      open: 1,
    });
  });
});

describe('the counts agree with the score', () => {
  let engine: Engine;
  beforeAll(async () => {
    engine = await loadEngine();
  });

  it('on the noisy circle with CNCUR: the status bar says the pieces and loops the score does', () => {
    const example = findExample('noise')!;
    const { xy, truth } = example.build();
    const r = engine.reconstruct(xy, { algorithm: 'cncur', params: presetParams('cncur') });
    const score = engine.evaluate(xy, r.edges, truth);
    const shape = shapeOf(r);
    expect(shape.pieces).toBe(score.components);
    expect(shape.loops).toBe(score.cycles);
    // More curves than pieces, and fewer closed curves than loops: pieces that branch,
    // which the status bar says.
    expect(shape.curves).toBeGreaterThan(shape.pieces);
    expect(shape.branching).toBeGreaterThan(0);
    const detail = describeResult(r, false);
    const topology = formatScore(score).topology;
    const pieces = `${shape.pieces} pieces, ${shape.loops} loops`;
    expect(detail).toContain(pieces);
    expect(topology).toContain(pieces);
    expect(detail).toContain(`${shape.branching} pieces branch`);
  });

  it('on the benchmark cases, whenever the outliers left out are the truth’s', () => {
    // Every third case with the fast algorithms in turn, and auto on each outliers case
    // (the score's evaluation is what takes the time).
    const algorithms = ['auto', 'cncur', 'crust', 'nn-crust', 'sigdt'];
    const cases = engine.generateDataset(1);
    const runs = cases.flatMap((c, k) => [
      ...(k % 3 === 0 ? [{ c, algorithm: algorithms[(k / 3) % algorithms.length] }] : []),
      ...(c.featureClass === 'outliers' ? [{ c, algorithm: 'auto' }] : []),
    ]);
    let compared = 0;
    let withOutliers = 0;
    for (const { c, algorithm } of runs) {
      const r = engine.reconstruct(c.xy, { algorithm, params: presetParams(algorithm) });
      if (Array.from(r.outliers ?? []).join() !== Array.from(c.outliers).join()) continue;
      const score = engine.evaluate(c.xy, r.edges, c.truth);
      const shape = shapeOf(r);
      expect([shape.pieces, shape.loops], `${c.name} ${algorithm}`).toEqual([
        score.components,
        score.cycles,
      ]);
      ++compared;
      if (c.outliers.length > 0) ++withOutliers;
    }
    expect(compared).toBeGreaterThan(50);
    expect(withOutliers).toBeGreaterThan(3);
  }, 60_000);
});
