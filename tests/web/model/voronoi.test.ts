// The Voronoi diagram derived from the core's Delaunay edges: every vertex is the centre
// of an empty circle through its triangle's three points, every edge lies on the
// perpendicular bisector of the Delaunay edge it crosses, hull edges send rays outward,
// and the diagram does not depend on the points' order, position or scale.
import fc from 'fast-check';
import { beforeAll, describe, expect, it } from 'vitest';
import type { Engine } from '../../../web/src/core/engine';
import { voronoiFromDelaunay, voronoiSegments } from '../../../web/src/model/voronoi';
import { random } from '../helpers/shapes';
import { loadEngine } from '../helpers/wasmModule';

let engine: Engine;
beforeAll(async () => {
  engine = await loadEngine();
});

function scattered(n: number, seed: number, scale = 10): Float64Array {
  const rand = random(seed);
  return Float64Array.from({ length: 2 * n }, () => scale * rand());
}

const dist = (xy: ArrayLike<number>, i: number, x: number, y: number) =>
  Math.hypot(xy[2 * i] - x, xy[2 * i + 1] - y);

/** The largest distance from a vertex of `a` to the nearest of `b`, and back (both
 * lists as x, y pairs): 0 for the same set of points. */
function vertexSetDistance(a: ArrayLike<number>, b: ArrayLike<number>): number {
  const oneWay = (p: ArrayLike<number>, q: ArrayLike<number>) => {
    let worst = 0;
    for (let i = 0; i < p.length; i += 2) {
      let nearest = Infinity;
      for (let j = 0; j < q.length; j += 2)
        nearest = Math.min(nearest, Math.hypot(p[i] - q[j], p[i + 1] - q[j + 1]));
      worst = Math.max(worst, nearest);
    }
    return worst;
  };
  return Math.max(oneWay(a, b), oneWay(b, a));
}

describe('the Voronoi diagram from the Delaunay edges', () => {
  it('has a vertex per triangle, each the centre of an empty circle through its three points', () => {
    for (const seed of [1, 2, 3]) {
      const xy = scattered(200, seed);
      const v = voronoiFromDelaunay(xy, engine.delaunayEdges(xy));
      const n = xy.length / 2;
      expect(v.triangles.length / 3).toBeGreaterThan(n);
      // The worst of each over all vertices: the spread of the distances to the three
      // corners, and how far the nearest point lies inside the circle.
      let spread = 0;
      let inside = 0;
      for (let f = 0; f < v.triangles.length / 3; ++f) {
        const [x, y] = [v.vertices[2 * f], v.vertices[2 * f + 1]];
        const r = dist(xy, v.triangles[3 * f], x, y);
        for (const corner of v.triangles.subarray(3 * f, 3 * f + 3)) {
          spread = Math.max(spread, Math.abs(dist(xy, corner, x, y) - r) / Math.max(1, r));
        }
        // No point lies inside the circle: the triangles are Delaunay faces.
        for (let i = 0; i < n; ++i) inside = Math.max(inside, 1 - dist(xy, i, x, y) / r);
      }
      expect(spread).toBeLessThan(1e-9);
      expect(inside).toBeLessThan(1e-9);
    }
  });

  it('crosses every Delaunay edge once, each edge perpendicular to it and on its bisector', () => {
    const xy = scattered(300, 7);
    const delaunay = engine.delaunayEdges(xy);
    const v = voronoiFromDelaunay(xy, delaunay);
    expect(v.edges.length / 2 + v.rays.length / 4).toBe(delaunay.length / 2);
    const duals = [...v.edgeDuals, ...v.rayDuals];
    const pairs = (flat: ArrayLike<number>) => {
      const out: string[] = [];
      for (let k = 0; k < flat.length; k += 2) out.push(`${flat[k]}-${flat[k + 1]}`);
      return out.sort();
    };
    expect(pairs(duals)).toEqual(pairs(delaunay));
    for (let k = 0; k < v.edges.length; k += 2) {
      const [p, q] = [v.edges[k], v.edges[k + 1]];
      const [a, b] = [v.edgeDuals[k], v.edgeDuals[k + 1]];
      const ex = v.vertices[2 * q] - v.vertices[2 * p];
      const ey = v.vertices[2 * q + 1] - v.vertices[2 * p + 1];
      const dx = xy[2 * b] - xy[2 * a];
      const dy = xy[2 * b + 1] - xy[2 * a + 1];
      const dot = ex * dx + ey * dy;
      expect(Math.abs(dot)).toBeLessThan(1e-8 * Math.hypot(ex, ey) * Math.hypot(dx, dy) + 1e-12);
      for (const w of [p, q]) {
        const [x, y] = [v.vertices[2 * w], v.vertices[2 * w + 1]];
        const ra = dist(xy, a, x, y);
        expect(Math.abs(ra - dist(xy, b, x, y))).toBeLessThan(1e-9 * Math.max(1, ra));
      }
    }
  });

  it('sends a ray outward from each hull edge, perpendicular to it', () => {
    const xy = scattered(150, 11);
    const v = voronoiFromDelaunay(xy, engine.delaunayEdges(xy));
    expect(v.rays.length / 4).toBeGreaterThanOrEqual(3);
    for (let k = 0; k < v.rays.length / 4; ++k) {
      const [dx, dy] = [v.rays[4 * k + 2], v.rays[4 * k + 3]];
      const [a, b] = [v.rayDuals[2 * k], v.rayDuals[2 * k + 1]];
      const ex = xy[2 * b] - xy[2 * a];
      const ey = xy[2 * b + 1] - xy[2 * a + 1];
      expect(Math.abs(dx * ex + dy * ey)).toBeLessThan(1e-9 * Math.hypot(ex, ey));
      // Every point lies behind the hull edge, as seen along the ray.
      for (let i = 0; i < xy.length / 2; ++i) {
        const behind = dx * (xy[2 * i] - xy[2 * a]) + dy * (xy[2 * i + 1] - xy[2 * a + 1]);
        expect(behind).toBeLessThan(1e-9);
      }
    }
  });

  it('is the same diagram whatever the order, position and scale of the points', () => {
    fc.assert(
      fc.property(
        fc.integer({ min: 1, max: 1000 }),
        fc.double({ min: 1e-3, max: 1e4, noNaN: true }),
        fc.double({ min: -1e4, max: 1e4, noNaN: true }),
        (seed, scale, shift) => {
          const xy = scattered(40, seed);
          const n = xy.length / 2;
          const base = voronoiFromDelaunay(xy, engine.delaunayEdges(xy));
          // Reversed, scaled and shifted: the vertices map the same way.
          const moved = new Float64Array(xy.length);
          for (let i = 0; i < n; ++i) {
            moved[2 * i] = xy[2 * (n - 1 - i)] * scale + shift;
            moved[2 * i + 1] = xy[2 * (n - 1 - i) + 1] * scale - shift;
          }
          const other = voronoiFromDelaunay(moved, engine.delaunayEdges(moved));
          const back = other.vertices.map((c, k) => (k % 2 === 0 ? c - shift : c + shift) / scale);
          // The same vertices, up to the rounding of the moved coordinates: a shift of
          // |shift| against a scale leaves |shift| / scale times the double's precision of
          // the points' spread of 10, and far circumcentres (of thin triangles at the
          // hull) magnify it as far as they are (the worst of 800 runs was 2% of this).
          expect(back.length).toBe(base.vertices.length);
          let far = 10;
          for (const c of base.vertices) far = Math.max(far, Math.abs(c));
          const tolerance = 1e-11 * (1 + Math.abs(shift) / scale) * (far / 10) ** 2;
          expect(vertexSetDistance(back, base.vertices)).toBeLessThan(tolerance);
          expect(other.edges.length).toBe(base.edges.length);
          expect(other.rays.length).toBe(base.rays.length);
        },
      ),
      { numRuns: 50 },
    );
  });

  it('is a triangle’s circumcentre with three rays, clipped to a box when drawn', () => {
    const xy = Float64Array.of(0, 0, 2, 0, 0, 2);
    const v = voronoiFromDelaunay(xy, Uint32Array.of(0, 1, 0, 2, 1, 2));
    expect([...v.vertices]).toEqual([1, 1]);
    expect(v.edges.length).toBe(0);
    const segments = voronoiSegments(v, { minX: -1, minY: -1, maxX: 3, maxY: 3 });
    const text: string[] = [];
    for (let k = 0; k < segments.length; k += 4) {
      text.push([...segments.subarray(k, k + 4)].map((c) => c.toFixed(9)).join(' '));
    }
    expect(text.sort()).toEqual(
      [
        [1, 1, 1, -1], // below the edge from (0, 0) to (2, 0)
        [1, 1, -1, 1], // left of the edge from (0, 0) to (0, 2)
        [1, 1, 3, 3], // beyond the long edge
      ]
        .map((s) => s.map((c) => c.toFixed(9)).join(' '))
        .sort(),
    );
    // A box the diagram misses draws nothing.
    expect(voronoiSegments(v, { minX: -9, minY: 5, maxX: -5, maxY: 9 }).length).toBe(0);
  });

  it('clips every segment to the box, keeping the parts inside whole', () => {
    const xy = scattered(100, 5);
    const v = voronoiFromDelaunay(xy, engine.delaunayEdges(xy));
    const box = { minX: 2, minY: 3, maxX: 7, maxY: 6 };
    const segments = voronoiSegments(v, box);
    expect(segments.length).toBeGreaterThan(0);
    for (let k = 0; k < segments.length; k += 2) {
      expect(segments[k]).toBeGreaterThanOrEqual(box.minX - 1e-9);
      expect(segments[k]).toBeLessThanOrEqual(box.maxX + 1e-9);
      expect(segments[k + 1]).toBeGreaterThanOrEqual(box.minY - 1e-9);
      expect(segments[k + 1]).toBeLessThanOrEqual(box.maxY + 1e-9);
    }
    // A finite edge inside the box comes out as it is.
    for (let k = 0; k < v.edges.length; k += 2) {
      const ends = [v.edges[k], v.edges[k + 1]].map((w) => [
        v.vertices[2 * w],
        v.vertices[2 * w + 1],
      ]);
      const inside = ends.every(
        ([x, y]) => x > box.minX && x < box.maxX && y > box.minY && y < box.maxY,
      );
      if (!inside) continue;
      let found = false;
      for (let s = 0; s < segments.length && !found; s += 4) {
        const got = segments.subarray(s, s + 4);
        found = [...ends[0], ...ends[1]].every((c, i) => Math.abs(got[i] - c) < 1e-12);
      }
      expect(found).toBe(true);
    }
  });

  it('is whole bisector lines for points on one line, which have no triangle', () => {
    const xy = Float64Array.of(0, 0, 1, 1, 3, 3, 4, 4);
    const v = voronoiFromDelaunay(xy, engine.delaunayEdges(xy));
    expect(v.vertices.length).toBe(0);
    expect(v.rays.length / 4).toBe(2 * 3);
    const segments = voronoiSegments(v, { minX: -10, minY: -10, maxX: 10, maxY: 10 });
    // Three lines, each across the box, perpendicular to the points' line.
    expect(segments.length / 4).toBe(6);
    for (let k = 0; k < segments.length; k += 4) {
      const dx = segments[k + 2] - segments[k];
      const dy = segments[k + 3] - segments[k + 1];
      expect(Math.abs(dx + dy)).toBeLessThan(1e-9);
    }
  });

  it('has no vertex and no ray for fewer than two points', () => {
    for (const xy of [new Float64Array(0), Float64Array.of(1, 2)]) {
      const v = voronoiFromDelaunay(xy, new Uint32Array(0));
      expect([v.vertices.length, v.edges.length, v.rays.length]).toEqual([0, 0, 0]);
    }
  });
});
