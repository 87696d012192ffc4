// The npm package's API from its sources in Node (the packed tarball is tested in
// tests/package): argument forms, errors that name the entry, and the polyline helpers.
import { beforeAll, describe, expect, it } from 'vitest';
import * as recurve from '../../web/src/lib/node';

beforeAll(() => recurve.init());

const square: [number, number][] = [
  [0, 0],
  [2, 0],
  [2, 2],
  [0, 2],
];

function error(run: () => unknown): recurve.RecurveError {
  try {
    run();
  } catch (caught) {
    if (caught instanceof recurve.RecurveError) return caught;
    throw caught;
  }
  throw new Error('nothing was thrown');
}

describe('the package API', () => {
  it('takes [x, y][] and Float64Array alike, and flat options', () => {
    const fromArray = recurve.reconstruct(square, { algorithm: 'sig-connect2d' });
    const fromFlat = recurve.reconstruct(Float64Array.from(square.flat()), {
      algorithm: 'sig-connect2d',
    });
    expect(Array.from(fromArray.edges)).toEqual([0, 1, 0, 3, 1, 2, 2, 3]);
    expect(fromFlat.edges).toEqual(fromArray.edges);
    const open = recurve.reconstruct(
      [
        [0, 0],
        [1, 0.1],
        [2, 0],
        [3, 0.1],
        [4, 0],
      ],
      {
        algorithm: 'cncur',
        delta: 1.8,
      },
    );
    expect(open.polylines.map((p) => p.closed)).toEqual([false]);
  });

  it('names the bad entry: point, option, edge', () => {
    const bad = error(() =>
      recurve.reconstruct([[0, 0], [1, 1], [2] as unknown as [number, number]]),
    );
    expect(bad.index).toBe(2);
    expect(bad.message).toMatch(/points\[2\] must be \[x, y\]/);
    expect(
      error(() =>
        recurve.reconstruct([
          [0, 0],
          [1, Number.NaN],
        ]),
      ).index,
    ).toBe(1);
    expect(
      error(() => recurve.reconstruct(square, { algorithm: 'cncur', delta: 'big' })).message,
    ).toMatch(/option delta must be a finite number/);
    expect(error(() => recurve.reconstruct(square, { algorithm: 'nope' })).message).toMatch(/nope/);
    expect(error(() => recurve.evaluate(square, [[0, 1]], [[0, -1]])).message).toMatch(
      /truth\[0\]/,
    );
  });

  it('turns flat results into points', () => {
    const result = recurve.reconstruct(square, { algorithm: 'sig-connect2d' });
    const [curve] = recurve.polylinesAsPoints(square, result, true);
    expect(curve.closed).toBe(true);
    expect(curve.points).toHaveLength(5);
    expect(curve.points[0]).toEqual(curve.points[4]);
    expect(new Set(curve.points.slice(0, 4).map(String))).toEqual(new Set(square.map(String)));
    expect(recurve.toEdgeArray(result.edges)).toEqual([
      [0, 1],
      [0, 3],
      [1, 2],
      [2, 3],
    ]);
    expect(recurve.toPointArray(recurve.toFlatPoints(square))).toEqual(square);
  });

  it('scores against a truth given as pairs, and runs sessions', () => {
    const score = recurve.evaluate(
      square,
      recurve.reconstruct(square, { algorithm: 'sig-connect2d' }).edges,
      [
        [0, 1],
        [1, 2],
        [2, 3],
        [3, 0],
      ],
    );
    expect(score.exact).toBe(true);
    const session = recurve.createSession({ algorithm: 'cncur' });
    const ids = session.insert(Float64Array.from(square.flat()));
    expect(Array.from(ids)).toEqual([0, 1, 2, 3]);
    expect(session.result().edges.length).toBeGreaterThan(0);
    session.dispose();
  });
});
