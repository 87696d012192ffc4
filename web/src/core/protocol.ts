// The one protocol between a client and the worker that hosts the engine (workerHost.ts):
// the app's reconstruction and session workers and the npm package's createWorker() all
// speak it. Every request but the warm-up carries an id, and every reply to it carries the
// same id; typed arrays travel in transfer lists. Also the merging of queued session
// edits, which both sides rely on.
import type {
  AlgorithmInfo,
  DatasetCase,
  DefaultableOptions,
  FlatReconstruction,
  ReconstructOptions,
  Score,
  SvgLegend,
} from './types';
import type { FlatPolylines } from './pack';

/** Answered with 'result' (then 'score' when `truth` is given) or 'error'. */
export interface ReconstructRequest {
  kind: 'reconstruct';
  id: number;
  xy: Float64Array;
  options: DefaultableOptions;
  /** Also return the Delaunay triangulation's edges (for the Delaunay layer). */
  delaunay?: boolean;
  /** Ground-truth edges (flat pairs) to score the result against, or null. */
  truth?: Uint32Array | null;
}

/** Scores `edges` against `truth` over the points; answered with 'evaluation' or 'error'. */
export interface EvaluateRequest {
  kind: 'evaluate';
  id: number;
  xy: Float64Array;
  edges: Uint32Array;
  truth: Uint32Array;
}

/** The curves over the points as SVG (the core's writer); answered with 'svg' or 'error'. */
export interface SvgRequest {
  kind: 'svg';
  id: number;
  xy: Float64Array;
  polylines: FlatPolylines;
  legend: SvgLegend | null;
}

/** The core's benchmark dataset for a seed; answered with 'dataset' or 'error'. */
export interface DatasetRequest {
  kind: 'dataset';
  id: number;
  seed: number;
}

/** One edit of a session that lives in the worker; a request's edits apply in order. */
export type SessionEdit =
  | { op: 'insert'; xy: Float64Array }
  /** ids[k] moves to (xy[2k], xy[2k+1]). */
  | { op: 'move'; ids: Uint32Array; xy: Float64Array }
  | { op: 'remove'; ids: Uint32Array }
  | { op: 'options'; options: ReconstructOptions };

/** Drives an incremental session in the worker, answered with a SessionReply or,
 * when the session does not exist or cannot be created, an 'error'. Requests are never
 * superseded: each one changes the session's state. */
export interface SessionRequest {
  kind: 'session';
  id: number;
  /** The client's number for the session. */
  session: number;
  /** Create the session, empty, with these options before the edits (replacing one with
   * the same number). */
  create?: DefaultableOptions;
  edits: SessionEdit[];
  /** Also send the whole result, e.g. to (re)build buffers or to resynchronise. */
  full?: boolean;
  /** Skip computing changes; the next reply that computes them covers these edits too.
   * For a global algorithm, whose changes cost a full recompute, so a drag can send its
   * moves every frame and ask for the changes only as often as it can afford. */
  skipChanges?: boolean;
  /** Also send the Delaunay edges added and removed since the last request of this
   * session that asked (all of them the first time, or after a request that did not). */
  delaunay?: boolean;
  /** Dispose of the session after the edits. */
  close?: boolean;
}

export interface SessionReply {
  kind: 'session';
  id: number;
  session: number;
  /** The ids given to the points of the request's insert edits, concatenated in order. */
  inserted: Uint32Array;
  /** Edges added and removed (flat id pairs) since the last reply that carried changes. */
  added: Uint32Array;
  removed: Uint32Array;
  /** With `delaunay`: the triangulation's edge changes (flat id pairs, sorted). */
  delaunayAdded: Uint32Array | null;
  delaunayRemoved: Uint32Array | null;
  /** With `full`: the whole reconstruction over ids. */
  result: FlatReconstruction | null;
  /** Whether the algorithm is local: edits are cheap and changes are incremental. */
  incremental: boolean;
  points: number;
  /** Time in the worker for the edits and the changes. */
  milliseconds: number;
  /** The edit that failed, or null. The edits before it took effect (and are in `added` /
   * `removed`); it and those after it did not. */
  error: { edit: number; message: string; index: number | null } | null;
}

/** Ready the module while the worker is idle (see warmUp.ts); nothing is answered. */
export interface WarmUpRequest {
  kind: 'warm-up';
}

export type WorkerRequest =
  | ReconstructRequest
  | EvaluateRequest
  | SvgRequest
  | DatasetRequest
  | SessionRequest
  | WarmUpRequest;

/** The requests that are answered, by the id they carry. */
export type AnsweredRequest = Exclude<WorkerRequest, WarmUpRequest>;

export type WorkerReply =
  /** The worker's script runs (it loads the core next). */
  | { kind: 'booting' }
  /** The core is loaded; sent once per worker (not again after a reload). */
  | { kind: 'ready'; algorithms: AlgorithmInfo[] }
  /** The core could not be loaded: the worker answers nothing more. */
  | { kind: 'fatal'; message: string }
  | { kind: 'result'; id: number; result: FlatReconstruction; delaunayEdges: Uint32Array | null }
  /** After the result of a request with truth: its score, or why it has none. */
  | { kind: 'score'; id: number; score: Score | null; message: string | null }
  | { kind: 'evaluation'; id: number; score: Score }
  | { kind: 'svg'; id: number; svg: string }
  | { kind: 'dataset'; id: number; cases: DatasetCase[] }
  | SessionReply
  | { kind: 'error'; id: number; message: string; index: number | null };

/** The reply that settles a request, by the request's kind. */
export interface AnswerOf {
  reconstruct: Extract<WorkerReply, { kind: 'result' }>;
  evaluate: Extract<WorkerReply, { kind: 'evaluation' }>;
  svg: Extract<WorkerReply, { kind: 'svg' }>;
  dataset: Extract<WorkerReply, { kind: 'dataset' }>;
  session: SessionReply;
}

/** Merges a queue of edits waiting to be sent: consecutive moves become one move edit in
 * which each point keeps only its last position. What the session ends up with is the
 * same; what changes() reports is the same net difference. */
export function coalesceEdits(edits: readonly SessionEdit[]): SessionEdit[] {
  const out: SessionEdit[] = [];
  let moves: Map<number, [number, number]> | null = null;
  const flush = () => {
    if (!moves) return;
    const ids = Uint32Array.from(moves.keys());
    const xy = new Float64Array(2 * ids.length);
    let k = 0;
    for (const [x, y] of moves.values()) {
      xy[k++] = x;
      xy[k++] = y;
    }
    out.push({ op: 'move', ids, xy });
    moves = null;
  };
  for (const edit of edits) {
    if (edit.op !== 'move') {
      flush();
      out.push(edit);
      continue;
    }
    moves ??= new Map();
    for (let k = 0; k < edit.ids.length; ++k) {
      // Re-inserting puts the point at the end, so the merged order follows the last moves.
      moves.delete(edit.ids[k]);
      moves.set(edit.ids[k], [edit.xy[2 * k], edit.xy[2 * k + 1]]);
    }
  }
  flush();
  return out;
}
