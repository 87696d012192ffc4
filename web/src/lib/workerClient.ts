// The page's (or Node script's) side of the package's async API: the same functions as
// the synchronous API, answered by a worker, with the same argument forms and types.
import { RecurveError } from '../core/errors';
import { unpackReconstruction } from '../core/pack';
import type { AlgorithmInfo, DatasetCase, Reconstruction, Score } from '../core/types';
import { toCoreOptions, toFlatPairs, toFlatPoints } from './convert';
import type { EdgeList, PointList, RecurveOptions } from './convert';
import type { LibReply, LibRequest } from './workerProtocol';

/** A started worker, however the platform made it. */
export interface WorkerPort {
  post(request: LibRequest): void;
  /** Replies, and a failure of the worker itself (it could not start or it died). */
  listen(onReply: (reply: LibReply) => void, onFailure: (message: string) => void): void;
  /** Whether requests are pending: in Node an idle worker does not keep the process alive. */
  hold(busy: boolean): void;
  terminate(): void;
}

type Waiting = { resolve: (reply: LibReply) => void; reject: (error: RecurveError) => void };

// Distributes Omit over the request union, so each method keeps its own fields.
type RequestBody = LibRequest extends infer R
  ? R extends LibRequest
    ? Omit<R, 'id'>
    : never
  : never;

export class RecurveWorker {
  private readonly port: WorkerPort;
  private readonly waiting = new Map<number, Waiting>();
  private nextId = 1;
  private failure: string | null = null;

  constructor(port: WorkerPort) {
    this.port = port;
    port.listen(
      (reply) => this.receive(reply),
      (message) => this.fail(message),
    );
    port.hold(false);
  }

  /** The algorithms with their parameters. */
  async algorithms(): Promise<AlgorithmInfo[]> {
    const reply = await this.request({ method: 'algorithms' });
    if (reply.method !== 'algorithms') throw new RecurveError(`unexpected ${reply.method} reply`);
    return reply.value;
  }

  /** As reconstruct(): rejects with RecurveError for bad points or options. */
  async reconstruct(points: PointList, options: RecurveOptions = {}): Promise<Reconstruction> {
    const reply = await this.request(() => ({
      method: 'reconstruct',
      xy: toFlatPoints(points),
      options: toCoreOptions(options),
    }));
    if (reply.method !== 'reconstruct') throw new RecurveError(`unexpected ${reply.method} reply`);
    return unpackReconstruction(reply.value);
  }

  /** As evaluate(). */
  async evaluate(points: PointList, edges: EdgeList, truth: EdgeList): Promise<Score> {
    const reply = await this.request(() => ({
      method: 'evaluate',
      xy: toFlatPoints(points),
      edges: toFlatPairs(edges, 'edges'),
      truth: toFlatPairs(truth, 'truth'),
    }));
    if (reply.method !== 'evaluate') throw new RecurveError(`unexpected ${reply.method} reply`);
    return reply.value;
  }

  /** As generateDataset(). */
  async generateDataset(seed = 1): Promise<DatasetCase[]> {
    if (typeof seed !== 'number')
      throw new RecurveError(`seed must be a number, got ${typeof seed}`);
    const reply = await this.request({ method: 'generateDataset', seed });
    if (reply.method !== 'generateDataset') {
      throw new RecurveError(`unexpected ${reply.method} reply`);
    }
    return reply.value;
  }

  /** Stops the worker; pending and later calls reject. */
  terminate(): void {
    this.fail('the worker was terminated');
    this.port.terminate();
  }

  private request(body: RequestBody | (() => RequestBody)): Promise<LibReply> {
    if (this.failure !== null) return Promise.reject(new RecurveError(this.failure));
    let message: LibRequest;
    try {
      // Arguments are converted (and refused) here, so errors name the caller's values.
      message = {
        ...(typeof body === 'function' ? body() : body),
        id: this.nextId++,
      };
    } catch (error) {
      return Promise.reject(error instanceof Error ? error : new RecurveError(String(error)));
    }
    try {
      this.port.post(message);
    } catch (error) {
      // The structured clone refused an argument (a buffer detached after the checks, an
      // object that cannot be cloned): a DOMException that should not reach the caller.
      const reason = error instanceof Error ? error.message : String(error);
      return Promise.reject(
        new RecurveError(
          `${message.method}: could not send the arguments to the worker: ${reason}`,
        ),
      );
    }
    return new Promise<LibReply>((resolve, reject) => {
      this.waiting.set(message.id, { resolve, reject });
      this.port.hold(true);
    });
  }

  private receive(reply: LibReply): void {
    if (reply.method === 'fatal') {
      this.fail(`recurve worker: ${reply.message}`);
      return;
    }
    const waiting = this.waiting.get(reply.id);
    if (!waiting) return;
    this.waiting.delete(reply.id);
    if (this.waiting.size === 0) this.port.hold(false);
    if (reply.method === 'error') waiting.reject(new RecurveError(reply.message, reply.index));
    else waiting.resolve(reply);
  }

  private fail(message: string): void {
    this.failure ??= message;
    for (const waiting of this.waiting.values()) waiting.reject(new RecurveError(message));
    this.waiting.clear();
    this.port.hold(false);
  }
}
