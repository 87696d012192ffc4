// The package's entry for browsers (bundlers and plain pages): the wasm is fetched from
// next to the module and the async API runs on a module Web Worker.
import { webWorkerPort, type WorkerPort } from '../core/connection';
import { installPlatform } from './api';
import { loadBrowserCore } from './browserLoad';

function startBrowserWorker(): WorkerPort {
  const worker = new Worker(new URL('./browserWorker.js', import.meta.url), { type: 'module' });
  return webWorkerPort(
    worker,
    (message) => `recurve worker failed: ${message || 'it could not be started'}`,
  );
}

installPlatform({ loadModule: loadBrowserCore, startWorker: startBrowserWorker });

export * from './exports';
