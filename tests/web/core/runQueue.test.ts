// The run queue on its own, over a client whose requests wait to be answered by hand: a
// run whose ticket moved on (a newer stamp, a supersede, a cancel) never delivers its
// answer or its failure, and requests coalesce into one start.
import { describe, expect, it } from 'vitest';
import type { Outcome, ReconstructionClient, RequestOptions } from '../../../web/src/core/client';
import { RunQueue } from '../../../web/src/core/runQueue';
import type { Reconstruction, ReconstructOptions } from '../../../web/src/core/types';
import { flush, ManualTimers } from '../helpers/editorFixture';

function heldClient() {
  const requests: {
    options: ReconstructOptions;
    request: RequestOptions;
    answer(outcome: Outcome | Error): void;
  }[] = [];
  const cancelled: (string | undefined)[] = [];
  const client: ReconstructionClient = {
    reconstruct: (_xy, options, request = {}) =>
      new Promise((resolve, reject) =>
        requests.push({
          options,
          request,
          answer: (o) => (o instanceof Error ? reject(o) : resolve(o)),
        }),
      ),
    cancel: (channel) => cancelled.push(channel),
  };
  return { client, requests, cancelled };
}

const done = (points: number): Outcome => ({
  status: 'done',
  result: { stats: { points } } as Reconstruction,
  delaunayEdges: null,
  score: Promise.resolve(null),
  elapsedMs: 0,
});

const xy = new Float64Array(2);

describe('RunQueue', () => {
  it('sends on its channel and delivers the answer of a run still current', async () => {
    const { client, requests } = heldClient();
    const queue = new RunQueue(client, 'side');
    const pending = queue.run(queue.ticket(), xy, { algorithm: 'auto' }, { truth: null });
    expect(requests[0].request).toEqual({ truth: null, channel: 'side' });
    requests[0].answer(done(1));
    expect(await pending).toMatchObject({ status: 'done' });
  });

  it('drops the answer of a run whose stamp changed, however late or early it arrives', async () => {
    const { client, requests } = heldClient();
    let version = 1;
    const queue = new RunQueue(client, 'main', () => String(version));
    const older = queue.run(queue.ticket(), xy, { algorithm: 'auto' });
    ++version;
    const newer = queue.run(queue.ticket(), xy, { algorithm: 'auto' });
    // The newer answer first, then the stale one: only the newer one is delivered.
    requests[1].answer(done(2));
    requests[0].answer(done(1));
    expect(await newer).toMatchObject({ status: 'done', result: { stats: { points: 2 } } });
    expect(await older).toEqual({ status: 'superseded' });
  });

  it('drops every run asked for before a supersede, and turns their failures into superseded', async () => {
    const { client, requests } = heldClient();
    const queue = new RunQueue(client, 'table');
    const ticket = queue.ticket();
    const failing = queue.run(ticket, xy, { algorithm: 'auto' });
    const answered = queue.run(ticket, xy, { algorithm: 'otr' });
    queue.supersede();
    expect(ticket.current()).toBe(false);
    requests[0].answer(new Error('worker failed'));
    requests[1].answer(done(1));
    expect(await failing).toEqual({ status: 'superseded' });
    expect(await answered).toEqual({ status: 'superseded' });
    // A current run's failure is reported.
    const current = queue.run(queue.ticket(), xy, { algorithm: 'auto' });
    requests[2].answer(new Error('bad points'));
    await expect(current).rejects.toThrow('bad points');
  });

  it('cancels the channel in the worker and drops only the cancelled run', async () => {
    const { client, requests, cancelled } = heldClient();
    const queue = new RunQueue(client, 'compare');
    const cancelledTicket = queue.ticket();
    const run = queue.run(cancelledTicket, xy, { algorithm: 'otr' });
    const other = queue.ticket();
    queue.cancel(cancelledTicket);
    expect(cancelled).toEqual(['compare']);
    expect(other.current()).toBe(true);
    requests[0].answer(done(1));
    expect(await run).toEqual({ status: 'superseded' });
    expect(queue.canCancel).toBe(true);
    expect(
      new RunQueue({ reconstruct: (...args) => client.reconstruct(...args) }, 'x').canCancel,
    ).toBe(false);
  });

  it('starts once for the requests of one task, and again for a later one', async () => {
    const { client } = heldClient();
    const queue = new RunQueue(client, 'main');
    let starts = 0;
    for (let k = 0; k < 3; ++k) queue.soon(() => ++starts);
    expect(starts).toBe(0);
    await flush();
    expect(starts).toBe(1);
    queue.soon(() => ++starts);
    await flush();
    expect(starts).toBe(2);
  });

  it('starts after a pause with no newer request, and not at all once unscheduled', () => {
    const { client } = heldClient();
    const timers = new ManualTimers();
    const queue = new RunQueue(client, 'table', undefined, timers);
    const started: string[] = [];
    queue.after(400, () => started.push('first'));
    queue.after(400, () => started.push('second'));
    expect(timers.pending).toBe(1);
    timers.runAll();
    expect(started).toEqual(['second']);
    queue.after(400, () => started.push('third'));
    queue.unschedule();
    timers.runAll();
    expect(started).toEqual(['second']);
  });
});
