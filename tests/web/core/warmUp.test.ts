// The worker's warm-up: its steps run one task at a time, stop when told or on a failure,
// and on the real module they touch the heap first, then run auto and every local
// algorithm without error and without changing what a later reconstruction returns.
import { beforeAll, describe, expect, it } from 'vitest';
import type { Engine } from '../../../web/src/core/engine';
import {
  runWarmUp,
  warmHeapMegabytes,
  warmUpDrawing,
  warmUpSteps,
} from '../../../web/src/core/warmUp';
import { loadEngine, loadNodeModule } from '../helpers/wasmModule';

/** A scheduler that keeps the tasks until the test runs them. */
function manualSchedule() {
  const tasks: (() => void)[] = [];
  return {
    tasks,
    schedule: (task: () => void) => void tasks.push(task),
    runOne: () => tasks.shift()?.(),
  };
}

describe('runWarmUp', () => {
  it('runs one step per task, in order, until the steps are done', () => {
    const ran: number[] = [];
    const s = manualSchedule();
    runWarmUp(
      [0, 1, 2].map((k) => () => void ran.push(k)),
      () => true,
      s.schedule,
    );
    expect(ran).toEqual([]);
    s.runOne();
    expect(ran).toEqual([0]);
    s.runOne();
    s.runOne();
    s.runOne();
    expect(ran).toEqual([0, 1, 2]);
    expect(s.tasks).toHaveLength(0);
  });

  it('stops when alive() turns false, and after a step that throws', () => {
    const ran: number[] = [];
    let alive = true;
    const s = manualSchedule();
    runWarmUp(
      [0, 1, 2].map((k) => () => void ran.push(k)),
      () => alive,
      s.schedule,
    );
    s.runOne();
    alive = false;
    s.runOne();
    expect(ran).toEqual([0]);
    expect(s.tasks).toHaveLength(0);

    const t = manualSchedule();
    const after: string[] = [];
    runWarmUp(
      [
        () => {
          throw new Error('trap');
        },
        () => void after.push('next'),
      ],
      () => true,
      t.schedule,
    );
    t.runOne();
    expect(t.tasks).toHaveLength(0);
    expect(after).toEqual([]);
  });
});

describe('warmUpSteps on the real module', () => {
  let engine: Engine;
  beforeAll(async () => {
    engine = await loadEngine();
  });

  it('touches the heap, then runs auto first and every local algorithm, never a global one', () => {
    const algorithms = engine.algorithms();
    const called: string[] = [];
    const spy = new Proxy(engine, {
      get(target, key) {
        if (key === 'reconstruct')
          return (xy: Float64Array, options: { algorithm: string }) => {
            called.push(options.algorithm);
            return target.reconstruct(xy, options);
          };
        if (key === 'prefaultHeap')
          return (mb: number) => {
            called.push(`heap ${mb}`);
            target.prefaultHeap(mb);
          };
        const value: unknown = Reflect.get(target, key);
        return typeof value === 'function' ? (value as () => unknown).bind(target) : value;
      },
    });
    const steps = warmUpSteps(spy, algorithms);
    for (const step of steps) step(); // a failing run would throw here
    const local = algorithms.filter((a) => a.incremental).map((a) => a.id);
    // The heap first, in growing steps up to the whole amount, then auto, then the rest.
    const heap = called.filter((c) => c.startsWith('heap '));
    expect(called.slice(0, heap.length)).toEqual(heap);
    const sizes = heap.map((c) => Number(c.slice(5)));
    expect(sizes).toEqual([...sizes].sort((p, q) => p - q));
    expect(sizes.at(-1)).toBe(warmHeapMegabytes);
    const runs = called.slice(heap.length);
    expect(runs[0]).toBe('auto');
    expect(new Set(runs)).toEqual(new Set(['auto', ...local]));
    const global = algorithms.filter((a) => !a.incremental && a.id !== 'auto').map((a) => a.id);
    expect(global.length).toBeGreaterThan(0);
    for (const id of global) expect(called).not.toContain(id);
  });

  it('grows the heap by what it touches, and leaves later results unchanged', async () => {
    const module = await loadNodeModule();
    const xy = new Float64Array(400);
    for (let k = 0; k < 200; ++k) {
      xy[2 * k] = Math.cos((2 * Math.PI * k) / 200);
      xy[2 * k + 1] = Math.sin((2 * Math.PI * k) / 200);
    }
    const before = engine.reconstruct(xy, { algorithm: 'auto' });
    engine.prefaultHeap(warmHeapMegabytes);
    const heapBytes = module.HEAP8?.buffer.byteLength ?? 0;
    expect(heapBytes).toBeGreaterThanOrEqual(warmHeapMegabytes * 1048576);
    for (const step of warmUpSteps(engine, engine.algorithms())) step();
    const after = engine.reconstruct(xy, { algorithm: 'auto' });
    expect(Array.from(after.edges)).toEqual(Array.from(before.edges));
    // Touching again reuses the freed block: the heap does not grow.
    engine.prefaultHeap(warmHeapMegabytes);
    expect(module.HEAP8?.buffer.byteLength).toBe(heapBytes);
  });
});

describe('warmUpDrawing', () => {
  let engine: Engine;
  beforeAll(async () => {
    engine = await loadEngine();
  });

  it('is the same for a seed, and seeds differ only in the noisy stretch', () => {
    const a = warmUpDrawing(1);
    expect(a).toHaveLength(2000);
    expect([...warmUpDrawing(1)]).toEqual([...a]);
    const b = warmUpDrawing(2);
    // The last 300 points are the noisy circle; the curves before it do not change.
    expect([...b.subarray(0, 1400)]).toEqual([...a.subarray(0, 1400)]);
    for (let k = 1400; k < 2000; ++k) expect(b[k]).not.toBe(a[k]);
  });

  it('holds what auto treats differently: a closed curve, open curves and noise', () => {
    const r = engine.reconstruct(warmUpDrawing(1), { algorithm: 'auto' });
    const closed = r.polylines.filter((p) => p.closed).map((p) => p.indices.length);
    const open = r.polylines.filter((p) => !p.closed);
    // The five-lobed flower, all 400 of its points in one closed curve.
    expect(closed).toContain(400);
    expect(open.length).toBeGreaterThan(0);
    // The noisy stretch sends auto down its denoising path.
    expect(r.proxyPoints?.length).toBeGreaterThan(0);
  });
});
