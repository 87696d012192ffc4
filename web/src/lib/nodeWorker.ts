// The worker thread behind the Node entry's createWorker().
import { parentPort } from 'node:worker_threads';
import { Engine } from '../core/engine';
import { loadNodeCore } from './nodeLoad';
import { serveRequests } from './workerHost';
import type { LibRequest } from './workerProtocol';

const port = parentPort;
if (port) {
  const serve = serveRequests(
    async () => new Engine(await loadNodeCore()),
    (reply, transfer) => port.postMessage(reply, transfer),
  );
  port.on('message', (request: LibRequest) => serve(request));
}
