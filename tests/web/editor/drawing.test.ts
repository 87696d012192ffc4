import { describe, expect, it } from 'vitest';
import { Drawing } from '../../../web/src/editor/drawing';
import { PointStore } from '../../../web/src/editor/points';

const coords = (d: Drawing) => Array.from(d.points.view());

describe('PointStore', () => {
  it('grows past its initial capacity and keeps every point', () => {
    const s = new PointStore();
    for (let i = 0; i < 1000; ++i) s.append([i, -i]);
    expect(s.count).toBe(1000);
    expect([s.x(999), s.y(999)]).toEqual([999, -999]);
  });

  it('removes and re-inserts points at their former positions', () => {
    const s = new PointStore([0, 0, 1, 1, 2, 2, 3, 3, 4, 4]);
    const removed = s.removeSorted(Uint32Array.of(1, 3));
    expect(Array.from(s.view())).toEqual([0, 0, 2, 2, 4, 4]);
    s.insertSorted(Uint32Array.of(1, 3), removed);
    expect(Array.from(s.view())).toEqual([0, 0, 1, 1, 2, 2, 3, 3, 4, 4]);
  });

  it('rejects an odd number of coordinates', () => {
    expect(() => new PointStore().append([1, 2, 3])).toThrow();
  });
});

describe('Drawing undo/redo', () => {
  it('undoes and redoes single adds', () => {
    const d = new Drawing();
    d.add([1, 2]);
    d.add([3, 4]);
    expect(d.points.count).toBe(2);
    d.undo();
    expect(coords(d)).toEqual([1, 2]);
    d.redo();
    expect(coords(d)).toEqual([1, 2, 3, 4]);
  });

  it('makes a stroke (one group) a single undo step', () => {
    const d = new Drawing();
    d.add([0, 0]);
    d.add([1, 1], 7);
    d.add([2, 2, 3, 3], 7);
    d.add([4, 4], 7);
    expect(d.points.count).toBe(5);
    d.undo();
    expect(coords(d)).toEqual([0, 0]);
    d.redo();
    expect(d.points.count).toBe(5);
  });

  it('makes a drag (one group) a single move step back to the start', () => {
    const d = new Drawing();
    d.add([0, 0, 5, 5]);
    d.move(1, 6, 6, 3);
    d.move(1, 7, 7, 3);
    d.move(1, 8, 9, 3);
    expect(coords(d)).toEqual([0, 0, 8, 9]);
    d.undo();
    expect(coords(d)).toEqual([0, 0, 5, 5]);
    d.redo();
    expect(coords(d)).toEqual([0, 0, 8, 9]);
  });

  it('undoes a removal, restoring order', () => {
    const d = new Drawing();
    d.add([0, 0, 1, 1, 2, 2, 3, 3]);
    d.remove([2, 0, 2]);
    expect(coords(d)).toEqual([1, 1, 3, 3]);
    d.undo();
    expect(coords(d)).toEqual([0, 0, 1, 1, 2, 2, 3, 3]);
  });

  it('covers replace (import) and clear', () => {
    const d = new Drawing();
    d.add([1, 1]);
    d.replace(Float64Array.of(9, 9, 8, 8), 'import');
    d.clear();
    expect(d.points.count).toBe(0);
    d.undo();
    expect(coords(d)).toEqual([9, 9, 8, 8]);
    d.undo();
    expect(coords(d)).toEqual([1, 1]);
    expect(d.canUndo).toBe(true);
    d.undo();
    expect(d.canUndo).toBe(false);
    expect(d.undo()).toBe(false);
  });

  it('drops the redo branch on a new edit', () => {
    const d = new Drawing();
    d.add([1, 1]);
    d.add([2, 2]);
    d.undo();
    d.add([3, 3]);
    expect(d.canRedo).toBe(false);
    expect(coords(d)).toEqual([1, 1, 3, 3]);
  });

  it('reset forgets the history', () => {
    const d = new Drawing();
    d.add([1, 1]);
    d.reset(Float64Array.of(5, 5));
    expect(d.canUndo).toBe(false);
    expect(coords(d)).toEqual([5, 5]);
  });

  it('notifies listeners and bumps the version on every change', () => {
    const d = new Drawing();
    let calls = 0;
    d.onChange(() => ++calls);
    const v0 = d.version;
    d.add([1, 1]);
    d.undo();
    d.redo();
    expect(calls).toBe(3);
    expect(d.version).toBe(v0 + 3);
  });

  it('ignores moves of points that do not exist and empty removals', () => {
    const d = new Drawing();
    d.add([1, 1]);
    d.move(5, 0, 0);
    d.remove([9]);
    expect(coords(d)).toEqual([1, 1]);
    d.undo();
    expect(d.points.count).toBe(0);
  });
});

describe('Drawing indexing (what index-bound data such as ground truth relies on)', () => {
  it('stays the same across moves and changes with adds, removals and replacements', () => {
    const d = new Drawing();
    d.reset(Float64Array.of(0, 0, 1, 0, 1, 1));
    const loaded = d.indexing;
    d.move(1, 2, 0, 7);
    d.move(1, 3, 0, 7);
    d.move(2, 5, 5);
    expect(d.indexing).toBe(loaded);
    d.add([9, 9]);
    const added = d.indexing;
    expect(added).not.toBe(loaded);
    d.remove([0]);
    expect(d.indexing).not.toBe(loaded);
    expect(d.indexing).not.toBe(added);
    d.replace(Float64Array.of(0, 0, 1, 0, 1, 1), 'same coordinates, new points');
    expect(d.indexing).not.toBe(loaded);
  });

  it('comes back with undo and goes forward again with redo', () => {
    const d = new Drawing();
    d.reset(Float64Array.of(0, 0, 1, 0));
    const loaded = d.indexing;
    d.move(0, -1, 0);
    d.add([5, 5], 3);
    d.add([6, 6], 3);
    const stroke = d.indexing;
    d.undo();
    expect(d.indexing).toBe(loaded);
    expect(d.points.count).toBe(2);
    d.redo();
    expect(d.indexing).toBe(stroke);
    d.clear();
    d.undo();
    expect(d.indexing).toBe(stroke);
  });

  it('names the content so that undo returns to the same name, and moves change it', () => {
    const d = new Drawing();
    d.reset(Float64Array.of(0, 0, 1, 0));
    const loaded = d.content;
    d.move(0, -1, 0, 4);
    const moved = d.content;
    expect(moved).not.toBe(loaded);
    d.move(0, -2, 0, 4);
    expect(d.content).not.toBe(moved);
    d.undo();
    expect(d.content).toBe(loaded);
    d.redo();
    d.add([3, 3]);
    d.undo();
    d.undo();
    expect(d.content).toBe(loaded);
  });

  it('keeps the origin through edits and changes it when all points are replaced', () => {
    const d = new Drawing();
    d.reset(Float64Array.of(0, 0, 1, 0));
    const loaded = d.origin;
    d.add([2, 2]);
    d.move(0, 5, 5);
    d.remove([1]);
    expect(d.origin).toBe(loaded);
    d.clear();
    expect(d.origin).not.toBe(loaded);
    d.undo();
    expect(d.origin).toBe(loaded);
    d.replace(Float64Array.of(7, 7), 'import');
    expect(d.origin).not.toBe(loaded);
  });

  it('starts afresh on reset, even with the same points', () => {
    const d = new Drawing();
    d.reset(Float64Array.of(1, 1));
    const first = d.indexing;
    d.reset(Float64Array.of(1, 1));
    expect(d.indexing).not.toBe(first);
  });
});

describe('Drawing: what merges into one undo step, and what is ignored', () => {
  it('keeps every point of a multi-point move undoable, one step per point', () => {
    const d = new Drawing();
    d.add([0, 0, 1, 1]);
    d.move(0, 5, 5, 3);
    d.move(1, 6, 6, 3);
    d.undo();
    expect(coords(d)).toEqual([5, 5, 1, 1]);
    d.undo();
    expect(coords(d)).toEqual([0, 0, 1, 1]);
  });

  it('merges moves and adds of one gesture only, not of the next', () => {
    const d = new Drawing();
    d.add([0, 0]);
    d.move(0, 1, 1, 3);
    d.move(0, 2, 2, 4);
    d.undo();
    expect(coords(d)).toEqual([1, 1]);
    d.add([5, 5], 7);
    d.add([6, 6], 8);
    d.undo();
    expect(coords(d)).toEqual([1, 1, 5, 5]);
  });

  it('does not fold a stroke continued after an undo into the step before it', () => {
    const d = new Drawing();
    d.add([0, 0], 7);
    d.add([9, 9]);
    d.undo();
    // The stroke goes on after the undo: a new step, so one undo takes back only it.
    d.add([1, 1], 7);
    expect(d.canRedo).toBe(false);
    d.undo();
    expect(coords(d)).toEqual([0, 0]);
  });

  it('ignores a move or a removal at the index just past the last point', () => {
    const d = new Drawing();
    d.add([1, 1, 2, 2]);
    const version = d.version;
    d.move(2, 7, 7);
    d.move(-1, 7, 7);
    d.remove([2]);
    expect(coords(d)).toEqual([1, 1, 2, 2]);
    expect(d.version).toBe(version);
    d.undo();
    expect(d.canUndo).toBe(false);
    expect(d.points.count).toBe(0);
  });
});

describe('Drawing: what listeners are told, and what the history reports', () => {
  it('tells listeners exactly which points each edit, undo and redo changed', () => {
    const d = new Drawing();
    const changes: unknown[] = [];
    d.onChange((c) =>
      changes.push(
        c.kind === 'remove' || c.kind === 'insert' ? { ...c, indices: [...c.indices] } : c,
      ),
    );
    d.add([0, 0, 1, 1, 2, 2]);
    d.add([3, 3], 5);
    d.add([4, 4, 5, 5], 5);
    d.move(1, 9, 9);
    d.remove([2, 0]);
    d.replace(Float64Array.of(7, 7), 'import');
    d.undo();
    d.undo();
    d.undo();
    d.undo();
    d.redo();
    expect(changes).toEqual([
      { kind: 'append', start: 0, count: 3 },
      { kind: 'append', start: 3, count: 1 },
      { kind: 'append', start: 4, count: 2 },
      { kind: 'move', index: 1 },
      { kind: 'remove', indices: [0, 2] },
      { kind: 'replace' },
      { kind: 'replace' },
      { kind: 'insert', indices: [0, 2] },
      { kind: 'move', index: 1 },
      { kind: 'truncate', count: 3 },
      { kind: 'append', start: 3, count: 3 },
    ]);
  });

  it('stops telling a listener once it unsubscribes', () => {
    const d = new Drawing();
    let calls = 0;
    const unsubscribe = d.onChange(() => ++calls);
    d.add([1, 1]);
    unsubscribe();
    d.add([2, 2]);
    d.undo();
    expect(calls).toBe(1);
  });

  it('makes no undo step and tells no one for an add of no points or a clear of nothing', () => {
    const d = new Drawing();
    let calls = 0;
    d.onChange(() => ++calls);
    d.add([]);
    d.add([], 4);
    d.clear();
    expect(calls).toBe(0);
    expect(d.version).toBe(0);
    expect(d.canUndo).toBe(false);
  });

  it('has nothing to redo when new, and says whether undo or redo did anything', () => {
    const d = new Drawing();
    expect(d.canRedo).toBe(false);
    expect(d.redo()).toBe(false);
    expect(d.undo()).toBe(false);
    d.add([1, 1]);
    expect(d.undo()).toBe(true);
    expect(d.redo()).toBe(true);
    expect(d.redo()).toBe(false);
    expect(d.points.count).toBe(1);
  });

  it('undoes and redoes a single move to its target', () => {
    const d = new Drawing();
    d.add([0, 0, 1, 1]);
    d.move(1, 4, 5);
    d.undo();
    expect(coords(d)).toEqual([0, 0, 1, 1]);
    d.redo();
    expect(coords(d)).toEqual([0, 0, 4, 5]);
  });

  it('keeps ungrouped moves of the same point as separate undo steps', () => {
    const d = new Drawing();
    d.add([0, 0]);
    d.move(0, 1, 1);
    d.move(0, 2, 2);
    d.undo();
    expect(coords(d)).toEqual([1, 1]);
  });

  it('names new content with every piece of a stroke and every step of a drag', () => {
    const d = new Drawing();
    d.reset(Float64Array.of(0, 0));
    const seen = [d.content];
    for (let k = 1; k <= 4; ++k) {
      d.add([k, k], 6);
      seen.push(d.content);
    }
    for (let k = 1; k <= 4; ++k) {
      d.move(0, -k, 0, 8);
      seen.push(d.content);
    }
    expect(new Set(seen).size).toBe(seen.length);
  });

  it('names a reset state anew, unlike any state before it', () => {
    const d = new Drawing();
    const seen = {
      content: new Set([d.content]),
      indexing: new Set([d.indexing]),
      origin: new Set([d.origin]),
    };
    const check = () => {
      expect(seen.content.has(d.content)).toBe(false);
      expect(seen.indexing.has(d.indexing)).toBe(false);
      expect(seen.origin.has(d.origin)).toBe(false);
      seen.content.add(d.content);
      seen.indexing.add(d.indexing);
      seen.origin.add(d.origin);
    };
    for (let k = 0; k < 3; ++k) {
      d.add([k, k]);
      seen.content.add(d.content);
      seen.indexing.add(d.indexing);
      d.reset(Float64Array.of(k, 1));
      check();
      d.replace(Float64Array.of(k, 0), 'import');
      check();
    }
  });

  it('forgets the redo branch on reset', () => {
    const d = new Drawing();
    d.add([1, 1]);
    d.undo();
    d.reset(Float64Array.of(2, 2));
    expect(d.canRedo).toBe(false);
    expect(d.redo()).toBe(false);
    expect(coords(d)).toEqual([2, 2]);
  });

  it('copies the points given to reset unless it is told to keep them', () => {
    const d = new Drawing();
    const given = Float64Array.of(1, 1, 2, 2);
    d.reset(given);
    given[0] = 99;
    expect(coords(d)).toEqual([1, 1, 2, 2]);
    // Owned, the array itself becomes the points (a million points are not copied).
    const owned = Float64Array.of(3, 3);
    d.reset(owned, true);
    expect(d.points.view().buffer).toBe(owned.buffer);
    expect(coords(d)).toEqual([3, 3]);
  });

  it('says whether the next undo or redo replaces all points', () => {
    const d = new Drawing();
    expect(d.undoReplaces).toBe(false);
    expect(d.redoReplaces).toBe(false);
    d.add([1, 1]);
    expect(d.undoReplaces).toBe(false);
    d.replace(Float64Array.of(2, 2), 'import');
    expect(d.undoReplaces).toBe(true);
    expect(d.redoReplaces).toBe(false);
    d.undo();
    // Next to redo: the replacement; below it in the history, the add.
    expect(d.redoReplaces).toBe(true);
    expect(d.undoReplaces).toBe(false);
    d.undo();
    expect(d.redoReplaces).toBe(false);
    d.redo();
    expect(d.redoReplaces).toBe(true);
  });
});

describe('Drawing: how much history it keeps', () => {
  const undoAll = (d: Drawing) => {
    let steps = 0;
    while (d.undo()) ++steps;
    return steps;
  };

  it('keeps the last 500 steps', () => {
    const d = new Drawing();
    for (let k = 0; k < 500; ++k) d.add([k, k]);
    expect(undoAll(d)).toBe(500);
    expect(d.points.count).toBe(0);
    for (let k = 0; k < 500; ++k) d.redo();
    d.add([500, 500]);
    expect(undoAll(d)).toBe(500);
    expect(d.points.count).toBe(1);
  });

  it('keeps steps up to 16 million stored coordinates, and drops the oldest past that', () => {
    const d = new Drawing();
    d.add([0, 0, 1, 1]); // 4 coordinates kept
    d.remove([0]); // 2
    d.move(0, 5, 5); // 4 (from and to)
    // An import keeps the points before (2) and after; the clear keeps them again.
    const big = new Float64Array(7_999_994);
    d.replace(big, 'import');
    d.clear();
    // 12 + 2 × 7,999,994 = 16,000,000: at the bound, everything is kept.
    expect(undoAll(d)).toBe(5);
    expect(d.points.count).toBe(0);
    for (let k = 0; k < 5; ++k) d.redo();
    // Two more coordinates: the oldest step goes.
    d.add([1, 1]);
    expect(undoAll(d)).toBe(5);
    expect(coords(d)).toEqual([0, 0, 1, 1]);
  });

  it('keeps a single step larger than the bound', () => {
    const d = new Drawing();
    d.replace(new Float64Array(16_000_002), 'import');
    expect(d.canUndo).toBe(true);
    d.undo();
    expect(d.points.count).toBe(0);
  });
});

describe('Drawing.moveMany', () => {
  it('moves several points as one undo step, merging a drag of the same points', () => {
    const d = new Drawing();
    d.reset(Float64Array.of(0, 0, 1, 1, 2, 2));
    const seen: string[] = [];
    d.onChange((c) => seen.push(c.kind === 'moveMany' ? `moveMany ${c.indices.join()}` : c.kind));
    const indexing = d.indexing;
    d.moveMany(Uint32Array.of(0, 2), [5, 5, 7, 7], 4);
    d.moveMany(Uint32Array.of(0, 2), [6, 5, 8, 7], 4);
    expect(coords(d)).toEqual([6, 5, 1, 1, 8, 7]);
    expect(seen).toEqual(['moveMany 0,2', 'moveMany 0,2']);
    // A move keeps which point is at which index (an example's truth still applies).
    expect(d.indexing).toBe(indexing);
    d.undo();
    expect(coords(d)).toEqual([0, 0, 1, 1, 2, 2]);
    expect(d.canUndo).toBe(false);
    d.redo();
    expect(coords(d)).toEqual([6, 5, 1, 1, 8, 7]);
  });

  it('keeps separate steps for other groups, other points, or no group', () => {
    const d = new Drawing();
    d.reset(Float64Array.of(0, 0, 1, 1));
    d.moveMany(Uint32Array.of(0, 1), [1, 0, 2, 1], 1);
    d.moveMany(Uint32Array.of(0), [3, 0], 1);
    d.moveMany(Uint32Array.of(0), [4, 0]);
    d.moveMany(Uint32Array.of(0), [5, 0]);
    d.undo();
    expect(coords(d)).toEqual([4, 0, 2, 1]);
    d.undo();
    expect(coords(d)).toEqual([3, 0, 2, 1]);
    d.undo();
    expect(coords(d)).toEqual([1, 0, 2, 1]);
    d.undo();
    expect(coords(d)).toEqual([0, 0, 1, 1]);
  });

  it('refuses positions that do not match the points, and indices out of range or order', () => {
    const d = new Drawing();
    d.reset(Float64Array.of(0, 0, 1, 1));
    expect(() => d.moveMany(Uint32Array.of(0, 1), [1, 1])).toThrow(/2 points but 1 positions/);
    expect(() => d.moveMany(Uint32Array.of(2), [1, 1])).toThrow(/index 2/);
    expect(() => d.moveMany(Uint32Array.of(1, 0), [1, 1, 2, 2])).toThrow(/index 0 at 1/);
    expect(coords(d)).toEqual([0, 0, 1, 1]);
    expect(d.canUndo).toBe(false);
  });
});
