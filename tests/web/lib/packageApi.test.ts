// The npm package's API from its sources in Node (the packed tarball is tested in
// tests/package): argument forms, errors that name the entry, and the polyline helpers.
import { beforeAll, describe, expect, it } from 'vitest';
import * as recurve from '../../../web/src/lib/node';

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

/** A Float64Array whose buffer was transferred away, as postMessage(…, [buffer]) leaves it. */
function detached(length = 4): Float64Array {
  const xy = new Float64Array(length);
  structuredClone(xy.buffer, { transfer: [xy.buffer] });
  return xy;
}

describe('the package API refuses what it cannot read, with RecurveError', () => {
  it('refuses a hole in a sparse array of points, naming its index', () => {
    // eslint-disable-next-line no-sparse-arrays
    const sparse = [[5, 5], , [7, 5], [6, 7]] as [number, number][];
    const hole = error(() => recurve.reconstruct(sparse));
    expect(hole.message).toBe('points[1] is a hole in a sparse array; every entry must be [x, y]');
    expect(hole.index).toBe(1);
    const inPoint = error(() => recurve.reconstruct([[0, 0], new Array(2) as [number, number]]));
    expect(inPoint.index).toBe(1);
    // eslint-disable-next-line no-sparse-arrays
    const sparseEdges = [[0, 1], , [1, 2]] as [number, number][];
    expect(error(() => recurve.evaluate(square, sparseEdges, [[0, 1]])).message).toMatch(
      /^edges\[1\] is a hole/,
    );
  });

  it('names the session method and argument for arguments of the wrong type', () => {
    const session = recurve.createSession({ algorithm: 'cncur' });
    const [id] = session.insert(Float64Array.from(square.flat()));
    expect(error(() => session.moveMany([0], [1, 1] as unknown as Float64Array)).message).toMatch(
      /^session\.moveMany: xy must be a Float64Array .*got an Array/,
    );
    expect(error(() => session.moveMany([0, -1], new Float64Array(4))).message).toMatch(
      /^session\.moveMany: ids\[1\] must be a point id/,
    );
    expect(error(() => session.remove(null as unknown as number[])).message).toBe(
      'session.remove: ids must be a Uint32Array or an array of point ids, got null',
    );
    expect(error(() => session.move(id, 1n as unknown as number, 0)).message).toBe(
      'session.move: x must be a number, got a bigint',
    );
    expect(error(() => session.move(1n as unknown as number, 0, 0)).message).toMatch(
      /^session\.move: id must be a point id/,
    );
    expect(error(() => session.insert(detached())).message).toMatch(
      /^session\.insert: xy: the Float64Array's buffer is detached/,
    );
    // Nothing was changed by the refused calls.
    expect(session.info().points).toBe(4);
    session.dispose();
  });

  it('refuses a detached Float64Array or Uint32Array', () => {
    expect(error(() => recurve.reconstruct(detached())).message).toMatch(
      /^points: the Float64Array's buffer is detached/,
    );
    const edges = new Uint32Array(2);
    structuredClone(edges.buffer, { transfer: [edges.buffer] });
    expect(error(() => recurve.evaluate(square, edges, [[0, 1]])).message).toMatch(
      /^edges: the Uint32Array's buffer is detached/,
    );
  });

  it('takes one options form in each place and refuses the other by name', () => {
    const session = recurve.createSession({ algorithm: 'cncur', delta: 1.8 });
    expect(session.options.params).toEqual({ delta: 1.8 });
    // setOptions takes the core's form; a parameter beside the algorithm was dropped.
    expect(
      error(() => session.setOptions({ algorithm: 'cncur', delta: 99 } as never)).message,
    ).toBe(
      "options.delta is not an option: this form is { algorithm, params: { delta: value }, stages }, with the algorithm's parameters in params",
    );
    expect(session.options.params).toEqual({ delta: 1.8 });
    session.setOptions({ algorithm: 'cncur', params: { delta: 2 } });
    expect(session.options.params).toEqual({ delta: 2 });
    // The flat form refuses the nested one.
    expect(
      error(() =>
        recurve.reconstruct(square, { algorithm: 'cncur', params: { delta: 1 } } as never),
      ).message,
    ).toMatch(/^option params is not taken here/);
    session.dispose();
  });

  it('refuses unknown, inherited and __proto__ option keys with their names', () => {
    expect(
      error(() => recurve.reconstruct(square, { algorithm: 'cncur', bogus: 1 })).message,
    ).toMatch(/unknown parameter 'bogus'/);
    const inherited = Object.assign(Object.create({ delta: 1.5 }) as object, {
      algorithm: 'cncur',
    });
    expect(error(() => recurve.reconstruct(square, inherited)).message).toBe(
      "options.delta is inherited, not the object's own; give it directly",
    );
    expect(error(() => recurve.createSession(inherited)).message).toMatch(
      /options\.delta is inherited/,
    );
    const proto = JSON.parse('{"algorithm": "cncur", "__proto__": 1}') as recurve.RecurveOptions;
    expect(error(() => recurve.reconstruct(square, proto)).message).toBe(
      'options.__proto__ is not an option',
    );
    const session = recurve.createSession({ algorithm: 'cncur' });
    const params = Object.create({ delta: 1 }) as Record<string, number>;
    expect(error(() => session.setOptions({ algorithm: 'cncur', params })).message).toBe(
      "options.params.delta is inherited, not the object's own; give it directly",
    );
    const protoParams = JSON.parse('{"__proto__": {"delta": 1}}') as Record<string, number>;
    expect(
      error(() => session.setOptions({ algorithm: 'cncur', params: protoParams })).message,
    ).toBe('options.params.__proto__ is not an option');
    session.dispose();
  });
});
