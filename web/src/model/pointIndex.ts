// Which point lies under the pointer, without looking at every point: an R-tree (rbush)
// of the points, kept in step with each edit and loaded afresh after a change of (nearly)
// all of them. A query takes the points nearest first (rbush-knn) and compares them as a
// scan would, until no point left can be as near on screen as the best one found.
import RBush, { type BBox } from 'rbush';
import knn from 'rbush-knn';
import type { Viewport } from './viewport';

/** The points the index follows, read at each change (they are already changed). */
export interface IndexedPoints {
  readonly count: number;
  /** The coordinates as flat x, y (read, never kept). */
  view(): Float64Array;
}

/** The view's mapping, screen = (x * scale + offsetX, -y * scale + offsetY), one scale on
 * both axes (as Viewport computes it): world distance orders points as the screen does,
 * up to rounding. */
export type ScreenMapping = Pick<
  Viewport,
  'scale' | 'offsetX' | 'offsetY' | 'toScreenX' | 'toScreenY'
>;

/** One point: its box is the point itself. */
type Entry = BBox & { index: number };

/** A change of more points than this, and of a quarter of them or more, loads the whole
 * tree again at the next query instead of filing each point. */
const wholesale = 1024;

/** Relative rounding allowed for in a query's reach: far above the few units in the last
 * place (2^-53 each) that the sums can lose, and still far below anything on screen. */
const margin = 2 ** -40;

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
    // The points come nearest first in the world from the pointer's world position, and
    // are compared on screen as a scan does, until the next one lies beyond the world
    // reach of the best screen distance so far, rounding allowed for.
    const scale = Math.abs(view.scale);
    const cx = (sx - view.offsetX) / view.scale;
    const cy = -(sy - view.offsetY) / view.scale;
    // What the screen sums can be off by, in pixels (a generous bound: a few units of
    // rounding of the largest magnitudes they meet), and the centre by, in world units.
    // A centre off the doubles leaves the reach unbounded: a scan, from the origin.
    const centred = Number.isFinite(cx) && Number.isFinite(cy);
    const slack = centred
      ? margin *
        (scale * (Math.abs(cx) + Math.abs(cy)) +
          Math.abs(view.offsetX) +
          Math.abs(view.offsetY) +
          Math.abs(sx) +
          Math.abs(sy))
      : Infinity;
    const off = centred ? margin * (Math.abs(cx) + Math.abs(cy)) : 0;
    /** The squared world distance (as the search sums it) beyond which every point is
     * farther than `d` on screen (as the scan sums it). */
    const reach = (d: number): number => {
      const r = ((Math.sqrt(d) + slack) * (1 + margin)) / scale + off;
      return r * r * (1 + margin);
    };
    const xy = this.points.view();
    let best = -1;
    let bestD = radius * radius;
    let reachD = reach(bestD);
    const fromX = centred ? cx : 0;
    const fromY = centred ? cy : 0;
    knn(this.tree, fromX, fromY, 1, ({ minX, minY, index: i }) => {
      // The search's own sums, by which no later point is nearer: the first point
      // beyond reach ends it.
      const ex = minX - fromX;
      const ey = minY - fromY;
      if (ex * ex + ey * ey > reachD) return true;
      const dx = view.toScreenX(xy[2 * i]) - sx;
      const dy = view.toScreenY(xy[2 * i + 1]) - sy;
      const d = dx * dx + dy * dy;
      if (d < bestD || (d === bestD && i > best)) {
        if (d < bestD) reachD = reach(d);
        best = i;
        bestD = d;
      }
      return false;
    });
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
