// Errors the core reports, and turning the module's error replies into them. Shared by
// the engine and the session, so neither imports the other for them.
import type { RawError } from './types';

/** A problem reported by the core, with the message it gave. */
export class RecurveError extends Error {
  /** 0-based index of the offending point, or null when the problem is not tied to one. */
  readonly index: number | null;

  constructor(message: string, index: number | null = null) {
    super(message);
    this.name = 'RecurveError';
    this.index = index;
  }
}

function isRawError(value: unknown): value is RawError {
  return typeof value === 'object' && value !== null && 'error' in value;
}

/** Throws a RecurveError for the module's {error, index} replies; passes the rest. */
export function throwIfError<T>(value: T | RawError): T {
  if (isRawError(value)) {
    throw new RecurveError(String(value.error), value.index >= 0 ? value.index : null);
  }
  return value;
}
