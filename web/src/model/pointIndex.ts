// Which point lies under the pointer, without looking at every point: a k-d tree over the
// drawing's points whose leaves hold small buckets of indices. It follows each edit as it
// happens (an added or moved point is filed again, a removal renumbers), rebuilds a
// subtree that edits left lopsided, and rebuilds itself at the next query after a change
// of (nearly) everything. A query then costs about the tree's depth plus the points near
// the pointer, whatever the drawing's size or the spread of its coordinates.
import type { Viewport } from './viewport';

/** The points the index follows, read at each change (they are already changed). */
export interface IndexedPoints {
  readonly count: number;
  /** The coordinates as flat x, y (read, never kept). */
  view(): Float64Array;
}

export type ScreenMapping = Pick<Viewport, 'toScreenX' | 'toScreenY'>;

/** Points per leaf when a subtree is built. */
const leafSize = 16;
/** A leaf whose bucket grows past this is split. */
const maxBucket = 2 * leafSize;
/** A subtree one of whose halves holds more than this share of its points is rebuilt. */
const maxShare = 0.75;
/** Subtrees smaller than this are left as they are (a leaf split is enough there). */
const minRebalance = 4 * leafSize;
/** A change of more points than this, and of a quarter of them or more, rebuilds
 * the whole tree at the next query instead of filing each point. */
const wholesale = 1024;

export class PointIndex {
  private readonly points: IndexedPoints;
  // Nodes, each with the box of every point ever filed under it since it was built (boxes
  // grow as points arrive and are not shrunk as they leave: still a bound, just looser).
  private nodes = 0;
  private minX = new Float64Array(0);
  private minY = new Float64Array(0);
  private maxX = new Float64Array(0);
  private maxY = new Float64Array(0);
  /** Inner node: a new point goes low when its coordinate on the axis is below this. */
  private split = new Float64Array(0);
  private onY = new Uint8Array(0);
  /** Children of an inner node; -1 for a leaf. */
  private low = new Int32Array(0);
  private high = new Int32Array(0);
  private parent = new Int32Array(0);
  /** Points in the subtree. */
  private size = new Int32Array(0);
  private buckets: number[][] = [];
  /** Nodes left behind by subtree rebuilds, for the next ones to reuse. */
  private free: number[] = [];
  // Per point: its leaf (-1: not filed, as a point with a coordinate that is not finite,
  // which no query can find) and its place in the leaf's bucket.
  private leafOf = new Int32Array(0);
  private slotOf = new Int32Array(0);
  /** How many points the tree follows. */
  private known = 0;
  /** Rebuild at the next query (changes are not followed until then). */
  private stale = true;
  /** Points filed and unfiled since the last build (a rebuild past `known` of them keeps
   * boxes tight at an amortized cost per change). */
  private churn = 0;
  private readonly path: number[] = [];
  private readonly stack: number[] = [];
  private readonly reaches: number[] = [];

  constructor(points: IndexedPoints) {
    this.points = points;
  }

  /**
   * The index of the point nearest to (sx, sy) on screen within `radius` CSS pixels, or
   * -1; of equally near points, the one with the highest index. Distances are taken
   * between screen positions as `view` maps them, so for a finite radius the answer is
   * exactly that of a scan over all points.
   */
  nearest(view: ScreenMapping, sx: number, sy: number, radius: number): number {
    this.refresh();
    const { stack, reaches } = this;
    const xy = this.points.view();
    let best = -1;
    let bestD = radius * radius;
    stack.length = 0;
    reaches.length = 0;
    stack.push(0);
    reaches.push(this.reach(0, view, sx, sy));
    while (stack.length > 0) {
      const node = stack.pop()!;
      // A box whose nearest point is as far as the best may still hold a tie.
      if (reaches.pop()! > bestD) continue;
      if (this.low[node] < 0) {
        for (const i of this.buckets[node]) {
          const dx = view.toScreenX(xy[2 * i]) - sx;
          const dy = view.toScreenY(xy[2 * i + 1]) - sy;
          const d = dx * dx + dy * dy;
          if (d < bestD || (d === bestD && i > best)) {
            best = i;
            bestD = d;
          }
        }
        continue;
      }
      const a = this.low[node];
      const b = this.high[node];
      const ra = this.reach(a, view, sx, sy);
      const rb = this.reach(b, view, sx, sy);
      // The nearer child goes on top, so that the best distance shrinks early.
      if (ra <= rb) {
        this.push(b, rb, bestD);
        this.push(a, ra, bestD);
      } else {
        this.push(a, ra, bestD);
        this.push(b, rb, bestD);
      }
    }
    return best;
  }

  private push(node: number, reach: number, bestD: number): void {
    if (reach > bestD) return;
    this.stack.push(node);
    this.reaches.push(reach);
  }

  /** Points [start, start + count) were appended. */
  appended(start: number, count: number): void {
    if (this.stale) return;
    if (start !== this.known || this.isWholesale(count)) {
      this.stale = true;
      return;
    }
    this.reserve(start + count);
    this.known = start + count;
    for (let i = start; i < start + count; ++i) this.file(i);
  }

  /** Point `index` moved. */
  moved(index: number): void {
    if (this.stale) return;
    if (index >= this.known) {
      this.stale = true;
      return;
    }
    this.unfile(index);
    this.file(index);
  }

  /** The points at these indices moved. */
  movedMany(indices: ArrayLike<number>): void {
    if (this.stale) return;
    if (this.isWholesale(indices.length)) {
      this.stale = true;
      return;
    }
    for (let k = 0; k < indices.length; ++k) this.moved(indices[k]);
  }

  /** The points from `count` on were dropped. */
  truncated(count: number): void {
    if (this.stale) return;
    if (count > this.known) {
      this.stale = true;
      return;
    }
    for (let i = count; i < this.known; ++i) this.unfile(i);
    this.known = count;
  }

  /** The points at these ascending former indices were deleted; the others moved down. */
  removed(indices: ArrayLike<number>): void {
    if (this.stale || indices.length === 0) return;
    if (!ascending(indices, this.known)) {
      this.stale = true;
      return;
    }
    for (let k = 0; k < indices.length; ++k) this.unfile(indices[k]);
    let k = 0;
    let write = indices[0];
    for (let read = indices[0]; read < this.known; ++read) {
      if (k < indices.length && indices[k] === read) ++k;
      else this.renumber(read, write++);
    }
    this.known -= indices.length;
  }

  /** Points were put back at these ascending new indices; the others moved up. */
  inserted(indices: ArrayLike<number>): void {
    if (this.stale || indices.length === 0) return;
    const total = this.known + indices.length;
    if (!ascending(indices, total)) {
      this.stale = true;
      return;
    }
    this.reserve(total);
    let read = this.known - 1;
    for (let i = total - 1, k = indices.length - 1; k >= 0; --i) {
      if (indices[k] === i) {
        this.leafOf[i] = -1;
        --k;
      } else {
        this.renumber(read--, i);
      }
    }
    this.known = total;
    for (let k = 0; k < indices.length; ++k) this.file(indices[k]);
  }

  /** All points were replaced. */
  replaced(): void {
    this.stale = true;
  }

  private isWholesale(count: number): boolean {
    return count > wholesale && 4 * count >= this.known;
  }

  /** Builds the tree again if it no longer follows the points or has worn loose. */
  private refresh(): void {
    if (this.stale || this.known !== this.points.count || this.churn > this.known + wholesale) {
      this.build();
    }
  }

  private build(): void {
    const n = this.points.count;
    this.nodes = 0;
    this.free = [];
    this.churn = 0;
    this.buckets = [];
    this.reserve(n);
    this.known = n;
    const xy = this.points.view();
    const ids = new Uint32Array(n);
    let m = 0;
    for (let i = 0; i < n; ++i) {
      this.leafOf[i] = -1;
      if (Number.isFinite(xy[2 * i]) && Number.isFinite(xy[2 * i + 1])) ids[m++] = i;
    }
    this.buildTree(this.allocate(), ids.subarray(0, m), -1);
    this.stale = false;
  }

  /** Makes `node` (whose parent is `up`) the root of a subtree over `ids`. */
  private buildTree(node: number, ids: Uint32Array, up: number): void {
    // The coordinates in the order of `ids`, reordered with them: a build then reads
    // memory in order, not by index.
    const xy = this.points.view();
    const at = new Float64Array(2 * ids.length);
    for (let k = 0; k < ids.length; ++k) {
      at[2 * k] = xy[2 * ids[k]];
      at[2 * k + 1] = xy[2 * ids[k] + 1];
    }
    const box = boxOf(at, 0, ids.length);
    this.buildNode(at, node, ids, 0, ids.length, up, box);
  }

  /** Makes `node` the root of a subtree over ids[lo, hi), whose coordinates `at` holds
   * at 2k, 2k + 1 and which lie in `region` [minX, minY, maxX, maxY]: splits choose
   * their axis by the region's shape, and boxes are gathered from the leaves up. */
  private buildNode(
    at: Float64Array,
    node: number,
    ids: Uint32Array,
    lo: number,
    hi: number,
    up: number,
    region: number[],
  ): void {
    this.parent[node] = up;
    this.size[node] = hi - lo;
    if (hi - lo <= leafSize) {
      const [minX, minY, maxX, maxY] = boxOf(at, lo, hi);
      this.setBox(node, minX, minY, maxX, maxY);
      this.low[node] = -1;
      this.high[node] = -1;
      const bucket: number[] = [];
      for (let k = lo; k < hi; ++k) {
        this.leafOf[ids[k]] = node;
        this.slotOf[ids[k]] = k - lo;
        bucket.push(ids[k]);
      }
      this.buckets[node] = bucket;
      return;
    }
    const axis = region[3] - region[1] > region[2] - region[0] ? 1 : 0;
    const [split, pivot] = splitAt(at, axis, ids, lo, hi);
    this.onY[node] = axis;
    this.split[node] = pivot;
    this.buckets[node] = [];
    const a = this.allocate();
    const b = this.allocate();
    this.low[node] = a;
    this.high[node] = b;
    const lowRegion = region.slice();
    const highRegion = region.slice();
    lowRegion[axis + 2] = pivot;
    highRegion[axis] = pivot;
    this.buildNode(at, a, ids, lo, split, node, lowRegion);
    this.buildNode(at, b, ids, split, hi, node, highRegion);
    this.setBox(
      node,
      Math.min(this.minX[a], this.minX[b]),
      Math.min(this.minY[a], this.minY[b]),
      Math.max(this.maxX[a], this.maxX[b]),
      Math.max(this.maxY[a], this.maxY[b]),
    );
  }

  private setBox(node: number, minX: number, minY: number, maxX: number, maxY: number): void {
    this.minX[node] = minX;
    this.minY[node] = minY;
    this.maxX[node] = maxX;
    this.maxY[node] = maxY;
  }

  /** Files point i under the leaf its position routes it to. */
  private file(i: number): void {
    const xy = this.points.view();
    const x = xy[2 * i];
    const y = xy[2 * i + 1];
    this.leafOf[i] = -1;
    if (!Number.isFinite(x) || !Number.isFinite(y)) return;
    ++this.churn;
    const path = this.path;
    path.length = 0;
    let node = 0;
    for (;;) {
      path.push(node);
      if (x < this.minX[node]) this.minX[node] = x;
      if (x > this.maxX[node]) this.maxX[node] = x;
      if (y < this.minY[node]) this.minY[node] = y;
      if (y > this.maxY[node]) this.maxY[node] = y;
      ++this.size[node];
      if (this.low[node] < 0) break;
      node = (this.onY[node] ? y : x) < this.split[node] ? this.low[node] : this.high[node];
    }
    const bucket = this.buckets[node];
    this.leafOf[i] = node;
    this.slotOf[i] = bucket.length;
    bucket.push(i);
    // The highest subtree on the way that became lopsided is rebuilt, or else the leaf
    // if it overflowed, so that the depth stays logarithmic however the points arrive.
    for (const v of path) {
      if (this.low[v] < 0 || this.size[v] < minRebalance) break;
      if (Math.max(this.size[this.low[v]], this.size[this.high[v]]) > maxShare * this.size[v]) {
        this.rebuild(v);
        return;
      }
    }
    if (bucket.length > maxBucket) this.rebuild(node);
  }

  private unfile(i: number): void {
    const leaf = this.leafOf[i];
    if (leaf < 0) return;
    ++this.churn;
    const bucket = this.buckets[leaf];
    const slot = this.slotOf[i];
    const last = bucket.pop()!;
    if (last !== i) {
      bucket[slot] = last;
      this.slotOf[last] = slot;
    }
    this.leafOf[i] = -1;
    for (let v = leaf; v >= 0; v = this.parent[v]) --this.size[v];
  }

  /** Point `from` is now called `to`. */
  private renumber(from: number, to: number): void {
    const leaf = this.leafOf[from];
    this.leafOf[to] = leaf;
    this.slotOf[to] = this.slotOf[from];
    if (leaf >= 0) this.buckets[leaf][this.slotOf[to]] = to;
  }

  /** Builds the subtree at `node` again from the points under it. */
  private rebuild(node: number): void {
    const ids: number[] = [];
    const pending = [node];
    while (pending.length > 0) {
      const v = pending.pop()!;
      if (this.low[v] < 0) {
        for (const i of this.buckets[v]) ids.push(i);
      } else {
        pending.push(this.low[v], this.high[v]);
      }
      if (v !== node) {
        this.buckets[v] = [];
        this.free.push(v);
      }
    }
    this.buildTree(node, Uint32Array.from(ids), this.parent[node]);
  }

  /** The squared screen distance from (sx, sy) to the node's box, a lower bound of every
   * point's under it as `nearest` computes them: rounding is monotonic, so the screen
   * positions of the box's corners bound those of the points inside. */
  private reach(node: number, view: ScreenMapping, sx: number, sy: number): number {
    const x0 = view.toScreenX(this.minX[node]);
    const x1 = view.toScreenX(this.maxX[node]);
    const y0 = view.toScreenY(this.minY[node]);
    const y1 = view.toScreenY(this.maxY[node]);
    const left = Math.min(x0, x1);
    const right = Math.max(x0, x1);
    const top = Math.min(y0, y1);
    const bottom = Math.max(y0, y1);
    const dx = left > sx ? left - sx : sx > right ? sx - right : 0;
    const dy = top > sy ? top - sy : sy > bottom ? sy - bottom : 0;
    return dx * dx + dy * dy;
  }

  private allocate(): number {
    const reused = this.free.pop();
    if (reused !== undefined) return reused;
    if (this.nodes === this.low.length) {
      const capacity = Math.max(64, 2 * this.nodes);
      const grow64 = (a: Float64Array) => {
        const b = new Float64Array(capacity);
        b.set(a);
        return b;
      };
      const grow32 = (a: Int32Array) => {
        const b = new Int32Array(capacity);
        b.set(a);
        return b;
      };
      this.minX = grow64(this.minX);
      this.minY = grow64(this.minY);
      this.maxX = grow64(this.maxX);
      this.maxY = grow64(this.maxY);
      this.split = grow64(this.split);
      const onY = new Uint8Array(capacity);
      onY.set(this.onY);
      this.onY = onY;
      this.low = grow32(this.low);
      this.high = grow32(this.high);
      this.parent = grow32(this.parent);
      this.size = grow32(this.size);
    }
    return this.nodes++;
  }

  /** Room for `count` points' per-point data. */
  private reserve(count: number): void {
    if (count <= this.leafOf.length) return;
    const capacity = Math.max(count, 2 * this.leafOf.length, 64);
    const leafOf = new Int32Array(capacity);
    leafOf.set(this.leafOf);
    this.leafOf = leafOf;
    const slotOf = new Int32Array(capacity);
    slotOf.set(this.slotOf);
    this.slotOf = slotOf;
  }
}

/** Whether `indices` ascend strictly and stay below `limit`. */
function ascending(indices: ArrayLike<number>, limit: number): boolean {
  for (let k = 0; k < indices.length; ++k) {
    if (indices[k] >= limit || (k > 0 && indices[k] <= indices[k - 1])) return false;
  }
  return true;
}

/** The box [minX, minY, maxX, maxY] of the points at [lo, hi) of `at` (flat x, y). */
function boxOf(at: Float64Array, lo: number, hi: number): number[] {
  let minX = Infinity;
  let minY = Infinity;
  let maxX = -Infinity;
  let maxY = -Infinity;
  for (let k = lo; k < hi; ++k) {
    const x = at[2 * k];
    const y = at[2 * k + 1];
    if (x < minX) minX = x;
    if (x > maxX) maxX = x;
    if (y < minY) minY = y;
    if (y > maxY) maxY = y;
  }
  return [minX, minY, maxX, maxY];
}

/** Scratch for splitAt. */
const sample = new Float64Array(63);

/** Splits ids[lo, hi) (more than a leaf's worth), with their coordinates in `at`, about
 * the median of a sample on `axis` (0: x, 1: y): returns [s, p], lo < s < hi, such that
 * none before s lies above p on the axis and none from s on below it. A sample's median
 * keeps the halves near even at one pass per level, where an exact median costs several. */
function splitAt(
  at: Float64Array,
  axis: number,
  ids: Uint32Array,
  lo: number,
  hi: number,
): [number, number] {
  // Evenly spaced samples, more for the few large subtrees where balance matters most,
  // sorted by insertion (small, and no allocation per node).
  const count = hi - lo;
  const size = count >= 4096 ? sample.length : 15;
  for (let s = 0; s < size; ++s) {
    const v = at[2 * (lo + Math.floor((count * (2 * s + 1)) / (2 * size))) + axis];
    let t = s;
    for (; t > 0 && sample[t - 1] > v; --t) sample[t] = sample[t - 1];
    sample[t] = v;
  }
  const pivot = sample[size >> 1];
  // Hoare's partition: [lo, j] holds no coordinate above the pivot, [i, hi) none below,
  // and what lies between equals it. The pivot is one of the coordinates, so the first
  // swap happens and lo <= j, i < hi after it.
  let i = lo;
  let j = hi - 1;
  while (i <= j) {
    while (at[2 * i + axis] < pivot) ++i;
    while (at[2 * j + axis] > pivot) --j;
    if (i <= j) {
      const id = ids[i];
      ids[i] = ids[j];
      ids[j] = id;
      const x = at[2 * i];
      const y = at[2 * i + 1];
      at[2 * i] = at[2 * j];
      at[2 * i + 1] = at[2 * j + 1];
      at[2 * j] = x;
      at[2 * j + 1] = y;
      ++i;
      --j;
    }
  }
  // Anywhere in [j + 1, i] splits correctly; nearest the middle keeps the tree even. The
  // first swap moved j below hi - 1 and i above lo, and the middle is inside.
  return [Math.min(i, Math.max(j + 1, (lo + hi) >>> 1)), pivot];
}
