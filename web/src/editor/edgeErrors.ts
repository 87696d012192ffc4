// How a reconstruction's edges differ from the ground truth's, edge by edge: the ones
// both have (correct), the truth's the result lacks (missing) and the result's the truth
// lacks (extra). The edges are compared as the core's metrics compare them, so these
// sets have the sizes of the score's matched, truth-minus-matched and edges-minus-matched
// counts: each point stands for the first point at the same coordinates, and an edge is
// an unordered pair, counted once.

export interface EdgeErrors {
  /** Flat pairs of point indices, each pair ascending, sorted. */
  correct: Uint32Array;
  missing: Uint32Array;
  extra: Uint32Array;
}

/** Splits `edges` (the result's) and `truth` (flat pairs over the same `xy` points) into
 * correct, missing and extra edges. `mayHaveDuplicates` false skips the search for points
 * at equal coordinates (the core reports whether it merged any). */
export function classifyEdges(
  xy: Float64Array,
  edges: Uint32Array,
  truth: Uint32Array,
  mayHaveDuplicates = true,
): EdgeErrors {
  const count = xy.length / 2;
  const first = mayHaveDuplicates ? firstOccurrences(xy) : null;
  const mine = canonical(edges, first, count);
  const theirs = canonical(truth, first, count);
  const correct: number[] = [];
  const missing: number[] = [];
  const extra: number[] = [];
  // Both lists are sorted: one merge pass.
  let i = 0;
  let j = 0;
  while (i < mine.length || j < theirs.length) {
    if (j >= theirs.length || (i < mine.length && mine[i] < theirs[j])) extra.push(mine[i++]);
    else if (i >= mine.length || theirs[j] < mine[i]) missing.push(theirs[j++]);
    else {
      correct.push(mine[i++]);
      ++j;
    }
  }
  return {
    correct: unpack(correct, count),
    missing: unpack(missing, count),
    extra: unpack(extra, count),
  };
}

/** Each point's index, or that of the first point at the same coordinates. */
function firstOccurrences(xy: Float64Array): Uint32Array | null {
  const count = xy.length / 2;
  const first = new Uint32Array(count);
  const seen = new Map<number, Map<number, number>>();
  let any = false;
  for (let k = 0; k < count; ++k) {
    const x = xy[2 * k];
    const y = xy[2 * k + 1];
    let column = seen.get(x);
    if (!column) seen.set(x, (column = new Map<number, number>()));
    const earlier = column.get(y);
    if (earlier === undefined) {
      column.set(y, k);
      first[k] = k;
    } else {
      first[k] = earlier;
      any = true;
    }
  }
  return any ? first : null;
}

/** Edges as sorted, distinct keys a * count + b (a < b), loops and edges past the points
 * dropped. Keys stay exact doubles below 2^53, far past any drawing's size squared. */
function canonical(edges: Uint32Array, first: Uint32Array | null, count: number): Float64Array {
  const keys: number[] = [];
  for (let k = 0; k + 1 < edges.length; k += 2) {
    let a = edges[k];
    let b = edges[k + 1];
    if (a >= count || b >= count) continue;
    if (first) {
      a = first[a];
      b = first[b];
    }
    if (a === b) continue;
    keys.push(a < b ? a * count + b : b * count + a);
  }
  const sorted = Float64Array.from(keys).sort();
  let n = 0;
  for (let k = 0; k < sorted.length; ++k)
    if (k === 0 || sorted[k] !== sorted[k - 1]) sorted[n++] = sorted[k];
  return sorted.subarray(0, n);
}

function unpack(keys: number[], count: number): Uint32Array {
  const out = new Uint32Array(2 * keys.length);
  keys.forEach((key, k) => {
    const a = Math.floor(key / count);
    out[2 * k] = a;
    out[2 * k + 1] = key - a * count;
  });
  return out;
}
