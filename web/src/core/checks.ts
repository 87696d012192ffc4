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

/** Whether a typed array's buffer was transferred away (to a worker, by
 * structuredClone): it then reads as empty, and embind or postMessage would fail on it
 * with a TypeError or a DOMException instead of saying so. */
export function isDetached(view: ArrayBufferView): boolean {
  if (view.byteLength !== 0) return false;
  try {
    new Uint8Array(view.buffer, 0, 0);
    return false;
  } catch {
    return true;
  }
}

function refuseDetached(view: ArrayBufferView, name: string): void {
  if (isDetached(view)) {
    throw new RecurveError(
      `${name}: the ${view.constructor.name}'s buffer is detached (it was transferred, e.g. to a worker); pass a copy made before the transfer`,
    );
  }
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
  refuseDetached(xy, name);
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
  refuseDetached(pairs, name);
  if (pairs.length % 2 !== 0) {
    throw new RecurveError(`${name}: edge array has odd length ${pairs.length}`);
  }
  return pairs;
}

/** A point id: an integer in [0, 2^32). `name` says where, e.g. "session.move: id". */
export function checkId(id: unknown, name: string): number {
  if (typeof id !== 'number' || !Number.isInteger(id) || id < 0 || id > 0xffffffff) {
    const shown = typeof id === 'number' ? String(id) : describe(id);
    throw new RecurveError(
      `${name} must be a point id (an integer from 0 to 2^32 - 1), got ${shown}`,
    );
  }
  return id;
}

/** Point ids as a Uint32Array (passed through) or an array of ids (each checked, holes
 * refused), for the session's move and remove. */
export function checkIds(ids: unknown, name: string): Uint32Array {
  if (ids instanceof Uint32Array) {
    refuseDetached(ids, name);
    return ids;
  }
  if (!Array.isArray(ids)) {
    throw new RecurveError(
      `${name} must be a Uint32Array or an array of point ids, got ${describe(ids)}`,
    );
  }
  const out = new Uint32Array(ids.length);
  for (let k = 0; k < ids.length; ++k) {
    if (!(k in ids)) throw new RecurveError(`${name}[${k}] is a hole in a sparse array`);
    out[k] = checkId(ids[k], `${name}[${k}]`);
  }
  return out;
}

/** A coordinate passed on its own (session.move): a number; the core refuses the
 * non-finite ones with its own message. */
export function checkNumber(value: unknown, name: string): number {
  if (typeof value !== 'number') {
    throw new RecurveError(`${name} must be a number, got ${describe(value)}`);
  }
  return value;
}

/** Refuses what a plain `Object.entries` walk would silently skip or mangle: enumerable
 * keys inherited from a prototype, and an own `__proto__` key (JSON.parse makes one),
 * which assigning into a fresh object would turn into a prototype change. */
export function checkOwnKeys(object: object, name: string): void {
  for (const key in object) {
    if (!Object.prototype.hasOwnProperty.call(object, key)) {
      throw new RecurveError(`${name}.${key} is inherited, not the object's own; give it directly`);
    }
  }
  if (Object.prototype.hasOwnProperty.call(object, '__proto__')) {
    throw new RecurveError(`${name}.__proto__ is not an option`);
  }
}

const optionKeys = new Set(['algorithm', 'params', 'stages']);

/** The options as a fresh plain object holding only a string algorithm and finite numbers
 * (getters, symbols and prototypes of the caller's object never reach the module). Keys
 * other than algorithm, params and stages are refused by name: a parameter given beside
 * the algorithm (the package's flat form) would otherwise be dropped without a word. */
export function checkOptions(options: unknown): Required<ReconstructOptions> {
  if (typeof options !== 'object' || options === null) {
    throw new RecurveError(`options must be an object, got ${describe(options)}`);
  }
  checkOwnKeys(options, 'options');
  for (const key of Object.keys(options)) {
    if (!optionKeys.has(key)) {
      throw new RecurveError(
        `options.${key} is not an option: this form is { algorithm, params: { ${key}: value }, stages }, with the algorithm's parameters in params`,
      );
    }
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
  if (params) checkOwnKeys(params, 'options.params');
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
