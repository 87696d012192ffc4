// The Voronoi diagram of the points, derived from the core's Delaunay edges (its dual):
// the triangles are the faces of the planar graph those edges make, found by walking
// each vertex's neighbours in angular order; each triangle's circumcentre is a Voronoi
// vertex, the two triangles beside an inner Delaunay edge join theirs with a Voronoi
// edge, and a hull edge sends an unbounded ray outward, perpendicular to it. Points all
// on one line have no triangle: each Delaunay edge's perpendicular bisector is then a
// whole line. Rays and lines are clipped to a box (the view) only when drawn.
import type { Bounds } from './viewport';

/** Most points the diagram is derived for: it is made on the page's thread, in about a
 * second per 100,000 points, so larger drawings do without it. */
export const voronoiPointLimit = 50_000;

export interface VoronoiDiagram {
  /** The circumcentres, one per Delaunay triangle, flat [x0, y0, x1, y1, ...]. */
  vertices: Float64Array;
  /** Each vertex's triangle: flat triples of point indices, counter-clockwise. */
  triangles: Uint32Array;
  /** Finite edges: flat pairs of vertex indices. */
  edges: Uint32Array;
  /** The Delaunay edge (a pair of point indices) each finite edge crosses. */
  edgeDuals: Uint32Array;
  /** Unbounded edges as rays: flat [x, y, dx, dy] each, from (x, y) along the unit
   * direction (dx, dy); a whole line is two rays from one point. */
  rays: Float64Array;
  /** The Delaunay edge each ray is perpendicular to. */
  rayDuals: Uint32Array;
}

/** Each point's neighbours, sorted counter-clockwise by angle (compressed rows). */
interface Neighbours {
  start: Uint32Array;
  list: Uint32Array;
}

function neighbours(xy: ArrayLike<number>, edges: ArrayLike<number>, n: number): Neighbours {
  const start = new Uint32Array(n + 1);
  for (let k = 0; k < edges.length; ++k) ++start[edges[k] + 1];
  for (let i = 0; i < n; ++i) start[i + 1] += start[i];
  const fill = start.slice(0, n);
  const list = new Uint32Array(edges.length);
  for (let k = 0; k + 1 < edges.length; k += 2) {
    const a = edges[k];
    const b = edges[k + 1];
    list[fill[a]++] = b;
    list[fill[b]++] = a;
  }
  const angle = new Float64Array(edges.length);
  for (let i = 0; i < n; ++i) {
    for (let s = start[i]; s < start[i + 1]; ++s) {
      const j = list[s];
      angle[s] = Math.atan2(xy[2 * j + 1] - xy[2 * i + 1], xy[2 * j] - xy[2 * i]);
    }
    const slots = Array.from({ length: start[i + 1] - start[i] }, (_, k) => start[i] + k);
    slots.sort((p, q) => angle[p] - angle[q] || list[p] - list[q]);
    list.set(
      slots.map((slot) => list[slot]),
      start[i],
    );
  }
  return { start, list };
}

/** The slot of `to` in `from`'s neighbour row, or -1. */
function slotOf(nb: Neighbours, from: number, to: number): number {
  for (let s = nb.start[from]; s < nb.start[from + 1]; ++s) if (nb.list[s] === to) return s;
  return -1;
}

/** Walking a face with it on the left: after a→b comes b→c, c the neighbour of b just
 * clockwise of a. */
function nextAround(nb: Neighbours, a: number, b: number): number {
  const s = slotOf(nb, b, a);
  const first = nb.start[b];
  const degree = nb.start[b + 1] - first;
  return nb.list[first + ((s - first + degree - 1) % degree)];
}

function orientation(xy: ArrayLike<number>, a: number, b: number, c: number): number {
  const ax = xy[2 * a];
  const ay = xy[2 * a + 1];
  return (xy[2 * b] - ax) * (xy[2 * c + 1] - ay) - (xy[2 * b + 1] - ay) * (xy[2 * c] - ax);
}

/** The centre of the circle through three points, not on one line. Coordinates are taken
 * from a, so that points far from the origin keep their precision. */
export function circumcentre(xy: ArrayLike<number>, a: number, b: number, c: number): number[] {
  const ax = xy[2 * a];
  const ay = xy[2 * a + 1];
  const bx = xy[2 * b] - ax;
  const by = xy[2 * b + 1] - ay;
  const cx = xy[2 * c] - ax;
  const cy = xy[2 * c + 1] - ay;
  const d = 2 * (bx * cy - by * cx);
  const b2 = bx * bx + by * by;
  const c2 = cx * cx + cy * cy;
  return [ax + (cy * b2 - by * c2) / d, ay + (bx * c2 - cx * b2) / d];
}

/** The Voronoi diagram of `xy` from its Delaunay edges (flat pairs of point indices, as
 * the core returns them). */
export function voronoiFromDelaunay(
  xy: ArrayLike<number>,
  delaunay: ArrayLike<number>,
): VoronoiDiagram {
  const n = xy.length / 2;
  const nb = neighbours(xy, delaunay, n);
  // The face left of each directed edge (by its slot in the neighbour rows), or -1.
  const faceOf = new Int32Array(nb.list.length).fill(-1);
  const triangles: number[] = [];
  for (let a = 0; a < n; ++a) {
    for (let s = nb.start[a]; s < nb.start[a + 1]; ++s) {
      const b = nb.list[s];
      if (b < a || faceOf[s] >= 0) continue;
      const c = nextAround(nb, a, b);
      // A triangle is found once, from its smallest corner; the outer face (clockwise, or
      // longer than three) and three points on a line are no triangle.
      if (c < a || nextAround(nb, b, c) !== a || orientation(xy, a, b, c) <= 0) continue;
      const face = triangles.length / 3;
      triangles.push(a, b, c);
      faceOf[s] = face;
      faceOf[slotOf(nb, b, c)] = face;
      faceOf[slotOf(nb, c, a)] = face;
    }
  }
  const vertices = new Float64Array(triangles.length * (2 / 3));
  for (let f = 0; f < triangles.length / 3; ++f) {
    const [x, y] = circumcentre(xy, triangles[3 * f], triangles[3 * f + 1], triangles[3 * f + 2]);
    vertices[2 * f] = x;
    vertices[2 * f + 1] = y;
  }
  const edges: number[] = [];
  const edgeDuals: number[] = [];
  const rays: number[] = [];
  const rayDuals: number[] = [];
  const ray = (x: number, y: number, dx: number, dy: number, a: number, b: number) => {
    const length = Math.hypot(dx, dy);
    if (!(length > 0)) return;
    rays.push(x, y, dx / length, dy / length);
    rayDuals.push(a, b);
  };
  for (let a = 0; a < n; ++a) {
    for (let s = nb.start[a]; s < nb.start[a + 1]; ++s) {
      const b = nb.list[s];
      if (b < a) continue;
      const left = faceOf[s];
      const right = faceOf[slotOf(nb, b, a)];
      const dx = xy[2 * b] - xy[2 * a];
      const dy = xy[2 * b + 1] - xy[2 * a + 1];
      if (left >= 0 && right >= 0) {
        edges.push(left, right);
        edgeDuals.push(a, b);
      } else if (left >= 0) {
        // A hull edge: away from its triangle, to the right of a→b.
        ray(vertices[2 * left], vertices[2 * left + 1], dy, -dx, a, b);
      } else if (right >= 0) {
        ray(vertices[2 * right], vertices[2 * right + 1], -dy, dx, a, b);
      } else {
        // No triangle either side: the whole perpendicular bisector.
        const mx = (xy[2 * a] + xy[2 * b]) / 2;
        const my = (xy[2 * a + 1] + xy[2 * b + 1]) / 2;
        ray(mx, my, dy, -dx, a, b);
        ray(mx, my, -dy, dx, a, b);
      }
    }
  }
  return {
    vertices,
    triangles: Uint32Array.from(triangles),
    edges: Uint32Array.from(edges),
    edgeDuals: Uint32Array.from(edgeDuals),
    rays: Float64Array.from(rays),
    rayDuals: Uint32Array.from(rayDuals),
  };
}

/** Clips the segment p + t·d, t in [t0, t1], to `box` (Liang–Barsky); null if outside. */
function clip(
  px: number,
  py: number,
  dx: number,
  dy: number,
  t0: number,
  t1: number,
  box: Bounds,
): number[] | null {
  const sides: [number, number][] = [
    [-dx, px - box.minX],
    [dx, box.maxX - px],
    [-dy, py - box.minY],
    [dy, box.maxY - py],
  ];
  for (const [p, q] of sides) {
    if (p === 0) {
      if (q < 0) return null;
    } else {
      const t = q / p;
      if (p < 0) t0 = Math.max(t0, t);
      else t1 = Math.min(t1, t);
    }
  }
  return t0 <= t1 ? [px + t0 * dx, py + t0 * dy, px + t1 * dx, py + t1 * dy] : null;
}

/** The diagram's edges and rays within `box`, as flat segments [x0, y0, x1, y1, ...]. */
export function voronoiSegments(diagram: VoronoiDiagram, box: Bounds): Float64Array {
  const out: number[] = [];
  const { vertices, edges, rays } = diagram;
  for (let k = 0; k + 1 < edges.length; k += 2) {
    const x0 = vertices[2 * edges[k]];
    const y0 = vertices[2 * edges[k] + 1];
    const part = clip(
      x0,
      y0,
      vertices[2 * edges[k + 1]] - x0,
      vertices[2 * edges[k + 1] + 1] - y0,
      0,
      1,
      box,
    );
    if (part) out.push(...part);
  }
  // A ray is long enough once it spans the box from wherever it starts.
  const reach =
    Math.hypot(box.maxX - box.minX, box.maxY - box.minY) +
    Math.max(Math.abs(box.minX), Math.abs(box.maxX), Math.abs(box.minY), Math.abs(box.maxY));
  for (let k = 0; k + 3 < rays.length; k += 4) {
    const [x, y] = [rays[k], rays[k + 1]];
    const far = reach + Math.hypot(x, y);
    const part = clip(x, y, rays[k + 2], rays[k + 3], 0, far, box);
    if (part) out.push(...part);
  }
  return Float64Array.from(out);
}
