// The package's entry for Node 20 and later: the wasm is read from the package and the
// async API runs on a worker thread, which does not keep the process alive while idle.
import { Worker } from 'node:worker_threads';
import type { WorkerPort } from '../core/connection';
import type { WorkerReply } from '../core/protocol';
import { installPlatform } from './api';
import { loadNodeCore } from './nodeLoad';

function startNodeWorker(): WorkerPort {
  const worker = new Worker(new URL('./nodeWorker.js', import.meta.url));
  return {
    post: (request, transfer) =>
      // Only ArrayBuffers are ever transferred.
      worker.postMessage(request, transfer as ArrayBuffer[]),
    listen: (onReply, onFailure) => {
      worker.on('message', (reply: WorkerReply) => onReply(reply));
      worker.on('error', (error: Error) => onFailure(`recurve worker failed: ${error.message}`));
      worker.on('exit', (code) => onFailure(`recurve worker exited with code ${code}`));
    },
    hold: (busy) => (busy ? worker.ref() : worker.unref()),
    terminate: () => void worker.terminate(),
  };
}

installPlatform({ loadModule: loadNodeCore, startWorker: startNodeWorker });

export * from './exports';
