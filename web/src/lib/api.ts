// The npm package's API: a small surface over the typed wrapper in ../core. Each entry
// point (browser.ts, node.ts) first installs the platform that knows how to load the wasm
// and start a worker there, then re-exports this module, so both entries have one API.
import { Engine } from '../core/engine';
import { RecurveError } from '../core/errors';
import type { Session } from '../core/session';
import type { AlgorithmInfo, DatasetCase, Reconstruction, Score } from '../core/types';
import { toCoreOptions, toFlatPairs, toFlatPoints } from './convert';
import type { EdgeList, PointList, RecurveOptions } from './convert';
import type { InitOptions, Platform } from './platform';
import { RecurveWorker } from './workerClient';

let platform: Platform | null = null;
let engine: Engine | null = null;
let loading: Promise<void> | null = null;

/** Called once by each entry point before anything else runs. */
export function installPlatform(chosen: Platform): void {
  platform = chosen;
}

function currentPlatform(): Platform {
  if (!platform)
    throw new RecurveError('recurve: no platform installed (import the package entry)');
  return platform;
}

function ready(): Engine {
  if (!engine) {
    throw new RecurveError('recurve is not loaded yet: await init() once before calling it');
  }
  return engine;
}

/** Loads and compiles the WebAssembly core. Call (and await) it once before the
 * synchronous functions; later calls return the same promise. A failed load can be
 * retried. */
export function init(options: InitOptions = {}): Promise<void> {
  loading ??= currentPlatform()
    .loadModule(options)
    .then(
      (module) => {
        engine = new Engine(module);
      },
      (error: unknown) => {
        loading = null;
        throw new RecurveError(`recurve: could not load the WebAssembly core: ${String(error)}`);
      },
    );
  return loading;
}

/** The algorithms with their parameters (ids, names, ranges, defaults). */
export function algorithms(): AlgorithmInfo[] {
  return ready()
    .algorithms()
    .map((info) => ({ ...info, params: info.params.map((param) => ({ ...param })) }));
}

/** Reconstructs the curves through `points`. `options.algorithm` defaults to "auto"; every
 * other option is a numeric parameter of that algorithm (see algorithms()). Throws
 * RecurveError naming the bad point's index (`error.index`) or option. */
export function reconstruct(points: PointList, options: RecurveOptions = {}): Reconstruction {
  return ready().reconstruct(toFlatPoints(points), toCoreOptions(options));
}

/** An empty incremental session: insert, move and remove points and read the edges that
 * changed. Dispose of it when done (it lives in wasm memory). */
export function createSession(options: RecurveOptions = {}): Session {
  return ready().createSession(toCoreOptions(options));
}

/** Scores reconstructed `edges` against ground-truth `truth` edges over `points`. */
export function evaluate(points: PointList, edges: EdgeList, truth: EdgeList): Score {
  return ready().evaluate(
    toFlatPoints(points),
    toFlatPairs(edges, 'edges'),
    toFlatPairs(truth, 'truth'),
  );
}

/** The core's benchmark cases with ground truth for a seed (the same as the CLI's
 * `recurve dataset --seed SEED`). */
export function generateDataset(seed = 1): DatasetCase[] {
  return ready().generateDataset(seed);
}

/** The same API, asynchronous, on a worker of its own (a Web Worker in browsers, a
 * worker thread in Node), so long reconstructions never block the caller's thread. */
export function createWorker(): RecurveWorker {
  const chosen = currentPlatform();
  return new RecurveWorker(() => chosen.startWorker());
}
