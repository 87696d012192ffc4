import { describe, expect, it } from 'vitest';
import { insidePolygon, layAlong, pointsInside } from '../../../web/src/input/geometry';
import { boundsOf, FreeAreaFit, Viewport } from '../../../web/src/model/viewport';

function view(): Viewport {
  const v = new Viewport();
  v.resize(800, 600);
  return v;
}

describe('viewport', () => {
  it('maps world to screen with y up, and back', () => {
    const v = view();
    v.scale = 10;
    v.centerOn(0, 0);
    expect([v.toScreenX(1), v.toScreenY(1)]).toEqual([410, 290]);
    expect(v.toWorld(410, 290)).toEqual([1, 1]);
  });

  it('says whether points all lie on the canvas', () => {
    const v = view();
    v.scale = 10;
    v.centerOn(0, 0);
    expect(v.showsAll(Float64Array.of(0, 0, 39, -29))).toBe(true);
    expect(v.showsAll(Float64Array.of(0, 0, 41, 0))).toBe(false);
    expect(v.showsAll(Float64Array.of(0, 31))).toBe(false);
    expect(v.showsAll(Float64Array.of(NaN, 0))).toBe(false);
  });

  it('fits bounds inside the margin, centred', () => {
    const v = view();
    v.fit({ minX: -1, minY: -2, maxX: 3, maxY: 2 }, 50);
    expect(v.scale).toBeCloseTo(125); // min((800-100)/4, (600-100)/4)
    const [x, y] = v.toWorld(400, 300);
    expect(x).toBeCloseTo(1);
    expect(y).toBeCloseTo(0);
  });

  it('keeps the zoom for a single point', () => {
    const v = view();
    v.scale = 7;
    v.fit({ minX: 5, minY: 5, maxX: 5, maxY: 5 });
    expect(v.scale).toBe(7);
    expect(v.toWorld(400, 300)).toEqual([5, 5]);
  });

  it('zooms about the pointer, keeping the world point under it', () => {
    const v = view();
    const before = v.toWorld(123, 456);
    v.zoomAt(123, 456, 2.5);
    const after = v.toWorld(123, 456);
    expect(after[0]).toBeCloseTo(before[0]);
    expect(after[1]).toBeCloseTo(before[1]);
  });

  it('describes and restores a view independently of the window size', () => {
    const a = view();
    a.fit({ minX: 0, minY: 0, maxX: 10, maxY: 10 });
    const d = a.describe();
    const b = new Viewport();
    b.resize(400, 400);
    b.restore(d);
    expect(b.toWorld(200, 200)[0]).toBeCloseTo(5);
    expect(b.describe().span).toBeCloseTo(d.span);
  });

  it('shows a restored view at the size the canvas settles at, until it is moved', () => {
    const v = view();
    const d = { cx: 3, cy: -2, span: 12 };
    v.restore(d);
    // The split view halves the canvas after the link opened: still the same description.
    v.resize(400, 600);
    expect(v.describe().span).toBeCloseTo(12);
    expect(v.toWorld(200, 300)[0]).toBeCloseTo(3);
    // Once panned, a resize keeps the zoom instead (the span follows the shorter side).
    v.pan(10, 0);
    const scale = v.scale;
    v.resize(800, 600);
    expect(v.scale).toBe(scale);
    // And so it does once released.
    v.restore(d);
    v.release();
    v.resize(400, 600);
    expect(v.scale).toBeCloseTo(600 / 12);
  });

  it('keeps a fitted drawing fitted as the canvas settles, until the view is moved', () => {
    const v = view();
    const bounds = { minX: 0, minY: 0, maxX: 10, maxY: 10 };
    v.fit(bounds, 20);
    // The status bar grows once the first result is in: the drawing is fitted again.
    v.resize(800, 300);
    expect(v.scale).toBeCloseTo((300 - 40) / 10);
    expect(v.toWorld(400, 150)[0]).toBeCloseTo(5);
    expect(v.toWorld(400, 150)[1]).toBeCloseTo(5);
    // Once zoomed, a resize keeps the zoom.
    v.zoomAt(0, 0, 2);
    const scale = v.scale;
    v.resize(800, 600);
    expect(v.scale).toBe(scale);
    // A restored view is not refitted either.
    v.fit(bounds, 20);
    v.restore({ cx: 1, cy: 1, span: 4 });
    v.resize(400, 400);
    expect(v.scale).toBeCloseTo(100);
  });

  it('fits with a margin that shrinks on a small canvas', () => {
    const v = new Viewport();
    v.resize(320, 160);
    v.fit({ minX: 0, minY: 0, maxX: 10, maxY: 10 });
    // A sixth of the shorter side, not 40 px of its 160.
    expect(v.scale).toBeCloseTo((160 - 2 * (160 / 6)) / 10);
    const big = view();
    big.fit({ minX: 0, minY: 0, maxX: 10, maxY: 10 });
    expect(big.scale).toBeCloseTo((600 - 80) / 10);
  });

  it('finds bounds, or none for no points', () => {
    expect(boundsOf(Float64Array.of(1, 5, -2, 3))).toEqual({ minX: -2, minY: 3, maxX: 1, maxY: 5 });
    expect(boundsOf(new Float64Array(0))).toBeNull();
  });
});

describe('viewport, more', () => {
  it('fits a horizontal or a vertical line by its length alone', () => {
    const v = view();
    v.fit({ minX: 0, minY: 1, maxX: 10, maxY: 1 }, 50);
    expect(v.scale).toBeCloseTo(70); // (800 - 100) / 10
    expect(v.toWorld(400, 300)).toEqual([5, 1]);
    v.fit({ minX: 2, minY: -5, maxX: 2, maxY: 5 }, 50);
    expect(v.scale).toBeCloseTo(50); // (600 - 100) / 10
    const [x, y] = v.toWorld(400, 300);
    expect(x).toBe(2);
    expect(y).toBeCloseTo(0);
  });

  it('fits the wider side when the width limits, and leaves nothing to fit alone', () => {
    const v = view();
    v.fit({ minX: 0, minY: 0, maxX: 70, maxY: 1 }, 50);
    expect(v.scale).toBeCloseTo(10);
    v.scale = 3;
    v.fit(null);
    expect(v.scale).toBe(3);
  });

  it('pans by screen pixels, moving the drawing with the pointer', () => {
    const v = view();
    v.scale = 10;
    v.centerOn(0, 0);
    v.pan(30, -20);
    expect([v.toScreenX(0), v.toScreenY(0)]).toEqual([430, 280]);
  });

  it('keeps the world point at the centre through a resize', () => {
    const v = view();
    v.scale = 20;
    v.centerOn(3, -4);
    v.resize(300, 900);
    const [x, y] = v.toWorld(150, 450);
    expect(x).toBeCloseTo(3);
    expect(y).toBeCloseTo(-4);
  });

  it('takes every point into the bounds, and none when a coordinate is not finite', () => {
    expect(boundsOf(Float64Array.of(0, 0, 4, -1, -3, 6, 2, 2))).toEqual({
      minX: -3,
      minY: -1,
      maxX: 4,
      maxY: 6,
    });
    expect(boundsOf(Float64Array.of(5, 7))).toEqual({ minX: 5, minY: 7, maxX: 5, maxY: 7 });
    expect(boundsOf(Float64Array.of(0, 0, NaN, 1))).toBeNull();
    expect(boundsOf(Float64Array.of(0, 0, 1, Infinity))).toBeNull();
    expect(boundsOf(Float64Array.of(0, -Infinity, 1, 1))).toBeNull();
    expect(boundsOf([3])).toBeNull();
  });
});

describe('FreeAreaFit: the drawing fitted to what a panel leaves, and put back', () => {
  const bounds = { minX: -1, minY: -1, maxX: 1, maxY: 1 };
  /** A canvas of 800 x 600 showing the square zoomed in on its corner (the person's view). */
  function setUp() {
    const v = view();
    v.scale = 500;
    v.centerOn(1, 1);
    const fit = new FreeAreaFit();
    const seen = { fits: 0, restores: 0 };
    const resize = (width: number, height: number) => {
      const untouched = fit.untouched(v);
      v.resize(width, height);
      fit.resized(
        v,
        untouched,
        () => (++seen.fits, v.fit(bounds)),
        (view) => (++seen.restores, v.restore(view)),
      );
    };
    return { v, fit, seen, resize };
  }

  it('fits the drawing into the smaller canvas, and restores the view on closing', () => {
    const { v, fit, seen, resize } = setUp();
    const before = v.describe();
    fit.panel(true, v);
    expect(fit.open).toBe(true);
    resize(800, 300);
    expect(seen.fits).toBe(1);
    // The whole square shows in the 300 pixels left, with the margin.
    expect(v.toScreenY(1)).toBeCloseTo(40);
    expect(v.toScreenY(-1)).toBeCloseTo(260);
    // The table grew a little: still fitted, the view being untouched.
    resize(800, 280);
    expect(seen.fits).toBe(2);
    expect(v.toScreenY(-1)).toBeCloseTo(240);
    fit.panel(false, v);
    expect(fit.open).toBe(false);
    resize(800, 600);
    expect(seen.restores).toBe(1);
    expect(v.describe()).toEqual(before);
    // Later resizes are the window's own: nothing more happens.
    resize(700, 600);
    expect([seen.fits, seen.restores]).toEqual([2, 1]);
  });

  it('leaves a view the person moved while the panel was open', () => {
    const { v, fit, seen, resize } = setUp();
    fit.panel(true, v);
    resize(800, 300);
    v.pan(30, 0);
    const moved = v.describe();
    // A resize now keeps their view (no refit)...
    resize(800, 290);
    expect(seen.fits).toBe(1);
    fit.panel(false, v);
    resize(800, 600);
    // ...and so does closing: the centre they chose stays.
    expect(seen.restores).toBe(0);
    expect(v.describe().cx).toBeCloseTo(moved.cx);
    expect(v.describe().cy).toBeCloseTo(moved.cy);
  });

  it('reopened before the canvas resized, still puts back the view from before the first', () => {
    const { v, fit, resize } = setUp();
    const before = v.describe();
    fit.panel(true, v);
    resize(800, 300);
    fit.panel(false, v);
    fit.panel(true, v);
    resize(800, 300);
    fit.panel(false, v);
    resize(800, 600);
    expect(v.describe()).toEqual(before);
  });
});

describe('tool geometry', () => {
  it('selects the points inside a lasso', () => {
    const v = view();
    v.scale = 1;
    v.centerOn(400, -300);
    const xy = Float64Array.of(10, -10, 50, -50, 90, -10);
    expect(pointsInside(xy, v, [0, 0, 60, 0, 60, 60, 0, 60])).toEqual([0, 1]);
    expect(insidePolygon([0, 0, 10, 0, 0, 10], 2, 2)).toBe(true);
    expect(insidePolygon([0, 0, 10, 0, 0, 10], 8, 8)).toBe(false);
  });

  it('lays stroke points at an even spacing across pointer moves', () => {
    let carry = 0;
    const laid: [number, number][] = [];
    let last: [number, number] = [0, 0];
    for (const p of [
      [3, 0],
      [7, 0],
      [25, 0],
      [26, 0],
    ] as [number, number][]) {
      const r = layAlong(last, p, 5, carry);
      laid.push(...r.points);
      carry = r.carry;
      last = p;
    }
    expect(laid.map(([x]) => Math.round(x * 1e9) / 1e9)).toEqual([5, 10, 15, 20, 25]);
  });
});
