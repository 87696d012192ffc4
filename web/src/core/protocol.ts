// Messages between the client (page) and the worker that hosts the engine.
import type { AlgorithmInfo, ReconstructOptions, Stats } from './types';

export interface ReconstructRequest {
  kind: 'reconstruct';
  id: number;
  xy: Float64Array;
  options: ReconstructOptions;
  /** Also return the Delaunay triangulation's edges (for the Delaunay layer). */
  delaunay: boolean;
}

export type WorkerRequest = ReconstructRequest;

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
}

export type WorkerReply =
  | { kind: 'ready'; algorithms: AlgorithmInfo[]; hasDelaunay: boolean }
  | { kind: 'fatal'; message: string }
  | { kind: 'result'; id: number; result: PackedReconstruction }
  | { kind: 'error'; id: number; message: string; index: number | null };
