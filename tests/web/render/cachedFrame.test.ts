import { describe, expect, it } from 'vitest';
import { viewChange } from '../../../web/src/render/cachedFrame';
import { Viewport } from '../../../web/src/model/viewport';

/** Where the change of view takes a screen position of the old view. */
function moved(from: Viewport, to: Viewport, sx: number, sy: number): [number, number] {
  const { k, tx, ty } = viewChange(from, to);
  return [sx * k + tx, sy * k + ty];
}

function copy(v: Viewport): Viewport {
  return Object.assign(new Viewport(), v);
}

describe('viewChange', () => {
  const start = new Viewport();
  start.resize(800, 600);
  start.scale = 37;
  start.centerOn(2.5, -1.25);
  const world: [number, number][] = [
    [0, 0],
    [2.5, -1.25],
    [-3, 4],
    [10, 7.5],
  ];

  /** Every world point's old screen position goes where the new view shows it. */
  function expectFollows(to: Viewport): void {
    for (const [x, y] of world) {
      const [sx, sy] = moved(start, to, start.toScreenX(x), start.toScreenY(y));
      expect(sx).toBeCloseTo(to.toScreenX(x), 9);
      expect(sy).toBeCloseTo(to.toScreenY(y), 9);
    }
  }

  it('moves every point of a panned view by the pan', () => {
    const to = copy(start);
    to.pan(120, -45);
    expectFollows(to);
  });

  it('takes the old screen position of a world point to its new one after zooms and pans', () => {
    const to = copy(start);
    to.zoomAt(310, 150, 1.7);
    to.pan(-20, 33);
    to.zoomAt(500, 420, 0.4);
    expectFollows(to);
  });

  it('keeps the point under the pointer in place during a zoom', () => {
    const to = copy(start);
    to.zoomAt(310, 150, 2.5);
    expect(moved(start, to, 310, 150)[0]).toBeCloseTo(310, 9);
    expect(moved(start, to, 310, 150)[1]).toBeCloseTo(150, 9);
  });
});
