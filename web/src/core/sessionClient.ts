// The page's side of the session protocol. Sessions run on a worker of their
// own, never restarted to cancel work the way RecurveClient restarts its worker, so the
// session state in it survives.
//
// A RemoteSession queues edits and keeps one request in flight: edits made while a reply
// is outstanding are merged (coalesceEdits) and sent together when it arrives. So a drag
// sends as often as the worker keeps up, a global algorithm's recompute throttles itself,
// and the page only ever receives edge changes (transferred typed arrays) to patch its
// buffers with.
//
// Ids need no round trip: a session gives the k-th point ever inserted into it id k, so
// insert() returns the ids at once. Every insert is checked here first (finite
// coordinates) so that the prediction holds; the reply's `inserted` confirms it.
import { webWorkerPort, WorkerConnection, type WorkerLike } from './connection';
import { RecurveError } from './errors';
import {
  coalesceEdits,
  type SessionEdit,
  type SessionReply,
  type SessionRequest,
} from './protocol';
import type { ReconstructOptions } from './types';

/** The session worker: the same as the reconstruction worker's. */
export type SessionWorkerLike = WorkerLike;

export function createSessionWorker(): SessionWorkerLike {
  return new Worker(new URL('./worker.ts', import.meta.url), { type: 'module' });
}

/** A session request without what the client fills in. */
export type SessionCall = Omit<SessionRequest, 'kind' | 'id'>;

/** The buffers of a request's edits, each once (an array may be in two edits). */
export function editTransfer(edits: readonly SessionEdit[]): ArrayBuffer[] {
  const transfer = new Set<ArrayBuffer>();
  for (const edit of edits) {
    if (edit.op === 'insert' || edit.op === 'move') transfer.add(edit.xy.buffer as ArrayBuffer);
    if (edit.op === 'move' || edit.op === 'remove') transfer.add(edit.ids.buffer as ArrayBuffer);
  }
  return [...transfer];
}

export class SessionClient {
  private readonly connection: WorkerConnection;
  private nextSession = 1;

  private constructor(connection: WorkerConnection) {
    this.connection = connection;
  }

  /** Starts the worker and resolves once its core is loaded. */
  static start(
    createWorker: () => SessionWorkerLike = createSessionWorker,
  ): Promise<SessionClient> {
    const connection = new WorkerConnection(() =>
      webWorkerPort(
        createWorker(),
        (message) => `the session worker failed: ${message || 'unknown error'}`,
      ),
    );
    const client = new SessionClient(connection);
    return new Promise((resolve, reject) => {
      connection.onReady = () => resolve(client);
      connection.onFailure = reject;
    });
  }

  /** A new session in the worker, created with its first request. */
  open(options: ReconstructOptions): RemoteSession {
    return new RemoteSession(this, this.nextSession++, options);
  }

  /** Sends one request, the edits' buffers moved; resolves with its reply or rejects with
   * the worker's error. */
  request(request: SessionCall): Promise<SessionReply> {
    return this.connection.call(
      { kind: 'session', ...request },
      { transfer: editTransfer(request.edits) },
    );
  }

  dispose(): void {
    this.connection.dispose('the session client was disposed');
  }
}

export class RemoteSession {
  /** Every reply, in order: patch the drawing with reply.added / reply.removed. */
  onReply: ((reply: SessionReply) => void) | null = null;
  /** A request the worker could not serve (e.g. it restarted and lost the session):
   * open a new session with the drawing's points. */
  onError: ((error: Error) => void) | null = null;

  private readonly client: SessionClient;
  private readonly number: number;
  private queue: SessionEdit[] = [];
  private created: ReconstructOptions | null;
  private wantFull = false;
  private wantDelaunay = false;
  /** A request must go out even without edits (the Delaunay layer was switched on). */
  private poke = false;
  private closing = false;
  private closeSent = false;
  private inFlight = false;
  private nextId = 0;
  private idle: Promise<void> = Promise.resolve();
  private settle: (() => void) | null = null;

  constructor(client: SessionClient, number: number, options: ReconstructOptions) {
    this.client = client;
    this.number = number;
    this.created = { algorithm: options.algorithm, params: { ...(options.params ?? {}) } };
    this.flush();
  }

  /** Queues the points [x0, y0, ...] and returns the ids they will have. Throws
   * RecurveError (naming the point) for a non-finite coordinate. */
  insert(xy: Float64Array): Uint32Array {
    if (xy.length % 2 !== 0) throw new RecurveError(`coordinate array has odd length ${xy.length}`);
    for (let k = 0; k < xy.length; ++k) {
      if (!Number.isFinite(xy[k])) {
        throw new RecurveError(`point ${k >> 1} has a non-finite coordinate`, k >> 1);
      }
    }
    const ids = new Uint32Array(xy.length / 2);
    for (let k = 0; k < ids.length; ++k) ids[k] = this.nextId++;
    this.push({ op: 'insert', xy: xy.slice() });
    return ids;
  }

  move(id: number, x: number, y: number): void {
    this.push({ op: 'move', ids: Uint32Array.of(id), xy: Float64Array.of(x, y) });
  }

  /** Moves several points at once: `xy` holds the new x, y of each of `ids`. */
  moveMany(ids: Uint32Array, xy: Float64Array): void {
    this.push({ op: 'move', ids: ids.slice(), xy: xy.slice() });
  }

  remove(ids: Uint32Array | readonly number[]): void {
    this.push({ op: 'remove', ids: Uint32Array.from(ids) });
  }

  setOptions(options: ReconstructOptions): void {
    this.push({
      op: 'options',
      options: { algorithm: options.algorithm, params: { ...(options.params ?? {}) } },
    });
  }

  /** Whether every reply carries the Delaunay edge changes (for a live Delaunay layer).
   * Switching on sends a request at once, whose reply holds all the edges. */
  setDelaunay(on: boolean): void {
    if (on === this.wantDelaunay) return;
    this.wantDelaunay = on;
    if (on) {
      this.poke = true;
      this.flush();
    }
  }

  /** Asks for the whole result with the next reply (to rebuild buffers). */
  requestFull(): void {
    this.wantFull = true;
    this.flush();
  }

  /** Closes the session in the worker after the queued edits. */
  close(): void {
    this.closing = true;
    this.flush();
  }

  /** Edits queued but not yet sent. Read in onReply: 0 means the reply covers every
   * edit made so far. */
  get pendingEdits(): number {
    return this.queue.length;
  }

  /** Resolves when every queued edit has been answered. */
  settled(): Promise<void> {
    return this.idle;
  }

  private push(edit: SessionEdit): void {
    if (this.closing) throw new RecurveError('this session is closed');
    this.queue.push(edit);
    this.flush();
  }

  private flush(): void {
    if (this.inFlight) return;
    const work =
      this.created ||
      this.queue.length > 0 ||
      this.wantFull ||
      this.poke ||
      (this.closing && !this.closeSent);
    if (!work) {
      this.done();
      return;
    }
    if (!this.settle) this.idle = new Promise((resolve) => (this.settle = resolve));
    const request: SessionCall = {
      session: this.number,
      edits: coalesceEdits(this.queue),
      full: this.wantFull,
      delaunay: this.wantDelaunay,
      close: this.closing,
    };
    this.poke = false;
    if (this.created) request.create = this.created;
    this.closeSent = this.closing;
    this.queue = [];
    this.created = null;
    this.wantFull = false;
    this.inFlight = true;
    this.client.request(request).then(
      (reply) => {
        this.inFlight = false;
        this.onReply?.(reply);
        this.flush();
      },
      (error: Error) => {
        this.inFlight = false;
        this.onError?.(error);
        this.queue = [];
        this.done();
      },
    );
  }

  private done(): void {
    this.settle?.();
    this.settle = null;
  }
}
