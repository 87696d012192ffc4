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
import { RecurveError } from './errors';
import {
  coalesceEdits,
  type AnyWorkerReply,
  type AnyWorkerRequest,
  type SessionEdit,
  type SessionReply,
  type SessionRequest,
} from './protocol';
import type { ReconstructOptions } from './types';

export interface SessionWorkerLike {
  postMessage(message: AnyWorkerRequest, transfer: Transferable[]): void;
  terminate(): void;
  onmessage: ((event: MessageEvent<AnyWorkerReply>) => void) | null;
  onerror: ((event: ErrorEvent) => void) | null;
}

export function createSessionWorker(): SessionWorkerLike {
  return new Worker(new URL('./worker.ts', import.meta.url), { type: 'module' });
}

type Pending = { resolve(reply: SessionReply): void; reject(error: Error): void };

export class SessionClient {
  private readonly worker: SessionWorkerLike;
  private readonly pending = new Map<number, Pending>();
  private nextRequest = 1;
  private nextSession = 1;
  private broken: string | null = null;

  private constructor(worker: SessionWorkerLike) {
    this.worker = worker;
  }

  /** Starts the worker and resolves once its core is loaded. */
  static start(
    createWorker: () => SessionWorkerLike = createSessionWorker,
  ): Promise<SessionClient> {
    const client = new SessionClient(createWorker());
    return new Promise((resolve, reject) => {
      client.worker.onerror = (event) => {
        event.preventDefault?.();
        const message = `the session worker failed: ${event.message || 'unknown error'}`;
        client.fail(message);
        reject(new RecurveError(message));
      };
      client.worker.onmessage = (event) => {
        const reply = event.data;
        if (reply.kind === 'ready') resolve(client);
        else if (reply.kind === 'fatal') {
          client.fail(reply.message);
          reject(new RecurveError(reply.message));
        } else client.receive(reply);
      };
    });
  }

  /** A new session in the worker, created with its first request. */
  open(options: ReconstructOptions): RemoteSession {
    return new RemoteSession(this, this.nextSession++, options);
  }

  /** Sends one request; resolves with its reply or rejects with the worker's error. */
  request(request: Omit<SessionRequest, 'kind' | 'id'>): Promise<SessionReply> {
    if (this.broken) return Promise.reject(new RecurveError(this.broken));
    const id = this.nextRequest++;
    const message: SessionRequest = { kind: 'session', id, ...request };
    const transfer: ArrayBuffer[] = [];
    for (const edit of request.edits) {
      if (edit.op === 'insert') transfer.push(edit.xy.buffer as ArrayBuffer);
      if (edit.op === 'move')
        transfer.push(edit.xy.buffer as ArrayBuffer, edit.ids.buffer as ArrayBuffer);
      if (edit.op === 'remove') transfer.push(edit.ids.buffer as ArrayBuffer);
    }
    return new Promise((resolve, reject) => {
      this.pending.set(id, { resolve, reject });
      this.worker.postMessage(message, [...new Set(transfer)]);
    });
  }

  dispose(): void {
    this.worker.terminate();
    this.fail('the session client was disposed');
  }

  private receive(reply: AnyWorkerReply): void {
    if (reply.kind !== 'session' && reply.kind !== 'error') return;
    const call = this.pending.get(reply.id);
    if (!call) return;
    this.pending.delete(reply.id);
    if (reply.kind === 'session') call.resolve(reply);
    else call.reject(new RecurveError(reply.message, reply.index));
  }

  private fail(message: string): void {
    this.broken ??= message;
    const error = new RecurveError(message);
    for (const call of this.pending.values()) call.reject(error);
    this.pending.clear();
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
    const request: Omit<SessionRequest, 'kind' | 'id'> = {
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
