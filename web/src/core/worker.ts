// The app's Web Worker: the engine hosted off the page's thread (workerHost.ts), so that
// long reconstructions never freeze the page. The app starts two of these, one for
// reconstructions (client.ts) and one for sessions (sessionClient.ts).
import { Engine } from './engine';
import { loadBrowserModule } from './loadModule';
import type { WorkerReply, WorkerRequest } from './protocol';
import { runWarmUp, warmUpSteps } from './warmUp';
import { serveWorker } from './workerHost';

const scope = self as unknown as {
  postMessage(message: WorkerReply, transfer?: Transferable[]): void;
  onmessage: ((event: MessageEvent<WorkerRequest>) => void) | null;
};

const serve = serveWorker(
  async () => new Engine(await loadBrowserModule()),
  (reply, transfer) => scope.postMessage(reply, transfer),
  (engine, current) => runWarmUp(warmUpSteps(engine, engine.algorithms()), current),
);
scope.onmessage = (event) => serve(event.data);
