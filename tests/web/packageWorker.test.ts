// The package's async client (createWorker) against its worker host, in-process: every
// message goes through structuredClone as postMessage would, so what a real worker
// refuses (a detached buffer) is refused here too, and must come back as RecurveError.
import { describe, expect, it } from 'vitest';
import type { WorkerPort } from '../../web/src/core/connection';
import { RecurveError } from '../../web/src/core/errors';
import type { WorkerReply, WorkerRequest } from '../../web/src/core/protocol';
import { serveWorker } from '../../web/src/core/workerHost';
import { RecurveWorker } from '../../web/src/lib/workerClient';
import { loadEngine } from './wasmModule';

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
