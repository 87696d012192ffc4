// The point under the pointer: the drawing's spatial index must name exactly the point a
// scan over every point names (the nearest on screen within the radius, the last of
// equally near ones), through every kind of edit, its undo and redo, and a new drawing.
import { describe, expect, it } from 'vitest';
import { Drawing } from '../../../web/src/editor/drawing';
import { PointIndex, type ScreenMapping } from '../../../web/src/model/pointIndex';
import { Viewport } from '../../../web/src/model/viewport';
import { random } from '../helpers/shapes';

/** What the tools did before the index: look at every point. */
function scan(xy: Float64Array, view: ScreenMapping, sx: number, sy: number, radius: number) {
  let best = -1;
  let bestD = radius * radius;
  for (let i = 0; i < xy.length; i += 2) {
    const dx = view.toScreenX(xy[i]) - sx;
    const dy = view.toScreenY(xy[i + 1]) - sy;
    const d = dx * dx + dy * dy;
    if (d <= bestD) {
      bestD = d;
      best = i / 2;
    }
  }
  return best;
}

/** A view where world (x, -y) is screen (x, y), so that lattice points tie exactly. */
function unitView(): Viewport {
  const v = new Viewport();
  v.resize(800, 600);
  v.scale = 1;
  v.offsetX = 0;
  v.offsetY = 0;
  return v;
}

/** Points at scales far apart: a lattice (ties), a tiny cluster, a huge spread. */
function scatter(rand: () => number, n: number): number[] {
  const xy: number[] = [];
  for (let k = 0; k < n; ++k) {
    const kind = rand();
    if (kind < 0.4) xy.push(Math.floor(rand() * 40), -Math.floor(rand() * 30));
    else if (kind < 0.6) xy.push(3 + rand() * 1e-6, -3 - rand() * 1e-6);
    else if (kind < 0.7) xy.push((rand() - 0.5) * 1e7, (rand() - 0.5) * 1e7);
    else xy.push(rand() * 800, -rand() * 600);
  }
  return xy;
}

/** Asks both at points likely to matter: on and between lattice points, near points,
 * and anywhere; in the unit view, zoomed into the tiny cluster, and fitted. */
function expectSameAnswers(drawing: Drawing, rand: () => number, queries: number): void {
  const xy = drawing.points.view();
  const n = drawing.points.count;
  const zoomed = new Viewport();
  zoomed.resize(800, 600);
  zoomed.scale = 1e7;
  zoomed.centerOn(3, -3);
  const fitted = new Viewport();
  fitted.resize(800, 600);
  fitted.fit({ minX: -5e6, minY: -5e6, maxX: 5e6, maxY: 5e6 });
  for (const view of [unitView(), zoomed, fitted]) {
    for (let q = 0; q < queries; ++q) {
      let sx: number;
      let sy: number;
      const kind = rand();
      if (kind < 0.3) {
        sx = Math.floor(rand() * 40) + (rand() < 0.5 ? 0.5 : 0);
        sy = Math.floor(rand() * 30) + (rand() < 0.5 ? 0.5 : 0);
      } else if (kind < 0.8 && n > 0) {
        const i = Math.floor(rand() * n);
        sx = view.toScreenX(xy[2 * i]) + (rand() - 0.5) * 30;
        sy = view.toScreenY(xy[2 * i + 1]) + (rand() - 0.5) * 30;
      } else {
        sx = rand() * 800;
        sy = rand() * 600;
      }
      const radius = rand() < 0.2 ? 0.5 : 12;
      const want = scan(xy, view, sx, sy, radius);
      const got = drawing.nearestPoint(view, sx, sy, radius);
      if (got !== want) {
        throw new Error(`at (${sx}, ${sy}) r ${radius} of ${n} points: ${got}, the scan ${want}`);
      }
    }
  }
}

describe('the point under the pointer', () => {
  it('is the nearest within the radius, or none', () => {
    const drawing = new Drawing();
    drawing.add([100, -100, 110, -100, 300, -300]);
    const view = unitView();
    expect(drawing.nearestPoint(view, 108, 100, 10)).toBe(1);
    expect(drawing.nearestPoint(view, 200, 200, 10)).toBe(-1);
  });

  it('is the last of equally near points, duplicates included', () => {
    const drawing = new Drawing();
    drawing.add([10, -10, 20, -10, 10, -10, 0, -10]);
    const view = unitView();
    // (15, 10) is 5 from points 0, 1 and 2; (5, 10) is 5 from 0, 2 and 3.
    expect(drawing.nearestPoint(view, 15, 10, 12)).toBe(2);
    expect(drawing.nearestPoint(view, 5, 10, 12)).toBe(3);
    // Exactly on the radius still counts.
    expect(drawing.nearestPoint(view, 10, 15, 5)).toBe(2);
  });

  it('agrees with a scan through random edits, their undo and redo, and new drawings', () => {
    for (let seed = 1; seed <= 6; ++seed) {
      const rand = random(seed);
      const drawing = new Drawing();
      drawing.reset(Float64Array.from(scatter(rand, 300 + 200 * seed)));
      let group = 1;
      for (let step = 0; step < 120; ++step) {
        const n = drawing.points.count;
        const pick = () => Math.floor(rand() * n);
        const op = rand();
        if (op < 0.2) {
          drawing.add(scatter(rand, 1 + Math.floor(rand() * 40)), rand() < 0.5 ? group : 0);
        } else if (op < 0.3 && n > 0) {
          // A duplicate of a point already there.
          const i = pick();
          drawing.add([drawing.points.x(i), drawing.points.y(i)]);
        } else if (op < 0.45 && n > 0) {
          const i = pick();
          const [x, y] = scatter(rand, 1);
          drawing.move(i, x, y, rand() < 0.5 ? group : 0);
        } else if (op < 0.55 && n > 0) {
          const indices = [...new Set(Array.from({ length: 1 + Math.floor(n / 20) }, pick))];
          const sorted = Uint32Array.from(indices).sort();
          drawing.moveMany(sorted, scatter(rand, sorted.length), group);
        } else if (op < 0.7 && n > 0) {
          drawing.remove(Array.from({ length: 1 + Math.floor(rand() * 30) }, pick));
        } else if (op < 0.82) {
          drawing.undo();
        } else if (op < 0.92) {
          drawing.redo();
        } else if (op < 0.95) {
          drawing.replace(Float64Array.from(scatter(rand, Math.floor(rand() * 800))), 'import');
        } else if (op < 0.97) {
          drawing.clear();
        } else {
          ++group;
        }
        expectSameAnswers(drawing, rand, 40);
      }
    }
  });

  it('agrees with a scan while large edits arrive in small and in big steps', () => {
    const rand = random(11);
    const drawing = new Drawing();
    drawing.reset(Float64Array.from(scatter(rand, 4000)));
    expectSameAnswers(drawing, rand, 200);
    // A long stroke heading one way, in pointer-move sized pieces (lopsided subtrees).
    for (let k = 0; k < 300; ++k) {
      const xy: number[] = [];
      for (let j = 0; j < 8; ++j) xy.push(400 + (8 * k + j) * 0.1, -300);
      drawing.add(xy, 99);
    }
    expectSameAnswers(drawing, rand, 200);
    // A drag of most points at once, then an import bigger than the drawing.
    const all = Uint32Array.from({ length: drawing.points.count }, (_, i) => i);
    drawing.moveMany(all, scatter(rand, all.length));
    expectSameAnswers(drawing, rand, 200);
    drawing.add(scatter(rand, 9000));
    expectSameAnswers(drawing, rand, 200);
    drawing.undo();
    drawing.undo();
    expectSameAnswers(drawing, rand, 200);
    // Many points in one place: one bucket that cannot split.
    drawing.add(new Array<number>(3000).fill(7));
    expectSameAnswers(drawing, rand, 200);
  });

  it('takes points exactly on the radius at any zoom, as the scan does', () => {
    // The pointer one radius from a point along an axis: the scan's rounding decides
    // whether the point is in reach, and the search's reach must never decide otherwise,
    // whatever the zoom and however far the view is panned (large offsets round coarsely).
    const rand = random(23);
    for (let trial = 0; trial < 2000; ++trial) {
      const view = new Viewport();
      view.resize(800, 600);
      view.scale = 10 ** (rand() * 12 - 4) * (1 + rand());
      view.centerOn((rand() - 0.5) * 10 ** (rand() * 8), (rand() - 0.5) * 10 ** (rand() * 8));
      const [x, y] = view.toWorld(rand() * 800, rand() * 600);
      const index = new PointIndex({ count: 1, view: () => Float64Array.of(x, y) });
      const radius = [12, 0.5, rand() * 20][trial % 3];
      const along = (trial & 2 ? 1 : -1) * radius;
      const sx = view.toScreenX(x) + (trial & 1 ? along : 0);
      const sy = view.toScreenY(y) + (trial & 1 ? 0 : along);
      const want = scan(Float64Array.of(x, y), view, sx, sy, radius);
      expect(index.nearest(view, sx, sy, radius)).toBe(want);
    }
  });

  it('never names a point whose coordinates are not finite', () => {
    const xy = Float64Array.of(5, -5, NaN, -5, 5, Infinity, 6, -5);
    const index = new PointIndex({ count: 4, view: () => xy });
    const view = unitView();
    expect(index.nearest(view, 5, 5, 12)).toBe(0);
    expect(index.nearest(view, 5.5, 5, 12)).toBe(3);
    expect(scan(xy, view, 5.5, 5, 12)).toBe(3);
    expect(index.nearest(view, 5, 9, 3)).toBe(-1);
  });
});
