// LiveSession's bookkeeping against a fake session whose replies are written by hand: when
// the live edges count as shown and current, the Delaunay layer's edges, which changes go
// to the session (and with which ids), how an error turns live editing off, and when a
// fresh session starts. The comparison with a real reconstruction is in live.test.ts.
import { afterEach, describe, expect, it, vi } from 'vitest';
import type { SessionReply } from '../../../web/src/core/protocol';
import type { SessionClient } from '../../../web/src/core/sessionClient';
import type { AlgorithmInfo, ReconstructOptions } from '../../../web/src/core/types';
import { Drawing } from '../../../web/src/editor/drawing';
import { LiveSession } from '../../../web/src/editor/liveSession';
import type { LiveEdges } from '../../../web/src/model/liveEdges';

const algorithms = [
  { id: 'cncur', name: 'CNCUR', incremental: true },
  { id: 'nn-crust', name: 'NN-crust', incremental: true },
  { id: 'global', name: 'Global', incremental: false },
] as AlgorithmInfo[];

/** A session as the page sees it: ids k = the k-th point inserted, every call recorded. */
class FakeRemote {
  onReply: ((reply: SessionReply) => void) | null = null;
  onError: ((error: Error) => void) | null = null;
  readonly inserts: number[][] = [];
  readonly moves: number[][] = [];
  readonly removes: number[][] = [];
  readonly options: ReconstructOptions[] = [];
  readonly delaunay: boolean[] = [];
  closed = false;
  pendingEdits = 0;
  private nextId = 0;

  constructor(readonly created: ReconstructOptions) {}

  insert(xy: Float64Array): Uint32Array {
    this.inserts.push([...xy]);
    return Uint32Array.from({ length: xy.length / 2 }, () => this.nextId++);
  }
  move(id: number, x: number, y: number): void {
    this.moves.push([id, x, y]);
  }
  remove(ids: Uint32Array): void {
    this.removes.push([...ids]);
  }
  setOptions(options: ReconstructOptions): void {
    this.options.push(options);
  }
  setDelaunay(on: boolean): void {
    this.delaunay.push(on);
  }
  close(): void {
    this.closed = true;
  }
  settled(): Promise<void> {
    return Promise.resolve();
  }

  reply(changes: {
    added?: number[];
    removed?: number[];
    delaunayAdded?: number[];
    delaunayRemoved?: number[];
    error?: string;
  }): void {
    this.onReply!({
      kind: 'session',
      id: 0,
      session: 0,
      inserted: new Uint32Array(0),
      added: Uint32Array.from(changes.added ?? []),
      removed: Uint32Array.from(changes.removed ?? []),
      delaunayAdded: changes.delaunayAdded ? Uint32Array.from(changes.delaunayAdded) : null,
      delaunayRemoved: changes.delaunayRemoved ? Uint32Array.from(changes.delaunayRemoved) : null,
      result: null,
      incremental: true,
      points: 0,
      milliseconds: 0,
      error: changes.error ? { edit: 0, message: changes.error, index: null } : null,
    });
  }
}

function setUp(algorithm = 'cncur') {
  const opened: FakeRemote[] = [];
  const client = {
    open: (options: ReconstructOptions) => {
      const remote = new FakeRemote(options);
      opened.push(remote);
      return remote;
    },
  } as unknown as SessionClient;
  const drawing = new Drawing();
  const live = new LiveSession(client, drawing, { algorithm, params: {} }, algorithms);
  const seen = { updates: 0 };
  live.onUpdate = () => ++seen.updates;
  drawing.onChange((change) => live.apply(change));
  const remote = () => opened[opened.length - 1];
  return { drawing, live, opened, remote, seen };
}

/** The shown edges as sorted "i-j" drawing-index pairs (hidden ones left out). */
function shown(edges: LiveEdges): string[] {
  const out: string[] = [];
  for (let s = 0; s < edges.count; ++s) {
    const a = edges.pairs[2 * s];
    const b = edges.pairs[2 * s + 1];
    if (a !== b) out.push(a < b ? `${a}-${b}` : `${b}-${a}`);
  }
  return out.sort();
}

const three = Float64Array.of(0, 0, 1, 0, 2, 0);

afterEach(() => {
  vi.restoreAllMocks();
});

describe('LiveSession', () => {
  it('counts as shown and current only once the session has answered every edit', () => {
    const { drawing, live, remote } = setUp();
    drawing.reset(three.slice());
    expect(live.active).toBe(false);
    expect(live.current).toBe(false);
    // A reply while edits are still queued speaks of an older state.
    remote().pendingEdits = 1;
    remote().reply({ added: [0, 1] });
    expect(live.active).toBe(false);
    expect(live.current).toBe(false);
    remote().pendingEdits = 0;
    remote().reply({ added: [1, 2] });
    expect(live.active).toBe(true);
    expect(live.current).toBe(true);
    expect(shown(live.edges)).toEqual(['0-1', '1-2']);
    // An edit not yet answered: the edges stay on show, but are not the drawing's.
    drawing.add([3, 0]);
    expect(live.active).toBe(true);
    expect(live.current).toBe(false);
    remote().reply({ added: [2, 3] });
    expect(live.current).toBe(true);
  });

  it('hands out Delaunay edges only while asked for, once the whole drawing is answered', () => {
    const { drawing, live, remote } = setUp();
    drawing.reset(three.slice());
    // Not asked for: sessions start without the triangulation.
    expect(remote().delaunay).toEqual([false]);
    remote().reply({ added: [0, 1, 1, 2] });
    expect(live.delaunayEdges).toBeNull();
    live.setDelaunay(true);
    expect(remote().delaunay).toEqual([false, true]);
    expect(live.delaunayEdges).toBeNull();
    // A fresh session for a new drawing, asked for the triangulation from the start.
    drawing.reset(three.slice());
    expect(remote().delaunay).toEqual([true]);
    remote().pendingEdits = 1;
    remote().reply({ delaunayAdded: [0, 1, 1, 2, 0, 2], delaunayRemoved: [] });
    // The triangulation came, but the curve's edges do not cover the drawing yet.
    expect(live.active).toBe(false);
    expect(live.delaunayEdges).toBeNull();
    remote().pendingEdits = 0;
    remote().reply({ added: [0, 1, 1, 2], delaunayRemoved: [0, 2], delaunayAdded: [] });
    expect(shown(live.delaunayEdges!)).toEqual(['0-1', '1-2']);
    // Asking again changes nothing.
    live.setDelaunay(true);
    expect(shown(live.delaunayEdges!)).toEqual(['0-1', '1-2']);
    // Off and on again: none until the next reply brings them.
    live.setDelaunay(false);
    expect(live.delaunayEdges).toBeNull();
    live.setDelaunay(true);
    expect(live.delaunayEdges).toBeNull();
    remote().reply({ delaunayAdded: [0, 1], delaunayRemoved: [] });
    expect(shown(live.delaunayEdges!)).toEqual(['0-1']);
  });

  it('sends a change of local algorithm to the same session, and ignores unchanged options', () => {
    const { drawing, live, opened, remote } = setUp();
    drawing.reset(three.slice());
    remote().reply({ added: [0, 1] });
    live.setOptions({ algorithm: 'cncur' });
    expect(remote().options).toEqual([]);
    live.setOptions({ algorithm: 'nn-crust', params: {} });
    expect(opened).toHaveLength(2);
    expect(remote().options).toEqual([{ algorithm: 'nn-crust', params: {} }]);
  });

  it('colours the live edges from the settled result, new ones too', () => {
    const { drawing, live, remote } = setUp();
    drawing.reset(three.slice());
    remote().reply({ added: [0, 1] });
    live.setColours(Uint8Array.of(3, 3, 4));
    expect(live.edges.colours[0]).toBe(3);
    remote().reply({ added: [1, 2] });
    expect([...live.edges.colours.subarray(0, 2)]).toEqual([3, 3]);
  });

  it('hides edges naming points the page does not know, at either end', () => {
    const { drawing, live, remote } = setUp();
    drawing.reset(three.slice());
    live.setDelaunay(true);
    // Id 7 is inside the id table but was never given out; 1024 and 1025 are past it.
    const edges = [0, 1, 1, 2, 0, 7, 1024, 2, 1, 1024, 2, 1025];
    remote().reply({ added: edges, delaunayAdded: edges, delaunayRemoved: [] });
    expect(live.edges.count).toBe(6);
    expect(shown(live.edges)).toEqual(['0-1', '1-2']);
    expect(live.delaunayEdges!.count).toBe(6);
    expect(shown(live.delaunayEdges!)).toEqual(['0-1', '1-2']);
  });

  it("keeps the session's ids in step with the drawing through strokes, drags, undo and redo", () => {
    const { drawing, live, opened, remote } = setUp();
    drawing.reset(three.slice());
    const session = remote();
    session.reply({ added: [0, 1, 1, 2] });
    drawing.add([3, 0, 4, 0, 5, 0, 6, 0]);
    expect(session.inserts.at(-1)).toEqual([3, 0, 4, 0, 5, 0, 6, 0]);
    drawing.move(6, 9, 9);
    expect(session.moves.at(-1)).toEqual([6, 9, 9]);
    session.reply({ added: [2, 3, 3, 4] });
    expect(shown(live.edges)).toEqual(['0-1', '1-2', '2-3', '3-4']);
    drawing.undo(); // the drag
    expect(session.moves.at(-1)).toEqual([6, 6, 0]);
    drawing.undo(); // the stroke: its edges go at once, before the session answers
    expect(session.removes.at(-1)).toEqual([3, 4, 5, 6]);
    expect(shown(live.edges)).toEqual(['0-1', '1-2']);
    drawing.redo();
    expect(session.inserts.at(-1)).toEqual([3, 0, 4, 0, 5, 0, 6, 0]);
    drawing.move(3, 3, 1);
    expect(session.moves.at(-1)).toEqual([7, 3, 1]);
    // Removing point 1: its edges go at once, and the later points move down an index.
    drawing.remove([1]);
    expect(session.removes.at(-1)).toEqual([1]);
    expect(shown(live.edges)).toEqual([]);
    drawing.move(1, 2, 1);
    expect(session.moves.at(-1)).toEqual([2, 2, 1]);
    session.reply({ added: [0, 2, 2, 7] });
    expect(shown(live.edges)).toEqual(['0-1', '1-2']);
    drawing.undo(); // the drag
    expect(session.moves.at(-1)).toEqual([2, 2, 0]);
    // Undoing the removal puts the point back under a new id, in the same session.
    drawing.undo();
    expect(session.inserts.at(-1)).toEqual([1, 0]);
    expect(opened).toHaveLength(2);
    session.reply({ added: [0, 11, 2, 11] });
    expect(shown(live.edges)).toEqual(['0-1', '0-2', '1-2', '2-3']);
    drawing.move(3, 5, 5);
    expect(session.moves.at(-1)).toEqual([7, 5, 5]);
    expect(live.current).toBe(false);
  });

  // Ids are never reused: once the ids given out pass twice the points plus 65,536, the
  // session starts over. With `total` ids spent it is kept down to `keep` points.
  for (const [total, keep] of [
    [70_000, 2_232],
    [70_001, 2_233],
  ]) {
    it(`starts a fresh session once most of ${total} ids are dead, not before`, () => {
      const { drawing, opened, remote } = setUp();
      const xy = Float64Array.from({ length: 2 * total }, (_, k) => k);
      drawing.add(xy);
      expect(opened).toHaveLength(1);
      drawing.remove(Array.from({ length: total - keep }, (_, k) => keep + k));
      expect(opened).toHaveLength(1);
      drawing.remove([keep - 1]);
      expect(opened).toHaveLength(2);
      expect(remote().inserts).toEqual([[...xy.subarray(0, 2 * (keep - 1))]]);
    });
  }

  it('turns live editing off on an error reply, until the drawing is replaced', () => {
    const warn = vi.spyOn(console, 'warn').mockImplementation(() => {});
    const { drawing, live, opened, remote, seen } = setUp();
    drawing.reset(three.slice());
    remote().reply({ added: [0, 1, 1, 2] });
    expect(live.current).toBe(true);
    const updates = seen.updates;
    remote().reply({ added: [0, 2], error: 'too many points' });
    expect(warn).toHaveBeenCalledWith(expect.stringContaining('too many points'));
    expect(live.active).toBe(false);
    expect(live.current).toBe(false);
    expect(live.edges.count).toBe(0);
    expect(seen.updates).toBeGreaterThan(updates);
    // While off, edits go nowhere.
    const session = remote();
    drawing.add([3, 0]);
    drawing.move(0, 1, 1);
    drawing.remove([1]);
    expect(opened).toHaveLength(2);
    expect(session.inserts).toHaveLength(1);
    expect(session.moves).toHaveLength(0);
    expect(session.removes).toHaveLength(0);
    drawing.replace(three.slice(), 'import');
    expect(opened).toHaveLength(3);
    expect(remote().inserts).toEqual([[...three]]);
    remote().reply({ added: [0, 1] });
    expect(live.current).toBe(true);
  });

  it('shows nothing of a replaced drawing until its fresh session answers', () => {
    const { drawing, live, opened, remote } = setUp();
    drawing.reset(three.slice());
    live.setDelaunay(true);
    const old = remote();
    old.reply({ added: [0, 1], delaunayAdded: [0, 1], delaunayRemoved: [] });
    expect(live.delaunayEdges).not.toBeNull();
    drawing.replace(Float64Array.of(5, 5, 6, 6), 'import');
    expect(old.closed).toBe(true);
    expect(opened).toHaveLength(3);
    expect(remote().delaunay).toEqual([true]);
    expect(live.active).toBe(false);
    expect(live.edges.count).toBe(0);
    // A late reply of the old session is not the new drawing's.
    old.reply({ added: [0, 1] });
    expect(live.active).toBe(false);
    remote().reply({ added: [0, 1] });
    expect(live.current).toBe(true);
    expect(live.delaunayEdges).toBeNull();
  });

  it('turns off when its session fails, not for an older session failing', () => {
    const warn = vi.spyOn(console, 'warn').mockImplementation(() => {});
    const { drawing, live, opened, remote, seen } = setUp();
    drawing.reset(three.slice());
    remote().reply({ added: [0, 1] });
    opened[0].onError!(new Error('an old session was lost'));
    expect(live.active).toBe(true);
    expect(warn).not.toHaveBeenCalled();
    const updates = seen.updates;
    remote().onError!(new Error('the worker restarted'));
    expect(warn).toHaveBeenCalledWith(expect.stringContaining('the worker restarted'));
    expect(remote().closed).toBe(true);
    expect(live.active).toBe(false);
    expect(seen.updates).toBeGreaterThan(updates);
    // No new session right away (a failing worker would fail it again); edits go nowhere.
    expect(opened).toHaveLength(2);
    drawing.add([3, 0]);
    expect(remote().inserts).toHaveLength(1);
  });

  it('opens no session for a global algorithm, and settles and disposes without one', async () => {
    const { drawing, live, opened } = setUp('global');
    expect(live.isLocal('global')).toBe(false);
    drawing.add([0, 0, 1, 1]);
    expect(opened).toHaveLength(0);
    expect(live.active).toBe(false);
    await expect(live.settled()).resolves.toBeUndefined();
    expect(() => live.dispose()).not.toThrow();
  });

  it('opens on an empty drawing with nothing to insert, and settles once answered', async () => {
    const { live, remote } = setUp();
    expect(remote().inserts).toEqual([]);
    remote().reply({});
    expect(live.current).toBe(true);
    await expect(live.settled()).resolves.toBeUndefined();
  });

  it('closes its session and clears the edges on dispose', () => {
    const { drawing, live, remote, seen } = setUp();
    drawing.reset(three.slice());
    live.setDelaunay(true);
    remote().reply({ added: [0, 1], delaunayAdded: [0, 1], delaunayRemoved: [] });
    const updates = seen.updates;
    live.dispose();
    expect(remote().closed).toBe(true);
    expect(live.active).toBe(false);
    expect(live.edges.count).toBe(0);
    expect(live.delaunay.count).toBe(0);
    expect(seen.updates).toBe(updates + 1);
  });
});
