// How a reconstruction's edges differ from the ground truth's, edge by edge: the ones
// both have (correct), the truth's the result lacks (missing) and the result's the truth
// lacks (extra). The edges are compared as the core's metrics compare them, so these
// sets have the sizes of the score's matched, truth-minus-matched and edges-minus-matched
// counts: each point stands for the first point at the same coordinates, and an edge is
// an unordered pair, counted once.

export interface EdgeErrors {
  /** Flat pairs of point indices, each pair ascending. */
  correct: Uint32Array;
  missing: Uint32Array;
  extra: Uint32Array;
}

/** Splits `edges` (the result's) and `truth` (flat pairs over the same `xy` points) into
 * correct, missing and extra edges. `mayHaveDuplicates` false skips the search for points
 * at equal coordinates (the core reports whether it merged any). Linear in the points and
 * edges (adjacency lists, no sort): a million-point drawing takes milliseconds. */
export function classifyEdges(
  xy: Float64Array,
  edges: Uint32Array,
  truth: Uint32Array,
  mayHaveDuplicates = true,
): EdgeErrors {
  const count = xy.length / 2;
  const first = mayHaveDuplicates ? firstOccurrences(xy) : null;
  const mine = new Adjacency(edges, first, count);
  const theirs = new Adjacency(truth, first, count);
  const matched = new Uint8Array(theirs.size);
  // Typed arrays of the largest size each can reach, cut to length at the end.
  const correct = new Uint32Array(2 * Math.min(mine.size, theirs.size));
  const extra = new Uint32Array(2 * mine.size);
  const missing = new Uint32Array(2 * theirs.size);
  let nc = 0;
  let ne = 0;
  let nm = 0;
  for (let a = 0; a < count; ++a) {
    for (let k = mine.start[a]; k < mine.end[a]; ++k) {
      const b = mine.other[k];
      const t = theirs.find(a, b);
      if (t >= 0) {
        matched[t] = 1;
        correct[nc++] = a;
        correct[nc++] = b;
      } else {
        extra[ne++] = a;
        extra[ne++] = b;
      }
    }
  }
  for (let a = 0; a < count; ++a) {
    for (let k = theirs.start[a]; k < theirs.end[a]; ++k) {
      if (matched[k]) continue;
      missing[nm++] = a;
      missing[nm++] = theirs.other[k];
    }
  }
  return {
    correct: correct.slice(0, nc),
    missing: missing.slice(0, nm),
    extra: extra.slice(0, ne),
  };
}

/** Distinct edges a < b (after mapping through `first`), listed under their smaller
 * end: the entries start[a] .. end[a] of `other` hold the b's. Loops and edges past the
 * points are left out. */
class Adjacency {
  readonly start: Uint32Array;
  readonly end: Uint32Array;
  readonly other: Uint32Array;
  readonly size: number;

  constructor(edges: Uint32Array, first: Uint32Array | null, count: number) {
    // The smaller and larger end of each edge, or equal ends for one left out.
    const m = edges.length >> 1;
    const low = new Uint32Array(m);
    const high = new Uint32Array(m);
    const start = new Uint32Array(count + 1);
    for (let e = 0; e < m; ++e) {
      let a = edges[2 * e];
      let b = edges[2 * e + 1];
      if (a >= count || b >= count) continue;
      if (first) {
        a = first[a];
        b = first[b];
      }
      if (a === b) continue;
      low[e] = a < b ? a : b;
      high[e] = a < b ? b : a;
      ++start[low[e] + 1];
    }
    for (let a = 0; a < count; ++a) start[a + 1] += start[a];
    this.start = start;
    this.end = start.slice(0, count);
    this.other = new Uint32Array(start[count]);
    for (let e = 0; e < m; ++e) {
      const a = low[e];
      const b = high[e];
      // A repeated edge is kept once.
      if (a !== b && this.find(a, b) < 0) this.other[this.end[a]++] = b;
    }
    this.size = start[count];
  }

  /** The entry of edge (a, b), a < b, or -1. */
  find(a: number, b: number): number {
    for (let k = this.start[a]; k < this.end[a]; ++k) if (this.other[k] === b) return k;
    return -1;
  }
}

/** Each point's index, or that of the first point at the same coordinates (as numbers:
 * 0 and -0 are the same); null when all points differ. An open-addressing hash table on
 * typed arrays, linear in the points. */
function firstOccurrences(xy: Float64Array): Uint32Array | null {
  const count = xy.length / 2;
  let size = 1;
  while (size < 2 * count) size *= 2;
  const table = new Int32Array(size).fill(-1);
  const bits = new Float64Array(1);
  const words = new Uint32Array(bits.buffer);
  const hashOf = (v: number) => {
    bits[0] = v === 0 ? 0 : v;
    return Math.imul(words[0] ^ Math.imul(words[1], 0x9e3779b1), 0x85ebca6b);
  };
  const first = new Uint32Array(count);
  let any = false;
  for (let k = 0; k < count; ++k) {
    const x = xy[2 * k];
    const y = xy[2 * k + 1];
    let slot = (hashOf(x) ^ Math.imul(hashOf(y), 0xc2b2ae35)) & (size - 1);
    first[k] = k;
    for (;;) {
      const j = table[slot];
      if (j < 0) {
        table[slot] = k;
        break;
      }
      if (xy[2 * j] === x && xy[2 * j + 1] === y) {
        first[k] = j;
        any = true;
        break;
      }
      slot = (slot + 1) & (size - 1);
    }
  }
  return any ? first : null;
}
