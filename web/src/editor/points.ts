// The drawing's points as one growable interleaved Float64Array [x0, y0, x1, y1, ...],
// so that 1e6 points cost 16 MB and reach the worker in one copy.

export class PointStore {
  private data: Float64Array;
  private size = 0;

  constructor(initial?: ArrayLike<number>) {
    this.data = new Float64Array(Math.max(64, initial?.length ?? 0));
    if (initial) this.append(initial);
  }

  get count(): number {
    return this.size;
  }

  /** A live view of the coordinates (valid until the next edit). */
  view(): Float64Array {
    return this.data.subarray(0, 2 * this.size);
  }

  /** A copy of the coordinates. */
  snapshot(): Float64Array {
    return this.data.slice(0, 2 * this.size);
  }

  x(i: number): number {
    return this.data[2 * i];
  }

  y(i: number): number {
    return this.data[2 * i + 1];
  }

  /** Appends interleaved coordinates (even length). */
  append(xy: ArrayLike<number>): void {
    const count = pairCount(xy);
    this.reserve(this.size + count);
    this.data.set(xy, 2 * this.size);
    this.size += count;
  }

  set(i: number, x: number, y: number): void {
    this.data[2 * i] = x;
    this.data[2 * i + 1] = y;
  }

  /** Drops the points from `count` on. */
  truncate(count: number): void {
    this.size = Math.min(this.size, Math.max(0, count));
  }

  replace(xy: ArrayLike<number>): void {
    this.size = 0;
    this.append(xy);
  }

  /** Replaces the points with `xy` itself, not a copy: the caller gives it up. A million
   * points are 16 MB, and fresh memory is slow to touch on some machines. */
  adopt(xy: Float64Array): void {
    this.size = pairCount(xy);
    this.data = xy;
  }

  /** Removes the points at the given ascending indices; returns their coordinates. */
  removeSorted(indices: Uint32Array): Float64Array {
    const removed = new Float64Array(indices.length * 2);
    let write = 0;
    let k = 0;
    for (let i = 0; i < this.size; ++i) {
      if (k < indices.length && indices[k] === i) {
        removed[2 * k] = this.data[2 * i];
        removed[2 * k + 1] = this.data[2 * i + 1];
        ++k;
        continue;
      }
      this.data[2 * write] = this.data[2 * i];
      this.data[2 * write + 1] = this.data[2 * i + 1];
      ++write;
    }
    this.size = write;
    return removed;
  }

  /** Puts removed points back at their former ascending indices (undo of removeSorted). */
  insertSorted(indices: Uint32Array, xy: Float64Array): void {
    const total = this.size + indices.length;
    this.reserve(total);
    let read = this.size - 1;
    let k = indices.length - 1;
    for (let i = total - 1; i >= 0; --i) {
      if (k >= 0 && indices[k] === i) {
        this.data[2 * i] = xy[2 * k];
        this.data[2 * i + 1] = xy[2 * k + 1];
        --k;
      } else {
        this.data[2 * i] = this.data[2 * read];
        this.data[2 * i + 1] = this.data[2 * read + 1];
        --read;
      }
    }
    this.size = total;
  }

  private reserve(count: number): void {
    if (2 * count <= this.data.length) return;
    const grown = new Float64Array(Math.max(2 * count, this.data.length * 2));
    grown.set(this.data.subarray(0, 2 * this.size));
    this.data = grown;
  }
}

/** How many points interleaved coordinates hold; they must come in pairs. */
function pairCount(xy: ArrayLike<number>): number {
  if (xy.length % 2 !== 0) throw new Error('coordinates must come in x, y pairs');
  return xy.length / 2;
}
