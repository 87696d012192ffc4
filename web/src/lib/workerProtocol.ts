// Messages between the package's async client and its worker (a Web Worker or a Node
// worker thread; both speak this).
import type { PackedReconstruction } from '../core/protocol';
import type { AlgorithmInfo, DatasetCase, ReconstructOptions, Score } from '../core/types';

export type LibRequest =
  | { id: number; method: 'algorithms' }
  | { id: number; method: 'reconstruct'; xy: Float64Array; options: ReconstructOptions }
  | { id: number; method: 'evaluate'; xy: Float64Array; edges: Uint32Array; truth: Uint32Array }
  | { id: number; method: 'generateDataset'; seed: number };

export type LibReply =
  | { id: number; method: 'algorithms'; value: AlgorithmInfo[] }
  | { id: number; method: 'reconstruct'; value: PackedReconstruction }
  | { id: number; method: 'evaluate'; value: Score }
  | { id: number; method: 'generateDataset'; value: DatasetCase[] }
  | { id: number; method: 'error'; message: string; index: number | null }
  /** The worker could not load the core; every request fails. */
  | { id: -1; method: 'fatal'; message: string };
