// A short warm-up of a freshly loaded module: V8 first runs wasm in its baseline tier and
// compiles hot functions with its optimising tier while they run, so without it the first
// real reconstruction pays for that. Small inputs for each local algorithm and the
// default, one reconstruction per task, so a request that arrives meanwhile waits for one
// small job at most; the warm-up stops as soon as real work has come in.
import type { Engine } from './engine';

/** Points per warm-up reconstruction, and how many rounds over the algorithms. */
const warmupPoints = 4000;
const warmupRounds = 3;

/** Points along a closed five-lobed curve with a little deterministic jitter (so the
 * noisy paths run too), in a shuffled order like a real drawing's. */
export function warmupInput(n: number): Float64Array {
  const xy = new Float64Array(2 * n);
  for (let k = 0; k < n; ++k) {
    // A multiplicative hash as the permutation (n is not a multiple of its odd factor).
    const j = (k * 2654435761) % n;
    const t = (2 * Math.PI * j) / n;
    const r = 1 + 0.25 * Math.sin(5 * t) + 1e-3 * Math.sin(977 * t);
    xy[2 * k] = r * Math.cos(t);
    xy[2 * k + 1] = r * Math.sin(t);
  }
  return xy;
}

export interface Warmup {
  /** Stops it (called when real work arrives); idempotent. */
  stop(): void;
  /** Resolves when it finished or was stopped. */
  readonly done: Promise<void>;
}

/** Starts warming `engine` up, one job per macrotask (yielding through `yieldTask`). */
export function startWarmup(
  engine: Engine,
  yieldTask: (next: () => void) => void = (next) => setTimeout(next, 0),
): Warmup {
  const ids = engine
    .algorithms()
    .filter((a) => a.incremental || a.id === 'auto')
    .map((a) => a.id);
  const xy = warmupInput(warmupPoints);
  const jobs: string[] = [];
  for (let r = 0; r < warmupRounds; ++r) jobs.push(...ids);
  let stopped = false;
  let finish!: () => void;
  const done = new Promise<void>((resolve) => (finish = resolve));
  const step = () => {
    const id = jobs.shift();
    if (stopped || id === undefined) {
      finish();
      return;
    }
    try {
      engine.reconstruct(xy, { algorithm: id, params: {} });
    } catch {
      // A warm-up that fails is only a missed speed-up; the real request reports errors.
    }
    yieldTask(step);
  };
  yieldTask(step);
  return {
    stop: () => {
      stopped = true;
    },
    done,
  };
}
