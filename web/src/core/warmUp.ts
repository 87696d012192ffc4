// Readies a fresh worker's module while the page has nothing for it to do. V8 compiles a
// wasm function on its first call in its baseline tier and swaps in optimised code only
// between calls, and every page the heap grows into costs a fault on first touch: so the
// first large reconstruction of a fresh module used to cost about twice a later one. Many
// short runs on small drawings get the hot functions optimised, and touching the heap once
// keeps its pages committed. Each step is short and runs from its own task, so a request
// that arrives waits for at most one step.
import type { Engine } from './engine';
import { seededRandom } from './random.js';
import type { AlgorithmInfo } from './types';

/** The heap touched once, in steps of `heapStepMegabytes`: what a reconstruction of about
 * 1e5 points uses. */
export const warmHeapMegabytes = 64;
const heapStepMegabytes = 8;
/** Runs of the app's default (the registry's first algorithm, auto) and of each other
 * local algorithm: enough for V8 to optimise the functions every run goes through. */
const defaultRounds = 8;
const localRounds = 3;

/** A small drawing with what the algorithms treat differently: a closed smooth curve, an
 * open one, a corner and a noisy stretch (auto's noise path). */
export function warmUpDrawing(seed: number): Float64Array {
  const random = seededRandom(seed);
  const xy: number[] = [];
  const tau = 2 * Math.PI;
  for (let k = 0; k < 400; ++k) {
    const t = (tau * k) / 400;
    const r = 1 + 0.2 * Math.sin(5 * t);
    xy.push(r * Math.cos(t), r * Math.sin(t));
  }
  for (let k = 0; k < 200; ++k) xy.push(1.6 + (2 * k) / 200, 0.4 * Math.sin((tau * k) / 100));
  for (let k = 0; k < 100; ++k) xy.push(-1.6 + k / 100, -1.6 + (k < 50 ? 0 : (k - 50) / 50));
  for (let k = 0; k < 300; ++k) {
    const t = (tau * k) / 300;
    xy.push(4.5 + Math.cos(t) + 0.03 * (random() - 0.5), Math.sin(t) + 0.03 * (random() - 0.5));
  }
  return Float64Array.from(xy);
}

/** The steps, in order: touch the heap, then the default, then every other local algorithm,
 * each run on a drawing with its own noise. Global algorithms are left out: one of their
 * runs can take long enough to delay a request. */
export function warmUpSteps(engine: Engine, algorithms: readonly AlgorithmInfo[]): (() => void)[] {
  const steps: (() => void)[] = [];
  // Each step touches only its new pages: the block of the step before is freed and
  // reused.
  for (let mb = heapStepMegabytes; mb <= warmHeapMegabytes; mb += heapStepMegabytes)
    steps.push(() => engine.prefaultHeap(mb));
  const [first] = algorithms;
  const local = algorithms.filter((a) => a.incremental && a !== first).map((a) => a.id);
  const runs: [string, number][] = [
    ...(first ? [[first.id, defaultRounds] as [string, number]] : []),
    ...local.map((id): [string, number] => [id, localRounds]),
  ];
  for (const [algorithm, rounds] of runs)
    for (let round = 0; round < rounds; ++round) {
      const xy = warmUpDrawing(round + 1);
      steps.push(() => void engine.reconstruct(xy, { algorithm, params: {} }));
    }
  return steps;
}

/** Runs the steps one task at a time until they are done, `alive()` turns false or a step
 * fails (a warm-up must never break the worker: it just stops). */
export function runWarmUp(
  steps: (() => void)[],
  alive: () => boolean = () => true,
  schedule: (step: () => void) => void = (step) => void setTimeout(step, 0),
): void {
  let next = 0;
  const step = () => {
    if (next >= steps.length || !alive()) return;
    try {
      steps[next++]();
    } catch {
      return;
    }
    schedule(step);
  };
  schedule(step);
}
