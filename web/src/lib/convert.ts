// The package's argument forms (arrays of [x, y] as well as flat typed arrays, options
// as one flat object) turned into what the core wrapper takes, with errors that name the
// offending entry; and helpers that turn flat results back into arrays of points.
import { checkOwnKeys, isDetached } from '../core/checks';
import { RecurveError } from '../core/errors';
import type { DefaultableOptions, Polyline } from '../core/types';

/** Points as flat [x0, y0, x1, y1, ...] or as an array of [x, y]. */
export type PointList = Float64Array | ReadonlyArray<readonly [number, number]>;
/** Edges as flat index pairs [i0, j0, i1, j1, ...] or as an array of [i, j]. */
export type EdgeList = Uint32Array | ReadonlyArray<readonly [number, number]>;

/** `algorithm` (default: the registry's first, "auto") and the algorithm's numeric
 * parameters by name, e.g. `{ algorithm: 'cncur', delta: 1.8 }`. */
export interface RecurveOptions {
  algorithm?: string;
  [parameter: string]: string | number | undefined;
}

function describe(value: unknown): string {
  if (value === null) return 'null';
  if (Array.isArray(value)) return `an array of length ${value.length}`;
  return typeof value;
}

/** Flat coordinates; a Float64Array is passed through as it is (not copied). */
export function toFlatPoints(points: PointList, name = 'points'): Float64Array {
  if (points instanceof Float64Array) {
    if (isDetached(points)) {
      throw new RecurveError(
        `${name}: the Float64Array's buffer is detached (it was transferred, e.g. to a worker); pass a copy made before the transfer`,
      );
    }
    return points;
  }
  if (!Array.isArray(points)) {
    throw new RecurveError(
      `${name} must be a Float64Array or an array of [x, y], got ${describe(points)}`,
    );
  }
  const xy = new Float64Array(2 * points.length);
  // An indexed loop, not forEach, which skips the holes of a sparse array and would leave
  // (0, 0) in their place.
  for (let i = 0; i < points.length; ++i) {
    if (!(i in points)) {
      throw new RecurveError(
        `${name}[${i}] is a hole in a sparse array; every entry must be [x, y]`,
        i,
      );
    }
    const point: unknown = points[i];
    if (!Array.isArray(point) || point.length !== 2) {
      throw new RecurveError(`${name}[${i}] must be [x, y], got ${describe(point)}`, i);
    }
    if (!(0 in point) || !(1 in point)) {
      throw new RecurveError(`${name}[${i}] has a hole; it must be [x, y]`, i);
    }
    const [x, y] = point as unknown[];
    if (typeof x !== 'number' || typeof y !== 'number') {
      throw new RecurveError(`${name}[${i}] must hold two numbers`, i);
    }
    xy[2 * i] = x;
    xy[2 * i + 1] = y;
  }
  return xy;
}

/** Flat index pairs; a Uint32Array is passed through as it is. */
export function toFlatPairs(pairs: EdgeList, name: string): Uint32Array {
  if (pairs instanceof Uint32Array) {
    if (isDetached(pairs)) {
      throw new RecurveError(
        `${name}: the Uint32Array's buffer is detached (it was transferred, e.g. to a worker); pass a copy made before the transfer`,
      );
    }
    return pairs;
  }
  if (!Array.isArray(pairs)) {
    throw new RecurveError(
      `${name} must be a Uint32Array or an array of [i, j], got ${describe(pairs)}`,
    );
  }
  const flat = new Uint32Array(2 * pairs.length);
  for (let k = 0; k < pairs.length; ++k) {
    if (!(k in pairs)) {
      throw new RecurveError(
        `${name}[${k}] is a hole in a sparse array; every entry must be [i, j]`,
      );
    }
    const pair: unknown = pairs[k];
    const isIndex = (v: unknown) =>
      Number.isInteger(v) && (v as number) >= 0 && (v as number) <= 0xffffffff;
    const valid = Array.isArray(pair) && pair.length === 2 && isIndex(pair[0]) && isIndex(pair[1]);
    if (!valid) throw new RecurveError(`${name}[${k}] must be two point indices [i, j]`);
    flat[2 * k] = (pair as number[])[0];
    flat[2 * k + 1] = (pair as number[])[1];
  }
  return flat;
}

/** The core's options: the algorithm (absent: the registry's default, which the core's
 * wrapper fills in) and the other keys as parameters.
 * Inherited keys and `__proto__` are refused by name, and so is `params` (the core's
 * nested form, which this flat form does not take); an unknown parameter name is refused
 * by the core. */
export function toCoreOptions(options: RecurveOptions): DefaultableOptions {
  if (typeof options !== 'object' || options === null) {
    throw new RecurveError(`options must be an object, got ${describe(options)}`);
  }
  checkOwnKeys(options, 'options');
  const { algorithm, ...rest } = options;
  const params: Record<string, number> = {};
  for (const [name, value] of Object.entries(rest)) {
    if (value === undefined) continue;
    if (name === 'params' || name === 'stages') {
      throw new RecurveError(
        `option ${name} is not taken here: give the parameters by name beside the algorithm, as { algorithm: ID, NAME: VALUE }`,
      );
    }
    if (typeof value !== 'number' || !Number.isFinite(value)) {
      throw new RecurveError(`option ${name} must be a finite number, got ${String(value)}`);
    }
    params[name] = value;
  }
  if (algorithm !== undefined && typeof algorithm !== 'string') {
    throw new RecurveError(`options.algorithm must be a string, got ${describe(algorithm)}`);
  }
  return algorithm === undefined ? { params } : { algorithm, params };
}

/** Flat coordinates as an array of [x, y]. */
export function toPointArray(xy: Float64Array): [number, number][] {
  const out = new Array<[number, number]>(xy.length >> 1);
  for (let i = 0; i < out.length; ++i) out[i] = [xy[2 * i], xy[2 * i + 1]];
  return out;
}

/** Flat index pairs as an array of [i, j]. */
export function toEdgeArray(edges: Uint32Array): [number, number][] {
  const out = new Array<[number, number]>(edges.length >> 1);
  for (let k = 0; k < out.length; ++k) out[k] = [edges[2 * k], edges[2 * k + 1]];
  return out;
}

/** A polyline's points in order, looked up in the points it was reconstructed from. A
 * closed polyline does not repeat its first point unless `repeatFirst` is set. */
export function polylinePoints(
  points: PointList,
  polyline: Polyline,
  repeatFirst = false,
): [number, number][] {
  const xy = toFlatPoints(points);
  const out = Array.from(polyline.indices, (i): [number, number] => {
    if (2 * i + 1 >= xy.length) {
      throw new RecurveError(`polyline index ${i} is past the ${xy.length / 2} points`, i);
    }
    return [xy[2 * i], xy[2 * i + 1]];
  });
  if (repeatFirst && polyline.closed && out.length > 0) out.push(out[0]);
  return out;
}

/** Every polyline of a result as its points (see polylinePoints). */
export function polylinesAsPoints(
  points: PointList,
  result: { polylines: readonly Polyline[] },
  repeatFirst = false,
): { points: [number, number][]; closed: boolean }[] {
  const xy = toFlatPoints(points);
  return result.polylines.map((polyline) => ({
    points: polylinePoints(xy, polyline, repeatFirst),
    closed: polyline.closed,
  }));
}
