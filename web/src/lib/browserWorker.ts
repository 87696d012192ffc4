// The Web Worker behind the browser entry's createWorker().
import { Engine } from '../core/engine';
import { loadBrowserCore } from './browserLoad';
import { serveRequests } from './workerHost';
import type { LibReply, LibRequest } from './workerProtocol';

const scope = self as unknown as {
  postMessage(message: LibReply, transfer: Transferable[]): void;
  onmessage: ((event: MessageEvent<LibRequest>) => void) | null;
};

const serve = serveRequests(
  async () => new Engine(await loadBrowserCore()),
  (reply, transfer) => scope.postMessage(reply, transfer),
);
scope.onmessage = (event) => serve(event.data);
