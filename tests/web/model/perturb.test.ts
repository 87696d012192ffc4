// The robustness actions' math: noise of the σ asked for (a share of the bounding-box
// diagonal, as the benchmark's), outliers inside the padded bounding box, resampling at
// an even spacing along each curve, and the same points again for the same seed.
import { describe, expect, it } from 'vitest';
import {
  diagonalOf,
  outlierBounds,
  outliersFor,
  resampleCurves,
  withNoise,
} from '../../../web/src/model/perturb';

/** n points on a circle of radius r about (cx, cy). */
function circle(n: number, r = 10, cx = 3, cy = -2): Float64Array {
  const xy = new Float64Array(2 * n);
  for (let k = 0; k < n; ++k) {
    xy[2 * k] = cx + r * Math.cos((2 * Math.PI * k) / n);
    xy[2 * k + 1] = cy + r * Math.sin((2 * Math.PI * k) / n);
  }
  return xy;
}

const sequence = (n: number) => Uint32Array.from({ length: n }, (_, k) => k);

describe('withNoise', () => {
  it('moves each coordinate by gaussian noise of σ times the diagonal', () => {
    const xy = circle(20_000);
    const sigma = 0.01;
    const noisy = withNoise(xy, sigma, 7);
    const target = sigma * diagonalOf(xy);
    let sum = 0;
    let squares = 0;
    let within = 0;
    for (let i = 0; i < xy.length; ++i) {
      const d = noisy[i] - xy[i];
      sum += d;
      squares += d * d;
      if (Math.abs(d) <= target) ++within;
    }
    const n = xy.length;
    const mean = sum / n;
    const sd = Math.sqrt(squares / n - mean * mean);
    // 40,000 draws: the standard errors are 0.5 % of σ (mean) and 0.35 % (spread).
    expect(Math.abs(mean)).toBeLessThan(0.03 * target);
    expect(sd / target).toBeGreaterThan(0.98);
    expect(sd / target).toBeLessThan(1.02);
    // Gaussian, not uniform: about 68.3 % within one σ.
    expect(within / n).toBeGreaterThan(0.67);
    expect(within / n).toBeLessThan(0.7);
  });

  it('gives the same points for the same seed and other points for another', () => {
    const xy = circle(50);
    expect(withNoise(xy, 0.02, 3)).toEqual(withNoise(xy, 0.02, 3));
    expect(withNoise(xy, 0.02, 4)).not.toEqual(withNoise(xy, 0.02, 3));
    // The input is left as it was.
    expect(xy).toEqual(circle(50));
  });

  it('scales with the drawing: the same seed on a scaled drawing gives the scaled points', () => {
    const xy = circle(30);
    const big = xy.map((v) => v * 1000);
    const a = withNoise(xy, 0.01, 5);
    const b = withNoise(big, 0.01, 5);
    for (let i = 0; i < xy.length; ++i) expect(b[i]).toBeCloseTo(a[i] * 1000, 6);
  });

  it('refuses a σ that is negative or not a number', () => {
    expect(() => withNoise(circle(5), -0.1, 1)).toThrow(/σ/);
    expect(() => withNoise(circle(5), Number.NaN, 1)).toThrow(/σ/);
  });
});

describe('outliersFor', () => {
  it('places the count asked for inside the padded bounding box, reaching into the padding', () => {
    const xy = Float64Array.of(0, 0, 100, 0, 100, 50, 0, 50);
    const bounds = outlierBounds(xy)!;
    expect(bounds).toEqual({ minX: -5, minY: -2.5, maxX: 105, maxY: 52.5 });
    const out = outliersFor(xy, 2000, 11);
    expect(out.length).toBe(4000);
    let outside = 0;
    for (let i = 0; i < out.length; i += 2) {
      const [x, y] = [out[i], out[i + 1]];
      expect(x).toBeGreaterThanOrEqual(bounds.minX);
      expect(x).toBeLessThanOrEqual(bounds.maxX);
      expect(y).toBeGreaterThanOrEqual(bounds.minY);
      expect(y).toBeLessThanOrEqual(bounds.maxY);
      if (x < 0 || x > 100 || y < 0 || y > 50) ++outside;
    }
    // Uniform over the padded box: the padding is 1 - 1/(1.1 * 1.1) = 17 % of it.
    expect(outside / 2000).toBeGreaterThan(0.13);
    expect(outside / 2000).toBeLessThan(0.21);
  });

  it('gives the same outliers for the same seed', () => {
    const xy = circle(40);
    expect(outliersFor(xy, 9, 2)).toEqual(outliersFor(xy, 9, 2));
    expect(outliersFor(xy, 9, 3)).not.toEqual(outliersFor(xy, 9, 2));
  });

  it('refuses a count that is not a whole number, and a drawing with no points', () => {
    expect(() => outliersFor(circle(5), 2.5, 1)).toThrow(/whole number/);
    expect(() => outliersFor(new Float64Array(0), 3, 1)).toThrow(/points/);
  });
});

/** The lengths of the steps between consecutive points of a path (closed: back to the
 * first too). */
function steps(xy: ArrayLike<number>, from: number, to: number, closed: boolean): number[] {
  const out: number[] = [];
  const last = closed ? to : to - 1;
  for (let k = from; k < last; ++k) {
    const next = k + 1 < to ? k + 1 : from;
    out.push(Math.hypot(xy[2 * next] - xy[2 * k], xy[2 * next + 1] - xy[2 * k + 1]));
  }
  return out;
}

describe('resampleCurves', () => {
  it('puts an open curve’s points at equal steps along it, keeping its ends', () => {
    // An L: 10 along x, then 5 up; 15 long, so a spacing of 2 gives round(7.5) = 8 steps.
    const xy = Float64Array.of(0, 0, 4, 0, 10, 0, 10, 5);
    const out = resampleCurves(xy, [{ indices: sequence(4), closed: false }], 2);
    expect(out.length / 2).toBe(9);
    expect([out[0], out[1]]).toEqual([0, 0]);
    expect([out[16], out[17]]).toEqual([10, 5]);
    // Along the path each step is 15 / 8; the straight ones measure it exactly.
    const along = steps(out, 0, 9, false);
    along.forEach((d, k) => {
      if (k !== 5) expect(d).toBeCloseTo(15 / 8, 12); // step 5 cuts the corner
    });
    // Every new point lies on the L.
    for (let i = 0; i < out.length; i += 2) {
      const [x, y] = [out[i], out[i + 1]];
      expect(
        (Math.abs(y) < 1e-12 && x >= 0 && x <= 10) || (Math.abs(x - 10) < 1e-12 && y <= 5),
      ).toBe(true);
    }
  });

  it('resamples a closed curve into n even steps from its first point', () => {
    const xy = circle(400, 10);
    const length = 400 * 2 * 10 * Math.sin(Math.PI / 400);
    const spacing = 1.3;
    const out = resampleCurves(xy, [{ indices: sequence(400), closed: true }], spacing);
    const n = Math.round(length / spacing);
    expect(out.length / 2).toBe(n);
    expect([out[0], out[1]]).toEqual([xy[0], xy[1]]);
    // Equal steps along the 400-gon: their chords are equal but for the polygon's corners
    // they cut (under 1e-4 of a step here), and close to the spacing asked for.
    const first = steps(out, 0, 2, false)[0];
    for (const d of steps(out, 0, n, true)) {
      expect(Math.abs(d - first) / first).toBeLessThan(1e-4);
      expect(Math.abs(d - spacing) / spacing).toBeLessThan(0.02);
    }
  });

  it('keeps a junction once, and points on no curve as they are', () => {
    // Three arms of a T meeting at point 0, and a lone point (5).
    const xy = Float64Array.of(0, 0, -4, 0, 4, 0, 0, -4, 99, 99, 7, 7);
    const curves = [
      { indices: Uint32Array.of(1, 0), closed: false },
      { indices: Uint32Array.of(0, 2), closed: false },
      { indices: Uint32Array.of(0, 3), closed: false },
    ];
    const out = resampleCurves(xy.subarray(0, 8).slice(), curves, 1);
    // 3 arms of 4 steps: 3 * 3 inner points and the four ends, the junction once.
    expect(out.length / 2).toBe(13);
    let junctions = 0;
    for (let i = 0; i < out.length; i += 2) if (out[i] === 0 && out[i + 1] === 0) ++junctions;
    expect(junctions).toBe(1);
    const withLone = Float64Array.of(0, 0, -4, 0, 4, 0, 0, -4, 7, 7);
    const kept = resampleCurves(withLone, curves, 1);
    expect(kept.length / 2).toBe(14);
    expect(Array.from(kept.slice(-2))).toEqual([7, 7]);
  });

  it('does not depend on the input’s scale', () => {
    const xy = circle(60, 1);
    const curves = [{ indices: sequence(60), closed: true }];
    const a = resampleCurves(xy, curves, 0.25);
    const b = resampleCurves(
      xy.map((v) => v * 1e6),
      curves,
      0.25e6,
    );
    expect(b.length).toBe(a.length);
    for (let i = 0; i < a.length; ++i) expect(b[i] / 1e6).toBeCloseTo(a[i], 9);
  });

  it('refuses a spacing that is not above 0', () => {
    expect(() => resampleCurves(circle(5), [], 0)).toThrow(/spacing/);
    expect(() => resampleCurves(circle(5), [], Number.POSITIVE_INFINITY)).toThrow(/spacing/);
  });
});
