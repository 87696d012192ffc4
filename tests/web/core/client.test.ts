// The worker client's scheduling with a fake worker: only the newest request per channel
// is computed, stale results are dropped, long stale runs are cancelled.
import { describe, expect, it } from 'vitest';
import { RecurveClient, type WorkerLike } from '../../../web/src/core/client';
import { RecurveError } from '../../../web/src/core/errors';
import type {
  DatasetRequest,
  ReconstructRequest,
  WorkerReply,
  WorkerRequest,
} from '../../../web/src/core/protocol';
import type { FlatReconstruction } from '../../../web/src/core/types';
import { madeUpAlgorithm } from '../helpers/registry';

/** What the fake worker's core lists. */
const fakeAlgorithms = [madeUpAlgorithm({ id: 'cncur', name: 'CNCUR' })];

class FakeWorker implements WorkerLike {
  onmessage: ((event: MessageEvent<WorkerReply>) => void) | null = null;
  onerror: ((event: ErrorEvent) => void) | null = null;
  received: ReconstructRequest[] = [];
  calls: DatasetRequest[] = [];
  /** Every message's kind, in the order sent. */
  kinds: string[] = [];
  terminated = false;

  postMessage(message: WorkerRequest): void {
    this.kinds.push(message.kind);
    if (message.kind === 'reconstruct') this.received.push(message);
    else if (message.kind === 'dataset') this.calls.push(message);
  }

  terminate(): void {
    this.terminated = true;
  }

  reply(message: WorkerReply): void {
    this.onmessage?.({ data: message } as MessageEvent<WorkerReply>);
  }

  ready(): void {
    this.reply({ kind: 'ready', algorithms: fakeAlgorithms });
  }

  /** Answers the request with the given id with an empty result for `points`. */
  answer(id: number, points: number, extra: Partial<FlatReconstruction> = {}): void {
    this.reply({
      kind: 'result',
      id,
      result: {
        edges: new Uint32Array(0),
        polylineOffsets: Uint32Array.of(0),
        polylineIndices: new Uint32Array(0),
        polylineClosed: new Uint8Array(0),
        stats: { points, duplicatesMerged: 0, edges: 0, curves: 0, milliseconds: 1 },
        warnings: [],
        ...extra,
      },
      delaunayEdges: null,
    });
  }
}

async function startClient(now: () => number = () => 0) {
  const workers: FakeWorker[] = [];
  const create = () => {
    const w = new FakeWorker();
    workers.push(w);
    return w;
  };
  const client = RecurveClient.open(fakeAlgorithms, create, { cancelAfterMs: 300, now });
  workers[0].ready();
  await client.started;
  return { client, workers };
}

const options = { algorithm: 'cncur' };
const xy = (n: number) => new Float64Array(2 * n);

describe('RecurveClient', () => {
  it('is started once the worker reports ready', async () => {
    const w = new FakeWorker();
    const client = RecurveClient.open(fakeAlgorithms, () => w);
    let started = false;
    void client.started.then(() => (started = true));
    await Promise.resolve();
    expect(started).toBe(false);
    w.ready();
    await client.started;
    expect(client.algorithms.map((a) => a.id)).toEqual(['cncur']);
  });

  it('fails to start when the worker cannot load the core', async () => {
    const w = new FakeWorker();
    const client = RecurveClient.open(fakeAlgorithms, () => w);
    w.reply({ kind: 'fatal', message: 'no wasm' });
    await expect(client.started).rejects.toThrow('no wasm');
  });

  it('opens at once with the built algorithm list, and sends requests before the core is up', async () => {
    const w = new FakeWorker();
    const client = RecurveClient.open(fakeAlgorithms, () => w);
    expect(client.algorithms.map((a) => a.id)).toEqual(['cncur']);
    // Sent at once: the worker keeps it until its core is loaded.
    const pending = client.reconstruct(xy(2), options);
    expect(w.received).toHaveLength(1);
    w.ready();
    await client.started;
    w.answer(w.received[0].id, 2);
    expect((await pending).status).toBe('done');
  });

  it('fails when the core lists other algorithms than the page was built with', async () => {
    const w = new FakeWorker();
    const built = [madeUpAlgorithm({ id: 'sigdt' })];
    const client = RecurveClient.open(built, () => w);
    const pending = client.reconstruct(xy(2), options);
    w.ready();
    await expect(client.started).rejects.toThrow(/different builds/);
    await expect(pending).rejects.toThrow(/different builds/);
  });

  it('computes only the newest of a burst and drops the stale result', async () => {
    const { client, workers } = await startClient();
    const w = workers[0];
    const first = client.reconstruct(xy(1), options);
    const middle = [2, 3, 4].map((n) => client.reconstruct(xy(n), options));
    const last = client.reconstruct(xy(5), options);
    // Only the first went to the worker; the others wait, and only the newest survives.
    expect(w.received).toHaveLength(1);
    for (const m of middle) expect(await m).toEqual({ status: 'superseded' });
    w.answer(w.received[0].id, 1);
    expect(await first).toEqual({ status: 'superseded' });
    expect(w.received).toHaveLength(2);
    expect(w.received[1].xy.length).toBe(10);
    w.answer(w.received[1].id, 5);
    const outcome = await last;
    expect(outcome.status).toBe('done');
    if (outcome.status === 'done') expect(outcome.result.stats.points).toBe(5);
  });

  it('keeps channels independent', async () => {
    const { client, workers } = await startClient();
    const w = workers[0];
    const main = client.reconstruct(xy(1), options);
    const link = client.reconstruct(xy(2), options, { channel: 'link' });
    w.answer(w.received[0].id, 1);
    expect((await main).status).toBe('done');
    w.answer(w.received[1].id, 2);
    expect((await link).status).toBe('done');
  });

  it('rejects with a RecurveError carrying the core message and index', async () => {
    const { client, workers } = await startClient();
    const w = workers[0];
    const pending = client.reconstruct(xy(3), options);
    w.reply({
      kind: 'error',
      id: w.received[0].id,
      message: 'point 2 has a non-finite coordinate',
      index: 2,
    });
    await expect(pending).rejects.toEqual(
      expect.objectContaining({ name: 'RecurveError', index: 2 }),
    );
    await expect(pending).rejects.toBeInstanceOf(RecurveError);
  });

  it('warms up only when asked, then every new worker once ready, after its waiting work', async () => {
    let t = 0;
    const { client, workers } = await startClient(() => t);
    void client.reconstruct(xy(10), options);
    expect(workers[0].kinds).toEqual(['reconstruct']);
    client.warmUp();
    client.warmUp();
    expect(workers[0].kinds).toEqual(['reconstruct', 'warm-up']);
    // A replaced worker (a long stale run cancelled) gets the newest request at once (it
    // keeps it while its core loads), and the warm-up once ready.
    t = 1000;
    void client.reconstruct(xy(20), options);
    expect(workers).toHaveLength(2);
    expect(workers[1].kinds).toEqual(['reconstruct']);
    workers[1].ready();
    expect(workers[1].kinds).toEqual(['reconstruct', 'warm-up']);
    expect(workers[1].received[0].xy.length).toBe(40);
  });

  it('cancels a long stale run by restarting the worker', async () => {
    let clock = 0;
    const { client, workers } = await startClient(() => clock);
    const slow = client.reconstruct(xy(1_000), options);
    clock = 1_000;
    const fresh = client.reconstruct(xy(2), options);
    expect(workers[0].terminated).toBe(true);
    expect(await slow).toEqual({ status: 'superseded' });
    expect(workers).toHaveLength(2);
    workers[1].ready();
    expect(workers[1].received).toHaveLength(1);
    workers[1].answer(workers[1].received[0].id, 2);
    expect((await fresh).status).toBe('done');
  });

  it('cancels a channel: its running run ends with a restart, other channels go on', async () => {
    const { client, workers } = await startClient();
    const slow = client.reconstruct(xy(100_000), options);
    const queued = client.reconstruct(xy(3), options, { channel: 'table' });
    client.cancel('main');
    expect(workers[0].terminated).toBe(true);
    expect(await slow).toEqual({ status: 'superseded' });
    // The fresh worker gets the other channel's request.
    expect(workers[1].received.map((r) => r.xy.length)).toEqual([6]);
    workers[1].ready();
    workers[1].answer(workers[1].received[0].id, 3);
    expect((await queued).status).toBe('done');
    // A channel with nothing running is cancelled without a restart.
    const waiting = client.reconstruct(xy(2), options, { channel: 'table' });
    const blocked = client.reconstruct(xy(4), options);
    client.cancel('main');
    expect(workers).toHaveLength(2);
    expect(await blocked).toEqual({ status: 'superseded' });
    workers[1].answer(workers[1].received[1].id, 2);
    expect((await waiting).status).toBe('done');
  });

  it('copies the points, leaving the caller’s array usable', async () => {
    const { client } = await startClient();
    const mine = Float64Array.of(1, 2, 3, 4);
    void client.reconstruct(mine, options);
    expect(Array.from(mine)).toEqual([1, 2, 3, 4]);
  });

  it('sends the ground truth with the request and passes the score on after the result', async () => {
    const { client, workers } = await startClient();
    const w = workers[0];
    const pending = client.reconstruct(xy(3), options, { truth: Uint32Array.of(0, 1, 1, 2) });
    expect(Array.from(w.received[0].truth ?? [])).toEqual([0, 1, 1, 2]);
    const score = {
      exact: false,
      edges: 1,
      truthEdges: 2,
      matchedEdges: 1,
      precision: 1,
      recall: 0.5,
      f1: 2 / 3,
      hausdorff: 0.25,
      rms: 0.1,
      curves: 1,
      truthCurves: 1,
      openEnds: 2,
      truthOpenEnds: 2,
      manifold: true,
      components: 1,
      truthComponents: 1,
      cycles: 0,
      truthCycles: 0,
      topologyCorrect: true,
      truthOutliers: 0,
      outliersLeftOut: 0,
      outlierPrecision: 1,
    };
    w.answer(w.received[0].id, 3);
    // The result is there before its score: the curves need not wait for it.
    const outcome = await pending;
    if (outcome.status !== 'done') throw new Error('expected a result');
    let scored: unknown = 'pending';
    void outcome.score.then((s) => (scored = s));
    await Promise.resolve();
    expect(scored).toBe('pending');
    w.reply({ kind: 'score', id: w.received[0].id, score, message: null });
    expect(await outcome.score).toEqual(score);
    // Without truth the request says so, and the outcome's score is null.
    const plain = client.reconstruct(xy(3), options);
    expect(w.received[1].truth).toBeNull();
    w.answer(w.received[1].id, 3);
    const second = await plain;
    expect(second.status === 'done' && (await second.score)).toBeNull();
  });

  it('rejects a score the worker could not compute, and keeps the result', async () => {
    const { client, workers } = await startClient();
    const w = workers[0];
    const pending = client.reconstruct(xy(3), options, { truth: Uint32Array.of(0, 7) });
    w.answer(w.received[0].id, 3);
    const outcome = await pending;
    if (outcome.status !== 'done') throw new Error('expected a result');
    expect(outcome.result.stats.points).toBe(3);
    w.reply({ kind: 'score', id: w.received[0].id, score: null, message: 'truth index 7 >= 3' });
    await expect(outcome.score).rejects.toThrow(/truth index 7/);
  });

  it('answers a dataset call by id, beside a running reconstruction', async () => {
    const { client, workers } = await startClient();
    const w = workers[0];
    const running = client.reconstruct(xy(2), options);
    const cases = client.dataset(5);
    expect(w.calls).toEqual([expect.objectContaining({ kind: 'dataset', seed: 5 })]);
    const one = {
      name: 'smooth-circle-dense',
      featureClass: 'smooth',
      shape: 'circle',
      sampling: 'dense',
      noise: 0,
      xy: new Float64Array(4),
      truth: Uint32Array.of(0, 1),
      outliers: new Uint32Array(0),
    };
    w.reply({ kind: 'dataset', id: w.calls[0].id, cases: [one] });
    expect(await cases).toEqual([one]);
    w.answer(w.received[0].id, 2);
    expect((await running).status).toBe('done');
  });

  it('sends a dataset call again to a restarted worker, and rejects its error', async () => {
    let clock = 0;
    const { client, workers } = await startClient(() => clock);
    void client.reconstruct(xy(1_000), options);
    const cases = client.dataset(1);
    clock = 1_000;
    void client.reconstruct(xy(2), options);
    expect(workers).toHaveLength(2);
    expect(workers[1].calls).toHaveLength(0);
    workers[1].ready();
    expect(workers[1].calls.map((c) => c.seed)).toEqual([1]);
    workers[1].reply({
      kind: 'error',
      id: workers[1].calls[0].id,
      message: 'bad seed',
      index: null,
    });
    await expect(cases).rejects.toThrow('bad seed');
  });

  it('reports busy while work is outstanding', async () => {
    const { client, workers } = await startClient();
    const states: boolean[] = [];
    client.onBusyChange = (b) => states.push(b);
    const p = client.reconstruct(xy(1), options);
    workers[0].answer(workers[0].received[0].id, 1);
    await p;
    expect(states).toEqual([true, false]);
  });
});

describe('RecurveClient: ending, failing and what a request carries', () => {
  it('settles everything outstanding as superseded on dispose, and ends the worker', async () => {
    const { client, workers } = await startClient();
    const w = workers[0];
    const states: boolean[] = [];
    client.onBusyChange = (b) => states.push(b);
    const scored = client.reconstruct(xy(2), options, { truth: Uint32Array.of(0, 1) });
    w.answer(w.received[0].id, 2);
    const outcome = await scored;
    const running = client.reconstruct(xy(2), options);
    const waiting = client.reconstruct(xy(2), options, { channel: 'table' });
    client.dispose();
    expect(w.terminated).toBe(true);
    expect(await running).toEqual({ status: 'superseded' });
    expect(await waiting).toEqual({ status: 'superseded' });
    expect(outcome.status === 'done' && (await outcome.score)).toBeNull();
    expect(states.at(-1)).toBe(false);
  });

  it('fails everything outstanding and every later request when the worker crashes', async () => {
    const { client, workers } = await startClient();
    const w = workers[0];
    const scored = client.reconstruct(xy(2), options, { truth: Uint32Array.of(0, 1) });
    w.answer(w.received[0].id, 2);
    const outcome = await scored;
    const running = client.reconstruct(xy(2), options);
    const waiting = client.reconstruct(xy(2), options, { channel: 'table' });
    const cases = client.dataset(1);
    let prevented = false;
    w.onerror!({
      message: 'out of memory',
      preventDefault: () => void (prevented = true),
    } as ErrorEvent);
    expect(prevented).toBe(true);
    const message = 'the reconstruction worker failed: out of memory';
    await expect(running).rejects.toThrow(message);
    await expect(waiting).rejects.toThrow(message);
    await expect(cases).rejects.toThrow(message);
    if (outcome.status !== 'done') throw new Error('expected a result');
    await expect(outcome.score).rejects.toThrow(message);
    await expect(client.reconstruct(xy(2), options)).rejects.toThrow(message);
    await expect(client.dataset(1)).rejects.toThrow(message);

    const other = new FakeWorker();
    const silent = RecurveClient.open(fakeAlgorithms, () => other);
    other.onerror!({ message: '' } as ErrorEvent);
    await expect(silent.started).rejects.toThrow('the reconstruction worker failed: unknown error');
    await silent.booted;
  });

  it('is booted by the worker’s first message, before its core is ready', async () => {
    const w = new FakeWorker();
    const client = RecurveClient.open(fakeAlgorithms, () => w);
    let booted = false;
    void client.booted.then(() => (booted = true));
    await Promise.resolve();
    expect(booted).toBe(false);
    w.reply({ kind: 'booting' });
    await client.booted;
    let started = false;
    void client.started.then(() => (started = true));
    await Promise.resolve();
    expect(started).toBe(false);
  });

  it('copies the options it sends, and asks for stages only when wanted', async () => {
    const { client, workers } = await startClient();
    const w = workers[0];
    const params = { delta: 1.5 };
    void client.reconstruct(xy(2), { algorithm: 'cncur', params, stages: false });
    params.delta = 3;
    expect(w.received[0].options).toEqual({ algorithm: 'cncur', params: { delta: 1.5 } });
    expect(w.received[0].delaunay).toBe(false);
    w.answer(w.received[0].id, 2);
    void client.reconstruct(xy(2), { algorithm: 'cncur', stages: true }, { delaunay: true });
    expect(w.received[1].options).toEqual({ algorithm: 'cncur', params: {}, stages: true });
    expect(w.received[1].delaunay).toBe(true);
  });

  it('runs the main channel first when several wait', async () => {
    const { client, workers } = await startClient();
    const w = workers[0];
    const first = client.reconstruct(xy(1), options, { channel: 'table' });
    const table = client.reconstruct(xy(2), options, { channel: 'table' });
    const compare = client.reconstruct(xy(3), options, { channel: 'compare' });
    const main = client.reconstruct(xy(4), options);
    // The first is running (and now stale); the rest wait, main to go next.
    expect(w.received.map((r) => r.xy.length / 2)).toEqual([1]);
    w.answer(w.received[0].id, 1);
    expect(await first).toEqual({ status: 'superseded' });
    expect(w.received.map((r) => r.xy.length / 2)).toEqual([1, 4]);
    w.answer(w.received[1].id, 4);
    expect((await main).status).toBe('done');
    expect(w.received.map((r) => r.xy.length / 2)).toEqual([1, 4, 2]);
    w.answer(w.received[2].id, 2);
    w.answer(w.received[3].id, 3);
    expect((await table).status).toBe('done');
    expect((await compare).status).toBe('done');
  });

  it('times a run from when the worker can start it, and ignores replies it did not ask for', async () => {
    let now = 100;
    const w = new FakeWorker();
    const client = RecurveClient.open(fakeAlgorithms, () => w, { now: () => now });
    const pending = client.reconstruct(xy(2), options);
    now = 400;
    w.ready();
    await client.started;
    now = 450;
    w.answer(9999, 2);
    w.reply({ kind: 'score', id: 9999, score: null, message: null });
    w.answer(w.received[0].id, 2);
    const outcome = await pending;
    expect(outcome.status === 'done' && outcome.elapsedMs).toBe(50);
  });
});
