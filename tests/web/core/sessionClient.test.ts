// The page's side of the session protocol against a worker the test answers by hand:
// starting (ready, a fatal load, a crash), one request in flight per session with the
// edits queued meanwhile sent together, what each request asks for, and errors.
import { describe, expect, it } from 'vitest';
import { RecurveError } from '../../../web/src/core/errors';
import type {
  WorkerReply,
  WorkerRequest,
  SessionReply,
  SessionRequest,
} from '../../../web/src/core/protocol';
import { SessionClient, type SessionWorkerLike } from '../../../web/src/core/sessionClient';

/** A worker that records what it is sent and replies only when told. */
class HandWorker implements SessionWorkerLike {
  readonly sent: { message: SessionRequest; transfer: Transferable[] }[] = [];
  terminated = false;
  onmessage: ((event: MessageEvent<WorkerReply>) => void) | null = null;
  onerror: ((event: ErrorEvent) => void) | null = null;

  postMessage(message: WorkerRequest, transfer: Transferable[]): void {
    this.sent.push({ message: message as SessionRequest, transfer });
  }

  terminate(): void {
    this.terminated = true;
  }

  deliver(reply: WorkerReply): void {
    this.onmessage?.({ data: reply } as MessageEvent<WorkerReply>);
  }

  /** Answers request `k` (in order sent) as a session reply. */
  answer(k: number, fields: Partial<SessionReply> = {}): void {
    const { id, session } = this.sent[k].message;
    this.deliver({
      kind: 'session',
      id,
      session,
      inserted: new Uint32Array(0),
      added: new Uint32Array(0),
      removed: new Uint32Array(0),
      delaunayAdded: null,
      delaunayRemoved: null,
      result: null,
      incremental: true,
      points: 0,
      milliseconds: 0,
      error: null,
      ...fields,
    });
  }
}

async function started() {
  const worker = new HandWorker();
  const starting = SessionClient.start(() => worker);
  worker.deliver({ kind: 'ready', algorithms: [] });
  return { worker, client: await starting };
}

const settledNow = () => new Promise((resolve) => setTimeout(resolve, 0));

describe('SessionClient', () => {
  it('starts once the worker is ready, or fails with its message', async () => {
    const fatal = new HandWorker();
    const failing = SessionClient.start(() => fatal);
    fatal.deliver({ kind: 'fatal', message: 'the core did not load' });
    await expect(failing).rejects.toThrow(new RecurveError('the core did not load'));

    const crashing = new HandWorker();
    const crashed = SessionClient.start(() => crashing);
    let prevented = false;
    crashing.onerror!({
      message: 'boom',
      preventDefault: () => void (prevented = true),
    } as ErrorEvent);
    await expect(crashed).rejects.toThrow('the session worker failed: boom');
    expect(prevented).toBe(true);

    const silent = new HandWorker();
    const silentStart = SessionClient.start(() => silent);
    silent.onerror!({ message: '' } as ErrorEvent);
    await expect(silentStart).rejects.toThrow('the session worker failed: unknown error');
  });

  it('sends the edits with their buffers moved, and answers each request by its id', async () => {
    const { worker, client } = await started();
    const xy = Float64Array.of(1, 2);
    const ids = Uint32Array.of(4);
    const first = client.request({
      session: 7,
      edits: [
        { op: 'insert', xy },
        { op: 'move', ids, xy },
        { op: 'remove', ids: Uint32Array.of(5) },
      ],
    });
    const second = client.request({ session: 7, edits: [] });
    expect(worker.sent.map((s) => s.message.kind)).toEqual(['session', 'session']);
    const [a, b] = worker.sent.map((s) => s.message.id);
    expect(a).not.toBe(b);
    // Each buffer once, though xy is in two edits.
    expect(worker.sent[0].transfer).toHaveLength(3);
    expect(worker.sent[0].transfer).toContain(xy.buffer);
    expect(worker.sent[0].transfer).toContain(ids.buffer);

    // Replies for no request, or of another kind, are ignored.
    worker.deliver({ kind: 'session', id: 999 } as SessionReply);
    worker.deliver({ kind: 'ready', algorithms: [] });
    worker.answer(1, { points: 2 });
    expect((await second).points).toBe(2);
    worker.deliver({ kind: 'error', id: a, message: 'no point with id 4', index: 0 });
    await expect(first).rejects.toMatchObject({
      name: 'RecurveError',
      message: 'no point with id 4',
      index: 0,
    });
  });

  it('rejects what is waiting, and every later request, once the worker fails or is disposed', async () => {
    const { worker, client } = await started();
    const waiting = client.request({ session: 1, edits: [] });
    client.dispose();
    expect(worker.terminated).toBe(true);
    await expect(waiting).rejects.toThrow('the session client was disposed');
    await expect(client.request({ session: 1, edits: [] })).rejects.toThrow(
      'the session client was disposed',
    );

    const crash = await started();
    const pending = crash.client.request({ session: 1, edits: [] });
    crash.worker.onerror!({ message: 'out of memory' } as ErrorEvent);
    await expect(pending).rejects.toThrow('the session worker failed: out of memory');
    // The first failure is the one reported.
    crash.client.dispose();
    await expect(crash.client.request({ session: 1, edits: [] })).rejects.toThrow(
      'the session worker failed: out of memory',
    );
  });
});

describe('RemoteSession', () => {
  it('creates itself with its first request, and queues edits while one is in flight', async () => {
    const { worker, client } = await started();
    const session = client.open({ algorithm: 'cncur', params: { delta: 1.5 } });
    expect(worker.sent).toHaveLength(1);
    expect(worker.sent[0].message).toMatchObject({
      create: { algorithm: 'cncur', params: { delta: 1.5 } },
      edits: [],
      full: false,
      delaunay: false,
      close: false,
    });
    expect([...session.insert(Float64Array.of(0, 0, 1, 1))]).toEqual([0, 1]);
    expect([...session.insert(Float64Array.of(2, 2))]).toEqual([2]);
    session.move(0, 5, 5);
    session.remove([1]);
    expect(session.pendingEdits).toBe(4);
    expect(worker.sent).toHaveLength(1);

    const replies: number[] = [];
    session.onReply = (reply) => replies.push(reply.id);
    worker.answer(0);
    await settledNow();
    expect(replies).toEqual([worker.sent[0].message.id]);
    // The queued edits go out together, without creating the session again.
    expect(worker.sent).toHaveLength(2);
    const next = worker.sent[1].message;
    expect(next.create).toBeUndefined();
    expect(next.edits.map((e) => e.op)).toEqual(['insert', 'insert', 'move', 'remove']);
    expect(session.pendingEdits).toBe(0);
    worker.answer(1);
    await session.settled();
    expect(worker.sent).toHaveLength(2);
  });

  it('refuses points it could not send, naming the point', async () => {
    const { client } = await started();
    const session = client.open({ algorithm: 'cncur' });
    expect(() => session.insert(Float64Array.of(0, 0, 1))).toThrow(
      'coordinate array has odd length 3',
    );
    expect(() => session.insert(Float64Array.of(0, 0, 1, Infinity))).toThrow(
      expect.objectContaining({ message: 'point 1 has a non-finite coordinate', index: 1 }),
    );
    expect(() => session.insert(Float64Array.of(NaN, 0))).toThrow(/^point 0 /);
    // Nothing was queued, and the ids go on from where they were.
    expect(session.pendingEdits).toBe(0);
    expect([...session.insert(Float64Array.of(0, 0))]).toEqual([0]);
  });

  it('sends options, the Delaunay layer and a full result as asked', async () => {
    const { worker, client } = await started();
    const session = client.open({ algorithm: 'cncur' });
    worker.answer(0);
    await settledNow();
    expect(worker.sent).toHaveLength(1);

    // Switching the Delaunay layer on sends a request at once, even with no edits.
    session.setDelaunay(true);
    expect(worker.sent).toHaveLength(2);
    expect(worker.sent[1].message).toMatchObject({ edits: [], delaunay: true });
    session.setDelaunay(true);
    worker.answer(1);
    await settledNow();
    expect(worker.sent).toHaveLength(2);

    const options = { algorithm: 'crust', params: { x: 1 } };
    session.setOptions(options);
    options.params.x = 2;
    expect(worker.sent[2].message.edits).toEqual([
      { op: 'options', options: { algorithm: 'crust', params: { x: 1 } } },
    ]);
    expect(worker.sent[2].message.delaunay).toBe(true);
    worker.answer(2);
    await settledNow();

    session.setDelaunay(false);
    expect(worker.sent).toHaveLength(3);
    session.requestFull();
    expect(worker.sent[3].message).toMatchObject({ full: true, delaunay: false });
    worker.answer(3);
    await settledNow();
    session.move(0, 1, 1);
    expect(worker.sent[4].message.full).toBe(false);
  });

  it('closes after the queued edits, and takes no edit after that', async () => {
    const { worker, client } = await started();
    const session = client.open({ algorithm: 'cncur' });
    session.insert(Float64Array.of(0, 0));
    session.close();
    expect(() => session.insert(Float64Array.of(1, 1))).toThrow('this session is closed');
    worker.answer(0);
    await settledNow();
    expect(worker.sent[1].message).toMatchObject({ close: true });
    expect(worker.sent[1].message.edits.map((e) => e.op)).toEqual(['insert']);
    worker.answer(1);
    await session.settled();
    // Closed once: no further request.
    expect(worker.sent).toHaveLength(2);
  });

  it('reports a request the worker could not serve and drops the edits queued behind it', async () => {
    const { worker, client } = await started();
    const session = client.open({ algorithm: 'cncur' });
    const errors: string[] = [];
    session.onError = (error) => errors.push(error.message);
    session.insert(Float64Array.of(0, 0));
    worker.deliver({
      kind: 'error',
      id: worker.sent[0].message.id,
      message: 'no session 1',
      index: null,
    });
    await session.settled();
    expect(errors).toEqual(['no session 1']);
    expect(session.pendingEdits).toBe(0);
    expect(worker.sent).toHaveLength(1);
  });
});
