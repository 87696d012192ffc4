// The client's side of the protocol (protocol.ts), shared by every client of a worker
// host: the app's reconstruction client (client.ts), its session client
// (sessionClient.ts) and the npm package's createWorker(). It starts the worker, numbers
// the requests and hands each reply to the request it answers, restarts the worker to
// abandon the work it runs (wasm cannot be interrupted in place), and fails every request
// once the worker cannot serve any more.
import { RecurveError } from './errors';
import type { AnsweredRequest, AnswerOf, WorkerReply, WorkerRequest } from './protocol';
import type { AlgorithmInfo } from './types';

/** A started worker, however the platform made it. */
export interface WorkerPort {
  post(message: WorkerRequest, transfer: Transferable[]): void;
  /** Replies, and a failure of the worker itself (it could not start or it died). */
  listen(onReply: (reply: WorkerReply) => void, onFailure: (message: string) => void): void;
  /** Whether requests are pending: in Node an idle worker does not keep the process alive. */
  hold(busy: boolean): void;
  terminate(): void;
}

/** What the connection needs of a Web Worker (the tests give fakes). */
export interface WorkerLike {
  postMessage(message: WorkerRequest, transfer: Transferable[]): void;
  terminate(): void;
  onmessage: ((event: MessageEvent<WorkerReply>) => void) | null;
  onerror: ((event: ErrorEvent) => void) | null;
}

/** A Web Worker as a port; `describe` turns the message of its error event (possibly
 * empty) into the failure's message. */
export function webWorkerPort(
  worker: WorkerLike,
  describe: (message: string) => string,
): WorkerPort {
  return {
    post: (message, transfer) => worker.postMessage(message, transfer),
    listen: (onReply, onFailure) => {
      worker.onmessage = (event) => onReply(event.data);
      worker.onerror = (event) => {
        event.preventDefault?.();
        onFailure(describe(event.message));
      };
    },
    hold: () => {},
    terminate: () => {
      worker.onmessage = null;
      worker.onerror = null;
      worker.terminate();
    },
  };
}

/** Why a request was not answered: its worker was restarted first. */
export class WorkerRestarted extends RecurveError {
  constructor() {
    super('the request was abandoned: its worker was restarted');
  }
}

// Distributes Omit over the union, so that each request keeps its own fields.
type WithoutId<R> = R extends AnsweredRequest ? Omit<R, 'id'> : never;
export type RequestBody = WithoutId<AnsweredRequest>;
type Kind = AnsweredRequest['kind'];

export type Settled<K extends Kind> = { reply: AnswerOf[K] } | { error: RecurveError };

export interface SendOptions {
  transfer?: Transferable[];
  /** Sent once the worker is ready, and again to the fresh worker after a restart instead
   * of being abandoned (only for requests without a transfer list, whose arguments are
   * still there to send). */
  resend?: boolean;
  /** Names the request in the error when its arguments cannot be sent (default: its kind). */
  label?: string;
}

interface Call {
  request: AnsweredRequest;
  transfer: Transferable[];
  resend: boolean;
  /** Posted to the current worker. */
  posted: boolean;
  settle(outcome: { reply: WorkerReply } | { error: RecurveError }): void;
}

export interface ConnectionOptions {
  /** Put before the worker's own message when its core cannot be loaded. */
  fatalPrefix?: string;
}

export class WorkerConnection {
  /** Each worker's 'ready', with the algorithms its core lists. */
  onReady: ((algorithms: AlgorithmInfo[]) => void) | null = null;
  /** The first message of each worker (its script runs), or its failure. */
  onBooted: (() => void) | null = null;
  /** Replies no request waits for any more, e.g. the score that follows a result. */
  onOtherReply: ((reply: WorkerReply) => void) | null = null;
  /** Once, when the worker can serve no more requests. */
  onFailure: ((error: RecurveError) => void) | null = null;

  private readonly start: () => WorkerPort;
  private readonly fatalPrefix: string;
  private port!: WorkerPort;
  private readonly calls = new Map<number, Call>();
  private nextId = 1;
  private failure: string | null = null;
  /** The current worker has loaded its core. */
  private ready = false;

  constructor(start: () => WorkerPort, options: ConnectionOptions = {}) {
    this.start = start;
    this.fatalPrefix = options.fatalPrefix ?? '';
    this.spawn();
  }

  /** The message every request now fails with, or null while the worker serves. */
  get failed(): string | null {
    return this.failure;
  }

  /** Sends a request (numbered here) and returns its number; `settle` is called, from
   * the reply's own message event, with the reply that answers it or the error (the
   * worker's, a failure, WorkerRestarted). */
  send<B extends RequestBody>(
    body: B,
    settle: (outcome: Settled<B['kind']>) => void,
    options: SendOptions = {},
  ): number {
    const id = this.nextId++;
    if (this.failure !== null) {
      settle({ error: new RecurveError(this.failure) });
      return id;
    }
    const request = { ...body, id };
    const call: Call = {
      request,
      transfer: options.transfer ?? [],
      resend: options.resend ?? false,
      posted: false,
      settle: settle,
    };
    try {
      if (!call.resend || this.ready) this.post(call);
    } catch (error) {
      // The structured clone refused an argument (a buffer detached after the checks, an
      // object that cannot be cloned): a DOMException that should not reach the caller.
      const reason = error instanceof Error ? error.message : String(error);
      settle({
        error: new RecurveError(
          `${options.label ?? body.kind}: could not send the arguments to the worker: ${reason}`,
        ),
      });
      return id;
    }
    this.calls.set(id, call);
    this.port.hold(true);
    return id;
  }

  /** send() as a promise. */
  call<B extends RequestBody>(body: B, options: SendOptions = {}): Promise<AnswerOf[B['kind']]> {
    return new Promise((resolve, reject) => {
      this.send(
        body,
        (outcome) => ('error' in outcome ? reject(outcome.error) : resolve(outcome.reply)),
        options,
      );
    });
  }

  /** A message that is not answered (the warm-up). */
  notify(message: Exclude<WorkerRequest, AnsweredRequest>): void {
    if (this.failure === null) this.port.post(message, []);
  }

  /** Replaces the worker, abandoning what it runs: its requests settle with
   * WorkerRestarted, except those sent with `resend`, which go to the fresh worker. */
  restart(): void {
    if (this.failure !== null) return;
    this.port.terminate();
    this.spawn();
    const abandoned: Call[] = [];
    for (const [id, call] of this.calls) {
      if (call.resend) call.posted = false;
      else {
        abandoned.push(call);
        this.calls.delete(id);
      }
    }
    this.port.hold(this.calls.size > 0);
    for (const call of abandoned) call.settle({ error: new WorkerRestarted() });
  }

  /** Stops the worker and fails every request, pending and later, with `message`. */
  dispose(message: string): void {
    if (this.failure !== null) return;
    this.port.terminate();
    this.fail(message);
  }

  /** Fails every request, pending and later, with `message`. */
  fail(message: string): void {
    if (this.failure !== null) return;
    this.failure = message;
    const error = new RecurveError(message);
    const failed = [...this.calls.values()];
    this.calls.clear();
    this.port.hold(false);
    for (const call of failed) call.settle({ error });
    this.onBooted?.();
    this.onFailure?.(error);
  }

  private post(call: Call): void {
    this.port.post(call.request, call.transfer);
    call.posted = true;
  }

  private spawn(): void {
    this.ready = false;
    const port = this.start();
    this.port = port;
    port.listen(
      (reply) => {
        if (this.port === port) this.receive(reply);
      },
      (message) => {
        if (this.port === port) this.fail(message);
      },
    );
    port.hold(false);
  }

  private receive(reply: WorkerReply): void {
    this.onBooted?.();
    switch (reply.kind) {
      case 'booting':
        return;
      case 'ready':
        this.ready = true;
        // Requests kept until now, or lost with a replaced worker.
        for (const call of this.calls.values()) if (!call.posted) this.post(call);
        this.onReady?.(reply.algorithms);
        return;
      case 'fatal':
        this.fail(`${this.fatalPrefix}${reply.message}`);
        return;
      case 'score':
        this.onOtherReply?.(reply);
        return;
    }
    const call = this.calls.get(reply.id);
    if (!call) {
      this.onOtherReply?.(reply);
      return;
    }
    this.calls.delete(reply.id);
    if (this.calls.size === 0) this.port.hold(false);
    if (reply.kind === 'error')
      call.settle({ error: new RecurveError(reply.message, reply.index) });
    else call.settle({ reply });
  }
}
