// Messages between the client (page) and the worker that hosts the engine.
import type { AlgorithmInfo, DatasetCase, ReconstructOptions, Score, Stats } from './types';

export interface ReconstructRequest {
  kind: 'reconstruct';
  id: number;
  xy: Float64Array;
  options: ReconstructOptions;
  /** Also return the Delaunay triangulation's edges (for the Delaunay layer). */
  delaunay: boolean;
  /** Ground-truth edges (flat pairs) to score the result against, or null. */
  truth: Uint32Array | null;
}

/** The core's benchmark dataset for a seed; answered with 'dataset' or 'error'. */
export interface DatasetRequest {
  kind: 'dataset';
  id: number;
  seed: number;
}

export type WorkerRequest = ReconstructRequest | DatasetRequest;

/** A reconstruction as it crosses postMessage: the polylines stay flat so that their
 * indices travel in one transferred buffer. */
export interface PackedReconstruction {
  edges: Uint32Array;
  polylineOffsets: Uint32Array;
  polylineIndices: Uint32Array;
  polylineClosed: Uint8Array;
  stats: Stats;
  warnings: string[];
  delaunayEdges: Uint32Array | null;
  graphEdges: Uint32Array | null;
  /** Against the request's truth, when it had one. */
  score: Score | null;
}

export type WorkerReply =
  | { kind: 'ready'; algorithms: AlgorithmInfo[]; hasDelaunay: boolean }
  | { kind: 'fatal'; message: string }
  | { kind: 'result'; id: number; result: PackedReconstruction }
  | { kind: 'dataset'; id: number; cases: DatasetCase[] }
  | { kind: 'error'; id: number; message: string; index: number | null };
