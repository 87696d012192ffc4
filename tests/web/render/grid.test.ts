// The grid layer's lines: a round step (1, 2 or 5 times a power of ten) that keeps them
// apart on screen at every zoom, lines at its multiples across the view, and the axes
// (the lines at 0) traced apart from the others.
import { describe, expect, it } from 'vitest';
import { Viewport } from '../../../web/src/model/viewport';
import { gridGap, gridLines, traceGrid, type PathContext } from '../../../web/src/render/draw';

function view(scale: number, width = 400, height = 300, centre: [number, number] = [0, 0]) {
  const v = new Viewport();
  v.resize(width, height);
  v.scale = scale;
  v.centerOn(...centre);
  return v;
}

/** The segments traced, as [x0, y0, x1, y1]. */
function segments(trace: (path: PathContext) => void): number[][] {
  const out: number[][] = [];
  const path: PathContext = {
    moveTo: (x, y) => out.push([x, y]),
    lineTo: (x, y) => out.at(-1)!.push(x, y),
    arc: () => {},
    rect: () => {},
    closePath: () => {},
  };
  trace(path);
  return out;
}

describe('gridLines', () => {
  it('takes the smallest round step that keeps lines the gap apart, at every zoom', () => {
    for (const [scale, step] of [
      [100, 1],
      [64, 1],
      [63, 2],
      [20, 5],
      [6.4, 10],
      [1e-3, 1e5],
      [1e4, 0.01],
    ]) {
      const grid = gridLines(view(scale));
      expect(grid.step).toBeCloseTo(step, 12);
      expect(grid.step * scale).toBeGreaterThanOrEqual(gridGap * (1 - 1e-9));
    }
  });

  it('puts lines at the multiples of the step across the view, 0 exactly', () => {
    const grid = gridLines(view(100));
    // 400 x 300 pixels at 100 a unit about the origin: x from -2 to 2, y from -1.5 to 1.5.
    expect(grid.xs).toEqual([-2, -1, 0, 1, 2]);
    expect(grid.ys).toEqual([-1, 0, 1]);
    const far = gridLines(view(0.02, 400, 300, [1e6, -3e5]));
    expect(far.step).toBe(5000);
    expect(far.xs[0]).toBeGreaterThanOrEqual(1e6 - 1e4);
    expect(far.xs.every((x) => Number.isInteger(x / far.step))).toBe(true);
    expect(far.xs).not.toContain(0);
  });

  it('traces the axes apart from the other lines, each across the whole view', () => {
    const v = view(100);
    const grid = gridLines(v);
    const axes = segments((path) => traceGrid(path, grid, v, 'axes'));
    // On pixel middles, so one-pixel lines stay sharp.
    expect(axes).toEqual([
      [200.5, 0, 200.5, 300],
      [0, 150.5, 400, 150.5],
    ]);
    const lines = segments((path) => traceGrid(path, grid, v, 'lines'));
    expect(lines).toHaveLength(grid.xs.length + grid.ys.length - 2);
    expect(lines).toContainEqual([100.5, 0, 100.5, 300]);
    expect(lines).toContainEqual([0, 50.5, 400, 50.5]);
  });
});
