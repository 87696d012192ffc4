// The worker's warm-up on the real module: one small reconstruction per task for each
// local algorithm and auto, and nothing more once real work has stopped it.
import { describe, expect, it } from 'vitest';
import type { Engine } from '../../web/src/core/engine';
import { startWarmup, warmupInput } from '../../web/src/core/warmup';
import { loadEngine } from './wasmModule';

/** The engine with its reconstruct() calls recorded, and a task queue run by hand. */
async function recorded() {
  const engine = await loadEngine();
  const calls: string[] = [];
  const spy = Object.create(engine) as Engine;
  spy.reconstruct = (xy, options) => {
    calls.push(options.algorithm ?? '');
    return engine.reconstruct(xy, options);
  };
  const tasks: (() => void)[] = [];
  return { engine, spy, calls, tasks, yieldTask: (next: () => void) => void tasks.push(next) };
}

describe('warm-up', () => {
  it('reconstructs small inputs with each local algorithm and auto, one per task', async () => {
    const { engine, spy, calls, tasks, yieldTask } = await recorded();
    const warmup = startWarmup(spy, yieldTask);
    const expected = engine
      .algorithms()
      .filter((a) => a.incremental || a.id === 'auto')
      .map((a) => a.id);
    expect(expected).toContain('cncur');
    expect(expected).toContain('auto');
    let perTask = 0;
    while (tasks.length > 0) {
      const before = calls.length;
      tasks.shift()!();
      perTask = Math.max(perTask, calls.length - before);
    }
    await warmup.done;
    expect(perTask).toBe(1);
    expect(new Set(calls)).toEqual(new Set(expected));
    expect(calls.length).toBeGreaterThanOrEqual(expected.length);
  });

  it('runs no job once stopped', async () => {
    const { spy, calls, tasks, yieldTask } = await recorded();
    const warmup = startWarmup(spy, yieldTask);
    tasks.shift()!();
    tasks.shift()!();
    const ran = calls.length;
    warmup.stop();
    while (tasks.length > 0) tasks.shift()!();
    await warmup.done;
    expect(calls.length).toBe(ran);
  });

  it('warms up on a drawing-like input that the core accepts', async () => {
    const engine = await loadEngine();
    const xy = warmupInput(4000);
    expect(new Set(Array.from(xy)).size).toBeGreaterThan(7000);
    const result = engine.reconstruct(xy, { algorithm: 'cncur', params: {} });
    expect(result.stats.points).toBe(4000);
    expect(result.stats.curves).toBeGreaterThan(0);
  });
});
