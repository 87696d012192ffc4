// The results table's model on its own (compare.test.ts drives it through the editor):
// a client answered by hand and a cost model the test sets, so each row's way to done,
// skipped or failed, the stale marks and the debounced passes show one at a time.
import { describe, expect, it } from 'vitest';
import type { Outcome } from '../../../web/src/core/client';
import type { AlgorithmInfo, Reconstruction } from '../../../web/src/core/types';
import type { CostModel } from '../../../web/src/editor/costModel';
import {
  ResultsTableModel,
  tableChannel,
  type TableSource,
} from '../../../web/src/editor/resultsTable';
import { flush, ManualTimers } from '../helpers/editorFixture';
import { madeUpAlgorithm } from '../helpers/registry';

const info = (id: string): AlgorithmInfo => madeUpAlgorithm({ id, name: id.toUpperCase() });

/** A result of one closed and two open curves: three pieces, one loop. */
const result = (ms: number): Reconstruction => ({
  edges: Uint32Array.of(0, 1, 0, 2, 1, 2, 3, 4, 5, 6),
  polylines: [
    { indices: Uint32Array.of(0, 1, 2), closed: true },
    { indices: Uint32Array.of(3, 4), closed: false },
    { indices: Uint32Array.of(5, 6), closed: false },
  ],
  stats: { points: 7, duplicatesMerged: 0, edges: 5, curves: 3, milliseconds: ms },
  warnings: ['one', 'two'],
});

function setUp(estimates: Record<string, number> = {}) {
  const requests: {
    algorithm: string;
    channel?: string;
    truth: Uint32Array | null | undefined;
    params: unknown;
    resolve(o: Outcome): void;
    reject(e: unknown): void;
  }[] = [];
  const recorded: [string, number, number][] = [];
  const costs = {
    estimate: (id: string) => estimates[id] ?? 10,
    record: (id: string, n: number, ms: number) => void recorded.push([id, n, ms]),
  } as unknown as CostModel;
  let xy = new Float64Array(14);
  const truth = Uint32Array.of(0, 1);
  const source: TableSource = {
    algorithms: [info('a'), info('b'), info('c')],
    costs,
    points: () => xy,
    truth: () => truth,
    params: (id) => ({ [`${id}-param`]: 1 }),
    drawingVersion: () => 0,
  };
  const client = {
    reconstruct: (
      _xy: Float64Array,
      options: { algorithm: string; params?: unknown },
      request?: { channel?: string; truth?: Uint32Array | null },
    ) =>
      new Promise<Outcome>((resolve, reject) =>
        requests.push({
          algorithm: options.algorithm,
          params: options.params,
          channel: request?.channel,
          truth: request?.truth,
          resolve,
          reject,
        }),
      ),
  };
  const timers = new ManualTimers();
  const model = new ResultsTableModel(client, source, timers, {
    debounceMs: 250,
    skipAboveMs: 1000,
  });
  let changes = 0;
  model.onChange = () => ++changes;
  const done = (k: number, ms = 3, score: Promise<null> = Promise.resolve(null)) =>
    requests[k].resolve({
      status: 'done',
      result: result(ms),
      delaunayEdges: null,
      score,
      elapsedMs: 0,
    });
  return {
    model,
    requests,
    recorded,
    timers,
    done,
    truth,
    changes: () => changes,
    setPoints: (n: number) => (xy = new Float64Array(2 * n)),
  };
}

describe('ResultsTableModel', () => {
  it('runs every algorithm in turn on the table channel, and fills in its row', async () => {
    const t = setUp();
    expect(t.model.isOpen).toBe(false);
    expect(t.model.rows.map((r) => [r.id, r.name, r.state])).toEqual([
      ['a', 'A', 'waiting'],
      ['b', 'B', 'waiting'],
      ['c', 'C', 'waiting'],
    ]);
    t.model.open();
    expect(t.model.isOpen).toBe(true);
    expect(t.requests).toHaveLength(1);
    expect(t.requests[0]).toMatchObject({
      algorithm: 'a',
      channel: tableChannel,
      truth: t.truth,
      params: { 'a-param': 1 },
    });
    expect(t.model.rows[0].state).toBe('running');
    t.done(0, 4);
    await flush();
    expect(t.model.rows[0]).toMatchObject({
      state: 'done',
      stale: false,
      edges: 5,
      shape: {
        curves: 3,
        closed: 1,
        open: 2,
        pieces: 3,
        loops: 1,
        paths: 2,
        cycles: 1,
        branching: 0,
        lonePoints: 0,
      },
      ms: 4,
      score: null,
      note: 'one · two',
    });
    expect(t.recorded).toEqual([['a', 7, 4]]);
    expect(t.requests.map((r) => r.algorithm)).toEqual(['a', 'b']);
    t.done(1);
    await flush();
    t.done(2);
    await flush();
    expect(t.model.rows.map((r) => r.state)).toEqual(['done', 'done', 'done']);
    expect(t.changes()).toBeGreaterThan(0);
  });

  it('shows a row as failed with the message, and goes on to the next', async () => {
    const t = setUp();
    t.model.open();
    t.requests[0].reject(new Error('the core refused'));
    await flush();
    expect(t.model.rows[0]).toMatchObject({ state: 'failed', note: 'the core refused' });
    t.requests[1].reject('not an Error');
    await flush();
    expect(t.model.rows[1]).toMatchObject({ state: 'failed', note: 'not an Error' });
    expect(t.requests.map((r) => r.algorithm)).toEqual(['a', 'b', 'c']);
  });

  it('keeps a result whose score could not be computed, without a score', async () => {
    const t = setUp();
    t.model.open();
    t.done(0, 3, Promise.reject(new Error('truth does not fit')));
    await flush();
    expect(t.model.rows[0]).toMatchObject({ state: 'done', score: null, edges: 5 });
  });

  it('skips an algorithm expected to be slow, with a note, until run anyway', async () => {
    const t = setUp({ b: 5000 });
    t.setPoints(2000);
    t.model.open();
    t.done(0);
    await flush();
    expect(t.model.rows[1]).toMatchObject({
      state: 'skipped',
      note: 'skipped: about 5 s on 2,000 points',
      edges: null,
    });
    expect(t.requests.map((r) => r.algorithm)).toEqual(['a', 'c']);
    t.model.runAnyway('b');
    await flush();
    expect(t.requests.map((r) => r.algorithm)).toEqual(['a', 'c', 'a']);
    // The new pass runs it when it gets there.
    t.done(2);
    await flush();
    expect(t.requests.map((r) => r.algorithm)).toEqual(['a', 'c', 'a', 'b']);
    expect(t.model.rows[1].state).toBe('running');
  });

  it('marks finished rows stale on a change and runs a new pass after the pause', async () => {
    const t = setUp();
    t.model.open();
    t.done(0);
    await flush();
    t.model.changed();
    expect(t.model.rows.map((r) => r.stale)).toEqual([true, false, false]);
    expect(t.timers.delays.at(-1)).toBe(250);
    // A second change within the pause starts the wait again: one pass follows.
    t.model.changed();
    expect(t.timers.pending).toBe(1);
    // The old pass stops: its next answer is not shown.
    t.done(1);
    await flush();
    expect(t.model.rows[1].state).toBe('running');
    t.timers.runAll();
    expect(t.requests.map((r) => r.algorithm)).toEqual(['a', 'b', 'a']);
    t.done(2, 9);
    await flush();
    expect(t.model.rows[0]).toMatchObject({ stale: false, ms: 9 });
  });

  it('follows nothing once closed', async () => {
    const t = setUp();
    t.model.changed();
    expect(t.timers.pending).toBe(0);
    t.model.open();
    t.model.changed();
    t.model.close();
    expect(t.model.isOpen).toBe(false);
    expect(t.timers.pending).toBe(0);
    t.done(0);
    await flush();
    expect(t.requests).toHaveLength(1);
    t.model.runAnyway('c');
    expect(t.requests).toHaveLength(1);
  });

  it('stops at a superseded request', async () => {
    const t = setUp();
    t.model.open();
    t.requests[0].resolve({ status: 'superseded' });
    await flush();
    expect(t.requests).toHaveLength(1);
    expect(t.model.rows[0].state).toBe('running');
  });
});
