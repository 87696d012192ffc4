// The examples gallery: point sets generated here, each with its ground truth (the
// chains the points were sampled along), one per feature class the app should show.

import { seededRandom } from '../core/random';

export type Feature =
  | 'closed'
  | 'open'
  | 'components'
  | 'corners'
  | 'self-intersection'
  | 'density'
  | 'noise'
  | 'large';

export interface ExampleData {
  xy: Float64Array;
  /** Ground-truth edges as flat pairs of point indices. */
  truth: Uint32Array;
}

export interface Example {
  id: string;
  title: string;
  feature: Feature;
  description: string;
  /** Parameters that suit the example (δ on for open curves). */
  params: Record<string, number>;
  build(): ExampleData;
  /** The same shape with fewer points, for a thumbnail of a large example. */
  preview?: () => ExampleData;
}

type Curve = (t: number) => [number, number];

interface Piece {
  curve: Curve;
  n: number;
  closed: boolean;
  /** Relative sampling density along t (default even in arc length). */
  density?: (t: number) => number;
}

/** n points along the curve, evenly spaced in (density-weighted) arc length, written to
 * `out` from point `at` on. */
function sample(piece: Piece, out: Float64Array, at: number): void {
  // The arc length is tabulated at a few steps per point, but at no more than 2e5 steps:
  // past that, the points of a large piece are placed on the table's chords (within about
  // 1e-9 of the curve at the million-point example) instead of on the curve itself, which
  // keeps that example's build (while the page opens) short.
  const fine = Math.max(2000, Math.min(piece.n * 4, 200_000));
  const onChords = fine < piece.n * 4;
  const weight = new Float64Array(fine + 1);
  const table = onChords ? new Float64Array(2 * (fine + 1)) : null;
  let [px, py] = piece.curve(0);
  if (table) [table[0], table[1]] = [px, py];
  for (let i = 1; i <= fine; ++i) {
    const t = i / fine;
    const [x, y] = piece.curve(t);
    weight[i] = weight[i - 1] + Math.hypot(x - px, y - py) * (piece.density?.(t) ?? 1);
    if (table) [table[2 * i], table[2 * i + 1]] = [x, y];
    px = x;
    py = y;
  }
  const steps = piece.closed ? piece.n : piece.n - 1;
  let j = 0;
  for (let k = 0; k < piece.n; ++k) {
    const o = 2 * (at + k);
    const target = (k / Math.max(1, steps)) * weight[fine];
    while (j < fine - 1 && weight[j + 1] < target) ++j;
    const span = weight[j + 1] - weight[j];
    const f = span > 0 ? (target - weight[j]) / span : 0;
    if (table) {
      out[o] = table[2 * j] + f * (table[2 * j + 2] - table[2 * j]);
      out[o + 1] = table[2 * j + 1] + f * (table[2 * j + 3] - table[2 * j + 1]);
    } else {
      const [x, y] = piece.curve((j + f) / fine);
      out[o] = x;
      out[o + 1] = y;
    }
  }
}

function build(pieces: Piece[], noise = 0, seed = 1): ExampleData {
  const rand = seededRandom(seed);
  const total = pieces.reduce((s, p) => s + p.n, 0);
  const xy = new Float64Array(total * 2);
  const edges = pieces.reduce((s, p) => s + p.n - 1 + (p.closed && p.n > 2 ? 1 : 0), 0);
  const truth = new Uint32Array(2 * edges);
  let offset = 0;
  let e = 0;
  for (const piece of pieces) {
    sample(piece, xy, offset);
    for (let i = 0; i + 1 < piece.n; ++i) {
      truth[e++] = offset + i;
      truth[e++] = offset + i + 1;
    }
    if (piece.closed && piece.n > 2) {
      truth[e++] = offset;
      truth[e++] = offset + piece.n - 1;
    }
    offset += piece.n;
  }
  if (noise > 0) {
    for (let i = 0; i < xy.length; ++i) {
      // Box-Muller gaussian noise.
      const g = Math.sqrt(-2 * Math.log(1 - rand())) * Math.cos(2 * Math.PI * rand());
      xy[i] += noise * g;
    }
  }
  return { xy, truth };
}

const tau = 2 * Math.PI;
const ellipse =
  (rx: number, ry: number, cx = 0, cy = 0): Curve =>
  (t) => [cx + rx * Math.cos(tau * t), cy + ry * Math.sin(tau * t)];
const blob =
  (lobes: number, amount: number, r = 1, cx = 0, cy = 0): Curve =>
  (t) => {
    const a = tau * t;
    const radius = r * (1 + amount * Math.sin(lobes * a));
    return [cx + radius * Math.cos(a), cy + radius * Math.sin(a)];
  };
/** A closed polygon through the given corners, parametrised by t. */
const polygon =
  (corners: [number, number][]): Curve =>
  (t) => {
    const k = corners.length;
    const s = (t % 1) * k;
    const i = Math.floor(s) % k;
    const f = s - Math.floor(s);
    const [ax, ay] = corners[i];
    const [bx, by] = corners[(i + 1) % k];
    return [ax + f * (bx - ax), ay + f * (by - ay)];
  };
const star = (points: number, outer: number, inner: number): [number, number][] =>
  Array.from({ length: 2 * points }, (_, i) => {
    const a = Math.PI / 2 + (Math.PI * i) / points;
    const r = i % 2 === 0 ? outer : inner;
    return [r * Math.cos(a), r * Math.sin(a)] as [number, number];
  });

const withDelta = { delta: 1.8 };

/** A hundred blobs on a 10 × 10 grid, of n points each. */
const hundredCurves = (n: number) =>
  build(
    Array.from({ length: 100 }, (_, k) => ({
      curve: blob(2 + (k % 6), 0.2, 0.4, 1.1 * (k % 10), 1.1 * Math.floor(k / 10)),
      n,
      closed: true,
    })),
  );

export const examples: Example[] = [
  {
    id: 'closed-and-open',
    title: 'Closed and open',
    feature: 'open',
    description: 'A closed blob beside an open wave: δ finds the wave’s two ends.',
    params: withDelta,
    build: () =>
      build([
        { curve: blob(5, 0.2, 1, -1.4, 0), n: 140, closed: true },
        {
          curve: (t) => [0.6 + 2.2 * t, 0.45 * Math.sin(tau * 1.25 * t)],
          n: 70,
          closed: false,
        },
      ]),
  },
  {
    id: 'blob',
    title: 'Closed blob',
    feature: 'closed',
    description: 'One smooth closed curve, evenly sampled.',
    params: withDelta,
    build: () => build([{ curve: blob(5, 0.25), n: 160, closed: true }]),
  },
  {
    id: 'spiral',
    title: 'Open spiral',
    feature: 'open',
    description: 'An open spiral: needs δ to leave its ends open.',
    params: withDelta,
    build: () =>
      build([
        {
          curve: (t) => {
            const a = 3 * Math.PI * t;
            const r = 0.35 + 1.1 * t;
            return [r * Math.cos(a), r * Math.sin(a)];
          },
          n: 150,
          closed: false,
        },
      ]),
  },
  {
    id: 'components',
    title: 'Several components',
    feature: 'components',
    description: 'Four separate closed curves of different sizes.',
    params: withDelta,
    build: () =>
      build([
        { curve: ellipse(1, 1, -1.6, 0.9), n: 90, closed: true },
        { curve: ellipse(0.6, 0.6, 0.6, 1.0), n: 56, closed: true },
        { curve: ellipse(1.3, 0.5, 0.1, -0.9), n: 100, closed: true },
        { curve: blob(3, 0.2, 0.55, 2.1, -0.2), n: 60, closed: true },
      ]),
  },
  {
    id: 'corners',
    title: 'Sharp corners',
    feature: 'corners',
    description: 'A star with sharp corners: where CNCUR cuts across the tips.',
    params: withDelta,
    build: () => build([{ curve: polygon(star(5, 1.3, 0.55)), n: 160, closed: true }]),
  },
  {
    id: 'figure-eight',
    title: 'Self-intersection',
    feature: 'self-intersection',
    description: 'A figure eight crossing itself: the crossing is hard for every algorithm.',
    params: withDelta,
    build: () =>
      build([
        {
          curve: (t) => [1.6 * Math.sin(tau * t), 0.9 * Math.sin(2 * tau * t)],
          n: 180,
          closed: true,
        },
      ]),
  },
  {
    id: 'density',
    title: 'Variable density',
    feature: 'density',
    description: 'A closed curve whose sampling is six times denser on one side.',
    params: withDelta,
    build: () =>
      build([
        {
          curve: ellipse(1.6, 1),
          n: 150,
          closed: true,
          density: (t) => 1 + 2.5 * (1 + Math.cos(tau * t)),
        },
      ]),
  },
  {
    id: 'noise',
    title: 'Noisy circle',
    feature: 'noise',
    description: 'A circle with gaussian noise of 1.5 % of its radius.',
    params: withDelta,
    build: () => build([{ curve: ellipse(1, 1), n: 120, closed: true }], 0.015, 7),
  },
  {
    id: 'hundred-thousand',
    title: '100,000 points',
    feature: 'large',
    description: 'A hundred curves of a thousand points each, to edit live at scale.',
    params: withDelta,
    build: () => hundredCurves(1000),
    preview: () => hundredCurves(40),
  },
  {
    id: 'large',
    title: '1,000,000 points',
    feature: 'large',
    description: 'A million points along a five-lobed curve, to try the app at scale.',
    params: withDelta,
    build: () => build([{ curve: blob(5, 0.25), n: 1_000_000, closed: true }]),
    preview: () => build([{ curve: blob(5, 0.25), n: 2000, closed: true }]),
  },
];

export const defaultExampleId = 'closed-and-open';

export function findExample(id: string): Example | undefined {
  return examples.find((e) => e.id === id);
}
