// The drawing being edited: its points plus an undo/redo history. Every edit is one
// command; a stroke or a drag passes a group token so that all its moves merge into a
// single undo step.
import { PointIndex, type ScreenMapping } from '../model/pointIndex';
import { PointStore } from './points';

/** What one change did to the points, for listeners that mirror them (the live session,
 * the renderer's GPU copy). Indices are the drawing's. */
export type DrawingChange =
  | { kind: 'append'; start: number; count: number }
  | { kind: 'move'; index: number }
  /** These points (ascending indices) moved together. */
  | { kind: 'moveMany'; indices: Uint32Array }
  /** The points from `count` on were dropped. */
  | { kind: 'truncate'; count: number }
  /** The points at these ascending former indices were deleted. */
  | { kind: 'remove'; indices: Uint32Array }
  /** Points were put back at these ascending new indices. */
  | { kind: 'insert'; indices: Uint32Array }
  | { kind: 'replace' };

/** The points a change may have moved or added, as a range [from, to), or 'all'. */
export function changedRange(change: DrawingChange): [number, number] | 'all' {
  if (change.kind === 'move') return [change.index, change.index + 1];
  if (change.kind === 'append') return [change.start, change.start + change.count];
  if (change.kind === 'moveMany' && change.indices.length > 0)
    return [change.indices[0], change.indices[change.indices.length - 1] + 1];
  return 'all';
}

/** One edit, as the edit methods describe it. */
type Edit =
  | { kind: 'add'; start: number; xy: Float64Array; group: number }
  | { kind: 'move'; index: number; from: [number, number]; to: [number, number]; group: number }
  | {
      kind: 'moveMany';
      indices: Uint32Array;
      /** Flat x, y of each point before and after, in the order of `indices`. */
      from: Float64Array;
      to: Float64Array;
      group: number;
    }
  | { kind: 'remove'; indices: Uint32Array; xy: Float64Array }
  | { kind: 'replace'; before: Float64Array; after: Float64Array; label: string };

/** The ids that name a state of the drawing (see Drawing). */
interface Ids {
  content: number;
  indexing: number;
  origin: number;
}

/** An edit in the history, with the ids before and after it. */
type Command = Edit & { idsBefore: Ids; idsAfter: Ids };

/** Undo history is bounded by steps and by stored coordinates (imports keep copies). */
const maxSteps = 500;
const maxStoredNumbers = 16_000_000;

function storedNumbers(c: Command): number {
  switch (c.kind) {
    case 'add':
    case 'remove':
      return c.xy.length;
    case 'move':
      return 4;
    case 'moveMany':
      return c.indices.length + c.from.length + c.to.length;
    case 'replace':
      return c.before.length + c.after.length;
  }
}

export class Drawing {
  readonly points = new PointStore();
  /** Follows every change of the points, before any listener hears of it. */
  private readonly spatial = new PointIndex(this.points);
  /** Increases on every change, including undo and redo. */
  version = 0;
  // Three ids name the state; undo and redo bring back the ids of the state they return
  // to (unlike `version`, which only grows).
  /** Names the exact content: every edit makes a new one. */
  content = 0;
  /** Names which point is at which index: unchanged by moves, new after an add, remove
   * or replace. Data tied to indices (an example's ground truth) stays valid exactly
   * while this is the same. */
  indexing = 0;
  /** Names where the points came from: new only when all of them are replaced (load,
   * import, clear), so edits of the same points keep it. */
  origin = 0;
  private nextId = 1;
  private undoStack: Command[] = [];
  private redoStack: Command[] = [];
  private readonly listeners = new Set<(change: DrawingChange) => void>();

  onChange(listener: (change: DrawingChange) => void): () => void {
    this.listeners.add(listener);
    return () => this.listeners.delete(listener);
  }

  get canUndo(): boolean {
    return this.undoStack.length > 0;
  }

  get canRedo(): boolean {
    return this.redoStack.length > 0;
  }

  /** The point nearest to (sx, sy), CSS pixels on `view`, within `radius` of them, or -1;
   * of equally near points the last. Its cost follows the points near (sx, sy), not all. */
  nearestPoint(view: ScreenMapping, sx: number, sy: number, radius: number): number {
    return this.spatial.nearest(view, sx, sy, radius);
  }

  /** Appends points. Calls with the same non-zero group merge into one undo step. */
  add(xy: ArrayLike<number>, group = 0): void {
    if (xy.length === 0) return;
    const start = this.points.count;
    this.points.append(xy);
    const top = this.undoStack[this.undoStack.length - 1];
    if (group !== 0 && top?.kind === 'add' && top.group === group && this.redoStack.length === 0) {
      const merged = new Float64Array(top.xy.length + xy.length);
      merged.set(top.xy);
      merged.set(xy, top.xy.length);
      top.xy = merged;
      this.redoStack = [];
      top.idsAfter = { ...top.idsAfter, content: (this.content = this.nextId++) };
      this.changed({ kind: 'append', start, count: xy.length / 2 });
      return;
    }
    this.push({ kind: 'add', start, xy: Float64Array.from(xy), group });
  }

  /** Moves one point. Calls with the same non-zero group merge into one undo step. */
  move(index: number, x: number, y: number, group = 0): void {
    if (index < 0 || index >= this.points.count) return;
    const from: [number, number] = [this.points.x(index), this.points.y(index)];
    this.points.set(index, x, y);
    const top = this.undoStack[this.undoStack.length - 1];
    if (group !== 0 && top?.kind === 'move' && top.group === group && top.index === index) {
      top.to = [x, y];
      this.redoStack = [];
      top.idsAfter = { ...top.idsAfter, content: (this.content = this.nextId++) };
      this.changed({ kind: 'move', index });
      return;
    }
    this.push({ kind: 'move', index, from, to: [x, y], group });
  }

  /** Moves several points at once: `xy` holds the new x, y of each of `indices`
   * (ascending, each once). Calls with the same non-zero group and the same points merge
   * into one undo step, so that a dragged selection is one. */
  moveMany(indices: Uint32Array, xy: ArrayLike<number>, group = 0): void {
    if (xy.length !== 2 * indices.length) {
      throw new Error(`moveMany: ${indices.length} points but ${xy.length / 2} positions`);
    }
    for (let k = 0; k < indices.length; ++k) {
      if (indices[k] >= this.points.count || (k > 0 && indices[k] <= indices[k - 1])) {
        throw new Error(`moveMany: index ${indices[k]} at ${k} is out of range or out of order`);
      }
    }
    if (indices.length === 0) return;
    const from = new Float64Array(xy.length);
    indices.forEach((i, k) => {
      from[2 * k] = this.points.x(i);
      from[2 * k + 1] = this.points.y(i);
      this.points.set(i, xy[2 * k], xy[2 * k + 1]);
    });
    const to = Float64Array.from(xy);
    const top = this.undoStack[this.undoStack.length - 1];
    if (
      group !== 0 &&
      top?.kind === 'moveMany' &&
      top.group === group &&
      sameIndices(top.indices, indices)
    ) {
      top.to = to;
      this.redoStack = [];
      top.idsAfter = { ...top.idsAfter, content: (this.content = this.nextId++) };
      this.changed({ kind: 'moveMany', indices: top.indices });
      return;
    }
    this.push({ kind: 'moveMany', indices: indices.slice(), from, to, group });
  }

  /** Deletes the given points (any order, duplicates ignored). */
  remove(indices: Iterable<number>): void {
    const sorted = Uint32Array.from(new Set(indices))
      .filter((i) => i < this.points.count)
      .sort();
    if (sorted.length === 0) return;
    const xy = this.points.removeSorted(sorted);
    this.push({ kind: 'remove', indices: sorted, xy });
  }

  /** Replaces all points (import, example, clear) as one undoable step. */
  replace(xy: Float64Array, label: string): void {
    const before = this.points.snapshot();
    this.points.replace(xy);
    this.push({ kind: 'replace', before, after: Float64Array.from(xy), label });
  }

  clear(): void {
    if (this.points.count > 0) this.replace(new Float64Array(0), 'clear');
  }

  /** Replaces the points and forgets the history (a fresh start, e.g. on load). With
   * `owned`, the drawing keeps `xy` itself: the caller must not use it again. */
  reset(xy: Float64Array, owned = false): void {
    if (owned) this.points.adopt(xy);
    else this.points.replace(xy);
    this.undoStack = [];
    this.redoStack = [];
    this.setIds({ content: this.nextId++, indexing: this.nextId++, origin: this.nextId++ });
    this.changed({ kind: 'replace' });
  }

  /** Whether the next undo replaces all points (it steps back to other points). */
  get undoReplaces(): boolean {
    return this.undoStack.at(-1)?.kind === 'replace';
  }

  /** Whether the next redo replaces all points. */
  get redoReplaces(): boolean {
    return this.redoStack.at(-1)?.kind === 'replace';
  }

  undo(): boolean {
    const c = this.undoStack.pop();
    if (!c) return false;
    let change: DrawingChange;
    switch (c.kind) {
      case 'add':
        this.points.truncate(c.start);
        change = { kind: 'truncate', count: c.start };
        break;
      case 'move':
        this.points.set(c.index, c.from[0], c.from[1]);
        change = { kind: 'move', index: c.index };
        break;
      case 'moveMany':
        this.setMany(c.indices, c.from);
        change = { kind: 'moveMany', indices: c.indices };
        break;
      case 'remove':
        this.points.insertSorted(c.indices, c.xy);
        change = { kind: 'insert', indices: c.indices };
        break;
      case 'replace':
        this.points.replace(c.before);
        change = { kind: 'replace' };
        break;
    }
    this.setIds(c.idsBefore);
    this.redoStack.push(c);
    this.changed(change);
    return true;
  }

  redo(): boolean {
    const c = this.redoStack.pop();
    if (!c) return false;
    let change: DrawingChange;
    switch (c.kind) {
      case 'add':
        change = { kind: 'append', start: this.points.count, count: c.xy.length / 2 };
        this.points.append(c.xy);
        break;
      case 'move':
        this.points.set(c.index, c.to[0], c.to[1]);
        change = { kind: 'move', index: c.index };
        break;
      case 'moveMany':
        this.setMany(c.indices, c.to);
        change = { kind: 'moveMany', indices: c.indices };
        break;
      case 'remove':
        this.points.removeSorted(c.indices);
        change = { kind: 'remove', indices: c.indices };
        break;
      case 'replace':
        this.points.replace(c.after);
        change = { kind: 'replace' };
        break;
    }
    this.setIds(c.idsAfter);
    this.undoStack.push(c);
    this.changed(change);
    return true;
  }

  private setMany(indices: Uint32Array, xy: Float64Array): void {
    indices.forEach((i, k) => this.points.set(i, xy[2 * k], xy[2 * k + 1]));
  }

  private get ids(): Ids {
    return { content: this.content, indexing: this.indexing, origin: this.origin };
  }

  private setIds(ids: Ids): void {
    ({ content: this.content, indexing: this.indexing, origin: this.origin } = ids);
  }

  private push(edit: Edit): void {
    const change = describe(edit);
    const idsBefore = this.ids;
    this.setIds({
      content: this.nextId++,
      indexing: edit.kind === 'move' || edit.kind === 'moveMany' ? this.indexing : this.nextId++,
      origin: edit.kind === 'replace' ? this.nextId++ : this.origin,
    });
    const c: Command = { ...edit, idsBefore, idsAfter: this.ids };
    this.undoStack.push(c);
    this.redoStack = [];
    let total = this.undoStack.reduce((sum, entry) => sum + storedNumbers(entry), 0);
    while (
      this.undoStack.length > 1 &&
      (this.undoStack.length > maxSteps || total > maxStoredNumbers)
    ) {
      total -= storedNumbers(this.undoStack.shift()!);
    }
    this.changed(change);
  }

  private changed(change: DrawingChange): void {
    ++this.version;
    follow(this.spatial, change);
    for (const listener of this.listeners) listener(change);
  }
}

/** Tells the spatial index what a change did. */
function follow(index: PointIndex, change: DrawingChange): void {
  switch (change.kind) {
    case 'append':
      return index.appended(change.start, change.count);
    case 'move':
      return index.moved(change.index);
    case 'moveMany':
      return index.movedMany(change.indices);
    case 'truncate':
      return index.truncated(change.count);
    case 'remove':
      return index.removed(change.indices);
    case 'insert':
      return index.inserted(change.indices);
    case 'replace':
      return index.replaced();
  }
}

/** The change a new edit made (the points are already updated). */
function describe(edit: Edit): DrawingChange {
  switch (edit.kind) {
    case 'add':
      return { kind: 'append', start: edit.start, count: edit.xy.length / 2 };
    case 'move':
      return { kind: 'move', index: edit.index };
    case 'moveMany':
      return { kind: 'moveMany', indices: edit.indices };
    case 'remove':
      return { kind: 'remove', indices: edit.indices };
    case 'replace':
      return { kind: 'replace' };
  }
}

function sameIndices(a: Uint32Array, b: Uint32Array): boolean {
  return a.length === b.length && a.every((v, k) => v === b[k]);
}
