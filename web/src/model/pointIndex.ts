// Which point lies under the pointer, without looking at every point: an R-tree (rbush)
// of the points, kept in step with each edit and loaded afresh after a change of (nearly)
// all of them. A query compares the points in a box around the pointer as a scan would.
import RBush, { type BBox } from 'rbush';
import type { Viewport } from './viewport';

/** The points the index follows, read at each change (they are already changed). */
export interface IndexedPoints {
  readonly count: number;
  /** The coordinates as flat x, y (read, never kept). */
  view(): Float64Array;
}

/** Each axis's mapping must be monotonic (an affine map rounded to doubles is);
 * `toWorld` need only be close, as the box it gives is checked on screen. */
export type ScreenMapping = Pick<Viewport, 'toScreenX' | 'toScreenY' | 'toWorld'>;

/** One point: its box is the point itself. */
type Entry = BBox & { index: number };

/** A change of more points than this, and of a quarter of them or more, loads the whole
 * tree again at the next query instead of filing each point. */
const wholesale = 1024;

export class PointIndex {
  private readonly tree = new RBush<Entry>();
  /** Per point its entry; null for a point that is not finite (never filed nor found). */
  private entries: (Entry | null)[] = [];
  /** Load the tree afresh at the next query (changes are not followed until then). */
  private stale = true;

  constructor(private readonly points: IndexedPoints) {}

  /** The index of the point nearest to (sx, sy) within `radius` CSS pixels, or -1; of
   * equally near points the highest. Distances are taken between screen positions as
   * `view` maps them, so the answer is exactly a scan's over all (finite) points. */
  nearest(view: ScreenMapping, sx: number, sy: number, radius: number): number {
    if (Number.isNaN(sx) || Number.isNaN(sy) || Number.isNaN(radius)) return -1;
    if (this.stale || this.entries.length !== this.points.count) this.load();
    // Reaches from a sixteenth of the radius up, so that where points crowd only the few
    // nearest are compared. A point found in reach is the answer: any nearer is inside.
    for (let part = 16; ; part /= 2) {
      const best = this.nearestWithin(view, sx, sy, Math.abs(radius) / part);
      if (best >= 0 || part === 1) return best;
    }
  }

  /** As `nearest`, for a reach no more than the radius. */
  private nearestWithin(view: ScreenMapping, sx: number, sy: number, reach: number): number {
    let bestD = reach * reach;
    const [x0, y0] = view.toWorld(sx - reach, sy - reach);
    const [x1, y1] = view.toWorld(sx + reach, sy + reach);
    const [minX, maxX] = span((x) => view.toScreenX(x), sx, bestD, x0, x1);
    const [minY, maxY] = span((y) => view.toScreenY(y), sy, bestD, y0, y1);
    const xy = this.points.view();
    let best = -1;
    for (const { index: i } of this.tree.search({ minX, minY, maxX, maxY })) {
      const dx = view.toScreenX(xy[2 * i]) - sx;
      const dy = view.toScreenY(xy[2 * i + 1]) - sy;
      const d = dx * dx + dy * dy;
      if (d < bestD || (d === bestD && i > best)) {
        best = i;
        bestD = d;
      }
    }
    return best;
  }

  /** Points [start, start + count) were appended. */
  appended(start: number, count: number): void {
    if (this.stale) return;
    if (start !== this.entries.length || this.isWholesale(count)) return this.replaced();
    this.fileAll(start, start + count);
  }

  /** Point `index` moved. */
  moved(index: number): void {
    if (this.stale) return;
    if (index >= this.entries.length) return this.replaced();
    this.unfile(index);
    this.entries[index] = this.file(index);
  }

  /** The points at these indices moved. */
  movedMany(indices: ArrayLike<number>): void {
    if (this.stale) return;
    if (this.isWholesale(indices.length)) return this.replaced();
    for (let k = 0; k < indices.length; ++k) this.moved(indices[k]);
  }

  /** The points from `count` on were dropped. */
  truncated(count: number): void {
    if (this.stale) return;
    const n = this.entries.length;
    if (count > n || this.isWholesale(n - count)) return this.replaced();
    for (let i = count; i < n; ++i) this.unfile(i);
    this.entries.length = count;
  }

  /** The points at these ascending former indices were deleted; the others moved down. */
  removed(indices: ArrayLike<number>): void {
    if (this.stale || indices.length === 0) return;
    if (this.isWholesale(indices.length)) return this.replaced();
    const { entries } = this;
    let write = indices[0];
    let k = 0;
    for (let read = write; read < entries.length; ++read) {
      if (k < indices.length && indices[k] === read) {
        this.unfile(read);
        ++k;
      } else {
        const entry = (entries[write] = entries[read]);
        if (entry) entry.index = write;
        ++write;
      }
    }
    entries.length = write;
    // Indices out of order or out of range are left unmatched: start afresh then.
    if (k < indices.length) this.replaced();
  }

  /** Points were put back at these ascending new indices; the others moved up. */
  inserted(indices: ArrayLike<number>): void {
    if (this.stale || indices.length === 0) return;
    if (this.isWholesale(indices.length)) return this.replaced();
    const { entries } = this;
    let read = entries.length - 1;
    entries.length += indices.length;
    let k = indices.length - 1;
    for (let write = entries.length - 1; k >= 0 && write >= 0; --write) {
      if (indices[k] === write) {
        entries[write] = this.file(write);
        --k;
      } else {
        const entry = (entries[write] = entries[read--]);
        if (entry) entry.index = write;
      }
    }
    if (k >= 0) this.replaced();
  }

  /** All points were replaced (or the index lost track of them). */
  replaced(): void {
    this.stale = true;
  }

  private isWholesale(count: number): boolean {
    return count > wholesale && 4 * count >= this.entries.length;
  }

  private load(): void {
    this.tree.clear();
    this.entries = [];
    this.fileAll(0, this.points.count);
    this.stale = false;
  }

  /** Files points [start, end), which the entries end just before, in one bulk load. */
  private fileAll(start: number, end: number): void {
    const batch: Entry[] = [];
    for (let i = start; i < end; ++i) {
      const entry = this.entryOf(i);
      this.entries.push(entry);
      if (entry) batch.push(entry);
    }
    this.tree.load(batch);
  }

  /** Files point i on its own, and returns its entry. */
  private file(i: number): Entry | null {
    const entry = this.entryOf(i);
    if (entry) this.tree.insert(entry);
    return entry;
  }

  private entryOf(i: number): Entry | null {
    const xy = this.points.view();
    const x = xy[2 * i];
    const y = xy[2 * i + 1];
    if (!Number.isFinite(x) || !Number.isFinite(y)) return null;
    return { minX: x, minY: y, maxX: x, maxY: y, index: i };
  }

  /** Takes point i out of the tree (which finds it by the box it was filed under). */
  private unfile(i: number): void {
    const entry = this.entries[i];
    if (entry) this.tree.remove(entry);
  }
}

/** The range [lo, hi] on one axis beyond which no point is within reach: widened from
 * the guesses a, b until its ends, as `toScreen` rounds them, lie on either side of
 * `centre` at squared distances above `limit`. The mapping being monotonic, anything
 * beyond an end is farther still by the scan's own sums, so the box loses none it takes. */
function span(
  toScreen: (v: number) => number,
  centre: number,
  limit: number,
  a: number,
  b: number,
): [number, number] {
  let lo = Math.min(a, b);
  let hi = Math.max(a, b);
  if (Number.isNaN(lo) || Number.isNaN(hi)) return [-Infinity, Infinity];
  // A round or two as a rule; the whole axis after a few thousand at most.
  let step = (hi - lo) * 2 ** -20 + (Math.abs(lo) + Math.abs(hi)) * 2 ** -52 + Number.MIN_VALUE;
  for (;;) {
    const dl = toScreen(lo) - centre;
    const dh = toScreen(hi) - centre;
    if (dl * dl > limit && dh * dh > limit && dl < 0 !== dh < 0) return [lo, hi];
    if (lo === -Infinity && hi === Infinity) return [lo, hi];
    lo -= step;
    hi += step;
    step *= 2;
  }
}
