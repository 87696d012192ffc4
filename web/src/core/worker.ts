// Hosts the engine in a Web Worker so that long reconstructions never freeze the page.
// Requests are handled one at a time; the client makes sure only the newest is sent.
import { Engine, RecurveError } from './engine';
import { loadBrowserModule } from './loadModule';
import { packReconstruction } from './pack';
import type { WorkerReply, WorkerRequest } from './protocol';

const scope = self as unknown as {
  postMessage(message: WorkerReply, transfer?: Transferable[]): void;
  onmessage: ((event: MessageEvent<WorkerRequest>) => void) | null;
};

let engine: Engine | null = null;

function handle(request: WorkerRequest): void {
  if (!engine) return;
  try {
    const result = engine.reconstruct(request.xy, request.options);
    const delaunay = request.delaunay ? engine.delaunayEdges(request.xy) : null;
    const { packed, transfer } = packReconstruction(result, delaunay);
    scope.postMessage({ kind: 'result', id: request.id, result: packed }, transfer);
  } catch (error) {
    const index = error instanceof RecurveError ? error.index : null;
    const message = error instanceof Error ? error.message : String(error);
    scope.postMessage({ kind: 'error', id: request.id, message, index });
    // Anything but a reported core error (a trap, running out of memory) may leave the
    // module in a bad state: load a fresh one for the next request.
    if (!(error instanceof RecurveError)) start();
  }
}

const pending: WorkerRequest[] = [];
scope.onmessage = (event) => {
  if (engine) handle(event.data);
  else pending.push(event.data);
};

let announced = false;

function start(): void {
  engine = null;
  loadBrowserModule().then(
    (module) => {
      engine = new Engine(module);
      if (!announced) {
        announced = true;
        scope.postMessage({
          kind: 'ready',
          algorithms: engine.algorithms(),
          hasDelaunay: engine.hasDelaunay(),
        });
      }
      for (const request of pending.splice(0)) handle(request);
    },
    (error: unknown) => {
      scope.postMessage({
        kind: 'fatal',
        message: `could not load the WebAssembly core: ${error}`,
      });
    },
  );
}

start();
