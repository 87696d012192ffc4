// The reconstruction cases through the real wasm module in Node, via the typed
// engine wrapper the app uses.
import { beforeAll, describe, expect, it } from 'vitest';
import { builtAlgorithms } from '../../../web/src/core/builtAlgorithms';
import { Engine } from '../../../web/src/core/engine';
import { RecurveError } from '../../../web/src/core/errors';
import type { RecurveModule } from '../../../web/src/core/types';
import { arc, chainEdges, circle, edgeKeys, ellipse, shuffle, toXY } from '../helpers/shapes';
import { loadEngine, loadNodeModule } from '../helpers/wasmModule';
import { findExample } from '../../../web/src/editor/examples';

let engine: Engine;
beforeAll(async () => {
  engine = await loadEngine();
});

const cncur = { algorithm: 'cncur' };

describe('engine over the wasm module', () => {
  it('lists CNCUR with its optional δ parameter', () => {
    const info = engine.algorithms().find((a) => a.id === 'cncur');
    expect(info?.name).toBe('CNCUR');
    const delta = info?.params.find((p) => p.name === 'delta');
    expect(delta?.optional).toBe(true);
    expect(delta!.min).toBeLessThan(delta!.max);
  });

  it('marks the local algorithms and auto incremental, as the live session relies on', () => {
    const local = engine
      .algorithms()
      .filter((a) => a.incremental)
      .map((a) => a.id);
    expect(local.sort()).toEqual(['auto', 'cncur', 'nn-crust']);
    for (const a of engine.algorithms()) expect(typeof a.incremental, a.id).toBe('boolean');
  });

  it('lists what the page was built with (generated/algorithms.json)', () => {
    // The page builds its toolbar from that list before its worker has the module; a
    // stale list would make every page refuse to start.
    expect(JSON.parse(JSON.stringify(engine.algorithms()))).toEqual(builtAlgorithms);
  });

  it('reconstructs a shuffled circle as one closed polyline through neighbours', () => {
    const n = 200;
    const s = shuffle(circle(n), 11);
    const r = engine.reconstruct(s.xy, cncur);
    expect(r.polylines).toHaveLength(1);
    expect(r.polylines[0].closed).toBe(true);
    expect(new Set(r.polylines[0].indices).size).toBe(n);
    expect(edgeKeys(r.edges, (i) => s.original[i])).toEqual(chainEdges(n, true));
    expect(r.stats).toMatchObject({ points: n, edges: n, curves: 1, duplicatesMerged: 0 });
    expect(r.stats.milliseconds).toBeGreaterThanOrEqual(0);
  });

  it('reconstructs an ellipse exactly', () => {
    const n = 150;
    const s = shuffle(ellipse(n, 3, 1), 3);
    const r = engine.reconstruct(s.xy, cncur);
    expect(edgeKeys(r.edges, (i) => s.original[i])).toEqual(chainEdges(n, true));
    expect(r.polylines.map((p) => p.closed)).toEqual([true]);
  });

  it('finds two closed curves for two disjoint circles', () => {
    const a = circle(80, 1, 0, 0);
    const b = circle(60, 0.7, 4, 0);
    const s = shuffle([...a, ...b], 5);
    const r = engine.reconstruct(s.xy, cncur);
    expect(r.polylines).toHaveLength(2);
    expect(r.polylines.every((p) => p.closed)).toBe(true);
    const expected = new Set([...chainEdges(80, true), ...chainEdges(60, true, 80)]);
    expect(edgeKeys(r.edges, (i) => s.original[i])).toEqual(expected);
  });

  it('gives one open polyline ending at the arc ends when δ is set', () => {
    const n = 60;
    const s = shuffle(arc(n, Math.PI), 9);
    const r = engine.reconstruct(s.xy, { algorithm: 'cncur', params: { delta: 1.8 } });
    expect(r.polylines).toHaveLength(1);
    const line = r.polylines[0];
    expect(line.closed).toBe(false);
    const ends = [s.original[line.indices[0]], s.original[line.indices[line.indices.length - 1]]];
    expect(ends.sort((x, y) => x - y)).toEqual([0, n - 1]);
    expect(edgeKeys(r.edges, (i) => s.original[i])).toEqual(chainEdges(n, false));
  });

  it('gives a single path for collinear points', () => {
    const points: [number, number][] = [0, 3, 1, 4, 2].map((t) => [t, 2 * t]);
    const r = engine.reconstruct(toXY(points), cncur);
    expect(r.polylines).toHaveLength(1);
    expect(r.polylines[0].closed).toBe(false);
    // Sorted along the line the indices run 0, 2, 4, 1, 3.
    expect(edgeKeys(r.edges)).toEqual(new Set(['0-2', '2-4', '1-4', '1-3']));
  });

  it('merges exact duplicates into their first occurrence', () => {
    const points = circle(40);
    const withDuplicates = [...points, points[5], points[17]];
    const r = engine.reconstruct(toXY(withDuplicates), cncur);
    expect(r.stats.duplicatesMerged).toBe(2);
    expect(r.stats.points).toBe(42);
    expect(edgeKeys(r.edges)).toEqual(chainEdges(40, true));
  });

  it('throws a RecurveError naming the index of a NaN point', () => {
    const xy = toXY(circle(10));
    xy[2 * 6 + 1] = Number.NaN;
    let caught: unknown;
    try {
      engine.reconstruct(xy, cncur);
    } catch (error) {
      caught = error;
    }
    expect(caught).toBeInstanceOf(RecurveError);
    expect((caught as RecurveError).index).toBe(6);
    expect((caught as RecurveError).message).toMatch(/6/);
  });

  it('handles 0, 1 and 2 points', () => {
    expect(engine.reconstruct(new Float64Array(0), cncur).edges).toHaveLength(0);
    const one = engine.reconstruct(toXY([[1, 2]]), cncur);
    expect(one.edges).toHaveLength(0);
    expect(one.stats.points).toBe(1);
    const two = engine.reconstruct(
      toXY([
        [0, 0],
        [1, 1],
      ]),
      cncur,
    );
    expect(Array.from(two.edges)).toEqual([0, 1]);
    expect(two.polylines).toHaveLength(1);
    expect(two.polylines[0].closed).toBe(false);
  });

  it('reports core errors for an unknown algorithm and an out-of-range parameter', () => {
    const xy = toXY(circle(10));
    expect(() => engine.reconstruct(xy, { algorithm: 'no-such' })).toThrow(/unknown algorithm/);
    expect(() => engine.reconstruct(xy, { algorithm: 'cncur', params: { delta: -3 } })).toThrow(
      RecurveError,
    );
  });

  it('stays usable after an error', () => {
    const bad = toXY(circle(10));
    bad[0] = Infinity;
    expect(() => engine.reconstruct(bad, cncur)).toThrow(RecurveError);
    expect(engine.reconstruct(toXY(circle(10)), cncur).stats.curves).toBe(1);
  });
});

describe('the intermediate graph for the graph layer', () => {
  it('comes from sig-connect2d as flat pairs over caller indices', () => {
    const s = shuffle(circle(80), 4);
    const r = engine.reconstruct(s.xy, { algorithm: 'sig-connect2d' });
    const graph = r.graphEdges!;
    expect(graph).toBeInstanceOf(Uint32Array);
    expect(graph.length % 2).toBe(0);
    expect(graph.length / 2).toBeGreaterThanOrEqual(80);
    for (const i of graph) expect(i).toBeLessThan(80);
    // On a dense circle the SIG graph holds the curve's edges.
    const keys = edgeKeys(graph, (i) => s.original[i]);
    for (const e of chainEdges(80, true)) expect(keys).toContain(e);
  });
});

describe('auto, the default, and its denoised proxy for the proxy layer', () => {
  it('comes first in the registry, so the app and a link without alg= use it', () => {
    expect(engine.algorithms()[0].id).toBe('auto');
  });

  it("gives the gallery's noisy circle as one closed curve, with a proxy to draw", () => {
    const noisy = findExample('noise')!.build();
    const r = engine.reconstruct(noisy.xy, { algorithm: 'auto' });
    expect(r.polylines).toHaveLength(1);
    expect(r.polylines[0].closed).toBe(true);
    expect(r.polylines[0].indices.length).toBe(noisy.xy.length / 2);
    const points = r.proxyPoints!;
    const edges = r.proxyEdges!;
    expect(points).toBeInstanceOf(Float64Array);
    expect(edges).toBeInstanceOf(Uint32Array);
    expect(points.length % 2).toBe(0);
    expect(edges.length).toBeGreaterThan(0);
    for (const i of edges) expect(i).toBeLessThan(points.length / 2);
  });

  it('builds no proxy for clean samples', () => {
    const r = engine.reconstruct(shuffle(circle(120), 3).xy, { algorithm: 'auto' });
    expect(r.polylines).toHaveLength(1);
    expect(r.proxyPoints).toBeUndefined();
    expect(r.proxyEdges).toBeUndefined();
  });
});

describe('Delaunay edges for the Delaunay layer', () => {
  it('returns the triangulation over caller indices', async () => {
    expect(typeof (await loadNodeModule()).delaunayEdges).toBe('function');
    const s = shuffle(circle(30), 2);
    const edges = engine.delaunayEdges(s.xy);
    // A convex polygon's triangulation has 2n - 3 edges, the hull among them.
    expect(edges.length / 2).toBe(2 * 30 - 3);
    const keys = edgeKeys(edges, (i) => s.original[i]);
    for (const hull of chainEdges(30, true)) expect(keys).toContain(hull);
  });

  it('throws a RecurveError naming a non-finite point', () => {
    const xy = toXY(circle(8));
    xy[2 * 3] = Number.NaN;
    expect(() => engine.delaunayEdges(xy)).toThrow(expect.objectContaining({ index: 3 }));
  });
});

describe('engine error path (wrapper only)', () => {
  // Only what these tests call; the rest of the module is never reached.
  function partialModule(methods: Partial<RecurveModule>): RecurveModule {
    return methods as RecurveModule;
  }

  function fakeModule(reply: unknown): RecurveModule {
    return partialModule({
      reconstruct: () => reply as never,
      algorithms: () => [],
    });
  }

  it('turns {error, index} into a RecurveError carrying both', () => {
    const e = new Engine(fakeModule({ error: 'point 3 is bad', index: 3 }));
    expect(() => e.reconstruct(new Float64Array(8), cncur)).toThrow(
      expect.objectContaining({ name: 'RecurveError', message: 'point 3 is bad', index: 3 }),
    );
  });

  it('maps index -1 to null', () => {
    const e = new Engine(fakeModule({ error: 'nope', index: -1 }));
    expect(() => e.reconstruct(new Float64Array(0), cncur)).toThrow(
      expect.objectContaining({ index: null }),
    );
  });

  it('rejects an odd-length coordinate array before calling the core', () => {
    let called = false;
    const e = new Engine(
      partialModule({
        reconstruct: () => {
          called = true;
          return { error: 'x', index: -1 };
        },
        algorithms: () => [],
      }),
    );
    expect(() => e.reconstruct(new Float64Array(3), cncur)).toThrow(/odd length/);
    expect(called).toBe(false);
  });
});

describe('benchmark metrics and dataset through the engine', () => {
  it('generates every feature class with truth over its own points', () => {
    const cases = engine.generateDataset(1);
    expect(new Set(cases.map((c) => c.featureClass))).toEqual(new Set(engine.datasetClasses()));
    for (const c of cases) {
      const n = c.xy.length / 2;
      expect(c.truth.length % 2, c.name).toBe(0);
      expect(Math.max(...c.truth), c.name).toBeLessThan(n);
    }
    expect(() => engine.generateDataset(-2)).toThrow(RecurveError);
  });

  it('scores a reconstruction: exact against itself, F1 below 1 with an edge missing', () => {
    const c = engine.generateDataset(1).find((x) => x.name === 'smooth-circle-dense')!;
    const r = engine.reconstruct(c.xy, cncur);
    expect(engine.evaluate(c.xy, r.edges, c.truth)).toMatchObject({ exact: true, f1: 1 });
    const missing = engine.evaluate(c.xy, c.truth.subarray(2), c.truth);
    expect(missing.exact).toBe(false);
    expect(missing.precision).toBe(1);
    expect(missing.recall).toBeCloseTo(1 - 2 / c.truth.length, 12);
    expect(missing.hausdorff).toBeGreaterThan(0);
  });

  it('measures topology: pieces and cycles over all points, against the truth', () => {
    const c = engine.generateDataset(1).find((x) => x.name === 'smooth-circle-dense')!;
    const right = engine.evaluate(c.xy, c.truth, c.truth);
    expect(right).toMatchObject({ components: 1, cycles: 1, topologyCorrect: true });
    // Two edges dropped: the circle becomes two open pieces and loses its cycle.
    const broken = engine.evaluate(c.xy, Uint32Array.from([...c.truth].slice(4)), c.truth);
    expect(broken.truthComponents).toBe(1);
    expect(broken.truthCycles).toBe(1);
    expect(broken.cycles).toBe(0);
    expect(broken.topologyCorrect).toBe(false);
  });

  it('reports truth that does not fit the points as a RecurveError', () => {
    const xy = toXY(circle(4));
    expect(() => engine.evaluate(xy, Uint32Array.of(0, 1), Uint32Array.of(0, 9))).toThrow(
      RecurveError,
    );
    expect(engine.evaluate(xy, Uint32Array.of(0, 1), Uint32Array.of(0, 1)).exact).toBe(true);
  });
});

describe('core exceptions become RecurveErrors and leave the module usable', () => {
  const valid = () => {
    const r = engine.reconstruct(toXY(circle(24)), cncur);
    expect(r.stats).toMatchObject({ points: 24, edges: 24, curves: 1 });
  };

  function coreError(call: () => unknown): RecurveError {
    let caught: unknown = null;
    try {
      call();
    } catch (error) {
      caught = error;
    }
    expect(caught).toBeInstanceOf(RecurveError);
    return caught as RecurveError;
  }

  it('a NaN, an infinite and a huge coordinate name their point', () => {
    for (const [value, text] of [
      [Number.NaN, /point 4 has a non-finite coordinate/],
      [-Infinity, /point 4 has a non-finite coordinate/],
      [1e200, /point 4 has a coordinate beyond/],
    ] as const) {
      const xy = toXY(circle(10));
      xy[9] = value;
      const e = coreError(() => engine.reconstruct(xy, cncur));
      expect(e.message).toMatch(text);
      expect(e.index).toBe(4);
      valid();
    }
  });

  it('an unknown algorithm lists the known ones', () => {
    const e = coreError(() => engine.reconstruct(toXY(circle(10)), { algorithm: 'spline' }));
    expect(e.message).toMatch(/^unknown algorithm 'spline' \(known: .*cncur/);
    expect(e.index).toBeNull();
    valid();
  });

  it('every parameter of every algorithm refuses values outside its range', () => {
    const xy = toXY(circle(30));
    for (const a of engine.algorithms()) {
      for (const p of a.params) {
        for (const value of [p.min - 1, p.max + 1]) {
          const e = coreError(() =>
            engine.reconstruct(xy, { algorithm: a.id, params: { [p.name]: value } }),
          );
          expect(e.message, `${a.id}.${p.name}=${value}`).toMatch(
            new RegExp(`parameter '${p.name}' of '${a.id}' must be within`),
          );
        }
      }
      const e = coreError(() => engine.reconstruct(xy, { algorithm: a.id, params: { zeta: 1 } }));
      expect(e.message).toMatch(/unknown parameter 'zeta'/);
      valid();
    }
  });

  it('more than 4,000,000 points are refused with the limit in the message', () => {
    // Materialised for real (64 MB), so the check is the one the app would hit.
    const xy = new Float64Array(2 * 4_000_001);
    for (let i = 0; i < xy.length; ++i) xy[i] = i;
    const e = coreError(() => engine.reconstruct(xy, cncur));
    expect(e.message).toBe('too many points: 4000001 (the limit is 4000000)');
    expect(() => engine.delaunayEdges(xy)).toThrow(/too many points/);
    valid();
  });
});

describe('bad arguments from JavaScript callers', () => {
  const xy = new Float64Array([0, 0, 1, 0, 0, 1, 1, 1]);
  // Each call as a caller without the types might make it; the casts stand for that.
  const badCalls: [string, () => unknown, RegExp][] = [
    ['a plain Array', () => engine.reconstruct([0, 0, 1, 1] as never, cncur), /xy.*Float64Array/],
    [
      'a BigInt parameter',
      () => engine.reconstruct(xy, { algorithm: 'cncur', params: { delta: 2n as never } }),
      /parameter delta/,
    ],
    [
      'a Symbol parameter',
      () => engine.reconstruct(xy, { algorithm: 'cncur', params: { delta: Symbol() as never } }),
      /parameter delta/,
    ],
    [
      'a non-string algorithm',
      () => engine.reconstruct(xy, { algorithm: 3 as never }),
      /options\.algorithm/,
    ],
    ['no options', () => engine.reconstruct(xy, null as never), /options/],
    [
      'Delaunay of an odd-length array',
      () => engine.delaunayEdges(xy.subarray(0, 5)),
      /odd length 5/,
    ],
    [
      'evaluate with odd-length edges',
      () => engine.evaluate(xy, Uint32Array.of(0, 1, 2), Uint32Array.of(0, 1)),
      /edges.*odd length 3/,
    ],
    [
      'evaluate with odd-length truth',
      () => engine.evaluate(xy, Uint32Array.of(0, 1), Uint32Array.of(0)),
      /truth.*odd length 1/,
    ],
    [
      'evaluate with odd-length points',
      () => engine.evaluate(xy.subarray(0, 3), Uint32Array.of(0, 1), Uint32Array.of(0, 1)),
      /xy.*odd length 3/,
    ],
    [
      'evaluate with a plain Array of edges',
      () => engine.evaluate(xy, [0, 1] as never, Uint32Array.of(0, 1)),
      /edges must be a Uint32Array/,
    ],
  ];

  it.each(badCalls)('%s throws a RecurveError naming the argument', (_, call, message) => {
    let caught: unknown;
    try {
      call();
    } catch (error) {
      caught = error;
    }
    expect(caught).toBeInstanceOf(RecurveError);
    expect((caught as Error).message).toMatch(message);
  });

  it('leaks no embind handle however often they are made', () => {
    const before = engine.liveHandles();
    for (let k = 0; k < 200; ++k) {
      for (const [, call] of badCalls) expect(call).toThrow(RecurveError);
    }
    expect(engine.liveHandles()).toBe(before);
    // And the module still works afterwards.
    expect(engine.reconstruct(xy, cncur).edges.length).toBeGreaterThan(0);
  });
});

describe('stray points through the module and the worker protocol', () => {
  it('lists the points auto leaves out, unless told not to, and carries them across the worker', async () => {
    const { packReconstruction, unpackReconstruction } = await import('../../../web/src/core/pack');
    const pts = [...circle(120), [1.6, 0.2] as [number, number], [1.62, 0.21] as [number, number]];
    const xy = toXY(pts);
    expect(
      engine.reconstruct(xy, { algorithm: 'auto', params: { outliers: 0 } }).outliers,
    ).toBeUndefined();
    const r = engine.reconstruct(xy, { algorithm: 'auto' });
    expect([...(r.outliers ?? [])]).toEqual([120, 121]);
    expect(r.polylines).toHaveLength(1);
    const { packed } = packReconstruction(r);
    expect([...(unpackReconstruction(structuredClone(packed)).outliers ?? [])]).toEqual([120, 121]);
    // Scored against the circle's truth, the two points on no true edge are its outliers:
    // both left out, and the circle itself exact.
    const truth = new Uint32Array(240);
    for (let k = 0; k < 120; ++k) truth.set([k, (k + 1) % 120], 2 * k);
    const score = engine.evaluate(xy, r.edges, truth);
    expect(score).toMatchObject({ exact: true, truthOutliers: 2, outliersLeftOut: 2 });
    expect(score.outlierPrecision).toBe(1);
    const joined = engine.reconstruct(xy, { algorithm: 'auto', params: { outliers: 0 } });
    expect(engine.evaluate(xy, joined.edges, truth)).toMatchObject({ outliersLeftOut: 0 });
  });

  it('gives every case of the outliers class its stray points, and no other case any', () => {
    for (const c of engine.generateDataset(2)) {
      expect(c.outliers.length > 0, c.name).toBe(c.featureClass === 'outliers');
      for (const o of c.outliers) expect(o, c.name).toBeLessThan(c.xy.length / 2);
    }
  });
});
