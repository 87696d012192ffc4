// The incremental session through the real wasm module and its TS wrapper: after every
// random edit the result equals a fresh reconstruct() of the live points in id order, and
// changes() is the exact difference between two calls.
import { describe, expect, it } from 'vitest';
import { RecurveError } from '../../../web/src/core/errors';
import type { EdgeChanges, Session } from '../../../web/src/core/session';
import { SessionClient } from '../../../web/src/core/sessionClient';
import { coalesceEdits } from '../../../web/src/core/protocol';
import { diffSortedPairs, SessionHost } from '../../../web/src/core/sessionHost';
import type { ReconstructOptions } from '../../../web/src/core/types';
import { InProcessWorker } from '../helpers/inProcessWorker';
import { random } from '../helpers/shapes';
import { useEngineSessions } from '../helpers/engineSessions';
import { loadNodeModule } from '../helpers/wasmModule';

const { engine, createSession } = useEngineSessions();

function pairs(flat: Uint32Array): string[] {
  const out: string[] = [];
  for (let k = 0; k < flat.length; k += 2) out.push(`${flat[k]}-${flat[k + 1]}`);
  return out;
}

/** The session's own record of its points, kept by the test: id -> [x, y]. */
type Points = Map<number, [number, number]>;

function expectMatchesFromScratch(session: Session, points: Points, context: string): void {
  const ids = [...points.keys()].sort((a, b) => a - b);
  const xy = new Float64Array(ids.flatMap((id) => points.get(id)!));
  const expected = engine().reconstruct(xy, session.options);
  const got = session.result();
  const mapped = Uint32Array.from(expected.edges, (i) => ids[i]);
  expect(pairs(got.edges), context).toEqual(pairs(mapped));
  expect(
    got.polylines.map((p) => [p.closed, [...p.indices]]),
    context,
  ).toEqual(expected.polylines.map((p) => [p.closed, Array.from(p.indices, (i) => ids[i])]));
  expect(got.stats.points, context).toBe(expected.stats.points);
  expect(got.stats.duplicatesMerged, context).toBe(expected.stats.duplicatesMerged);
  const delaunay = Uint32Array.from(engine().delaunayEdges(xy), (i) => ids[i]);
  expect(new Set(pairs(session.delaunayEdges())), context).toEqual(new Set(pairs(delaunay)));
}

function applyChanges(changes: EdgeChanges, known: Set<string>): void {
  for (const e of pairs(changes.removed))
    expect(known.delete(e), `removed unknown ${e}`).toBe(true);
  for (const e of pairs(changes.added)) {
    expect(known.has(e), `added known ${e}`).toBe(false);
    known.add(e);
  }
}

/** Integer-grid points (duplicates, collinear runs and co-circular quadruples galore). */
function runRandomEdits(session: Session, seed: number, steps: number): void {
  const rand = random(seed);
  const int = (n: number) => Math.floor(rand() * n);
  const gridPoint = (): [number, number] => [int(7), int(7)];
  const points: Points = new Map();
  const known = new Set<string>();
  for (let step = 0; step < steps; ++step) {
    const live = [...points.keys()];
    const anyLive = () => live[int(live.length)];
    const roll = int(100);
    let what: string;
    if (live.length === 0 || roll < 35) {
      const count = int(20) === 0 ? 70 : 1 + int(4);
      const batch: [number, number][] = [];
      for (let k = 0; k < count; ++k) {
        batch.push(live.length > 0 && int(5) === 0 ? [...points.get(anyLive())!] : gridPoint());
      }
      const ids = session.insert(new Float64Array(batch.flat()));
      expect(ids.length).toBe(count);
      ids.forEach((id, k) => points.set(id, batch[k]));
      what = `insert ${count}`;
    } else if (roll < 70) {
      const id = anyLive();
      const to = int(3) === 0 ? [...points.get(anyLive())!] : gridPoint();
      session.move(id, to[0], to[1]);
      points.set(id, [to[0], to[1]]);
      what = `move ${id}`;
    } else if (roll < 98) {
      const gone = new Set<number>();
      for (let k = 0; k < (live.length > 60 ? 20 : 1 + int(3)); ++k) gone.add(anyLive());
      session.remove([...gone]);
      for (const id of gone) points.delete(id);
      what = `remove ${gone.size}`;
    } else {
      session.remove(live);
      points.clear();
      what = 'remove all';
    }
    const context = `step ${step} (${what}), ${points.size} points`;
    expectMatchesFromScratch(session, points, context);
    if (int(3) === 0) {
      applyChanges(session.changes(), known);
      expect([...known].sort(), context).toEqual(pairs(session.result().edges).sort());
    }
  }
}

describe('session over the wasm module', () => {
  it('has sessions', async () => {
    const module = await loadNodeModule();
    for (const name of ['sessionCreate', 'sessionInsert', 'sessionChanges', 'sessionDelete'])
      expect(typeof module[name as keyof typeof module], name).toBe('function');
  });

  const local: ReconstructOptions[] = [
    { algorithm: 'cncur' },
    { algorithm: 'cncur', params: { delta: 1.8 } },
    { algorithm: 'nn-crust' },
    { algorithm: 'auto' },
  ];
  for (const options of local) {
    it(`matches reconstruct() after every random edit: ${JSON.stringify(options)}`, () => {
      const session = createSession(options);
      expect(session.incremental).toBe(true);
      runRandomEdits(session, 11, 400);
    });
  }

  it('updates auto a window at a time on a curve, matching reconstruct() after every edit', () => {
    // Five lobes of 1,500 samples: drags of a fifth of a spacing, points put between two
    // joined ones, removals. Each edit is checked against a fresh run, and most are windows.
    const n = 1500;
    const points: Points = new Map();
    const xy: number[] = [];
    for (let i = 0; i < n; ++i) {
      const t = (2 * Math.PI * i) / n;
      const r = 1 + 0.25 * Math.sin(5 * t);
      xy.push(r * Math.cos(t), r * Math.sin(t));
    }
    const session = createSession({ algorithm: 'auto' });
    session.insert(new Float64Array(xy)).forEach((id, k) => {
      points.set(id, [xy[2 * k], xy[2 * k + 1]]);
    });
    const rand = random(3);
    const spacing = 8.3 / n;
    let windows = 0;
    const steps = 60;
    for (let step = 0; step < steps; ++step) {
      const live = [...points.keys()];
      const id = live[Math.floor(rand() * live.length)];
      const [x, y] = points.get(id)!;
      const kind = step % 3;
      if (kind === 0) {
        const a = 2 * Math.PI * rand();
        const to: [number, number] = [
          x + 0.2 * spacing * Math.cos(a),
          y + 0.2 * spacing * Math.sin(a),
        ];
        session.move(id, to[0], to[1]);
        points.set(id, to);
      } else if (kind === 1) {
        const edges = session.result().edges;
        const e = 2 * Math.floor((rand() * edges.length) / 2);
        const [p, q] = [points.get(edges[e])!, points.get(edges[e + 1])!];
        const mid: [number, number] = [(p[0] + q[0]) / 2, (p[1] + q[1]) / 2];
        points.set(session.insert(new Float64Array(mid))[0], mid);
      } else {
        session.remove([id]);
        points.delete(id);
      }
      const { incremental, recomputedVertices } = session.info().lastEdit;
      if (incremental && recomputedVertices < points.size / 4) ++windows;
      expectMatchesFromScratch(session, points, `step ${step}`);
    }
    expect(windows).toBeGreaterThanOrEqual((steps * 3) / 4);
  });

  it('falls back to a full recompute for a global algorithm, and says so', () => {
    const session = createSession({ algorithm: 'sigdt' });
    expect(session.incremental).toBe(false);
    runRandomEdits(session, 5, 80);
    expect(session.info().lastEdit).toMatchObject({ incremental: false, recomputedVertices: 0 });
  });

  it('reports exact changes on a collinear run with a duplicate', () => {
    const session = createSession({ algorithm: 'cncur' });
    expect([...session.insert(new Float64Array([0, 0, 1, 0, 3, 0]))]).toEqual([0, 1, 2]);
    let c = session.changes();
    expect(pairs(c.added)).toEqual(['0-1', '1-2']);
    expect(pairs(c.removed)).toEqual([]);

    session.insert(new Float64Array([4, 0]));
    c = session.changes();
    expect(pairs(c.added)).toEqual(['2-3']);
    expect(pairs(c.removed)).toEqual([]);

    // Onto point 1: one location named by its smallest id.
    session.move(2, 1, 0);
    c = session.changes();
    expect(pairs(c.added)).toEqual(['1-3']);
    expect(pairs(c.removed)).toEqual(['1-2', '2-3']);

    // Removing 1 hands the location's edges to 2.
    session.remove([1]);
    c = session.changes();
    expect(pairs(c.added)).toEqual(['0-2', '2-3']);
    expect(pairs(c.removed)).toEqual(['0-1', '1-3']);

    // There and back between two calls: nothing to report.
    session.move(3, 10, 0);
    session.move(3, 4, 0);
    c = session.changes();
    expect(c.added.length + c.removed.length).toBe(0);

    // Many moves in one call.
    session.moveMany(Uint32Array.of(0, 3), new Float64Array([-1, 0, 1, 0]));
    c = session.changes();
    expect(pairs(c.added)).toEqual([]);
    expect(pairs(c.removed)).toEqual(['2-3']);
    expect(pairs(session.result().edges)).toEqual(['0-2']);
    expect(session.info().points).toBe(3);
  });

  it('reports bad edits as RecurveErrors and changes nothing', () => {
    const session = createSession({ algorithm: 'cncur' });
    session.insert(new Float64Array([0, 0, 1, 0, 0, 1]));
    session.changes();
    expect(() => session.insert(new Float64Array([2, 2, NaN, 0]))).toThrow(
      expect.objectContaining({ name: 'RecurveError', index: 1 }),
    );
    expect(() => session.move(7, 0, 0)).toThrow(RecurveError);
    expect(() => session.move(1.5, 0, 0)).toThrow(RecurveError);
    expect(() => session.move(0, Infinity, 0)).toThrow(RecurveError);
    expect(() => session.remove([1, 1])).toThrow(/listed twice/);
    expect(() => session.setOptions({ algorithm: 'nope' })).toThrow(RecurveError);
    expect(() => engine().createSession({ algorithm: 'cncur', params: { delta: 0.1 } })).toThrow(
      RecurveError,
    );
    expect(session.options.algorithm).toBe('cncur');
    const c = session.changes();
    expect(c.added.length + c.removed.length).toBe(0);
    expect(session.info().points).toBe(3);
  });

  it('switches algorithms and reports only the difference', () => {
    const session = createSession({ algorithm: 'cncur' });
    const rand = random(3);
    const n = 60;
    const xy = new Float64Array(2 * n);
    for (let i = 0; i < n; ++i) {
      const t = 2 * Math.PI * rand();
      xy[2 * i] = (1 + 0.3 * Math.sin(3 * t)) * Math.cos(t);
      xy[2 * i + 1] = (1 + 0.3 * Math.sin(3 * t)) * Math.sin(t);
    }
    session.insert(xy);
    const known = new Set<string>();
    applyChanges(session.changes(), known);
    const steps: ReconstructOptions[] = [
      { algorithm: 'nn-crust' },
      { algorithm: 'sigdt' },
      { algorithm: 'cncur', params: { delta: 1.5 } },
      { algorithm: 'crust' },
      { algorithm: 'cncur' },
    ];
    for (const options of steps) {
      const before = pairs(session.result().edges);
      session.setOptions(options);
      expect(session.incremental).toBe(
        options.algorithm.startsWith('cncur') || options.algorithm === 'nn-crust',
      );
      const after = pairs(session.result().edges);
      const c = session.changes();
      expect(pairs(c.added).sort()).toEqual(after.filter((e) => !before.includes(e)).sort());
      expect(pairs(c.removed).sort()).toEqual(before.filter((e) => !after.includes(e)).sort());
      applyChanges(c, known);
      expect([...known].sort()).toEqual([...after].sort());
    }
  });

  it('frees the core session on dispose, and refuses calls afterwards', () => {
    const first = engine().createSession({ algorithm: 'cncur' });
    first.insert(new Float64Array(20000).map(() => Math.random()));
    first.dispose();
    const heap = engine().heapBytes();
    for (let k = 0; k < 30; ++k) {
      const session = engine().createSession({ algorithm: 'cncur' });
      session.insert(new Float64Array(20000).map(() => Math.random()));
      session.dispose();
    }
    // 30 sessions of 10,000 points would need tens of megabytes if none were freed.
    expect(engine().heapBytes()).toBe(heap);
    first.dispose();
    expect(first.disposed).toBe(true);
    expect(() => first.insert(new Float64Array([0, 0]))).toThrow(/disposed/);
    expect(() => first.changes()).toThrow(RecurveError);
  });
});

describe('sessions in a worker (protocol, host and client)', () => {
  it('merges queued moves, keeping each point last position and the order of other edits', () => {
    const merged = coalesceEdits([
      { op: 'move', ids: Uint32Array.of(1), xy: Float64Array.of(1, 1) },
      { op: 'move', ids: Uint32Array.of(2, 1), xy: Float64Array.of(2, 2, 3, 3) },
      { op: 'remove', ids: Uint32Array.of(5) },
      { op: 'move', ids: Uint32Array.of(1), xy: Float64Array.of(4, 4) },
    ]);
    expect(merged.map((e) => e.op)).toEqual(['move', 'remove', 'move']);
    const first = merged[0] as { ids: Uint32Array; xy: Float64Array };
    expect([...first.ids]).toEqual([2, 1]);
    expect([...first.xy]).toEqual([2, 2, 3, 3]);
  });

  it('reports a failing edit with its index after applying the ones before it', () => {
    const host = new SessionHost(engine());
    const { reply } = host.handle({
      kind: 'session',
      id: 1,
      session: 4,
      create: { algorithm: 'cncur' },
      edits: [
        { op: 'insert', xy: new Float64Array([0, 0, 1, 0, 3, 0]) },
        { op: 'remove', ids: Uint32Array.of(9) },
        { op: 'insert', xy: new Float64Array([5, 0]) },
      ],
    });
    expect([...reply.inserted]).toEqual([0, 1, 2]);
    expect(pairs(reply.added)).toEqual(['0-1', '1-2']);
    expect(reply.error).toMatchObject({ edit: 1, message: 'no point with id 9' });
    expect(reply).toMatchObject({ incremental: true, points: 3, result: null });
    expect(() => host.handle({ kind: 'session', id: 2, session: 5, edits: [] })).toThrow(
      /no session 5/,
    );
    host.closeAll();
    expect(host.openSessions).toBe(0);
  });

  it('drives a session through the client: ids at once, coalesced drags, changes that add up', async () => {
    let worker: InProcessWorker | null = null;
    const client = await SessionClient.start(() => (worker = new InProcessWorker(engine())));
    const remote = client.open({ algorithm: 'cncur' });
    const known = new Set<string>();
    let replies = 0;
    let full: Uint32Array | null = null;
    remote.onReply = (reply) => {
      ++replies;
      expect(reply.error).toBeNull();
      applyChanges(reply, known);
      if (reply.result) full = reply.result.edges;
    };
    const points: Points = new Map();
    const rand = random(21);
    const xy = new Float64Array(400).map(() => Math.floor(rand() * 12));
    const ids = remote.insert(xy);
    expect([...ids]).toEqual(Array.from({ length: 200 }, (_, i) => i));
    ids.forEach((id, k) => points.set(id, [xy[2 * k], xy[2 * k + 1]]));
    // A drag: 300 moves of one point, queued faster than the worker answers.
    for (let step = 0; step < 300; ++step) {
      const to: [number, number] = [6 + 4 * Math.cos(step / 20), 6 + 4 * Math.sin(step / 20)];
      remote.move(17, to[0], to[1]);
      points.set(17, to);
    }
    remote.remove([3, 4]);
    points.delete(3);
    points.delete(4);
    expect([...remote.insert(new Float64Array([0.5, 0.5]))]).toEqual([200]);
    points.set(200, [0.5, 0.5]);
    expect(() => remote.insert(new Float64Array([NaN, 0]))).toThrow(RecurveError);
    await remote.settled();
    expect(replies).toBeLessThan(10);
    expect(worker!.requests).toBe(replies);

    remote.requestFull();
    await remote.settled();
    expect([...known].sort()).toEqual(pairs(full!).sort());
    // The same as reconstructing the page's final points from scratch.
    const order = [...points.keys()].sort((a, b) => a - b);
    const fresh = engine().reconstruct(new Float64Array(order.flatMap((id) => points.get(id)!)), {
      algorithm: 'cncur',
    });
    expect(pairs(full!)).toEqual(pairs(Uint32Array.from(fresh.edges, (i) => order[i])));

    remote.close();
    await remote.settled();
    expect(() => remote.move(1, 0, 0)).toThrow(/closed/);
    client.dispose();
  });
});

describe('diffSortedPairs', () => {
  it('gives the pairs added and removed between two sorted lists', () => {
    const before = Uint32Array.of(0, 1, 0, 2, 1, 2, 3, 4);
    const after = Uint32Array.of(0, 2, 1, 3, 3, 4, 5, 6);
    const { added, removed } = diffSortedPairs(before, after);
    expect([...added]).toEqual([1, 3, 5, 6]);
    expect([...removed]).toEqual([0, 1, 1, 2]);
    expect([...diffSortedPairs(after, after).added]).toEqual([]);
  });
});
