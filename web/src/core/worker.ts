// Hosts the engine in a Web Worker so that long reconstructions never freeze the page.
// Requests are handled one at a time; the client makes sure only the newest is sent.
import { Engine } from './engine';
import { RecurveError } from './errors';
import { loadBrowserModule } from './loadModule';
import { packReconstruction } from './pack';
import type {
  AnyWorkerReply,
  AnyWorkerRequest,
  DatasetRequest,
  ReconstructRequest,
  SessionRequest,
} from './protocol';
import { SessionHost } from './sessionHost';
import { runWarmUp, warmUpSteps } from './warmUp';

const scope = self as unknown as {
  postMessage(message: AnyWorkerReply, transfer?: Transferable[]): void;
  onmessage: ((event: MessageEvent<AnyWorkerRequest>) => void) | null;
};

let engine: Engine | null = null;
// Sessions live in the module they were created in; a reloaded module starts without any.
let sessions: SessionHost | null = null;

function reconstruct(engine: Engine, request: ReconstructRequest): void {
  const result = engine.reconstruct(request.xy, request.options);
  const delaunay = request.delaunay ? engine.delaunayEdges(request.xy) : null;
  // The edges travel with the result; the score (slower than the reconstruction at 1e6
  // points) follows it, so that the curves are drawn without waiting for it.
  const scored = request.truth ? { truth: request.truth, edges: result.edges.slice() } : null;
  const { packed, transfer } = packReconstruction(result, delaunay);
  scope.postMessage({ kind: 'result', id: request.id, result: packed }, transfer);
  if (scored) score(engine, request.id, request.xy, scored.edges, scored.truth);
}

function score(
  engine: Engine,
  id: number,
  xy: Float64Array,
  edges: Uint32Array,
  truth: Uint32Array,
): void {
  try {
    scope.postMessage({
      kind: 'score',
      id,
      score: engine.evaluate(xy, edges, truth),
      message: null,
    });
  } catch (error) {
    // Truth that does not fit the points is the page's mistake: the result stands.
    const message = error instanceof Error ? error.message : String(error);
    scope.postMessage({ kind: 'score', id, score: null, message });
    if (!(error instanceof RecurveError)) throw error;
  }
}

function dataset(engine: Engine, request: DatasetRequest): void {
  const cases = engine.generateDataset(request.seed);
  const transfer = cases.flatMap((c) => [
    c.xy.buffer,
    c.truth.buffer,
    c.outliers.buffer,
  ]) as ArrayBuffer[];
  scope.postMessage({ kind: 'dataset', id: request.id, cases }, transfer);
}

function session(host: SessionHost, request: SessionRequest): void {
  const { reply, transfer } = host.handle(request);
  scope.postMessage(reply, transfer);
}

function handle(request: AnyWorkerRequest): void {
  if (!engine) return;
  if (request.kind === 'warm-up') {
    const warming = engine;
    // A module replaced after a failure is not warmed any further.
    runWarmUp(warmUpSteps(warming, warming.algorithms()), () => engine === warming);
    return;
  }
  try {
    if (request.kind === 'dataset') dataset(engine, request);
    else if (request.kind === 'session') session((sessions ??= new SessionHost(engine)), request);
    else reconstruct(engine, request);
  } catch (error) {
    const index = error instanceof RecurveError ? error.index : null;
    const message = error instanceof Error ? error.message : String(error);
    scope.postMessage({ kind: 'error', id: request.id, message, index });
    // Anything but a reported core error (a trap, running out of memory) may leave the
    // module in a bad state: load a fresh one for the next request.
    if (!(error instanceof RecurveError)) start();
  }
}

const pending: AnyWorkerRequest[] = [];
scope.onmessage = (event) => {
  if (engine) handle(event.data);
  else pending.push(event.data);
};

let announced = false;
// Tells the page the worker has started, from the worker's first task: the browser holds
// the page's messages to a new worker until the page's thread has seen it start, so the
// page waits for this before a long task of its own (building the page), and its first
// request is not held until that task ends.
setTimeout(() => scope.postMessage({ kind: 'booting' }), 0);

function start(): void {
  engine = null;
  sessions = null;
  loadBrowserModule().then(
    (module) => {
      engine = new Engine(module);
      if (!announced) {
        announced = true;
        scope.postMessage({
          kind: 'ready',
          algorithms: engine.algorithms(),
        });
      }
      for (const request of pending.splice(0)) handle(request);
    },
    (error: unknown) => {
      scope.postMessage({
        kind: 'fatal',
        message: `could not load the WebAssembly core: ${String(error)}`,
      });
    },
  );
}

start();
