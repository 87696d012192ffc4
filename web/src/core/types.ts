// Types shared by the engine, the worker, the client and the UI. They describe what the
// wasm module returns (plain JS objects with copied typed arrays) and what the UI sees.

export interface ParamInfo {
  name: string;
  label: string;
  description: string;
  defaultValue: number;
  min: number;
  max: number;
  /** Absent means "off" (e.g. CNCUR's δ): the UI shows an on/off toggle. */
  optional: boolean;
  /** The value the app starts with, which turns an optional parameter on (CNCUR's δ);
   * absent, the app starts at the default. */
  preset?: number;
}

/** How an algorithm's time grows with the number of points n: about prior × n^exponent
 * ms, at or above the wasm benchmark's figures (used until the algorithm is timed). */
export interface CostGrowth {
  exponent: number;
  prior: number;
}

/** Advisory: past `points` (0: no limit) the algorithm would run for minutes, so the
 * command line refuses it and suggests `instead`. */
export interface PointLimit {
  points: number;
  instead: string;
}

export interface Capabilities {
  /** Its result can depend on an order other than the points' own (memory order in
   * CGAL's OTR), so the native and the wasm build can differ. */
  dependsOnOrder: boolean;
  /** Always one closed curve through every point, whatever the samples. */
  closedCurvesOnly: boolean;
  /** Its curves may pass through a subset of the points (the others get no edge). */
  simplifies: boolean;
}

/** An algorithm's facts, from its descriptor in the core's registry, as the wasm module
 * lists them (its About texts come with the page's generated list: AlgorithmAbout). */
export interface AlgorithmInfo {
  id: string;
  name: string;
  description: string;
  params: ParamInfo[];
  /** Local: an edit re-decides only its neighbourhood, so sessions update in place. */
  incremental: boolean;
  cost: CostGrowth;
  pointLimit: PointLimit;
  capabilities: Capabilities;
}

/** What the About panel says of an algorithm, from its descriptor: the wasm build leaves
 * these texts out, and the page's generated list (core/builtAlgorithms) has them. */
export interface AlgorithmAbout {
  /** Two or three sentences on the method. */
  summary: string;
  /** The paper (or document) the method comes from. */
  source: string;
  /** Per parameter name: what it means and when to change it. */
  params: Record<string, string>;
}

export interface Stats {
  points: number;
  duplicatesMerged: number;
  edges: number;
  curves: number;
  milliseconds: number;
}

export interface Polyline {
  /** Caller indices along the chain; a closed chain does not repeat its first index. */
  indices: Uint32Array;
  closed: boolean;
}

/** One named step of an algorithm, as its paper draws it (asked for with
 * ReconstructOptions.stages). */
export interface Stage {
  /** Short and stable, e.g. "sig". */
  id: string;
  /** One line saying what the step does. */
  caption: string;
  /** Flat pairs of caller indices, i < j, sorted. */
  edges: Uint32Array;
  /** Circles the step draws (e.g. spheres of influence), flat [x0, y0, r0, x1, ...]. */
  circles: Float64Array;
  /** Points of the step's own (e.g. Voronoi vertices), flat [x0, y0, x1, y1, ...]. */
  points: Float64Array;
}

export interface Reconstruction {
  /** Flat pairs [i0, j0, i1, j1, ...] of caller indices, i < j, sorted. */
  edges: Uint32Array;
  polylines: Polyline[];
  stats: Stats;
  warnings: string[];
  /** The algorithm's intermediate graph (e.g. SIG) as flat pairs, when it reports one. */
  graphEdges?: Uint32Array;
  /** The denoised proxy the samples were ordered along (auto on noisy input): its own
   * points as flat [x0, y0, x1, y1, ...], and edges as flat pairs of their indices. */
  proxyPoints?: Float64Array;
  proxyEdges?: Uint32Array;
  /** The points left out as stray (auto with `outliers` on), sorted; they have no edge. */
  outliers?: Uint32Array;
  /** With ReconstructOptions.stages: the algorithm's steps from the Delaunay edges to the
   * last, whose edges are `edges`. */
  stages?: Stage[];
}

export interface ReconstructOptions {
  algorithm: string;
  /** Parameter values by name; an absent optional parameter is "off". */
  params?: Record<string, number>;
  /** Also report the algorithm's stages (Reconstruction.stages); off costs nothing. */
  stages?: boolean;
}

/** What made the curves, for an SVG export's legend (the core's svg.hpp). */
export interface SvgLegend {
  algorithm: string;
  params: Record<string, number>;
  /** Against the ground truth on show, or null. */
  score: Score | null;
  /** Drawn below the curves; otherwise it is only the file's description. */
  visible: boolean;
}
/** Options whose algorithm may be left out: the core's wrapper then takes the registry's
 * default (the first it lists). The package's calls take this form. */
export type DefaultableOptions = Omit<ReconstructOptions, 'algorithm'> & { algorithm?: string };

/** How a reconstruction compares with ground-truth edges (the core's metrics.hpp). */
export interface Score {
  /** The edge set equals the truth's. */
  exact: boolean;
  edges: number;
  truthEdges: number;
  matchedEdges: number;
  precision: number;
  recall: number;
  f1: number;
  /** Symmetric Hausdorff distance between the two edge sets, as a fraction of the
   * points' bounding-box diagonal. */
  hausdorff: number;
  rms: number;
  curves: number;
  truthCurves: number;
  openEnds: number;
  truthOpenEnds: number;
  /** Every vertex of the reconstruction has degree at most 2. */
  manifold: boolean;
  /** Connected pieces over all points (an isolated point is one) and independent cycles,
   * of the reconstruction and of the truth. */
  components: number;
  truthComponents: number;
  cycles: number;
  truthCycles: number;
  /** As many pieces and cycles as the truth: one circle, not fragments or extra loops. */
  topologyCorrect: boolean;
  /** The truth's outliers (its points on no truth edge; exactness and topology above set
   * them aside), how many of them the result left with no edge, and the share of points
   * left with no edge that are outliers. */
  truthOutliers: number;
  outliersLeftOut: number;
  outlierPrecision: number;
}

/** One case of the core's ground-truth benchmark dataset (dataset.hpp). */
export interface DatasetCase {
  /** Unique, e.g. "corners-star5-sparse". */
  name: string;
  featureClass: string;
  shape: string;
  /** "dense" or "sparse". */
  sampling: string;
  /** Gaussian sigma as a fraction of the bounding-box diagonal. */
  noise: number;
  xy: Float64Array;
  /** Ground-truth edges as flat pairs of point indices. */
  truth: Uint32Array;
  /** Stray points (the outliers class), sorted indices with no truth edge. */
  outliers: Uint32Array;
}

/** A reconstruction with its polylines flat: what the module's reconstruct() returns, and
 * what crosses postMessage between the worker and its client (all the polylines' indices
 * in one buffer, transferred, and no array per polyline to clone). Polyline k is
 * polylineIndices[polylineOffsets[k] .. polylineOffsets[k + 1]], closed when
 * polylineClosed[k] is 1. The optional fields are absent when the result has none. */
export interface FlatReconstruction {
  edges: Uint32Array;
  polylineOffsets: Uint32Array;
  polylineIndices: Uint32Array;
  polylineClosed: Uint8Array;
  stats: Stats;
  warnings: string[];
  graphEdges?: Uint32Array;
  proxyPoints?: Float64Array;
  proxyEdges?: Uint32Array;
  outliers?: Uint32Array;
  stages?: Stage[];
}

/** What module functions return when the core reports a problem. */
export interface RawError {
  error: string;
  /** 0-based index of the offending point, or -1. */
  index: number;
}

/** What the module's sessionChanges() returns: flat id pairs. */
export interface RawSessionChanges {
  added: Uint32Array;
  removed: Uint32Array;
}

/** What the module's sessionInfo() returns. */
export interface RawSessionInfo {
  incremental: boolean;
  points: number;
  idBound: number;
  lastEditIncremental: boolean;
  lastEditRecomputed: number;
  lastEditMilliseconds: number;
}

/** The module's incremental sessions, addressed by numeric handles. Results and
 * changes are over point ids; functions without a value to return give null on success. */
export interface SessionModule {
  sessionCreate(algorithm: string, params: Record<string, number>): number | RawError;
  sessionDelete(handle: number): void;
  sessionInsert(handle: number, xy: Float64Array): Uint32Array | RawError;
  sessionMove(handle: number, id: number, x: number, y: number): null | RawError;
  sessionMoveMany(handle: number, ids: Uint32Array, xy: Float64Array): null | RawError;
  sessionRemove(handle: number, ids: Uint32Array): null | RawError;
  sessionSetOptions(
    handle: number,
    algorithm: string,
    params: Record<string, number>,
  ): null | RawError;
  sessionResult(handle: number): FlatReconstruction | RawError;
  sessionChanges(handle: number): RawSessionChanges | RawError;
  sessionInfo(handle: number): RawSessionInfo | RawError;
  sessionDelaunayEdges(handle: number): Uint32Array | RawError;
}

/** The loaded embind module, as far as this front end uses it. */
export interface RecurveModule extends SessionModule {
  reconstruct(
    xy: Float64Array,
    algorithm: string,
    params: Record<string, number>,
  ): FlatReconstruction | RawError;
  /** reconstruct() that also reports the algorithm's stages. */
  reconstructWithStages(
    xy: Float64Array,
    algorithm: string,
    params: Record<string, number>,
  ): FlatReconstruction | RawError;
  algorithms(): AlgorithmInfo[];
  /** Touches that much fresh heap once, so that later runs find it committed. */
  prefaultHeap(megabytes: number): void;
  /** Delaunay edges over caller indices (flat pairs). */
  delaunayEdges(xy: Float64Array): Uint32Array | RawError;
  /** Metrics of `edges` against `truthEdges` (flat pairs) over the points. */
  evaluate(xy: Float64Array, edges: Uint32Array, truthEdges: Uint32Array): Score | RawError;
  /** The benchmark dataset for a seed (a non-negative integer). */
  generateDataset(seed: number): DatasetCase[] | RawError;
  /** The dataset's feature classes in display order. */
  datasetClasses(): string[];
  /** The curves (polylines packed as a result packs them) over the points as SVG. */
  curvesSvg(
    xy: Float64Array,
    polylineOffsets: Uint32Array,
    polylineIndices: Uint32Array,
    polylineClosed: Uint8Array,
    legend: SvgLegend | null,
  ): string | RawError;
  // The two below come from the Emscripten runtime, not from the bindings, and depend on
  // its version and link flags.
  /** Emscripten's view of the whole wasm memory (its buffer is the heap). */
  HEAP8?: Int8Array;
  /** embind's count of live JS value handles (a leak check). */
  count_emval_handles?(): number;
}

export type ModuleFactory = (options: {
  wasmBinary?: ArrayBuffer | Uint8Array;
  locateFile?: (path: string) => string;
}) => Promise<RecurveModule>;
