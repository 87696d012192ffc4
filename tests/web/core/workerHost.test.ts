// The one worker host (the app's workers and the package's run it) on the real module,
// with its replies collected as a worker would post them: requests wait for the core,
// a result carries the Delaunay edges and is followed by its score, and a trap (anything
// worse than a core error) is answered and then costs the module, which is loaded afresh,
// sessions and all, for the next request.
import { describe, expect, it } from 'vitest';
import { Engine } from '../../../web/src/core/engine';
import { packPolylines } from '../../../web/src/core/pack';
import type { WorkerReply, WorkerRequest } from '../../../web/src/core/protocol';
import type { ReconstructOptions } from '../../../web/src/core/types';
import { serveWorker, type WarmUp } from '../../../web/src/core/workerHost';
import { loadNodeModule } from '../helpers/wasmModule';

/** An engine that traps (as wasm does on `unreachable`) on the algorithm "trap". */
class TrappingEngine extends Engine {
  override reconstruct(xy: Float64Array, options: ReconstructOptions) {
    if (options.algorithm === 'trap') throw new WebAssembly.RuntimeError('unreachable');
    return super.reconstruct(xy, options);
  }
}

function host(load: () => Promise<Engine>, warmUp?: WarmUp) {
  const replies: { reply: WorkerReply; transfer: Transferable[] }[] = [];
  let waiter: (() => void) | null = null;
  const serve = serveWorker(
    load,
    (reply, transfer) => {
      replies.push({ reply, transfer });
      waiter?.();
    },
    warmUp,
  );
  /** Resolves once a reply of `kind` (for `id`, if given) has come. */
  const until = async (kind: WorkerReply['kind'], id?: number) => {
    const found = () =>
      replies.find(
        (r) =>
          r.reply.kind === kind && (id === undefined || ('id' in r.reply && r.reply.id === id)),
      );
    while (!found()) await new Promise<void>((resolve) => (waiter = resolve));
    return found()!;
  };
  return { serve: (request: WorkerRequest) => serve(request), replies, until };
}

const square = () => Float64Array.of(0, 0, 1, 0, 1, 1, 0, 1);
const cncur = { algorithm: 'cncur', params: {} };

describe('the worker host', () => {
  it('boots, keeps requests until the core is up, then answers them in order', async () => {
    const h = host(async () => new Engine(await loadNodeModule()));
    h.serve({ kind: 'reconstruct', id: 1, xy: square(), options: cncur });
    h.serve({ kind: 'dataset', id: 2, seed: 1 });
    await h.until('dataset', 2);
    expect(h.replies.map((r) => r.reply.kind)).toEqual(['booting', 'ready', 'result', 'dataset']);
    const ready = h.replies[1].reply;
    expect(ready.kind === 'ready' && ready.algorithms.map((a) => a.id)).toContain('cncur');
    const dataset = h.replies[3];
    if (dataset.reply.kind !== 'dataset') throw new Error('expected the dataset');
    expect(dataset.transfer).toContain(dataset.reply.cases[0].outliers.buffer);
  });

  it('sends the Delaunay edges with the result, moved, and the score after it', async () => {
    const h = host(async () => new Engine(await loadNodeModule()));
    const truth = Uint32Array.of(0, 1, 1, 2, 2, 3, 0, 3);
    h.serve({ kind: 'reconstruct', id: 1, xy: square(), options: cncur, delaunay: true, truth });
    const score = await h.until('score', 1);
    const result = await h.until('result', 1);
    expect(h.replies.indexOf(result)).toBeLessThan(h.replies.indexOf(score));
    if (result.reply.kind !== 'result' || score.reply.kind !== 'score') throw new Error('kinds');
    expect(result.reply.delaunayEdges).toHaveLength(10);
    expect(result.transfer).toContain(result.reply.delaunayEdges!.buffer);
    expect(score.reply.score?.exact).toBe(true);
    h.serve({ kind: 'evaluate', id: 2, xy: square(), edges: Uint32Array.of(0, 1), truth });
    const evaluation = (await h.until('evaluation', 2)).reply;
    expect(evaluation.kind === 'evaluation' && evaluation.score.recall).toBe(0.25);
  });

  it('writes SVG with the core, and answers a bad polyline with the core’s error', async () => {
    const h = host(async () => new Engine(await loadNodeModule()));
    const polylines = packPolylines([{ indices: Uint32Array.of(0, 1, 2, 3), closed: true }]);
    const legend = { algorithm: 'cncur', params: {}, score: null, visible: true };
    h.serve({ kind: 'svg', id: 1, xy: square(), polylines, legend });
    const svg = (await h.until('svg', 1)).reply;
    if (svg.kind !== 'svg') throw new Error('expected the svg');
    expect(svg.svg).toContain('<polygon stroke="#2563eb" points="0,0 1,0 1,1 0,1"/>');
    expect(svg.svg).toContain('>Parameters: delta off</text>');
    const past = packPolylines([{ indices: Uint32Array.of(0, 4), closed: false }]);
    h.serve({ kind: 'svg', id: 2, xy: square(), polylines: past, legend: null });
    expect((await h.until('error', 2)).reply).toMatchObject({
      message: 'polyline 0 names a point past the last one',
    });
  });

  it('answers a core error and keeps the module', async () => {
    let loads = 0;
    const h = host(async () => (++loads, new Engine(await loadNodeModule())));
    h.serve({ kind: 'reconstruct', id: 1, xy: Float64Array.of(0, 0, NaN, 1), options: cncur });
    const error = (await h.until('error', 1)).reply;
    expect(error).toMatchObject({ kind: 'error', index: 1 });
    h.serve({ kind: 'reconstruct', id: 2, xy: square(), options: cncur });
    await h.until('result', 2);
    expect(loads).toBe(1);
  });

  it('loads a fresh module after a trap, without the sessions of the old one', async () => {
    let loads = 0;
    const h = host(async () => (++loads, new TrappingEngine(await loadNodeModule())));
    h.serve({ kind: 'session', id: 1, session: 1, create: cncur, edits: [] });
    await h.until('session', 1);
    h.serve({ kind: 'reconstruct', id: 2, xy: square(), options: { algorithm: 'trap' } });
    // Sent right behind the trap: it waits for the fresh module.
    h.serve({ kind: 'reconstruct', id: 3, xy: square(), options: cncur });
    h.serve({ kind: 'session', id: 4, session: 1, edits: [] });
    expect((await h.until('error', 2)).reply).toMatchObject({ message: 'unreachable' });
    await h.until('result', 3);
    expect(loads).toBe(2);
    const lost = (await h.until('error', 4)).reply;
    expect(lost.kind === 'error' && lost.message).toMatch(/^no session 1 in the worker/);
    // Announced once: a client's requests are not held up by a second 'ready'.
    expect(h.replies.filter((r) => r.reply.kind === 'ready')).toHaveLength(1);
  });

  it('warms the module up when asked, until a trap replaces it', async () => {
    const warmed: { engine: Engine; current: () => boolean }[] = [];
    const h = host(
      async () => new TrappingEngine(await loadNodeModule()),
      (engine, current) => warmed.push({ engine, current }),
    );
    h.serve({ kind: 'warm-up' });
    h.serve({ kind: 'reconstruct', id: 1, xy: square(), options: cncur });
    await h.until('result', 1);
    expect(warmed).toHaveLength(1);
    expect(warmed[0].current()).toBe(true);
    h.serve({ kind: 'reconstruct', id: 2, xy: square(), options: { algorithm: 'trap' } });
    await h.until('error', 2);
    expect(warmed[0].current()).toBe(false);
    // Without a warm-up to run (the package's worker), the request is passed over.
    const plain = host(async () => new Engine(await loadNodeModule()));
    plain.serve({ kind: 'warm-up' });
    plain.serve({ kind: 'dataset', id: 1, seed: 1 });
    await plain.until('dataset', 1);
  });

  it('tells the client once when the core cannot be loaded, and answers nothing more', async () => {
    const h = host(() => Promise.reject(new Error('no wasm here')));
    h.serve({ kind: 'dataset', id: 1, seed: 1 });
    const fatal = (await h.until('fatal')).reply;
    expect(fatal).toEqual({
      kind: 'fatal',
      message: 'could not load the WebAssembly core: Error: no wasm here',
    });
    h.serve({ kind: 'dataset', id: 2, seed: 1 });
    await new Promise((resolve) => setTimeout(resolve, 0));
    // Neither request is answered (the booting message may come before or after).
    expect(h.replies.map((r) => r.reply.kind).sort()).toEqual(['booting', 'fatal']);
  });
});
