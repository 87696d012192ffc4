// The worker's side of the protocol (protocol.ts), whatever runs it: the app's worker
// (worker.ts), the package's Web Worker and Node worker thread. Requests are handled one
// at a time, in order; those that arrive while the core loads wait for it. A core error
// is answered as an error; anything worse (a trap, running out of memory) may leave the
// module broken, so a fresh one is loaded for the next request, and the sessions, which
// lived in the old one, are gone.
import type { Engine } from './engine';
import { RecurveError } from './errors';
import { packReconstruction } from './pack';
import type {
  AnsweredRequest,
  DatasetRequest,
  ReconstructRequest,
  WorkerReply,
  WorkerRequest,
} from './protocol';
import { SessionHost } from './sessionHost';

export type SendReply = (reply: WorkerReply, transfer: Transferable[]) => void;

/** Readies an idle engine's module (the app's warmUp.ts), as long as `current()` holds. */
export type WarmUp = (engine: Engine, current: () => boolean) => void;

/** Starts loading an engine with `load` and returns the function that takes each request.
 * Tells the client 'booting' from its first task, 'ready' once the first engine is up,
 * and 'fatal' if one cannot be loaded. A 'warm-up' runs `warmUp` (none: ignored), passed
 * in so that a worker whose clients never ask (the package's) does not carry it. */
export function serveWorker(
  load: () => Promise<Engine>,
  send: SendReply,
  warmUp?: WarmUp,
): (request: WorkerRequest) => void {
  let engine: Engine | null = null;
  // Sessions live in the module they were created in; a reloaded module starts without any.
  let sessions: SessionHost | null = null;
  let announced = false;
  let dead = false;
  const pending: WorkerRequest[] = [];

  const handle = (request: WorkerRequest, current: Engine) => {
    if (request.kind === 'warm-up') {
      // A module replaced after a failure is not warmed any further.
      warmUp?.(current, () => engine === current);
      return;
    }
    try {
      answer(current, request);
    } catch (error) {
      const index = error instanceof RecurveError ? error.index : null;
      const message = error instanceof Error ? error.message : String(error);
      send({ kind: 'error', id: request.id, message, index }, []);
      if (!(error instanceof RecurveError)) start();
    }
  };

  const answer = (current: Engine, request: AnsweredRequest) => {
    switch (request.kind) {
      case 'reconstruct':
        return reconstruct(current, request, send);
      case 'evaluate':
        return send(
          {
            kind: 'evaluation',
            id: request.id,
            score: current.evaluate(request.xy, request.edges, request.truth),
          },
          [],
        );
      case 'svg':
        return send(
          {
            kind: 'svg',
            id: request.id,
            svg: current.curvesSvg(request.xy, request.polylines, request.legend),
          },
          [],
        );
      case 'dataset':
        return dataset(current, request, send);
      case 'session': {
        const { reply, transfer } = (sessions ??= new SessionHost(current)).handle(request);
        return send(reply, transfer);
      }
    }
  };

  const start = () => {
    engine = null;
    sessions = null;
    load().then(
      (loaded) => {
        engine = loaded;
        if (!announced) {
          announced = true;
          send({ kind: 'ready', algorithms: loaded.algorithms() }, []);
        }
        // A request may trap and reload the module: the rest wait for the new one.
        while (engine === loaded && pending.length > 0) handle(pending.shift()!, loaded);
      },
      (error: unknown) => {
        dead = true;
        pending.length = 0;
        send(
          { kind: 'fatal', message: `could not load the WebAssembly core: ${String(error)}` },
          [],
        );
      },
    );
  };

  // From the worker's first task: the browser holds the page's messages to a new worker
  // until the page's thread has seen it start, so the page waits for this before a long
  // task of its own (building the page), and its first request is not held until then.
  setTimeout(() => send({ kind: 'booting' }, []), 0);
  start();
  return (request) => {
    if (dead) return;
    if (engine && pending.length === 0) handle(request, engine);
    else pending.push(request);
  };
}

function reconstruct(engine: Engine, request: ReconstructRequest, send: SendReply): void {
  const result = engine.reconstruct(request.xy, request.options);
  const delaunayEdges = request.delaunay ? engine.delaunayEdges(request.xy) : null;
  // The edges travel with the result; the score (slower than the reconstruction at 1e6
  // points) follows it, so that the curves are drawn without waiting for it.
  const truth = request.truth ?? null;
  const edges = truth ? result.edges.slice() : null;
  const { packed, transfer } = packReconstruction(result);
  if (delaunayEdges) transfer.push(delaunayEdges.buffer as ArrayBuffer);
  send({ kind: 'result', id: request.id, result: packed, delaunayEdges }, transfer);
  if (truth && edges) score(engine, request.id, request.xy, edges, truth, send);
}

function score(
  engine: Engine,
  id: number,
  xy: Float64Array,
  edges: Uint32Array,
  truth: Uint32Array,
  send: SendReply,
): void {
  try {
    send({ kind: 'score', id, score: engine.evaluate(xy, edges, truth), message: null }, []);
  } catch (error) {
    // Truth that does not fit the points is the caller's mistake: the result stands.
    const message = error instanceof Error ? error.message : String(error);
    send({ kind: 'score', id, score: null, message }, []);
    if (!(error instanceof RecurveError)) throw error;
  }
}

function dataset(engine: Engine, request: DatasetRequest, send: SendReply): void {
  const cases = engine.generateDataset(request.seed);
  const transfer = cases.flatMap((c) => [c.xy.buffer, c.truth.buffer, c.outliers.buffer]);
  send({ kind: 'dataset', id: request.id, cases }, transfer as ArrayBuffer[]);
}
