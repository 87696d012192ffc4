// The live result layer: the edges of an incremental session, which names points by
// id, kept as drawing-index pairs in slots a renderer can upload as they are. A change
// touches one slot (removal moves the last slot into the hole), and `dirty` says which
// slots to upload again, so a drag patches a few bytes instead of rebuilding the layer.
import { DirtyRange } from './dirtyRange';

/** Colour class of an edge whose curve is not known yet. */
export const unknownColour = 255;

export class LiveEdges {
  /** Slot k joins drawing indices pairs[2k] and pairs[2k+1]; equal when hidden (a point
   * the drawing no longer has). Valid up to 2 * count. */
  pairs = new Uint32Array(64);
  /** Colour class of slot k (an index into the result palette, or unknownColour). */
  colours = new Uint8Array(32);
  count = 0;
  /** Slots changed since the last frame took them (takeFrameChanges). */
  readonly dirty = new DirtyRange();
  /** Grows on every change (for caches of derived data such as openEnds). */
  version = 0;
  // The points of degree one, kept as edges come and go: an edit costs the edges it
  // changes, not the drawing's size.
  /** Edges at each drawing index (hidden edges have none). */
  private degree = new Uint32Array(0);
  /** The indices of degree one, in no order, and where each is in it, plus one (0: none). */
  private endList = new Uint32Array(64);
  private endCount = 0;
  private endAt = new Uint32Array(0);
  /** No index above this has an edge (a bound: tightened when asked). */
  private top = -1;
  /** Grows whenever the indices of degree one change. */
  private endsVersion = 0;
  private ends: {
    /** Every edge lay below `points`: the list is all ends (see openEnds). */
    complete: boolean;
    version: number;
    endsVersion: number;
    points: number;
    indices: Uint32Array;
  } | null = null;
  /** Scratch for openEnds when some edges lie past the points asked about. */
  private partialDegree = new Uint8Array(0);

  /** Slot k's edge as session ids. */
  private ids = new Uint32Array(64);
  /** Open addressing over id pairs: slot + 1, or 0 for an empty entry. */
  private table = new Int32Array(64);
  /** With trackChanges(): the drawn edges added and removed since takeChanges(), as
   * (index a, index b, colour, +1 | -1) quadruples; null after a change of every slot. */
  private journal: number[] | null = null;
  private tracking = false;

  /** Starts keeping the journal that takeChanges() hands out (for partial redraws). */
  trackChanges(): void {
    this.tracking = true;
    this.journal ??= [];
  }

  /** The edges added and removed since the last call (see `journal`), or null when
   * every slot may have changed (cleared, renumbered, recoloured) or nothing was kept. */
  takeChanges(): number[] | null {
    const out = this.journal;
    this.journal = this.tracking ? [] : null;
    return out;
  }

  clear(): void {
    ++this.version;
    this.journal = null;
    for (let s = 0; s < this.count; ++s) this.unlink(s);
    this.count = 0;
    this.table.fill(0);
    this.dirty.markAll();
  }

  has(a: number, b: number): boolean {
    return this.find(a, b) >= 0;
  }

  /** Adds the edge between ids a < b, drawn between indices ia and ib (-1: hidden). */
  add(a: number, b: number, ia: number, ib: number, colour: number): void {
    if (this.find(a, b) >= 0) return;
    ++this.version;
    if (2 * (this.count + 1) > this.table.length) this.grow();
    const slot = this.count++;
    this.ids[2 * slot] = a;
    this.ids[2 * slot + 1] = b;
    this.setPair(slot, ia, ib);
    this.link(slot);
    this.colours[slot] = colour;
    if (ia >= 0 && ib >= 0 && ia !== ib) this.journal?.push(ia, ib, colour, 1);
    let h = hash(a, b) & (this.table.length - 1);
    while (this.table[h] !== 0) h = (h + 1) & (this.table.length - 1);
    this.table[h] = slot + 1;
    this.dirty.mark(slot);
  }

  /** Removes the edge between ids a < b; false if it is not there. */
  remove(a: number, b: number): boolean {
    const entry = this.find(a, b);
    if (entry < 0) return false;
    const slot = this.table[entry] - 1;
    ++this.version;
    if (this.pairs[2 * slot] !== this.pairs[2 * slot + 1]) {
      this.journal?.push(this.pairs[2 * slot], this.pairs[2 * slot + 1], this.colours[slot], -1);
    }
    this.unlink(slot);
    this.deleteEntry(entry);
    const last = --this.count;
    if (slot !== last) {
      // Move the last slot into the hole and point its table entry at the new place.
      const la = this.ids[2 * last];
      const lb = this.ids[2 * last + 1];
      this.table[this.find(la, lb)] = slot + 1;
      this.ids[2 * slot] = la;
      this.ids[2 * slot + 1] = lb;
      this.pairs[2 * slot] = this.pairs[2 * last];
      this.pairs[2 * slot + 1] = this.pairs[2 * last + 1];
      this.colours[slot] = this.colours[last];
      this.dirty.mark(slot);
    }
    this.dirty.mark(last);
    return true;
  }

  /** Re-derives every slot's indices after the drawing renumbered its points. */
  remap(indexOfId: Int32Array): void {
    ++this.version;
    this.journal = null;
    for (let s = 0; s < this.count; ++s) {
      const a = this.ids[2 * s];
      const b = this.ids[2 * s + 1];
      this.unlink(s);
      this.setPair(
        s,
        a < indexOfId.length ? indexOfId[a] : -1,
        b < indexOfId.length ? indexOfId[b] : -1,
      );
      this.link(s);
    }
    this.dirty.markAll();
  }

  /** Sets every slot's colour from a per-index table (unknownColour past its end). */
  recolour(colourOfIndex: Uint8Array): void {
    this.journal = null;
    for (let s = 0; s < this.count; ++s) {
      this.colours[s] = edgeColour(colourOfIndex, this.pairs[2 * s], this.pairs[2 * s + 1]);
    }
    this.dirty.markAll();
  }

  /** Drawing indices below `points` with exactly one edge there (the ends of open
   * curves), ascending; the same array while they stay the same. */
  openEnds(points: number): Uint32Array {
    while (this.top >= points && this.degree[this.top] === 0) --this.top;
    // Edges past the points asked about (points the drawing just dropped) do not count.
    const complete = this.top < points;
    const cached = this.ends;
    if (
      cached &&
      (complete
        ? cached.complete && cached.endsVersion === this.endsVersion
        : !cached.complete && cached.version === this.version && cached.points === points)
    ) {
      return cached.indices;
    }
    const indices = complete
      ? this.endList.slice(0, this.endCount).sort()
      : this.recountEnds(points);
    this.ends = {
      complete,
      version: this.version,
      endsVersion: this.endsVersion,
      points,
      indices,
    };
    return indices;
  }

  /** openEnds from every edge, for when some lie past `points`. */
  private recountEnds(points: number): Uint32Array {
    if (this.partialDegree.length < points)
      this.partialDegree = new Uint8Array(Math.max(points, 2 * this.partialDegree.length));
    const degree = this.partialDegree;
    degree.fill(0, 0, points);
    for (let k = 0; k < 2 * this.count; k += 2) {
      const a = this.pairs[k];
      const b = this.pairs[k + 1];
      if (a === b || a >= points || b >= points) continue;
      if (degree[a] < 2) ++degree[a];
      if (degree[b] < 2) ++degree[b];
    }
    const out: number[] = [];
    for (let i = 0; i < points; ++i) if (degree[i] === 1) out.push(i);
    return Uint32Array.from(out);
  }

  /** Counts slot s's edge at its two points (none if hidden). */
  private link(s: number): void {
    const a = this.pairs[2 * s];
    const b = this.pairs[2 * s + 1];
    if (a === b) return;
    this.changeDegree(a, 1);
    this.changeDegree(b, 1);
  }

  /** Stops counting slot s's edge (before its pair changes). */
  private unlink(s: number): void {
    const a = this.pairs[2 * s];
    const b = this.pairs[2 * s + 1];
    if (a === b) return;
    this.changeDegree(a, -1);
    this.changeDegree(b, -1);
  }

  private changeDegree(i: number, by: 1 | -1): void {
    if (i >= this.degree.length) {
      const capacity = Math.max(i + 1, 2 * this.degree.length, 64);
      const degree = new Uint32Array(capacity);
      degree.set(this.degree);
      this.degree = degree;
      const endAt = new Uint32Array(capacity);
      endAt.set(this.endAt);
      this.endAt = endAt;
    }
    const before = this.degree[i];
    const after = before + by;
    this.degree[i] = after;
    if (after > 0 && i > this.top) this.top = i;
    if (before === 1) {
      // Out of the list: the last entry takes its place.
      const at = this.endAt[i] - 1;
      const last = this.endList[--this.endCount];
      this.endList[at] = last;
      this.endAt[last] = at + 1;
      this.endAt[i] = 0;
      ++this.endsVersion;
    }
    if (after === 1) {
      if (this.endCount === this.endList.length) {
        const list = new Uint32Array(2 * this.endList.length);
        list.set(this.endList);
        this.endList = list;
      }
      this.endList[this.endCount++] = i;
      this.endAt[i] = this.endCount;
      ++this.endsVersion;
    }
  }

  /** The edges as sorted flat id pairs (for tests and checks). */
  idPairs(): Uint32Array {
    const keys: [number, number][] = [];
    for (let s = 0; s < this.count; ++s) keys.push([this.ids[2 * s], this.ids[2 * s + 1]]);
    keys.sort((p, q) => p[0] - q[0] || p[1] - q[1]);
    return Uint32Array.from(keys.flat());
  }

  private setPair(slot: number, ia: number, ib: number): void {
    const hidden = ia < 0 || ib < 0;
    this.pairs[2 * slot] = hidden ? 0 : ia;
    this.pairs[2 * slot + 1] = hidden ? 0 : ib;
  }

  /** The table entry holding ids (a, b), or -1. */
  private find(a: number, b: number): number {
    const mask = this.table.length - 1;
    for (let h = hash(a, b) & mask; ; h = (h + 1) & mask) {
      const v = this.table[h];
      if (v === 0) return -1;
      if (this.ids[2 * (v - 1)] === a && this.ids[2 * (v - 1) + 1] === b) return h;
    }
  }

  /** Linear-probing deletion without tombstones: later entries of the run shift back. */
  private deleteEntry(entry: number): void {
    const mask = this.table.length - 1;
    let hole = entry;
    this.table[hole] = 0;
    for (let h = (hole + 1) & mask; this.table[h] !== 0; h = (h + 1) & mask) {
      const v = this.table[h];
      const home = hash(this.ids[2 * (v - 1)], this.ids[2 * (v - 1) + 1]) & mask;
      // Move v into the hole unless its home lies cyclically in (hole, h].
      const between = hole <= h ? home > hole && home <= h : home > hole || home <= h;
      if (!between) {
        this.table[hole] = v;
        this.table[h] = 0;
        hole = h;
      }
    }
  }

  private grow(): void {
    const capacity = this.table.length * 2;
    const ids = new Uint32Array(capacity);
    ids.set(this.ids.subarray(0, 2 * this.count));
    this.ids = ids;
    const pairs = new Uint32Array(capacity);
    pairs.set(this.pairs.subarray(0, 2 * this.count));
    this.pairs = pairs;
    const colours = new Uint8Array(capacity / 2);
    colours.set(this.colours.subarray(0, this.count));
    this.colours = colours;
    this.table = new Int32Array(capacity);
    const mask = capacity - 1;
    for (let s = 0; s < this.count; ++s) {
      let h = hash(this.ids[2 * s], this.ids[2 * s + 1]) & mask;
      while (this.table[h] !== 0) h = (h + 1) & mask;
      this.table[h] = s + 1;
    }
    this.dirty.markAll();
  }
}

/** The colour class of an edge between indices ia and ib (-1: gone) from a per-index
 * table: its first point's, else its second's, else unknownColour. */
export function edgeColour(colourOfIndex: Uint8Array, ia: number, ib: number): number {
  if (ia >= 0 && ia < colourOfIndex.length && colourOfIndex[ia] !== unknownColour) {
    return colourOfIndex[ia];
  }
  if (ib >= 0 && ib < colourOfIndex.length) return colourOfIndex[ib];
  return unknownColour;
}

function hash(a: number, b: number): number {
  let h = Math.imul(a, 0x9e3779b1) ^ Math.imul(b ^ (b >>> 16), 0x85ebca77);
  h ^= h >>> 15;
  return Math.imul(h, 0x2c1b3c6d) >>> 0;
}
