// Changes to a drawing that show how robust an algorithm is: gaussian noise, stray points
// (outliers) and resampling the curves at an even spacing. Noise and outliers are drawn
// as the benchmark's dataset draws them (cpp/src/eval/sampling.cpp): σ is a fraction of
// the points' bounding-box diagonal, and outliers fall uniformly in the bounding box
// grown by a twentieth of its width and height on each side. The same seed gives the same
// points. No DOM.
import { seededRandom } from '../core/random';
import { boundsOf, type Bounds } from './viewport';

/** How far outliers may fall outside the points' bounding box, as a share of its width
 * (left and right) and height (top and bottom): the benchmark's. */
export const outlierPadding = 1 / 20;

/** The length of the points' bounding-box diagonal; 0 for fewer than two distinct points. */
export function diagonalOf(xy: ArrayLike<number>): number {
  const b = boundsOf(xy);
  return b ? Math.hypot(b.maxX - b.minX, b.maxY - b.minY) : 0;
}

/** The bounds outliers are drawn in: the points' bounding box, padded. */
export function outlierBounds(xy: ArrayLike<number>): Bounds | null {
  const b = boundsOf(xy);
  if (!b) return null;
  const growX = (b.maxX - b.minX) * outlierPadding;
  const growY = (b.maxY - b.minY) * outlierPadding;
  return { minX: b.minX - growX, minY: b.minY - growY, maxX: b.maxX + growX, maxY: b.maxY + growY };
}

/** The points with gaussian noise of standard deviation `sigma` × the bounding-box
 * diagonal added to each coordinate. */
export function withNoise(xy: Float64Array, sigma: number, seed: number): Float64Array {
  if (!(sigma >= 0) || !Number.isFinite(sigma)) {
    throw new RangeError(`noise σ must be a finite number of 0 or more, not ${sigma}`);
  }
  const scale = sigma * diagonalOf(xy);
  const gaussian = gaussians(seed);
  const out = Float64Array.from(xy);
  for (let i = 0; i < out.length; ++i) out[i] += scale * gaussian();
  return out;
}

/** `count` points drawn uniformly in outlierBounds(xy), flat x, y. */
export function outliersFor(xy: ArrayLike<number>, count: number, seed: number): Float64Array {
  if (!Number.isInteger(count) || count < 0) {
    throw new RangeError(
      `the number of outliers must be a whole number of 0 or more, not ${count}`,
    );
  }
  const b = outlierBounds(xy);
  if (!b) throw new RangeError('outliers need points to place them around');
  const random = seededRandom(seed);
  const out = new Float64Array(2 * count);
  for (let k = 0; k < count; ++k) {
    out[2 * k] = b.minX + (b.maxX - b.minX) * random();
    out[2 * k + 1] = b.minY + (b.maxY - b.minY) * random();
  }
  return out;
}

/** A curve of a result: its point indices in order, a closed one's first point once. */
export interface CurveLine {
  readonly indices: ArrayLike<number>;
  readonly closed: boolean;
}

/**
 * The points resampled along their curves at about `spacing` (drawing units). Each curve
 * of length L gets n = round(L / spacing) equal steps of L / n along it (at least one on an
 * open curve and three on a closed one): an open curve keeps its two end points where they
 * are and gets n - 1 new points between them; a closed curve gets n points, the first at
 * its first point. An end shared by several curves (a junction) is kept once. Points on no
 * curve stay as they are.
 */
export function resampleCurves(
  xy: ArrayLike<number>,
  curves: readonly CurveLine[],
  spacing: number,
): Float64Array {
  if (!(spacing > 0) || !Number.isFinite(spacing)) {
    throw new RangeError(`the resampling spacing must be a finite number above 0, not ${spacing}`);
  }
  const n = xy.length / 2;
  const onCurve = new Uint8Array(n);
  const kept = new Uint8Array(n);
  const out: number[] = [];
  const keep = (i: number) => {
    if (kept[i]) return;
    kept[i] = 1;
    out.push(xy[2 * i], xy[2 * i + 1]);
  };
  for (const curve of curves) {
    const ix = Array.from(curve.indices);
    for (const i of ix) onCurve[i] = 1;
    if (ix.length < 2) continue;
    const path = curve.closed ? [...ix, ix[0]] : ix;
    const cumulative = [0];
    for (let k = 1; k < path.length; ++k) {
      const a = path[k - 1];
      const b = path[k];
      cumulative.push(
        cumulative[k - 1] + Math.hypot(xy[2 * b] - xy[2 * a], xy[2 * b + 1] - xy[2 * a + 1]),
      );
    }
    const length = cumulative[cumulative.length - 1];
    if (!(length > 0)) {
      for (const i of ix) keep(i);
      continue;
    }
    const steps = Math.max(curve.closed ? 3 : 1, Math.round(length / spacing));
    const step = length / steps;
    keep(path[0]);
    let segment = 1;
    for (let k = 1; k < steps; ++k) {
      const at = k * step;
      while (segment < path.length - 1 && cumulative[segment] < at) ++segment;
      const a = path[segment - 1];
      const b = path[segment];
      const span = cumulative[segment] - cumulative[segment - 1];
      const t = span > 0 ? (at - cumulative[segment - 1]) / span : 0;
      out.push(
        xy[2 * a] + t * (xy[2 * b] - xy[2 * a]),
        xy[2 * a + 1] + t * (xy[2 * b + 1] - xy[2 * a + 1]),
      );
    }
    if (!curve.closed) keep(path[path.length - 1]);
  }
  for (let i = 0; i < n; ++i) if (!onCurve[i]) out.push(xy[2 * i], xy[2 * i + 1]);
  return Float64Array.from(out);
}

/** Standard normal numbers from a seed (Box–Muller over the app's one generator). */
function gaussians(seed: number): () => number {
  const random = seededRandom(seed);
  let spare: number | null = null;
  return () => {
    if (spare !== null) {
      const next = spare;
      spare = null;
      return next;
    }
    const radius = Math.sqrt(-2 * Math.log(1 - random()));
    const angle = 2 * Math.PI * random();
    spare = radius * Math.sin(angle);
    return radius * Math.cos(angle);
  };
}
