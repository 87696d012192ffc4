// Argument checks for the typed wrapper, run before anything crosses into wasm. embind
// reports a wrong type with a TypeError or BindingError, not a RecurveError, and leaves a
// JS handle behind each time; odd-length arrays it would pass on silently. Checking here
// gives every bad call one error type, a message naming the argument, and no leak.
import { RecurveError } from './errors';
import type { ReconstructOptions } from './types';

/** What a value is, for messages: "an Array", "a bigint", "null". */
function describe(value: unknown): string {
  if (value === null) return 'null';
  if (Array.isArray(value)) return 'an Array';
  if (ArrayBuffer.isView(value)) return `a ${value.constructor.name}`;
  const type = typeof value;
  if (type === 'object') {
    const name = (value as object).constructor?.name;
    return name && name !== 'Object' ? `a ${name}` : 'an object';
  }
  return type === 'undefined' ? 'undefined' : `a ${type}`;
}

/** Flat [x0, y0, x1, y1, ...] coordinates. A plain number[] is refused rather than
 * converted: the wrapper copies nothing behind the caller's back, and the fix is one
 * Float64Array.from away. */
export function checkCoordinates(xy: unknown, name = 'xy'): Float64Array {
  if (!(xy instanceof Float64Array)) {
    throw new RecurveError(
      `${name} must be a Float64Array of [x0, y0, x1, y1, ...], got ${describe(xy)}` +
        (Array.isArray(xy) ? ' (convert it with Float64Array.from)' : ''),
    );
  }
  if (xy.length % 2 !== 0) {
    throw new RecurveError(`${name}: coordinate array has odd length ${xy.length}`);
  }
  return xy;
}

/** Flat [a0, b0, a1, b1, ...] index pairs. */
export function checkPairs(pairs: unknown, name: string): Uint32Array {
  if (!(pairs instanceof Uint32Array)) {
    throw new RecurveError(`${name} must be a Uint32Array of index pairs, got ${describe(pairs)}`);
  }
  if (pairs.length % 2 !== 0) {
    throw new RecurveError(`${name}: edge array has odd length ${pairs.length}`);
  }
  return pairs;
}

/** The options as a fresh plain object holding only a string algorithm and finite numbers
 * (getters, symbols and prototypes of the caller's object never reach the module). */
export function checkOptions(options: unknown): Required<ReconstructOptions> {
  if (typeof options !== 'object' || options === null) {
    throw new RecurveError(`options must be an object, got ${describe(options)}`);
  }
  const { algorithm, params, stages } = options as {
    algorithm?: unknown;
    params?: unknown;
    stages?: unknown;
  };
  if (typeof algorithm !== 'string') {
    throw new RecurveError(`options.algorithm must be a string, got ${describe(algorithm)}`);
  }
  if (stages !== undefined && typeof stages !== 'boolean') {
    throw new RecurveError(`options.stages must be a boolean, got ${describe(stages)}`);
  }
  if (params !== undefined && (typeof params !== 'object' || params === null)) {
    throw new RecurveError(`options.params must be an object, got ${describe(params)}`);
  }
  const copy: Record<string, number> = {};
  for (const [name, value] of Object.entries(params ?? {})) {
    if (typeof value !== 'number' || !Number.isFinite(value)) {
      throw new RecurveError(
        `parameter ${name} must be a finite number, got ${typeof value === 'number' ? String(value) : describe(value)}`,
      );
    }
    copy[name] = value;
  }
  return { algorithm, params: copy, stages: stages === true };
}
