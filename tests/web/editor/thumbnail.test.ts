// A gallery thumbnail's geometry: where the points are plotted and where the truth is
// stroked, at the edges of its box and of its inputs.
import { describe, expect, it } from 'vitest';
import { thumbnail, thumbnailBacking } from '../../../web/src/editor/thumbnail';

/** The (x, y) of every set pixel, row by row. */
function setPixels(t: { width: number; pixels: Uint8Array }): [number, number][] {
  const out: [number, number][] = [];
  t.pixels.forEach((v, i) => {
    if (v) out.push([i % t.width, Math.floor(i / t.width)]);
  });
  return out;
}

// An L of three points, 4 wide and 2 tall, away from the origin (so that its spans are
// not its extremes), in a 25 × 13 box with 2 pixels of padding: the height binds, 4
// pixels a unit, 2 to 10 down; 4 to 20 across, centred.
const ell = Float64Array.from([10, 20, 14, 20, 14, 22]);
const fit = { width: 25, height: 13, padding: 2 };
const corner = { bottomLeft: [4, 10], bottomRight: [20, 10], topRight: [20, 2] };

describe('thumbnail geometry', () => {
  it('fits a shape whose height binds between the top and bottom padding, centred across', () => {
    const t = thumbnail(ell, null, fit.width, fit.height, { padding: fit.padding });
    expect(setPixels(t)).toEqual([corner.topRight, corner.bottomLeft, corner.bottomRight]);
  });

  it('strokes each truth edge between its two points, in the order of the truth', () => {
    const truth = Uint32Array.from([0, 1, 1, 2, 2, 0]);
    const t = thumbnail(ell, truth, fit.width, fit.height, { padding: fit.padding });
    expect(Array.from(t.segments!)).toEqual([
      ...corner.bottomLeft,
      ...corner.bottomRight,
      ...corner.bottomRight,
      ...corner.topRight,
      ...corner.topRight,
      ...corner.bottomLeft,
    ]);
  });

  it('leaves out a truth edge with an end past the points, stroking nothing in its place', () => {
    // Point 3 does not exist: once as the first end of an edge, once as the second.
    const truth = Uint32Array.from([0, 1, 3, 0, 1, 3, 1, 2]);
    const t = thumbnail(ell, truth, fit.width, fit.height, { padding: fit.padding });
    const s = Array.from(t.segments!);
    expect(s.every(Number.isFinite)).toBe(true);
    expect(s.slice(0, 4)).toEqual([...corner.bottomLeft, ...corner.bottomRight]);
    expect(s.slice(12, 16)).toEqual([...corner.bottomRight, ...corner.topRight]);
    // The left-out edges are zero-length: drawn, they leave no mark.
    for (const k of [4, 8]) expect(s.slice(k, k + 2)).toEqual(s.slice(k + 2, k + 4));
  });

  it('strokes the truth up to maxEdges edges, and plots only the points past that', () => {
    const truth = Uint32Array.from([0, 1, 1, 2, 2, 0]);
    expect(thumbnail(ell, truth, 25, 13, { maxEdges: 3 }).segments).toHaveLength(12);
    expect(thumbnail(ell, truth, 25, 13, { maxEdges: 2 }).segments).toBeNull();
  });

  it('plots a single point at the centre of the box', () => {
    const t = thumbnail(Float64Array.of(3, 7), null, 9, 7);
    expect(setPixels(t)).toEqual([[4, 3]]);
  });

  it('is blank, with nothing to stroke, for no points', () => {
    const t = thumbnail(new Float64Array(0), Uint32Array.of(0, 1), 8, 6);
    expect(t).toEqual({ width: 8, height: 6, pixels: new Uint8Array(48), segments: null });
  });

  it('clips the points that fall outside the box rather than wrapping them onto another row', () => {
    // A negative padding zooms in past the box: the unit square spans pixels -2 to 9 of
    // an 8 × 8 box. A row of points across it at pixel row 3, one point in row 0, and two
    // points above and below the box that set its vertical extent.
    const xy: number[] = [];
    for (let k = 0; k <= 11; ++k) xy.push(k / 11, 6 / 11);
    xy.push(0.4, 9 / 11, 0.4, 0, 0.4, 1);
    const t = thumbnail(Float64Array.from(xy), null, 8, 8, { padding: -2 });
    const row3 = Array.from({ length: 8 }, (_, x) => [x, 3]);
    expect(setPixels(t)).toEqual([[2, 0], ...row3]);
  });
});

describe('thumbnailBacking', () => {
  const fallback = { width: 96, height: 64 };

  it('takes a zero, negative or infinite pixel ratio as one device pixel per CSS pixel', () => {
    for (const ratio of [0, -2, Infinity]) {
      expect(thumbnailBacking({ width: 96, height: 64 }, ratio, fallback), String(ratio)).toEqual({
        width: 96,
        height: 64,
        scale: 1,
      });
    }
  });

  it('uses the default size when either side is not laid out', () => {
    for (const css of [
      { width: 0, height: 64 },
      { width: 96, height: 0 },
    ]) {
      expect(thumbnailBacking(css, 2, fallback)).toEqual({ ...fallback, scale: 1 });
    }
  });
});
