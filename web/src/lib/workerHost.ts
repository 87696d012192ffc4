// The worker side of the package's async API: one request at a time, against an engine
// that is loaded on first use and reloaded after anything worse than a reported error.
import type { Engine } from '../core/engine';
import { RecurveError } from '../core/errors';
import { packReconstruction } from '../core/pack';
import type { LibReply, LibRequest } from './workerProtocol';

export interface HostReply {
  reply: LibReply;
  transfer: ArrayBuffer[];
}

function answer(engine: Engine, request: LibRequest): HostReply {
  switch (request.method) {
    case 'algorithms':
      return {
        reply: { id: request.id, method: 'algorithms', value: engine.algorithms() },
        transfer: [],
      };
    case 'reconstruct': {
      const result = engine.reconstruct(request.xy, request.options);
      const { packed, transfer } = packReconstruction(result, null);
      return { reply: { id: request.id, method: 'reconstruct', value: packed }, transfer };
    }
    case 'evaluate': {
      const score = engine.evaluate(request.xy, request.edges, request.truth);
      return { reply: { id: request.id, method: 'evaluate', value: score }, transfer: [] };
    }
    case 'generateDataset': {
      const cases = engine.generateDataset(request.seed);
      const transfer = cases.flatMap((c) => [c.xy.buffer, c.truth.buffer]) as ArrayBuffer[];
      return { reply: { id: request.id, method: 'generateDataset', value: cases }, transfer };
    }
  }
}

/** Serves requests with engines from `load`; `send` posts each reply. */
export function serveRequests(
  load: () => Promise<Engine>,
  send: (reply: LibReply, transfer: ArrayBuffer[]) => void,
): (request: LibRequest) => void {
  let engine = load();
  let queue = Promise.resolve();
  const handle = async (request: LibRequest) => {
    let current: Engine;
    try {
      current = await engine;
    } catch (error) {
      send(
        {
          id: -1,
          method: 'fatal',
          message: `could not load the WebAssembly core: ${String(error)}`,
        },
        [],
      );
      return;
    }
    try {
      const { reply, transfer } = answer(current, request);
      send(reply, transfer);
    } catch (error) {
      const index = error instanceof RecurveError ? error.index : null;
      const message = error instanceof Error ? error.message : String(error);
      send({ id: request.id, method: 'error', message, index }, []);
      // A trap or running out of memory may leave the module broken: use a fresh one.
      if (!(error instanceof RecurveError)) engine = load();
    }
  };
  return (request) => {
    queue = queue.then(() => handle(request));
  };
}
