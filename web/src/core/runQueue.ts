// One consumer's runs on a channel of the worker client (the editor's drawing, the other
// side of compare mode, the results table, the gallery's scores). Each run holds a ticket
// of what it was asked for: the queue's generation (moved on by supersede) and the
// consumer's stamp (e.g. the drawing's and the options' versions). An answer that arrives
// once either has moved on, or once the ticket was dropped, is taken as superseded, so a
// stale run never overwrites a newer one. The queue also coalesces requests: the edits of
// one event, or those of a pause, start one run.
import type { Outcome, ReconstructionClient, RequestOptions } from './client';
import type { ReconstructOptions } from './types';

export interface QueueTimers {
  setTimeout(run: () => void, ms: number): unknown;
  clearTimeout(handle: unknown): void;
}

const superseded: Outcome = { status: 'superseded' };

/** What a run was asked for. */
export class RunTicket {
  private dropped = false;

  constructor(private readonly stillCurrent: () => boolean) {}

  /** Nothing newer was asked for since, and the run was not dropped. */
  current(): boolean {
    return !this.dropped && this.stillCurrent();
  }

  /** The run's answer is not wanted any more (it was cancelled). */
  drop(): void {
    this.dropped = true;
  }
}

export class RunQueue {
  private generation = 0;
  private startQueued = false;
  private timer: unknown = null;

  /** `stamp` describes what runs are of now: a run asked for under another stamp is stale.
   * `timers` serve `after` (the global ones by default). */
  constructor(
    private readonly client: ReconstructionClient,
    readonly channel: string,
    private readonly stamp: () => string = () => '',
    private readonly timers: QueueTimers | null = null,
  ) {}

  /** A ticket for a run of what is current now. */
  ticket(): RunTicket {
    const generation = this.generation;
    const stamp = this.stamp();
    return new RunTicket(() => generation === this.generation && stamp === this.stamp());
  }

  /** Every run asked for until now is stale. */
  supersede(): void {
    ++this.generation;
  }

  /** Whether the client can stop a run (without, cancel only drops its answer). */
  get canCancel(): boolean {
    return this.client.cancel !== undefined;
  }

  /** Stops the channel's work in the worker, and drops the answer of `ticket`'s run. */
  cancel(ticket: RunTicket | null = null): void {
    this.client.cancel?.(this.channel);
    ticket?.drop();
  }

  /** Calls `start` once the current task is done (a microtask), once however often it is
   * asked meanwhile: the edits of one event make one request. */
  soon(start: () => void): void {
    if (this.startQueued) return;
    this.startQueued = true;
    queueMicrotask(() => {
      this.startQueued = false;
      start();
    });
  }

  /** Calls `start` after a pause of `ms` with no other call of `after`. */
  after(ms: number, start: () => void): void {
    this.unschedule();
    const timers = this.timers ?? globalThis;
    this.timer = timers.setTimeout(() => {
      this.timer = null;
      start();
    }, ms);
  }

  /** Drops the start `after` has waiting. */
  unschedule(): void {
    if (this.timer === null) return;
    const timers = this.timers ?? globalThis;
    timers.clearTimeout(this.timer as ReturnType<typeof setTimeout>);
    this.timer = null;
  }

  /** Runs on the queue's channel. Once the ticket is no longer current, the outcome is
   * superseded, and so is a failure: only a current run reports one. */
  run(
    ticket: RunTicket,
    xy: Float64Array,
    options: ReconstructOptions,
    request: Omit<RequestOptions, 'channel'> = {},
  ): Promise<Outcome> {
    return this.client.reconstruct(xy, options, { ...request, channel: this.channel }).then(
      (outcome) => (ticket.current() ? outcome : superseded),
      (error: unknown) => {
        if (!ticket.current()) return superseded;
        throw error;
      },
    );
  }
}
