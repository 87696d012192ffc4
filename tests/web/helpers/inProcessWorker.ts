// The session worker's SessionHost run in-process, answering asynchronously as a worker
// would, so SessionClient and what is built on it can be tested in Node.
import type { Engine } from '../../../web/src/core/engine';
import type { WorkerReply, WorkerRequest } from '../../../web/src/core/protocol';
import type { SessionWorkerLike } from '../../../web/src/core/sessionClient';
import { SessionHost } from '../../../web/src/core/sessionHost';

export class InProcessWorker implements SessionWorkerLike {
  onmessage: ((event: MessageEvent<WorkerReply>) => void) | null = null;
  onerror: ((event: ErrorEvent) => void) | null = null;
  requests = 0;
  private readonly host: SessionHost;

  constructor(engine: Engine) {
    this.host = new SessionHost(engine);
    setTimeout(() => this.send({ kind: 'ready', algorithms: [] }), 0);
  }

  postMessage(message: WorkerRequest): void {
    if (message.kind !== 'session') return;
    ++this.requests;
    setTimeout(() => {
      try {
        this.send(this.host.handle(message).reply);
      } catch (error) {
        const text = error instanceof Error ? error.message : String(error);
        this.send({ kind: 'error', id: message.id, message: text, index: null });
      }
    }, 0);
  }

  terminate(): void {
    this.host.closeAll();
  }

  private send(reply: WorkerReply): void {
    this.onmessage?.({ data: reply } as MessageEvent<WorkerReply>);
  }
}
