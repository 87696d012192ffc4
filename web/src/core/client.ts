// The asynchronous API the UI uses. One worker runs one request at a time; per channel
// only the newest request is kept, so a burst of edits never builds a queue of stale
// work. A newer request on the same channel supersedes the running one (its result is
// dropped), and if that run is already long the worker is restarted to cancel it.
import {
  webWorkerPort,
  WorkerConnection,
  WorkerRestarted,
  type Settled,
  type WorkerLike,
} from './connection';
import { RecurveError } from './errors';
import { packPolylines, unpackReconstruction } from './pack';
import type {
  AlgorithmInfo,
  DatasetCase,
  Polyline,
  Reconstruction,
  ReconstructOptions,
  Score,
  SvgLegend,
} from './types';

export type { WorkerLike } from './connection';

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

  private readonly connection: WorkerConnection;
  private ready = false;
  private running: Job | null = null;
  private readonly waiting = new Map<string, Job>();
  /** Scores still to come, by the id of the request whose result has arrived. */
  private readonly scores = new Map<number, ScoreWaiter>();
  private readonly cancelAfterMs: number;
  private warmUpWanted = false;
  private readonly now: () => number;
  private readonly firstReady: Promise<void>;
  private readonly firstBooted: Promise<void>;
  private onFirstReady: (() => void) | null = null;
  private onFirstFailure: ((error: Error) => void) | null = null;
  private onFirstBooted: (() => void) | null = null;
  private busy = false;

  private constructor(
    algorithms: AlgorithmInfo[],
    createWorker: () => WorkerLike,
    options: ClientOptions,
  ) {
    this.algorithms = algorithms;
    this.cancelAfterMs = options.cancelAfterMs ?? 300;
    this.now = options.now ?? (() => performance.now());
    this.firstReady = new Promise<void>((resolve, reject) => {
      this.onFirstReady = resolve;
      this.onFirstFailure = reject;
    });
    this.firstBooted = new Promise<void>((resolve) => (this.onFirstBooted = resolve));
    this.connection = new WorkerConnection(() => {
      this.ready = false;
      return webWorkerPort(
        createWorker(),
        (message) => `the reconstruction worker failed: ${message || 'unknown error'}`,
      );
    });
    this.connection.onBooted = () => {
      this.onFirstBooted?.();
      this.onFirstBooted = null;
    };
    this.connection.onReady = (listed) => this.workerReady(listed);
    this.connection.onOtherReply = (reply) => {
      if (reply.kind !== 'score') return;
      const waiter = this.scores.get(reply.id);
      this.scores.delete(reply.id);
      if (reply.message !== null) waiter?.reject(new RecurveError(reply.message));
      else waiter?.resolve(reply.score);
    };
    this.connection.onFailure = (error) => this.failed(error);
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
    if (this.ready) this.connection.notify({ kind: 'warm-up' });
  }

  /** The points are copied, so the caller may keep editing its array. */
  reconstruct(
    xy: Float64Array,
    options: ReconstructOptions,
    request: RequestOptions = {},
  ): Promise<Outcome> {
    const broken = this.connection.failed;
    if (broken !== null) return Promise.reject(new RecurveError(broken));
    const channel = request.channel ?? 'main';
    return new Promise<Outcome>((resolve, reject) => {
      const job: Job = {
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

  /** The curves over the points as SVG, by the core's one writer. Not superseded by
   * reconstructions; if the worker is restarted meanwhile, the request is sent again. */
  async curvesSvg(
    xy: Float64Array,
    polylines: readonly Polyline[],
    legend: SvgLegend | null,
  ): Promise<string> {
    // Copied by the structured clone, not transferred: a resent request posts them again.
    const reply = await this.connection.call(
      { kind: 'svg', xy, polylines: packPolylines(polylines), legend },
      { resend: true },
    );
    return reply.svg;
  }

  /** The core's benchmark cases for a seed. Not superseded by reconstructions; if the
   * worker is restarted meanwhile, the request is sent again. */
  async dataset(seed: number): Promise<DatasetCase[]> {
    const reply = await this.connection.call({ kind: 'dataset', seed }, { resend: true });
    return reply.cases;
  }

  dispose(): void {
    this.running?.resolve(superseded);
    this.running = null;
    for (const job of this.waiting.values()) job.resolve(superseded);
    this.waiting.clear();
    this.dropScores();
    this.connection.dispose('the reconstruction client was disposed');
    this.setBusy(false);
  }

  private workerReady(listed: AlgorithmInfo[]): void {
    if (JSON.stringify(listed) !== JSON.stringify(this.algorithms)) {
      this.connection.fail(
        'the page and its reconstruction core come from different builds: reload',
      );
      return;
    }
    this.ready = true;
    // A request sent while the core loaded starts running now.
    if (this.running) this.running.startedAt = this.now();
    this.onFirstReady?.();
    this.onFirstReady = null;
    this.onFirstFailure = null;
    // After the waiting work, so that the warm-up only runs when there is none.
    if (this.warmUpWanted) this.connection.notify({ kind: 'warm-up' });
  }

  /** Cancels the running job by replacing the worker. */
  private restart(): void {
    // A replaced worker's scores never come.
    this.dropScores();
    this.connection.restart();
  }

  private dropScores(): void {
    for (const waiter of this.scores.values()) waiter.resolve(null);
    this.scores.clear();
  }

  private failed(error: RecurveError): void {
    this.running?.reject(error);
    this.running = null;
    for (const job of this.waiting.values()) job.reject(error);
    this.waiting.clear();
    for (const waiter of this.scores.values()) waiter.reject(error);
    this.scores.clear();
    this.onFirstFailure?.(error);
    this.onFirstFailure = null;
    this.setBusy(false);
  }

  private finish(job: Job, outcome: Settled<'reconstruct'>): void {
    if (this.running !== job) return;
    this.running = null;
    if (job.stale || ('error' in outcome && outcome.error instanceof WorkerRestarted)) {
      job.resolve(superseded);
    } else if ('error' in outcome) {
      job.reject(outcome.error);
    } else {
      const score = job.truth
        ? new Promise<Score | null>((resolve, reject) =>
            this.scores.set(outcome.reply.id, { resolve, reject }),
          )
        : Promise.resolve(null);
      // A caller that ignores the score should not see an unhandled rejection.
      score.catch(() => {});
      job.resolve({
        status: 'done',
        result: unpackReconstruction(outcome.reply.result),
        delaunayEdges: outcome.reply.delaunayEdges,
        score,
        elapsedMs: this.now() - job.startedAt,
      });
    }
    this.pump();
  }

  private pump(): void {
    // A worker still loading its core keeps the request until it can run it: sent now,
    // it does not wait for this thread to see the worker's 'ready' (which may be busy
    // building the page).
    if (this.connection.failed === null && !this.running && this.waiting.size > 0) {
      // The main channel (what the person sees) goes first.
      const channel = this.waiting.has('main') ? 'main' : this.waiting.keys().next().value!;
      const job = this.waiting.get(channel)!;
      this.waiting.delete(channel);
      job.startedAt = this.now();
      this.running = job;
      const transfer: Transferable[] = [job.xy.buffer];
      if (job.truth) transfer.push(job.truth.buffer);
      this.connection.send(
        {
          kind: 'reconstruct',
          xy: job.xy,
          options: job.options,
          delaunay: job.delaunay,
          truth: job.truth,
        },
        (outcome) => this.finish(job, outcome),
        { transfer },
      );
    }
    this.setBusy(this.running !== null || this.waiting.size > 0);
  }

  private setBusy(busy: boolean): void {
    if (busy === this.busy) return;
    this.busy = busy;
    this.onBusyChange?.(busy);
  }
}
