// The package's entry for browsers (bundlers and plain pages): the wasm is fetched from
// next to the module and the async API runs on a module Web Worker.
import { installPlatform } from './api';
import { loadBrowserCore } from './browserLoad';
import type { WorkerPort } from './workerClient';
import type { LibReply } from './workerProtocol';

function startBrowserWorker(): WorkerPort {
  const worker = new Worker(new URL('./browserWorker.js', import.meta.url), { type: 'module' });
  return {
    post: (request) => worker.postMessage(request),
    listen: (onReply, onFailure) => {
      worker.onmessage = (event: MessageEvent<LibReply>) => onReply(event.data);
      worker.onerror = (event) => {
        event.preventDefault();
        onFailure(`recurve worker failed: ${event.message || 'it could not be started'}`);
      };
    },
    hold: () => {},
    terminate: () => worker.terminate(),
  };
}

installPlatform({ loadModule: loadBrowserCore, startWorker: startBrowserWorker });

export * from './exports';
