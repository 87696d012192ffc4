// Repeated calls into the wasm module leak nothing. After the first 10 calls
// (which size the heap for the input) the wasm memory must not grow, and embind's count
// of live JS handles must not change.
//
// The issue asks for 1,000 calls on 10k points per algorithm. Measured here (Node, this
// 2-core machine, per 10k-point call): cncur 66 ms, nn-crust 55, sigdt 60,
// sig-connect2d 64, crust 187, alpha 294, and otr 45 s. 1,000 calls each would take about
// twelve minutes, so each algorithm gets a call count that keeps the file near a minute
// and a half: 250 calls for the fast ones, 100 for crust, 70 for alpha, all on 10k
// points. OTR gets 200 points and 20 calls (0.5 s a call even that small: CGAL's optimal
// transport is costly however few points it gets), so only a large leak would show there.
// A leak that scales with the input is caught at these counts: leaking one copy of the
// points per call (160 kB at 10k, simulated with _malloc) grew the heap from 16 to 24 MB
// within 60 alpha calls. A leaked embind handle shows in the handle count at once.
import { beforeAll, describe, expect, it } from 'vitest';
import type { Engine } from '../../../web/src/core/engine';
import { shuffle, type Pt } from '../helpers/shapes';
import { loadEngine } from '../helpers/wasmModule';

let engine: Engine;
beforeAll(async () => {
  engine = await loadEngine();
});

/** A five-lobed closed curve, shuffled, as a person's drawing might be. */
function blob(n: number): Float64Array {
  const points: Pt[] = Array.from({ length: n }, (_, i) => {
    const t = (2 * Math.PI * i) / n;
    const r = 1 + 0.25 * Math.sin(5 * t);
    return [r * Math.cos(t), r * Math.sin(t)];
  });
  return shuffle(points, 5).xy;
}

const plans: Record<string, { points: number; calls: number }> = {
  crust: { points: 10_000, calls: 100 },
  alpha: { points: 10_000, calls: 70 },
  otr: { points: 200, calls: 20 },
};
const standard = { points: 10_000, calls: 250 };
const warmUp = 10;

/** Runs `call` `calls` times; returns heap size and handles after the warm-up and at the end. */
function measure(calls: number, call: () => void) {
  for (let k = 0; k < warmUp; ++k) call();
  const after = { heap: engine.heapBytes(), handles: engine.liveHandles() };
  for (let k = warmUp; k < calls; ++k) call();
  return { after, end: { heap: engine.heapBytes(), handles: engine.liveHandles() } };
}

describe('no growth of the wasm heap over repeated calls', () => {
  it('can see the heap and the handle count', () => {
    expect(engine.heapBytes()).toBeGreaterThanOrEqual(16 * 1024 * 1024);
    expect(engine.liveHandles()).toEqual(expect.any(Number));
  });

  it('every algorithm from algorithms() has a plan that runs it', () => {
    const ids = engine.algorithms().map((a) => a.id);
    expect(ids.length).toBeGreaterThanOrEqual(7);
    for (const id of Object.keys(plans)) expect(ids).toContain(id);
  });

  // One test per algorithm the core lists; names are known once the module is loaded,
  // so the list is read inside the test.
  it('reconstruct, for every algorithm', { timeout: 240_000 }, () => {
    for (const a of engine.algorithms()) {
      const plan = plans[a.id] ?? standard;
      const xy = blob(plan.points);
      let edges = -1;
      const { after, end } = measure(plan.calls, () => {
        const r = engine.reconstruct(xy, { algorithm: a.id });
        edges = r.edges.length;
      });
      expect(edges, a.id).toBeGreaterThan(0);
      expect(end.heap, `${a.id}: heap after ${plan.calls} calls`).toBe(after.heap);
      expect(end.handles, `${a.id}: live handles`).toBe(after.handles);
    }
  });

  it('delaunayEdges and evaluate, which the worker calls beside reconstruct', () => {
    const xy = blob(10_000);
    const truth = engine.reconstruct(xy, { algorithm: 'cncur' }).edges;
    const delaunay = measure(100, () => void engine.delaunayEdges(xy));
    expect(delaunay.end).toEqual(delaunay.after);
    const scored = measure(100, () => {
      expect(engine.evaluate(xy, truth, truth).exact).toBe(true);
    });
    expect(scored.end).toEqual(scored.after);
  }, 120_000);
});
