// The main run's scheduling on its own, with a fake host and a client whose requests wait
// to be answered by hand: one run per event, a stale answer never shown, a slow run asked
// about first (a "no" goes back to the last algorithm that completed), and cancel.
import { describe, expect, it } from 'vitest';
import type { Outcome, ReconstructionClient } from '../../../web/src/core/client';
import type {
  AlgorithmInfo,
  Reconstruction,
  ReconstructOptions,
} from '../../../web/src/core/types';
import { Runs, slowRunMs, type RunState, type RunsHost } from '../../../web/src/editor/runs';
import { flush } from '../helpers/editorFixture';
import { infoOf, madeUpAlgorithm } from '../helpers/registry';

// A near-linear algorithm and the registry's OTR, whose cost grows with the square.
const algorithms: AlgorithmInfo[] = [
  madeUpAlgorithm({ id: 'quick', name: 'Quick' }),
  infoOf('otr'),
];

interface SetUpOptions {
  ask?: boolean;
  answer?: boolean;
  /** Questions wait in `pending` until answered by hand. */
  holdAnswers?: boolean;
  /** The host has no run status to show. */
  noStatus?: boolean;
}

function setUp(options: SetUpOptions = {}) {
  const requests: { options: ReconstructOptions; answer(o: Outcome | Error): void }[] = [];
  const cancelled: (string | undefined)[] = [];
  const client: ReconstructionClient = {
    reconstruct: (_xy, opts) =>
      new Promise((resolve, reject) =>
        requests.push({
          options: opts,
          answer: (o) => (o instanceof Error ? reject(o) : resolve(o)),
        }),
      ),
    // The worker is not stopped: a cancelled run may still answer, late.
    cancel: (channel) => void cancelled.push(channel),
  };
  const state = { algorithm: 'quick', points: 10, version: 0, editing: false, live: false };
  const seen = {
    done: [] as number[],
    failed: [] as string[],
    runs: [] as RunState[],
    questions: [] as string[],
    messages: [] as string[],
    stats: '',
  };
  const pending: ((yes: boolean) => void)[] = [];
  let clock = 0;
  const host: RunsHost = {
    algorithms,
    algorithm: () => state.algorithm,
    points: () => state.points,
    stamp: () => `${state.version}/${state.algorithm}`,
    gesture: () => state.editing,
    waitsForGesture: () => state.editing && state.live,
    resultIsCurrent: () => false,
    job: () => ({
      xy: new Float64Array(2 * state.points),
      options: { algorithm: state.algorithm },
      request: {},
    }),
    done: (outcome) => seen.done.push(outcome.result.stats.points),
    failed: (message) => seen.failed.push(message),
    // As the editor's: a change of algorithm asks for a run.
    setAlgorithm: (id) => {
      state.algorithm = id;
      ++state.version;
      runs.request();
    },
    showRun: options.noStatus ? undefined : (run) => seen.runs.push(run),
    confirmSlowRun: options.ask
      ? (q) => {
          seen.questions.push(q.name);
          if (options.holdAnswers) return new Promise((resolve) => pending.push(resolve));
          return Promise.resolve(options.answer ?? true);
        }
      : undefined,
    showMessage: (text) => seen.messages.push(text),
    setStats: (text) => (seen.stats = text),
  };
  const runs = new Runs(client, host, () => clock);
  const advance = (ms: number) => (clock += ms);
  return { runs, requests, cancelled, state, seen, advance, pending };
}

const done = (points: number, ms = 1): Outcome => ({
  status: 'done',
  result: { stats: { points, milliseconds: ms } } as Reconstruction,
  delaunayEdges: null,
  score: Promise.resolve(null),
  elapsedMs: 0,
});

describe('Runs', () => {
  it('makes one run of the requests of one event', async () => {
    const { runs, requests } = setUp();
    runs.request();
    runs.request();
    await flush();
    expect(requests).toHaveLength(1);
  });

  it('never shows a stale answer over a newer one', async () => {
    const { runs, requests, state, seen } = setUp();
    runs.request();
    await flush();
    state.points = 11;
    ++state.version;
    runs.request();
    await flush();
    requests[1].answer(done(11));
    await flush();
    requests[0].answer(done(10));
    await flush();
    expect(seen.done).toEqual([11]);
    // A stale failure is not shown either.
    state.points = 12;
    ++state.version;
    runs.request();
    await flush();
    ++state.version;
    requests[2].answer(new Error('worker failed'));
    await flush();
    expect(seen.failed).toEqual([]);
  });

  it('holds a run back while a gesture goes on with the live session, until it ends', async () => {
    const { runs, requests, state } = setUp();
    state.editing = true;
    state.live = true;
    runs.request();
    await flush();
    expect(requests).toHaveLength(0);
    state.editing = false;
    runs.gestureEnded();
    await flush();
    expect(requests).toHaveLength(1);
    // Without a held-back run, the end of a gesture starts nothing.
    runs.gestureEnded();
    await flush();
    expect(requests).toHaveLength(1);
  });

  it('asks before a slow run, once, and runs on a yes', async () => {
    const { runs, requests, state, seen } = setUp({ ask: true, answer: true });
    state.algorithm = 'otr';
    state.points = 100_000;
    expect(runs.costs.estimate('otr', state.points)).toBeGreaterThanOrEqual(slowRunMs);
    expect(runs.approved('otr', state.points)).toBe(false);
    runs.request();
    await flush();
    expect(seen.questions).toEqual(['OTR']);
    expect(requests).toHaveLength(1);
    // Approved at this size: the next edit runs unasked.
    expect(runs.approved('otr', state.points + 1)).toBe(true);
    ++state.version;
    runs.request();
    await flush();
    expect(seen.questions).toHaveLength(1);
    expect(requests).toHaveLength(2);
  });

  it('on a "no" goes back to the last algorithm that completed, and runs it', async () => {
    const { runs, requests, state, seen } = setUp({ ask: true, answer: false });
    state.points = 100_000;
    runs.request();
    await flush();
    requests[0].answer(done(100_000));
    await flush();
    state.algorithm = 'otr';
    ++state.version;
    runs.request();
    await flush();
    expect(seen.questions).toEqual(['OTR']);
    expect(state.algorithm).toBe('quick');
    expect(seen.runs).toContainEqual(
      expect.objectContaining({ phase: 'declined', algorithm: 'otr', revertedTo: 'Quick' }),
    );
    expect(seen.messages.at(-1)).toMatch(/^OTR was not run: .*; back to Quick\.$/);
    expect(requests.map((r) => r.options.algorithm)).toEqual(['quick', 'quick']);
    // "Run anyway" approves it at this size.
    state.algorithm = 'otr';
    ++state.version;
    runs.runAnyway();
    await flush();
    expect(requests.at(-1)?.options.algorithm).toBe('otr');
    expect(seen.questions).toHaveLength(1);
  });

  it('cancels the running run: its answer is dropped, the last completed algorithm comes back, and the next run asks', async () => {
    const { runs, requests, cancelled, state, seen, advance } = setUp({ ask: true });
    runs.request();
    await flush();
    requests[0].answer(done(10));
    await flush();
    state.algorithm = 'otr';
    ++state.version;
    runs.request();
    await flush();
    expect(seen.runs.at(-1)).toMatchObject({ phase: 'running', algorithm: 'otr' });
    advance(6_000);
    runs.cancel();
    expect(cancelled).toEqual(['main']);
    expect(seen.runs.at(-1)).toMatchObject({
      phase: 'cancelled',
      ranMs: 6_000,
      revertedTo: 'Quick',
    });
    expect(state.algorithm).toBe('quick');
    await flush();
    requests[1].answer(done(99));
    expect(requests.at(-1)?.options.algorithm).toBe('quick');
    requests.at(-1)!.answer(done(10));
    await flush();
    // The cancelled run's answer never arrives as a result; the reverted one's does.
    expect(seen.done).toEqual([10, 10]);
    expect(runs.costs.estimate('otr', 10)).toBeGreaterThanOrEqual(6_000);
    expect(runs.approved('otr', 10)).toBe(false);
    // Nothing runs: a second cancel does nothing.
    runs.cancel();
    expect(cancelled).toHaveLength(1);
  });

  it('says in the counts that nothing runs after a cancel with nothing to go back to', async () => {
    const { runs, requests, state, seen, advance } = setUp();
    state.points = 1_000_000;
    seen.stats = 'Reconstructing 1,000,000 points…';
    runs.request();
    await flush();
    expect(requests).toHaveLength(1);
    advance(3_000);
    runs.cancel();
    expect(seen.runs.at(-1)).toMatchObject({ phase: 'cancelled', revertedTo: null });
    expect(seen.stats).toBe('1,000,000 points · Quick cancelled');
    // A late answer of the cancelled run changes nothing.
    requests[0].answer(done(1_000_000));
    await flush();
    expect(seen.done).toEqual([]);
    expect(seen.stats).toBe('1,000,000 points · Quick cancelled');
  });

  it('starts nothing at the end of a gesture that held no run back', async () => {
    const { runs, requests } = setUp();
    runs.gestureEnded();
    await flush();
    expect(requests).toHaveLength(0);
  });

  it('times a cancelled run from its start, and says so when nothing came before it', async () => {
    const { runs, state, seen, advance } = setUp();
    advance(500);
    runs.request();
    await flush();
    advance(3_000);
    runs.cancel();
    expect(seen.runs.at(-1)).toMatchObject({ phase: 'cancelled', startedAt: 500, ranMs: 3_000 });
    expect(seen.messages).toEqual(['Cancelled Quick after 3 s.']);
    expect(state.algorithm).toBe('quick');
  });

  it('keeps the algorithm on a cancel when it is the one that last completed', async () => {
    const { runs, requests, state, seen, advance } = setUp();
    runs.request();
    await flush();
    requests[0].answer(done(10));
    await flush();
    ++state.version;
    runs.request();
    await flush();
    advance(2_000);
    runs.cancel();
    expect(seen.runs.at(-1)).toMatchObject({ phase: 'cancelled', revertedTo: null });
    expect(seen.messages).toEqual(['Cancelled Quick after 2 s.']);
    expect(seen.stats).toBe('10 points · Quick cancelled');
    expect(requests).toHaveLength(2);
  });

  it('goes back to the algorithm that last completed, wherever it is in the list', async () => {
    const { runs, requests, state, seen } = setUp();
    state.algorithm = 'otr';
    runs.request();
    await flush();
    requests[0].answer(done(10));
    await flush();
    state.algorithm = 'quick';
    ++state.version;
    runs.request();
    await flush();
    runs.cancel();
    expect(seen.runs.at(-1)).toMatchObject({ phase: 'cancelled', revertedTo: 'OTR' });
    expect(seen.messages.at(-1)).toMatch(/^Cancelled Quick after .*; back to OTR\.$/);
    expect(state.algorithm).toBe('otr');
  });

  it('runs a slow run unasked when the host has no way to ask', async () => {
    const { runs, requests, state } = setUp();
    state.algorithm = 'otr';
    state.points = 100_000;
    expect(runs.costs.estimate('otr', state.points)).toBeGreaterThanOrEqual(slowRunMs);
    expect(runs.approved('otr', state.points)).toBe(true);
    runs.request();
    await flush();
    expect(requests).toHaveLength(1);
  });

  it('asks about a run expected to take exactly the slow-run threshold', () => {
    const { runs } = setUp({ ask: true });
    // A measurement at this very size is the estimate as it stands.
    runs.costs.record('quick', 1_000, slowRunMs);
    expect(runs.costs.estimate('quick', 1_000)).toBe(slowRunMs);
    expect(runs.approved('quick', 1_000)).toBe(false);
  });

  it('takes a yes as approval for up to a quarter more points, not beyond', async () => {
    const { runs } = setUp({ ask: true, answer: true });
    expect(await runs.ask('otr', 100_000)).toBe(true);
    expect(runs.approved('otr', 125_000)).toBe(true);
    expect(runs.approved('otr', 125_001)).toBe(false);
  });

  it('shows one question for asks about the same algorithm while it is open', async () => {
    const { runs, seen, pending } = setUp({ ask: true, holdAnswers: true });
    const first = runs.ask('otr', 100_000);
    const second = runs.ask('otr', 100_000);
    await flush();
    expect(seen.questions).toEqual(['OTR']);
    pending[0](false);
    expect(await first).toBe(false);
    await flush();
    expect(seen.questions).toEqual(['OTR']);
    // Let a second dialog, were there one, end the test instead of hanging it.
    for (const answer of pending.slice(1)) answer(false);
    expect(await second).toBe(false);
  });

  it('does not ask again about a size already approved', async () => {
    const { runs, seen } = setUp({ ask: true, answer: true });
    expect(await runs.ask('otr', 100_000)).toBe(true);
    expect(await runs.ask('otr', 100_000)).toBe(true);
    expect(seen.questions).toEqual(['OTR']);
  });

  it('runs unasked at a size where a completed run took seconds', async () => {
    const { runs, requests, state, seen } = setUp({ ask: true, answer: false });
    state.algorithm = 'otr';
    state.points = 500;
    expect(runs.approved('otr', 500)).toBe(true);
    runs.request();
    await flush();
    requests[0].answer(done(500, 6_000));
    await flush();
    expect(runs.costs.estimate('otr', 500)).toBeGreaterThanOrEqual(slowRunMs);
    expect(runs.approved('otr', 500)).toBe(true);
    ++state.version;
    runs.request();
    await flush();
    expect(seen.questions).toEqual([]);
    expect(requests).toHaveLength(2);
  });

  it('on a "no" with nothing to go back to runs nothing and says so in the counts', async () => {
    const { runs, requests, state, seen } = setUp({ ask: true, answer: false });
    state.algorithm = 'otr';
    state.points = 100_000;
    runs.request();
    await flush();
    expect(seen.questions).toEqual(['OTR']);
    expect(requests).toHaveLength(0);
    expect(state.algorithm).toBe('otr');
    expect(seen.runs.at(-1)).toMatchObject({
      phase: 'declined',
      stale: true,
      algorithm: 'otr',
      points: 100_000,
      revertedTo: null,
    });
    expect(seen.messages).toHaveLength(1);
    expect(seen.messages[0]).toMatch(/^OTR was not run: about \d+ (s|min|h) on 100,000 points\.$/);
    expect(seen.stats).toBe('100,000 points · not run');
  });

  it('shows a failed run as idle and current, with nothing left to cancel', async () => {
    const { runs, requests, cancelled, seen } = setUp();
    runs.request();
    await flush();
    expect(seen.runs.at(-1)).toMatchObject({ phase: 'running', stale: true });
    requests[0].answer(new Error('worker failed'));
    await flush();
    expect(seen.failed).toEqual(['worker failed']);
    expect(seen.runs.at(-1)).toMatchObject({
      phase: 'idle',
      stale: false,
      algorithm: 'quick',
      points: 10,
    });
    runs.cancel();
    expect(cancelled).toEqual([]);
    expect(seen.messages).toEqual([]);
  });

  for (const end of ['completes', 'fails'] as const) {
    it(`keeps a later run cancellable when an earlier run of the same drawing ${end}`, async () => {
      const { runs, requests, cancelled } = setUp();
      runs.request();
      await flush();
      // A second event asks again with nothing changed: both runs are current.
      runs.request();
      await flush();
      expect(requests).toHaveLength(2);
      requests[0].answer(end === 'completes' ? done(10) : new Error('worker failed'));
      await flush();
      runs.cancel();
      expect(cancelled).toEqual(['main']);
    });
  }

  it('runs, fails, asks, declines and cancels for a host with no run status', async () => {
    const { runs, requests, state, seen } = setUp({ ask: true, answer: false, noStatus: true });
    runs.request();
    await flush();
    requests[0].answer(done(10));
    await flush();
    ++state.version;
    runs.request();
    await flush();
    requests[1].answer(new Error('worker failed'));
    await flush();
    state.algorithm = 'otr';
    state.points = 100_000;
    ++state.version;
    runs.request();
    await flush();
    expect(state.algorithm).toBe('quick');
    runs.cancel();
    expect(seen.done).toEqual([10]);
    expect(seen.failed).toEqual(['worker failed']);
    expect(seen.messages[0]).toMatch(/^OTR was not run: .*; back to Quick\.$/);
    expect(seen.messages[1]).toMatch(/^Cancelled Quick after /);
  });

  it('names an algorithm the list does not have by its id', async () => {
    const { runs, state, seen } = setUp();
    state.algorithm = 'mystery';
    runs.request();
    await flush();
    expect(seen.runs.at(-1)).toMatchObject({ phase: 'running', name: 'mystery' });
  });
});
