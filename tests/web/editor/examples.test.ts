// The gallery: every feature class is covered, ground truth is well formed, and the
// examples of curves CNCUR handles are reconstructed to their ground truth.
import { beforeAll, describe, expect, it } from 'vitest';
import type { Engine } from '../../../web/src/core/engine';
import {
  defaultExampleId,
  examples,
  findExample,
  type ExampleData,
} from '../../../web/src/editor/examples';
import { edgeKeys } from '../helpers/shapes';
import { loadEngine } from '../helpers/wasmModule';

let engine: Engine;
beforeAll(async () => {
  engine = await loadEngine();
});

const small = examples.filter((e) => e.feature !== 'large');

describe('examples gallery', () => {
  it('covers every feature class, and the default is one of them', () => {
    const features = new Set(examples.map((e) => e.feature));
    for (const f of [
      'closed',
      'open',
      'components',
      'corners',
      'self-intersection',
      'density',
      'noise',
    ]) {
      expect(features).toContain(f);
    }
    expect(findExample(defaultExampleId)).toBeDefined();
    expect(new Set(examples.map((e) => e.id)).size).toBe(examples.length);
  });

  for (const ex of small) {
    it(`${ex.id}: ground truth refers to its points, each of degree at most 2`, () => {
      const { xy, truth } = ex.build();
      const n = xy.length / 2;
      expect(xy.every(Number.isFinite)).toBe(true);
      const degree = new Uint32Array(n);
      for (const i of truth) {
        expect(i).toBeLessThan(n);
        ++degree[i];
      }
      expect(Math.max(...degree)).toBeLessThanOrEqual(2);
    });
  }

  for (const id of ['closed-and-open', 'blob', 'spiral', 'components', 'density']) {
    it(`${id}: CNCUR with the example's δ finds exactly the ground truth`, () => {
      const ex = findExample(id)!;
      const { xy, truth } = ex.build();
      const r = engine.reconstruct(xy, { algorithm: 'cncur', params: ex.params });
      expect(edgeKeys(r.edges)).toEqual(edgeKeys(truth));
    });
  }

  it('hundred-thousand: CNCUR finds its hundred closed curves exactly', () => {
    const ex = findExample('hundred-thousand')!;
    const { xy, truth } = ex.build();
    expect(xy.length).toBe(200_000);
    const r = engine.reconstruct(xy, { algorithm: 'cncur', params: ex.params });
    expect(r.polylines.filter((p) => p.closed).length).toBe(100);
    expect(edgeKeys(r.edges)).toEqual(edgeKeys(truth));
  });
});

/** How many times each point is an end of a truth edge. */
function degrees({ xy, truth }: { xy: Float64Array; truth: Uint32Array }): Uint32Array {
  const degree = new Uint32Array(xy.length / 2);
  for (const i of truth) ++degree[i];
  return degree;
}

/** The largest distance of a point from the blob r (1 + amount sin(lobes θ)) around
 * (cx, cy), measured along the ray from its centre. */
function offBlob(
  xy: Float64Array,
  from: number,
  to: number,
  blob: { lobes: number; amount: number; r: number; cx: number; cy: number },
): number {
  let worst = 0;
  for (let i = from; i < to; ++i) {
    const [x, y] = [xy[2 * i] - blob.cx, xy[2 * i + 1] - blob.cy];
    const radius = blob.r * (1 + blob.amount * Math.sin(blob.lobes * Math.atan2(y, x)));
    worst = Math.max(worst, Math.abs(Math.hypot(x, y) - radius));
  }
  return worst;
}

/** The distances between consecutive points of a closed chain, the last to the first
 * included. */
function gaps(xy: Float64Array): number[] {
  const n = xy.length / 2;
  return Array.from({ length: n }, (_, i) => {
    const j = (i + 1) % n;
    return Math.hypot(xy[2 * j] - xy[2 * i], xy[2 * j + 1] - xy[2 * i + 1]);
  });
}

/** The largest gap over the smallest. */
function spread(g: number[]): number {
  return g.reduce((a, b) => Math.max(a, b)) / g.reduce((a, b) => Math.min(a, b));
}

/** Whether the segments pq and rs meet, touching included: a curve through the same
 * point twice meets itself there, whichever way rounding puts its samples. */
function meet(p: number[], q: number[], r: number[], s: number[]): boolean {
  const side = (a: number[], b: number[], c: number[]) => {
    const v = (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
    return Math.abs(v) < 1e-12 ? 0 : Math.sign(v);
  };
  const [d1, d2, d3, d4] = [side(p, q, r), side(p, q, s), side(r, s, p), side(r, s, q)];
  if (d1 * d2 > 0 || d3 * d4 > 0) return false;
  if (d1 || d2 || d3 || d4) return true;
  // On one line: they meet where their extents overlap.
  const overlap = (k: number) =>
    Math.max(Math.min(p[k], q[k]), Math.min(r[k], s[k])) <=
    Math.min(Math.max(p[k], q[k]), Math.max(r[k], s[k]));
  return overlap(0) && overlap(1);
}

/** The pairs of truth edges without a common end that meet. */
function crossings({ xy, truth }: { xy: Float64Array; truth: Uint32Array }): number {
  const at = (i: number) => [xy[2 * i], xy[2 * i + 1]];
  let count = 0;
  for (let e = 0; e < truth.length; e += 2) {
    for (let f = e + 2; f < truth.length; f += 2) {
      const ends = [truth[e], truth[e + 1], truth[f], truth[f + 1]];
      if (new Set(ends).size < 4) continue;
      if (meet(at(ends[0]), at(ends[1]), at(ends[2]), at(ends[3]))) ++count;
    }
  }
  return count;
}

describe('examples: the shapes they promise', () => {
  const built = (id: string) => findExample(id)!.build();

  for (const ex of examples.filter((e) => e.id !== 'large')) {
    const sets: [string, () => ExampleData][] = [['build', () => ex.build()]];
    if (ex.preview) sets.push(['preview', ex.preview]);
    for (const [which, make] of sets) {
      it(`${ex.id} (${which}): has points, each on a chain, with two ends per open curve`, () => {
        const degree = degrees(make());
        expect(degree.length).toBeGreaterThan(0);
        expect(degree.every((d) => d === 1 || d === 2)).toBe(true);
        const ends = degree.filter((d) => d === 1).length;
        expect(ends).toBe(ex.feature === 'open' ? 2 : 0);
      });
    }
  }

  it('large: a million points on one closed five-lobed curve, within 1e-8 of it', () => {
    const data = findExample('large')!.build();
    expect(data.xy.length).toBe(2_000_000);
    expect(degrees(data).every((d) => d === 2)).toBe(true);
    const curve = { lobes: 5, amount: 0.25, r: 1, cx: 0, cy: 0 };
    expect(offBlob(data.xy, 0, 1_000_000, curve)).toBeLessThan(1e-8);
    // Evenly spaced along it: a millionth of its length each.
    expect(spread(gaps(data.xy))).toBeLessThan(1.01);
  });

  it('blob and the large preview: their points lie on the five-lobed curve itself', () => {
    const curve = { lobes: 5, amount: 0.25, r: 1, cx: 0, cy: 0 };
    for (const data of [built('blob'), findExample('large')!.preview!()]) {
      expect(offBlob(data.xy, 0, data.xy.length / 2, curve)).toBeLessThan(1e-9);
    }
  });

  it('hundred-thousand: a hundred blobs on a 10 × 10 grid 1.1 apart, each point on its blob', () => {
    const ex = findExample('hundred-thousand')!;
    for (const [data, n] of [
      [ex.build(), 1000],
      [ex.preview!(), 40],
    ] as const) {
      expect(data.xy.length).toBe(2 * 100 * n);
      let worst = 0;
      for (let k = 0; k < 100; ++k) {
        // Blob k has 2 + (k mod 6) lobes, so that neighbours differ.
        const blob = { lobes: 2 + (k % 6), amount: 0.2, r: 0.4 };
        const centre = { cx: 1.1 * (k % 10), cy: 1.1 * Math.floor(k / 10) };
        worst = Math.max(worst, offBlob(data.xy, k * n, (k + 1) * n, { ...blob, ...centre }));
      }
      expect(worst).toBeLessThan(1e-9);
    }
  });

  it('corners: an upright five-pointed star, tips at 1.3 and inner corners at 0.55', () => {
    const { xy } = built('corners');
    const n = xy.length / 2;
    const r = Array.from({ length: n }, (_, i) => Math.hypot(xy[2 * i], xy[2 * i + 1]));
    const peaks = (sign: number) =>
      r
        .map((v, i) => ({ v, i }))
        .filter(
          ({ v, i }) => sign * (v - r[(i + n - 1) % n]) > 0 && sign * (v - r[(i + 1) % n]) > 0,
        );
    const tips = peaks(1);
    const inner = peaks(-1);
    expect(tips).toHaveLength(5);
    expect(inner).toHaveLength(5);
    for (const t of tips) expect(t.v).toBeCloseTo(1.3, 9);
    for (const c of inner) expect(c.v).toBeCloseTo(0.55, 9);
    // One tip points straight up.
    const top = tips.find(({ i }) => xy[2 * i + 1] > 1.29)!;
    expect(xy[2 * top.i]).toBeCloseTo(0, 9);
  });

  it('figure-eight crosses itself, and no other small example does', () => {
    expect(crossings(built('figure-eight'))).toBeGreaterThan(0);
    for (const ex of small.filter((e) => e.id !== 'figure-eight')) {
      expect(crossings(ex.build()), ex.id).toBe(0);
    }
  });

  it('spiral: turns more than once around its centre, moving steadily outward', () => {
    const { xy } = built('spiral');
    let turned = 0;
    for (let i = 2; i < xy.length; i += 2) {
      const step = Math.atan2(xy[i + 1], xy[i]) - Math.atan2(xy[i - 1], xy[i - 2]);
      turned += Math.atan2(Math.sin(step), Math.cos(step));
      expect(Math.hypot(xy[i], xy[i + 1])).toBeGreaterThan(Math.hypot(xy[i - 2], xy[i - 1]));
    }
    expect(Math.abs(turned)).toBeGreaterThan(2 * Math.PI);
  });

  it('density: six times denser on one side than on the other', () => {
    const ratio = spread(gaps(built('density').xy));
    expect(ratio).toBeGreaterThan(5);
    expect(ratio).toBeLessThan(7);
  });

  it('noise: gaussian noise of about 1.5 % of the radius about the unit circle', () => {
    const { xy } = built('noise');
    const off = gaps(xy).map((_, i) => Math.hypot(xy[2 * i], xy[2 * i + 1]) - 1);
    const mean = off.reduce((s, v) => s + v, 0) / off.length;
    const sd = Math.sqrt(off.reduce((s, v) => s + (v - mean) ** 2, 0) / off.length);
    expect(Math.abs(mean)).toBeLessThan(0.005);
    expect(sd).toBeGreaterThan(0.01);
    expect(sd).toBeLessThan(0.02);
  });
});
