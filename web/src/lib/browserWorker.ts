// The Web Worker behind the browser entry's createWorker(): the core's one host.
import { Engine } from '../core/engine';
import type { WorkerReply, WorkerRequest } from '../core/protocol';
import { serveWorker } from '../core/workerHost';
import { loadBrowserCore } from './browserLoad';

const scope = self as unknown as {
  postMessage(message: WorkerReply, transfer: Transferable[]): void;
  onmessage: ((event: MessageEvent<WorkerRequest>) => void) | null;
};

const serve = serveWorker(
  async () => new Engine(await loadBrowserCore()),
  (reply, transfer) => scope.postMessage(reply, transfer),
);
scope.onmessage = (event) => serve(event.data);
