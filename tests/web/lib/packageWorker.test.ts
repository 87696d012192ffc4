// The package's async client (createWorker) against its worker host, in-process: every
// message goes through structuredClone as postMessage would, so what a real worker
// refuses (a detached buffer) is refused here too, and must come back as RecurveError.
import { describe, expect, it } from 'vitest';
import type { WorkerPort } from '../../../web/src/core/connection';
import { RecurveError } from '../../../web/src/core/errors';
import type { WorkerReply, WorkerRequest } from '../../../web/src/core/protocol';
import { serveWorker } from '../../../web/src/core/workerHost';
import { RecurveWorker } from '../../../web/src/lib/workerClient';
import { loadEngine } from '../helpers/wasmModule';

function inProcessPort(post?: (request: WorkerRequest) => void): () => WorkerPort {
  return () => {
    let deliver: (reply: WorkerReply) => void = () => {};
    const serve = serveWorker(loadEngine, (reply, transfer) =>
      setTimeout(() => deliver(structuredClone(reply, { transfer }))),
    );
    return {
      post: (request, transfer) => {
        post?.(request);
        const copy = structuredClone(request, { transfer });
        setTimeout(() => serve(copy));
      },
      listen: (onReply) => {
        deliver = onReply;
      },
      hold: () => {},
      terminate: () => {},
    };
  };
}

async function rejection(promise: Promise<unknown>): Promise<RecurveError> {
  try {
    await promise;
  } catch (caught) {
    if (caught instanceof RecurveError) return caught;
    throw caught;
  }
  throw new Error('nothing was rejected');
}

const square = new Float64Array([0, 0, 2, 0, 2, 2, 0, 2]);

describe('the package worker', () => {
  it('reconstructs through the cloned messages', async () => {
    const worker = new RecurveWorker(inProcessPort());
    const result = await worker.reconstruct(square, { algorithm: 'sig-connect2d' });
    expect(Array.from(result.edges)).toEqual([0, 1, 0, 3, 1, 2, 2, 3]);
  });

  it('rejects a detached Float64Array with RecurveError, not a DOMException', async () => {
    const worker = new RecurveWorker(inProcessPort());
    const xy = new Float64Array(square);
    structuredClone(xy.buffer, { transfer: [xy.buffer] });
    const refused = await rejection(worker.reconstruct(xy));
    expect(refused.message).toMatch(/^points: the Float64Array's buffer is detached/);
    // eslint-disable-next-line no-sparse-arrays
    const sparse = [[5, 5], , [7, 5], [6, 7]] as [number, number][];
    expect((await rejection(worker.reconstruct(sparse))).index).toBe(1);
    // The worker still answers.
    expect((await worker.reconstruct(square)).stats.points).toBe(4);
  });

  it('turns a message the structured clone refuses into RecurveError', async () => {
    const worker = new RecurveWorker(
      inProcessPort((request) => {
        if (request.kind === 'evaluate') {
          // A buffer detached between the checks and the post, e.g. by another thread.
          structuredClone(request.edges.buffer, { transfer: [request.edges.buffer] });
        }
      }),
    );
    const refused = await rejection(worker.evaluate(square, [[0, 1]], [[0, 1]]));
    expect(refused.message).toMatch(/^evaluate: could not send the arguments to the worker: /);
  });
});

describe('the package worker: cancel and sessions', () => {
  it('cancels the calls in flight with a RecurveError, and serves the next on a fresh worker', async () => {
    let started = 0;
    const start = inProcessPort();
    const worker = new RecurveWorker(() => (++started, start()));
    const session = await worker.createSession({ algorithm: 'cncur' });
    await session.insert(square);
    const running = worker.reconstruct(square);
    const cases = worker.generateDataset(1);
    worker.cancel();
    await expect(running).rejects.toThrow(new RecurveError('reconstruct was cancelled'));
    await expect(cases).rejects.toThrow(new RecurveError('generateDataset was cancelled'));
    expect((await worker.reconstruct(square)).stats.points).toBe(4);
    // The main worker twice, the sessions' once: the session survived the cancel.
    expect(started).toBe(3);
    expect((await session.changes()).added).toHaveLength(8);
    expect((await worker.algorithms()).map((a) => a.id)).toContain('cncur');
  });

  it('runs a session as createSession() does, each call answered in order', async () => {
    const worker = new RecurveWorker(inProcessPort());
    const session = await worker.createSession({ algorithm: 'cncur' });
    // Not awaited one by one: the calls apply in the order they were made.
    const inserted = session.insert(square);
    const moved = session.move(3, 50, 50);
    const changes = session.changes();
    expect([...(await inserted)]).toEqual([0, 1, 2, 3]);
    await moved;
    // The same net changes as the synchronous session's after the same edits.
    const local = (await loadEngine()).createSession({ algorithm: 'cncur' });
    local.insert(square);
    local.move(3, 50, 50);
    const expected = local.changes();
    local.dispose();
    const { added, removed } = await changes;
    expect([...added]).toEqual([...expected.added]);
    expect([...removed]).toEqual([...expected.removed]);
    expect(added.length).toBeGreaterThan(0);
    await session.moveMany([3], Float64Array.of(0, 2));
    await session.remove(Uint32Array.of(0));
    await session.setOptions({ algorithm: 'nn-crust' });
    expect((await session.result()).stats.points).toBe(3);
    await session.dispose();
    expect(session.disposed).toBe(true);
    await expect(session.changes()).rejects.toThrow('this session has been disposed');
  });

  it('rejects a session call as the synchronous session throws, naming the argument', async () => {
    const worker = new RecurveWorker(inProcessPort());
    await expect(worker.createSession({ algorithm: 'nope' })).rejects.toBeInstanceOf(RecurveError);
    const session = await worker.createSession({ algorithm: 'cncur' });
    const bad = await rejection(session.insert(Float64Array.of(0, 0, 1, Infinity)));
    expect(bad.index).toBe(1);
    await expect(session.move(7, 0, 0)).rejects.toThrow(RecurveError);
    await expect(session.remove(null as never)).rejects.toThrow(/^session\.remove: ids must be/);
    // Nothing went in, and the session still answers.
    expect([...(await session.insert(square))]).toEqual([0, 1, 2, 3]);
  });
});
