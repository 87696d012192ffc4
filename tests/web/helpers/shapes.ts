// Point-set builders for the web tests: ordered samples, shuffling with a known
// permutation, and ground-truth chain edges.

import { seededRandom } from '../../../web/src/core/random';

export type Pt = [number, number];

export function ellipse(n: number, rx: number, ry: number, cx = 0, cy = 0): Pt[] {
  return Array.from({ length: n }, (_, i) => {
    const t = (2 * Math.PI * i) / n;
    return [cx + rx * Math.cos(t), cy + ry * Math.sin(t)] as Pt;
  });
}

export function circle(n: number, r = 1, cx = 0, cy = 0): Pt[] {
  return ellipse(n, r, r, cx, cy);
}

/** An open arc of the unit circle from angle 0 to `sweep`. */
export function arc(n: number, sweep: number): Pt[] {
  return Array.from({ length: n }, (_, i) => {
    const t = (sweep * i) / (n - 1);
    return [Math.cos(t), Math.sin(t)] as Pt;
  });
}

/** The app's seeded generator, so that failures reproduce. */
export const random = seededRandom;

export interface Shuffled {
  xy: Float64Array;
  /** original[k] = ordered index of the point now at position k. */
  original: number[];
}

export function shuffle(points: Pt[], seed = 7): Shuffled {
  const original = points.map((_, i) => i);
  const rand = random(seed);
  for (let i = original.length - 1; i > 0; --i) {
    const j = Math.floor(rand() * (i + 1));
    [original[i], original[j]] = [original[j], original[i]];
  }
  return { xy: toXY(original.map((i) => points[i])), original };
}

export function toXY(points: Pt[]): Float64Array {
  const xy = new Float64Array(points.length * 2);
  points.forEach(([x, y], i) => {
    xy[2 * i] = x;
    xy[2 * i + 1] = y;
  });
  return xy;
}

/** "i-j" keys (i < j) of consecutive points, plus the closing edge when closed. */
export function chainEdges(n: number, closed: boolean, offset = 0): Set<string> {
  const out = new Set<string>();
  for (let i = 0; i + 1 < n; ++i) out.add(key(offset + i, offset + i + 1));
  if (closed && n > 2) out.add(key(offset, offset + n - 1));
  return out;
}

export function key(a: number, b: number): string {
  return a < b ? `${a}-${b}` : `${b}-${a}`;
}

/** Edge keys of flat pairs, optionally mapped through a permutation. */
export function edgeKeys(edges: Uint32Array, map: (i: number) => number = (i) => i): Set<string> {
  const out = new Set<string>();
  for (let k = 0; k < edges.length; k += 2) out.add(key(map(edges[k]), map(edges[k + 1])));
  return out;
}
