// A typed, synchronous wrapper over a loaded wasm module. Everything that crosses the
// boundary goes through here; the UI never calls the module directly.
import { checkCoordinates, checkOptions, checkPairs } from './checks';
import { RecurveError, throwIfError } from './errors';
import { unpackReconstruction, type FlatPolylines } from './pack';
import { Session } from './session';
import type {
  AlgorithmInfo,
  DatasetCase,
  DefaultableOptions,
  Reconstruction,
  ReconstructOptions,
  RecurveModule,
  Score,
  SvgLegend,
} from './types';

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

  /** Throws RecurveError for bad points or options: arguments of the wrong type or shape
   * before the core is called, the core's message for the rest. Without an algorithm, the
   * registry's default. */
  reconstruct(xy: Float64Array, options: DefaultableOptions): Reconstruction {
    const points = checkCoordinates(xy);
    const { algorithm, params, stages } = checkOptions(this.withAlgorithm(options));
    const raw = stages
      ? this.module.reconstructWithStages(points, algorithm, params)
      : this.module.reconstruct(points, algorithm, params);
    return unpackReconstruction(throwIfError(raw));
  }

  /** A new, empty session; the caller owns it and must dispose() it. Throws RecurveError
   * for bad options. Without an algorithm, the registry's default. */
  createSession(options: DefaultableOptions): Session {
    return Session.create(this.module, this.withAlgorithm(options));
  }

  /** The options with the algorithm filled in where absent: the registry's first, its
   * default. */
  private withAlgorithm(options: DefaultableOptions): ReconstructOptions {
    if (typeof options !== 'object' || options === null || options.algorithm !== undefined)
      return options as ReconstructOptions;
    const [first] = this.algorithms();
    return { ...options, algorithm: first.id };
  }

  /** Touches `megabytes` of fresh heap once (clamped to 0–1024), so that a later large
   * run does not fault on every new page. */
  prefaultHeap(megabytes: number): void {
    this.module.prefaultHeap(megabytes);
  }

  /** Delaunay edges over caller indices as flat pairs. */
  delaunayEdges(xy: Float64Array): Uint32Array {
    return throwIfError(this.module.delaunayEdges(checkCoordinates(xy)));
  }

  /** Scores `edges` against `truth` (both flat pairs over the points of `xy`). Throws
   * RecurveError for a non-finite point or an edge index out of range. */
  evaluate(xy: Float64Array, edges: Uint32Array, truth: Uint32Array): Score {
    const points = checkCoordinates(xy);
    const checked = [checkPairs(edges, 'edges'), checkPairs(truth, 'truth')] as const;
    return { ...throwIfError(this.module.evaluate(points, ...checked)) };
  }

  /** The curves over the points as SVG in the points' own coordinates, by the core's one
   * SVG writer (the CLI's --format svg). Throws RecurveError for a non-finite point or a
   * polyline index past the points. */
  curvesSvg(xy: Float64Array, polylines: FlatPolylines, legend: SvgLegend | null): string {
    const points = checkCoordinates(xy);
    const { polylineOffsets, polylineIndices, polylineClosed } = polylines;
    return throwIfError(
      this.module.curvesSvg(points, polylineOffsets, polylineIndices, polylineClosed, legend),
    );
  }

  /** The core's ground-truth benchmark cases for a seed (the same bit for bit as
   * `recurve dataset --seed`). */
  generateDataset(seed = 1): DatasetCase[] {
    if (typeof seed !== 'number')
      throw new RecurveError(`seed must be a number, got ${typeof seed}`);
    return throwIfError(this.module.generateDataset(seed));
  }

  /** The dataset's feature classes in display order. */
  datasetClasses(): string[] {
    return this.module.datasetClasses();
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
