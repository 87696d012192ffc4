// A typed, synchronous wrapper over a loaded wasm module. Everything that crosses the
// boundary goes through here; the UI never calls the module directly.
import type {
  AlgorithmInfo,
  DatasetCase,
  Polyline,
  RawError,
  RawResult,
  Reconstruction,
  ReconstructOptions,
  RecurveModule,
  Score,
} from './types';
import { hasSessions, Session } from './session';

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
  const out: Polyline[] = new Array(count);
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
  return out;
}

export class Engine {
  private readonly module: RecurveModule;
  private cachedAlgorithms: AlgorithmInfo[] | null = null;

  constructor(module: RecurveModule) {
    this.module = module;
  }

  algorithms(): AlgorithmInfo[] {
    this.cachedAlgorithms ??= this.module.algorithms();
    return this.cachedAlgorithms;
  }

  /** Throws RecurveError with the core's message for bad points or options. */
  reconstruct(xy: Float64Array, options: ReconstructOptions): Reconstruction {
    if (xy.length % 2 !== 0) {
      throw new RecurveError(`coordinate array has odd length ${xy.length}`);
    }
    return fromRawResult(
      throwIfError(this.module.reconstruct(xy, options.algorithm, options.params ?? {})),
    );
  }

  /** Whether the module has incremental sessions. */
  hasSessions(): boolean {
    return hasSessions(this.module);
  }

  /** A new, empty session; the caller owns it and must dispose() it. Throws RecurveError
   * for bad options or a module without sessions. */
  createSession(options: ReconstructOptions): Session {
    return Session.create(this.module, options);
  }

  /** Whether the module can return the Delaunay triangulation's edges. */
  hasDelaunay(): boolean {
    return typeof this.module.delaunayEdges === 'function';
  }

  /** Delaunay edges over caller indices as flat pairs; empty when unsupported. */
  delaunayEdges(xy: Float64Array): Uint32Array {
    if (!this.module.delaunayEdges) return new Uint32Array(0);
    return throwIfError(this.module.delaunayEdges(xy));
  }

  /** Whether the module has the benchmark's metrics and dataset generator. */
  hasMetrics(): boolean {
    return typeof this.module.evaluate === 'function';
  }

  /** Scores `edges` against `truth` (both flat pairs over the points of `xy`). Throws
   * RecurveError for a non-finite point or an edge index out of range. */
  evaluate(xy: Float64Array, edges: Uint32Array, truth: Uint32Array): Score {
    if (!this.module.evaluate) throw new RecurveError('this build of the core has no metrics');
    return { ...throwIfError(this.module.evaluate(xy, edges, truth)) };
  }

  /** The core's ground-truth benchmark cases for a seed (the same bit for bit as
   * `recurve dataset --seed`). */
  generateDataset(seed = 1): DatasetCase[] {
    if (!this.module.generateDataset) {
      throw new RecurveError('this build of the core has no dataset generator');
    }
    return throwIfError(this.module.generateDataset(seed));
  }

  /** The dataset's feature classes in display order. */
  datasetClasses(): string[] {
    return this.module.datasetClasses ? this.module.datasetClasses() : [];
  }

  /** Size of the wasm memory in bytes (it only ever grows), or 0 when unknown. */
  heapBytes(): number {
    return this.module.HEAP8?.buffer.byteLength ?? 0;
  }

  /** embind's live JS handles, or null when the module does not report them. */
  liveHandles(): number | null {
    return this.module.count_emval_handles ? this.module.count_emval_handles() : null;
  }
}
