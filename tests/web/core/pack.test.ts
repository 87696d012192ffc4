// A reconstruction crossing postMessage: packed, cloned with its transfer list (as the
// worker posts it) and unpacked, it is the same reconstruction, and every buffer it holds
// is moved rather than copied.
import { describe, expect, it } from 'vitest';
import { packReconstruction, unpackReconstruction } from '../../../web/src/core/pack';
import type { Reconstruction } from '../../../web/src/core/types';

const stats = { points: 6, duplicatesMerged: 0, edges: 5, curves: 2, milliseconds: 1.5 };

/** A triangle (closed), an open chain of three and, optionally, every extra field. */
function sample(extras: boolean): Reconstruction {
  const r: Reconstruction = {
    edges: Uint32Array.of(0, 1, 0, 2, 1, 2, 3, 4, 4, 5),
    polylines: [
      { indices: Uint32Array.of(0, 1, 2), closed: true },
      { indices: Uint32Array.of(3, 4, 5), closed: false },
      { indices: Uint32Array.of(), closed: false },
    ],
    stats,
    warnings: ['a warning'],
  };
  if (!extras) return r;
  r.graphEdges = Uint32Array.of(0, 1, 2, 3);
  r.proxyPoints = Float64Array.of(0.5, 0.25, 1, 2);
  r.proxyEdges = Uint32Array.of(0, 1);
  r.outliers = Uint32Array.of(6);
  r.stages = [
    {
      id: 'delaunay',
      caption: 'the triangulation',
      edges: Uint32Array.of(0, 1),
      circles: Float64Array.of(0, 0, 1),
      points: Float64Array.of(3, 4),
    },
  ];
  return r;
}

/** The reconstruction as plain arrays, to compare one that crossed with the original. */
function plain(r: Reconstruction) {
  return {
    edges: [...r.edges],
    polylines: r.polylines.map((p) => ({ indices: [...p.indices], closed: p.closed })),
    stats: r.stats,
    warnings: r.warnings,
    graphEdges: r.graphEdges && [...r.graphEdges],
    proxyPoints: r.proxyPoints && [...r.proxyPoints],
    proxyEdges: r.proxyEdges && [...r.proxyEdges],
    outliers: r.outliers && [...r.outliers],
    stages: r.stages?.map((s) => ({
      ...s,
      edges: [...s.edges],
      circles: [...s.circles],
      points: [...s.points],
    })),
    keys: Object.keys(r).sort(),
  };
}

function cross(r: Reconstruction) {
  const { packed, transfer } = packReconstruction(r);
  const moved = structuredClone(packed, { transfer });
  return { moved, back: unpackReconstruction(moved), transfer };
}

describe('a reconstruction across the worker boundary', () => {
  for (const extras of [false, true]) {
    it(`arrives whole and in order (${extras ? 'with' : 'without'} the optional fields)`, () => {
      const expected = plain(sample(extras));
      const { back, moved } = cross(sample(extras));
      expect(plain(back)).toEqual(expected);
      // The flat form lists only the fields the result has, as the module's own does.
      expect(Object.keys(moved).length).toBe(extras ? 11 : 6);
      // Each polyline is its own stretch of the one index buffer.
      expect(back.polylines.map((p) => p.indices.length)).toEqual([3, 3, 0]);
    });
  }

  it('moves every buffer, leaving the worker none of them', () => {
    const r = sample(true);
    const { transfer } = cross(r);
    const held = [
      r.edges,
      r.graphEdges!,
      r.proxyPoints!,
      r.proxyEdges!,
      r.outliers!,
      r.stages![0].edges,
      r.stages![0].circles,
      r.stages![0].points,
    ];
    for (const a of held) expect(a.byteLength).toBe(0);
    // Plus the three flat polyline buffers, each listed once.
    expect(transfer).toHaveLength(held.length + 3);
    expect(new Set(transfer).size).toBe(transfer.length);
  });

  it('drops a proxy that comes without its edges', () => {
    const r = sample(false);
    r.proxyPoints = Float64Array.of(1, 2);
    const { back } = cross(r);
    expect(back.proxyPoints).toBeUndefined();
    expect(back.proxyEdges).toBeUndefined();
  });
});
