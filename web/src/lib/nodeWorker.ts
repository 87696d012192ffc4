// The worker thread behind the Node entry's createWorker(): the core's one host.
import { parentPort } from 'node:worker_threads';
import { Engine } from '../core/engine';
import type { WorkerRequest } from '../core/protocol';
import { serveWorker } from '../core/workerHost';
import { loadNodeCore } from './nodeLoad';

const port = parentPort;
if (port) {
  const serve = serveWorker(
    async () => new Engine(await loadNodeCore()),
    (reply, transfer) => port.postMessage(reply, transfer as ArrayBuffer[]),
  );
  port.on('message', (request: WorkerRequest) => serve(request));
}
