// The page's (or Node script's) side of the package's async API: the same functions as
// the synchronous API, answered by a worker that runs the core's one host
// (core/workerHost.ts), with the same argument forms and types; plus cancel(), and
// sessions, which live on a worker of their own so that cancel() does not end them.
import { checkCoordinates, checkId, checkIds, checkNumber, checkOptions } from '../core/checks';
import {
  WorkerConnection,
  WorkerRestarted,
  type RequestBody,
  type SendOptions,
  type WorkerPort,
} from '../core/connection';
import { RecurveError } from '../core/errors';
import { unpackReconstruction } from '../core/pack';
import type { AnswerOf, SessionEdit, SessionReply } from '../core/protocol';
import type { EdgeChanges } from '../core/session';
import type {
  AlgorithmInfo,
  DatasetCase,
  Reconstruction,
  ReconstructOptions,
  Score,
} from '../core/types';
import { toCoreOptions, toFlatPairs, toFlatPoints } from './convert';
import type { EdgeList, PointList, RecurveOptions } from './convert';

export type { WorkerPort } from '../core/connection';

/** A connection to a package worker, with the package's messages. */
function connect(start: () => WorkerPort): WorkerConnection {
  return new WorkerConnection(start, { fatalPrefix: 'recurve worker: ' });
}

/** The algorithms a connection's worker listed when its core was up. */
function listed(connection: WorkerConnection): Promise<AlgorithmInfo[]> {
  return new Promise((resolve, reject) => {
    connection.onReady = resolve;
    connection.onFailure = reject;
  });
}

/** Sends a request; a restart (cancel()) rejects it with a RecurveError that says so.
 * Arguments are converted (and refused) by the caller before, so errors name its values. */
async function ask<B extends RequestBody>(
  connection: WorkerConnection,
  label: string,
  body: B,
  options: SendOptions = {},
): Promise<AnswerOf[B['kind']]> {
  try {
    return await connection.call(body, { label, ...options });
  } catch (error) {
    if (error instanceof WorkerRestarted) throw new RecurveError(`${label} was cancelled`);
    throw error;
  }
}

export class RecurveWorker {
  private readonly start: () => WorkerPort;
  private readonly connection: WorkerConnection;
  private readonly listed: Promise<AlgorithmInfo[]>;
  private sessions: WorkerConnection | null = null;
  private nextSession = 1;

  /** `start` starts a worker: once now, and again for each cancel() and for sessions. */
  constructor(start: () => WorkerPort) {
    this.start = start;
    this.connection = connect(start);
    this.listed = listed(this.connection);
    // Reported by algorithms(); not an unhandled rejection.
    this.listed.catch(() => {});
  }

  /** The algorithms with their parameters. */
  async algorithms(): Promise<AlgorithmInfo[]> {
    const failed = this.connection.failed;
    if (failed !== null) throw new RecurveError(failed);
    const list = await this.listed;
    return list.map((info) => ({ ...info, params: info.params.map((param) => ({ ...param })) }));
  }

  /** As reconstruct(): rejects with RecurveError for bad points or options. */
  async reconstruct(points: PointList, options: RecurveOptions = {}): Promise<Reconstruction> {
    const body = {
      kind: 'reconstruct' as const,
      xy: toFlatPoints(points),
      options: toCoreOptions(options),
    };
    const reply = await ask(this.connection, 'reconstruct', body);
    return unpackReconstruction(reply.result);
  }

  /** As evaluate(). */
  async evaluate(points: PointList, edges: EdgeList, truth: EdgeList): Promise<Score> {
    const body = {
      kind: 'evaluate' as const,
      xy: toFlatPoints(points),
      edges: toFlatPairs(edges, 'edges'),
      truth: toFlatPairs(truth, 'truth'),
    };
    return (await ask(this.connection, 'evaluate', body)).score;
  }

  /** As generateDataset(). */
  async generateDataset(seed = 1): Promise<DatasetCase[]> {
    if (typeof seed !== 'number')
      throw new RecurveError(`seed must be a number, got ${typeof seed}`);
    return (await ask(this.connection, 'generateDataset', { kind: 'dataset' as const, seed }))
      .cases;
  }

  /** As createSession(), on a second worker that this starts on first use. Rejects with
   * RecurveError for bad options. */
  async createSession(options: RecurveOptions = {}): Promise<WorkerSession> {
    const create = toCoreOptions(options);
    this.sessions ??= connect(this.start);
    const number = this.nextSession++;
    const session = new WorkerSession(this.sessions, number);
    await ask(this.sessions, 'createSession', {
      kind: 'session' as const,
      session: number,
      create,
      edits: [],
      skipChanges: true,
    });
    return session;
  }

  /** Abandons the reconstruct, evaluate and generateDataset calls in flight: they reject
   * with a RecurveError saying they were cancelled, and the worker is replaced by a fresh
   * one (wasm cannot be stopped in place) for the calls that follow. Sessions are kept. */
  cancel(): void {
    this.connection.restart();
  }

  /** Stops the worker (and the sessions'); pending and later calls reject. */
  terminate(): void {
    this.connection.dispose('the worker was terminated');
    this.sessions?.dispose('the worker was terminated');
  }
}

/** A session (as createSession() gives) in a worker: the same methods, returning promises.
 * Calls are sent at once and applied in order, so they need not be awaited one by one;
 * each rejects with the RecurveError its synchronous form would throw. */
export class WorkerSession {
  private readonly connection: WorkerConnection;
  private readonly number: number;
  private closed = false;

  constructor(connection: WorkerConnection, number: number) {
    this.connection = connection;
    this.number = number;
  }

  get disposed(): boolean {
    return this.closed;
  }

  /** Adds the points [x0, y0, x1, y1, ...]; resolves with their ids, in order. */
  async insert(xy: Float64Array): Promise<Uint32Array> {
    const points = checkCoordinates(xy, 'session.insert: xy');
    return (await this.edit('insert', { op: 'insert', xy: points })).inserted;
  }

  async move(id: number, x: number, y: number): Promise<void> {
    checkId(id, 'session.move: id');
    checkNumber(x, 'session.move: x');
    checkNumber(y, 'session.move: y');
    await this.edit('move', { op: 'move', ids: Uint32Array.of(id), xy: Float64Array.of(x, y) });
  }

  /** Moves ids[k] to (xy[2k], xy[2k+1]), in order. */
  async moveMany(ids: Uint32Array | readonly number[], xy: Float64Array): Promise<void> {
    const list = checkIds(ids, 'session.moveMany: ids');
    const to = checkCoordinates(xy, 'session.moveMany: xy');
    if (to.length !== 2 * list.length) {
      throw new RecurveError(
        `session.moveMany: ${list.length} ids but ${to.length / 2} points in xy`,
      );
    }
    await this.edit('moveMany', { op: 'move', ids: list, xy: to });
  }

  async remove(ids: Uint32Array | readonly number[]): Promise<void> {
    await this.edit('remove', { op: 'remove', ids: checkIds(ids, 'session.remove: ids') });
  }

  /** In the form { algorithm, params: { name: value } }, as Session.setOptions. */
  async setOptions(options: ReconstructOptions): Promise<void> {
    await this.edit('setOptions', { op: 'options', options: checkOptions(options) });
  }

  /** The edges added and removed since the previous call (or since the session began). */
  async changes(): Promise<EdgeChanges> {
    const reply = await this.send('changes', {});
    return { added: reply.added, removed: reply.removed };
  }

  /** The whole reconstruction over ids. */
  async result(): Promise<Reconstruction> {
    const reply = await this.send('result', { full: true, skipChanges: true });
    return unpackReconstruction(reply.result!);
  }

  /** Frees the session in the worker. Safe to call twice. */
  async dispose(): Promise<void> {
    if (this.closed) return;
    this.closed = true;
    await ask(this.connection, 'session.dispose', {
      kind: 'session' as const,
      session: this.number,
      edits: [],
      skipChanges: true,
      close: true,
    });
  }

  private async edit(method: string, edit: SessionEdit): Promise<SessionReply> {
    const reply = await this.send(method, { edits: [edit], skipChanges: true });
    if (reply.error) throw new RecurveError(reply.error.message, reply.error.index);
    return reply;
  }

  private send(
    method: string,
    fields: { edits?: SessionEdit[]; full?: boolean; skipChanges?: boolean },
  ): Promise<SessionReply> {
    if (this.closed) return Promise.reject(new RecurveError('this session has been disposed'));
    // Not transferred: the caller's arrays stay theirs.
    return ask(this.connection, `session.${method}`, {
      kind: 'session' as const,
      session: this.number,
      edits: [],
      ...fields,
    });
  }
}
