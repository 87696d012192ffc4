import { describe, expect, it } from 'vitest';
import { Drawing } from '../../web/src/editor/drawing';
import { PointStore } from '../../web/src/editor/points';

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
