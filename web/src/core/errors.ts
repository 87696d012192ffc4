// Errors the core reports, and turning the module's raw replies into what the rest of the
// wrapper returns. Shared by the engine and the session, so neither imports the other
// for them.
import type { Polyline, RawError, RawResult, Reconstruction } from './types';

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

/** Splits the module's flat polyline arrays into one view per polyline (no copies). */
export function splitPolylines(raw: RawResult): Polyline[] {
  const count = raw.polylineClosed.length;
  const out = new Array<Polyline>(count);
  for (let k = 0; k < count; ++k) {
    out[k] = {
      indices: raw.polylineIndices.subarray(raw.polylineOffsets[k], raw.polylineOffsets[k + 1]),
      closed: raw.polylineClosed[k] === 1,
    };
  }
  return out;
}

/** A module result as the UI sees it (its typed arrays are the module's own copies). */
export function fromRawResult(raw: RawResult): Reconstruction {
  const out: Reconstruction = {
    edges: raw.edges,
    polylines: splitPolylines(raw),
    stats: { ...raw.stats },
    warnings: [...raw.warnings],
  };
  if (raw.graphEdges instanceof Uint32Array) out.graphEdges = raw.graphEdges;
  if (raw.outliers instanceof Uint32Array) out.outliers = raw.outliers;
  if (raw.proxyPoints instanceof Float64Array && raw.proxyEdges instanceof Uint32Array) {
    out.proxyPoints = raw.proxyPoints;
    out.proxyEdges = raw.proxyEdges;
  }
  if (Array.isArray(raw.stages)) {
    out.stages = raw.stages.map(({ id, caption, edges, circles, points }) => ({
      id,
      caption,
      edges,
      circles,
      points,
    }));
  }
  return out;
}
