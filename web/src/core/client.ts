// The asynchronous API the UI uses. One worker runs one request at a time; per channel
// only the newest request is kept, so a burst of edits never builds a queue of stale
// work. A newer request on the same channel supersedes the running one (its result is
// dropped), and if that run is already long the worker is restarted to cancel it.
import { RecurveError } from './errors';
import { unpackReconstruction } from './pack';
import type { WorkerReply, WorkerRequest } from './protocol';
import type {
  AlgorithmInfo,
  DatasetCase,
  Reconstruction,
  ReconstructOptions,
  Score,
} from './types';

export interface WorkerLike {
  postMessage(message: WorkerRequest, transfer: Transferable[]): void;
  terminate(): void;
  onmessage: ((event: MessageEvent<WorkerReply>) => void) | null;
  onerror: ((event: ErrorEvent) => void) | null;
}

export type Outcome =
  | {
      status: 'done';
      result: Reconstruction;
      /** Flat pairs of caller indices, when requested. */
      delaunayEdges: Uint32Array | null;
      /** Against the request's truth (null without one). It follows the result: the
       * curves can be shown first. Rejects if the truth does not fit the points. */
      score: Promise<Score | null>;
      /** Round trip seen by the page, including transfer. */
      elapsedMs: number;
    }
  | { status: 'superseded' };

export interface RequestOptions {
  /** Requests on different channels do not supersede each other. */
  channel?: string;
  delaunay?: boolean;
  /** Ground-truth edges (flat pairs over the same points) to score the result against. */
  truth?: Uint32Array | null;
}

/** What every consumer of reconstructions needs of the worker client (RecurveClient has
 * it; the tests give fakes). */
export interface ReconstructionClient {
  reconstruct(
    xy: Float64Array,
    options: ReconstructOptions,
    request?: RequestOptions,
  ): Promise<Outcome>;
  /** Stops a channel's work. */
  cancel?(channel?: string): void;
}

export interface ClientOptions {
  /** A superseded run older than this is cancelled by restarting the worker. */
  cancelAfterMs?: number;
  now?: () => number;
}

interface Job {
  id: number;
  channel: string;
  xy: Float64Array;
  options: ReconstructOptions;
  delaunay: boolean;
  truth: Uint32Array | null;
  startedAt: number;
  stale: boolean;
  resolve(outcome: Outcome): void;
  reject(error: Error): void;
}

/** A request outside the reconstruction queue (e.g. the dataset), answered by id. */
interface Call {
  request: WorkerRequest;
  resolve(value: unknown): void;
  reject(error: Error): void;
}

interface ScoreWaiter {
  resolve(score: Score | null): void;
  reject(error: Error): void;
}

const superseded: Outcome = { status: 'superseded' };

export function createDefaultWorker(): WorkerLike {
  return new Worker(new URL('./worker.ts', import.meta.url), { type: 'module' });
}

export class RecurveClient implements ReconstructionClient {
  /** The list the page was built with; every worker's core must list the same. */
  readonly algorithms: AlgorithmInfo[];
  /** Called with true when work starts and false when the worker is idle. */
  onBusyChange: ((busy: boolean) => void) | null = null;

  private worker!: WorkerLike;
  private ready = false;
  private broken: string | null = null;
  private nextId = 1;
  private running: Job | null = null;
  private readonly waiting = new Map<string, Job>();
  private readonly calls = new Map<number, Call>();
  /** Scores still to come, by the id of the request whose result has arrived. */
  private readonly scores = new Map<number, ScoreWaiter>();
  private readonly cancelAfterMs: number;
  private warmUpWanted = false;
  private readonly now: () => number;
  private readonly createWorker: () => WorkerLike;
  private firstReady!: Promise<void>;
  private firstBooted!: Promise<void>;
  private onFirstBooted: (() => void) | null = null;
  private busy = false;

  private constructor(
    algorithms: AlgorithmInfo[],
    createWorker: () => WorkerLike,
    options: ClientOptions,
  ) {
    this.algorithms = algorithms;
    this.createWorker = createWorker;
    this.cancelAfterMs = options.cancelAfterMs ?? 300;
    this.now = options.now ?? (() => performance.now());
    this.spawn();
  }

  /** Starts the worker and returns at once, with the algorithm list the page was built
   * with (generated/algorithms.json), so that the page can be built while the worker
   * loads the core; requests wait for it. `started` settles once the core is up, and
   * fails if the core lists other algorithms (a page and a core of different builds). */
  static open(
    algorithms: AlgorithmInfo[],
    createWorker: () => WorkerLike = createDefaultWorker,
    options: ClientOptions = {},
  ): RecurveClient {
    const client = new RecurveClient(algorithms, createWorker, options);
    // Reported through `started` and every request; not an unhandled rejection.
    client.firstReady.catch(() => {});
    return client;
  }

  /** Settles once the first worker has loaded the core. */
  get started(): Promise<void> {
    return this.firstReady;
  }

  /** Resolves once the first worker's script runs (or it failed). Until then, starting it
   * needs turns of the page's thread, which a long task of building the page would hold up. */
  get booted(): Promise<void> {
    return this.firstBooted;
  }

  /** Readies the worker's module while it is idle (see warmUp.ts), and every worker's
   * after a restart, so that a later large run is not slowed by a cold module. The page
   * asks once its first curves are shown: before that the warm-up would only delay them. */
  warmUp(): void {
    if (this.warmUpWanted) return;
    this.warmUpWanted = true;
    if (this.ready) this.worker.postMessage({ kind: 'warm-up' }, []);
  }

  /** The points are copied, so the caller may keep editing its array. */
  reconstruct(
    xy: Float64Array,
    options: ReconstructOptions,
    request: RequestOptions = {},
  ): Promise<Outcome> {
    if (this.broken) return Promise.reject(new RecurveError(this.broken));
    const channel = request.channel ?? 'main';
    return new Promise<Outcome>((resolve, reject) => {
      const job: Job = {
        id: this.nextId++,
        channel,
        xy: xy.slice(),
        options: {
          algorithm: options.algorithm,
          params: { ...(options.params ?? {}) },
          ...(options.stages ? { stages: true } : {}),
        },
        delaunay: request.delaunay ?? false,
        // Copied to be transferred: a clone of a large array costs more, on both sides.
        truth: request.truth ? request.truth.slice() : null,
        startedAt: 0,
        stale: false,
        resolve,
        reject,
      };
      this.waiting.get(channel)?.resolve(superseded);
      this.waiting.set(channel, job);
      const running = this.running;
      if (running && running.channel === channel) {
        running.stale = true;
        if (this.now() - running.startedAt > this.cancelAfterMs) this.restart();
      }
      this.pump();
    });
  }

  /** Stops the work of one channel: its waiting request is dropped and a running one is
   * abandoned by restarting the worker (wasm cannot be interrupted in place). Both resolve
   * as superseded. Requests on other channels are kept and sent to the fresh worker;
   * sessions live on their own worker (sessionClient.ts) and are not affected. */
  cancel(channel = 'main'): void {
    this.waiting.get(channel)?.resolve(superseded);
    this.waiting.delete(channel);
    if (this.running?.channel === channel) this.restart();
    this.pump();
  }

  /** The core's benchmark cases for a seed. Not superseded by reconstructions; if the
   * worker is restarted meanwhile, the request is sent again. */
  dataset(seed: number): Promise<DatasetCase[]> {
    if (this.broken) return Promise.reject(new RecurveError(this.broken));
    return new Promise<DatasetCase[]>((resolve, reject) => {
      const id = this.nextId++;
      const call: Call = {
        request: { kind: 'dataset', id, seed },
        resolve,
        reject,
      };
      this.calls.set(id, call);
      if (this.ready) this.worker.postMessage(call.request, []);
    });
  }

  dispose(): void {
    this.worker.terminate();
    this.running?.resolve(superseded);
    for (const job of this.waiting.values()) job.resolve(superseded);
    for (const waiter of this.scores.values()) waiter.resolve(null);
    this.running = null;
    this.waiting.clear();
    this.scores.clear();
    this.setBusy(false);
  }

  private spawn(): void {
    this.ready = false;
    this.worker = this.createWorker();
    this.firstReady ??= new Promise<void>((resolve, reject) => {
      this.onFirstReady = resolve;
      this.onFirstFailure = reject;
    });
    this.firstBooted ??= new Promise<void>((resolve) => (this.onFirstBooted = resolve));
    this.worker.onmessage = (event) => this.receive(event.data);
    this.worker.onerror = (event) => {
      event.preventDefault?.();
      this.fail(`the reconstruction worker failed: ${event.message || 'unknown error'}`);
    };
  }

  private onFirstReady: (() => void) | null = null;
  private onFirstFailure: ((error: Error) => void) | null = null;

  /** Cancels the running job by replacing the worker. */
  private restart(): void {
    this.worker.onmessage = null;
    this.worker.onerror = null;
    this.worker.terminate();
    this.running?.resolve(superseded);
    this.running = null;
    // A replaced worker's scores never come.
    for (const waiter of this.scores.values()) waiter.resolve(null);
    this.scores.clear();
    this.spawn();
  }

  private fail(message: string): void {
    this.broken = message;
    const error = new RecurveError(message);
    this.running?.reject(error);
    for (const job of this.waiting.values()) job.reject(error);
    for (const call of this.calls.values()) call.reject(error);
    for (const waiter of this.scores.values()) waiter.reject(error);
    this.scores.clear();
    this.running = null;
    this.waiting.clear();
    this.calls.clear();
    this.onFirstFailure?.(error);
    this.onFirstFailure = null;
    this.onFirstBooted?.();
    this.onFirstBooted = null;
    this.setBusy(false);
  }

  private receive(reply: WorkerReply): void {
    this.onFirstBooted?.();
    this.onFirstBooted = null;
    if (reply.kind === 'booting') return;
    if (reply.kind === 'ready') {
      if (JSON.stringify(reply.algorithms) !== JSON.stringify(this.algorithms)) {
        this.fail('the page and its reconstruction core come from different builds: reload');
        return;
      }
      this.ready = true;
      // A request sent while the core loaded starts running now.
      if (this.running) this.running.startedAt = this.now();
      this.onFirstReady?.();
      this.onFirstReady = null;
      this.onFirstFailure = null;
      // Calls made before this worker was ready, or lost with a replaced one.
      for (const call of this.calls.values()) this.worker.postMessage(call.request, []);
      this.pump();
      // After the waiting work, so that the warm-up only runs when there is none.
      if (this.warmUpWanted) this.worker.postMessage({ kind: 'warm-up' }, []);
      return;
    }
    if (reply.kind === 'fatal') {
      this.fail(reply.message);
      return;
    }
    if (reply.kind === 'score') {
      const waiter = this.scores.get(reply.id);
      this.scores.delete(reply.id);
      if (reply.message !== null) waiter?.reject(new RecurveError(reply.message));
      else waiter?.resolve(reply.score);
      return;
    }
    const call = this.calls.get(reply.id);
    if (call) {
      this.calls.delete(reply.id);
      if (reply.kind === 'dataset') call.resolve(reply.cases);
      else if (reply.kind === 'error') call.reject(new RecurveError(reply.message, reply.index));
      return;
    }
    const job = this.running;
    if (!job || job.id !== reply.id) return;
    this.running = null;
    if (job.stale) job.resolve(superseded);
    else if (reply.kind === 'result') {
      const score = job.truth
        ? new Promise<Score | null>((resolve, reject) =>
            this.scores.set(job.id, { resolve, reject }),
          )
        : Promise.resolve(null);
      // A caller that ignores the score should not see an unhandled rejection.
      score.catch(() => {});
      job.resolve({
        status: 'done',
        result: unpackReconstruction(reply.result),
        delaunayEdges: reply.result.delaunayEdges,
        score,
        elapsedMs: this.now() - job.startedAt,
      });
    } else if (reply.kind === 'error') {
      job.reject(new RecurveError(reply.message, reply.index));
    }
    this.pump();
  }

  private pump(): void {
    // A worker still loading its core keeps the request until it can run it: sent now,
    // it does not wait for this thread to see the worker's 'ready' (which may be busy
    // building the page).
    if (!this.broken && !this.running && this.waiting.size > 0) {
      // The main channel (what the person sees) goes first.
      const channel = this.waiting.has('main') ? 'main' : this.waiting.keys().next().value!;
      const job = this.waiting.get(channel)!;
      this.waiting.delete(channel);
      job.startedAt = this.now();
      this.running = job;
      const request: WorkerRequest = {
        kind: 'reconstruct',
        id: job.id,
        xy: job.xy,
        options: job.options,
        delaunay: job.delaunay,
        truth: job.truth,
      };
      const transfer: Transferable[] = [job.xy.buffer];
      if (job.truth) transfer.push(job.truth.buffer);
      this.worker.postMessage(request, transfer);
    }
    this.setBusy(this.running !== null || this.waiting.size > 0);
  }

  private setBusy(busy: boolean): void {
    if (busy === this.busy) return;
    this.busy = busy;
    this.onBusyChange?.(busy);
  }
}
