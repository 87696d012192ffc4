// The session wrapper's own promises, method by method (session.test.ts checks the
// results against reconstruct()): moveMany's pairing of ids and points, what info()
// reports of the last edit, options that cannot be changed from outside, and every call
// after dispose() refused.
import { describe, expect, it } from 'vitest';
import { RecurveError } from '../../../web/src/core/errors';
import { useEngineSessions } from '../helpers/engineSessions';

const { engine, createSession } = useEngineSessions();

/** A circle of n points, as flat coordinates. */
function circle(n: number): Float64Array {
  const xy = new Float64Array(2 * n);
  for (let k = 0; k < n; ++k) {
    xy[2 * k] = Math.cos((2 * Math.PI * k) / n);
    xy[2 * k + 1] = Math.sin((2 * Math.PI * k) / n);
  }
  return xy;
}

describe('Session', () => {
  it('gives consecutive ids, and moves many points to theirs in order', () => {
    const session = createSession({ algorithm: 'cncur' });
    expect([...session.insert(circle(12))]).toEqual([...Array(12).keys()]);
    expect([...session.insert(Float64Array.of(5, 5))]).toEqual([12]);
    // Two points swapped by moveMany (as ids and as a Uint32Array) are the same curve.
    const before = [...session.result().edges];
    const xy = circle(12);
    session.moveMany([0, 1], Float64Array.of(xy[2], xy[3], xy[0], xy[1]));
    session.moveMany(Uint32Array.of(0, 1), Float64Array.of(xy[0], xy[1], xy[2], xy[3]));
    expect([...session.result().edges]).toEqual(before);
    expect(session.info()).toMatchObject({ points: 13, idBound: 13 });
  });

  it('refuses moveMany with a point count that is not the id count, and bad ids', () => {
    const session = createSession({ algorithm: 'cncur' });
    session.insert(circle(6));
    expect(() => session.moveMany([0, 1], Float64Array.of(1, 1))).toThrow(
      'session.moveMany: 2 ids but 1 points in xy',
    );
    expect(() => session.moveMany([0], Float64Array.of(1, 1, 2, 2))).toThrow(
      'session.moveMany: 1 ids but 2 points in xy',
    );
    expect(() => session.moveMany([0.5], Float64Array.of(1, 1))).toThrow(
      /^session\.moveMany: ids\[0\] must be a point id/,
    );
    expect(() => session.moveMany([0], Float64Array.of(1))).toThrow(
      /^session\.moveMany: xy: coordinate array has odd length 1/,
    );
    const text = '1' as unknown as number;
    expect(() => session.move(0, 0, text)).toThrow(
      'session.move: y must be a number, got a string',
    );
    expect(() => session.move(0, text, 0)).toThrow(
      'session.move: x must be a number, got a string',
    );
    expect(() => session.move(-1, 0, 0)).toThrow(/^session\.move: id/);
    expect(() => session.remove([0.5])).toThrow(/^session\.remove: ids\[0\]/);
    expect(() => session.insert(Float64Array.of(1))).toThrow(/^session\.insert: xy/);
  });

  it('reports the last edit: in place and how many places it re-decided, or a recompute', () => {
    const local = createSession({ algorithm: 'cncur' });
    local.insert(circle(40));
    local.result();
    local.move(3, 1.01, 0.3);
    const info = local.info();
    expect(info.incremental).toBe(true);
    expect(info.lastEdit.incremental).toBe(true);
    expect(info.lastEdit.recomputedVertices).toBeGreaterThan(0);
    expect(info.lastEdit.recomputedVertices).toBeLessThan(40);
    expect(info.lastEdit.milliseconds).toBeGreaterThanOrEqual(0);

    const global = createSession({ algorithm: 'crust' });
    global.insert(circle(40));
    global.move(3, 1.01, 0.3);
    expect(global.incremental).toBe(false);
    expect(global.info().lastEdit).toMatchObject({ incremental: false, recomputedVertices: 0 });
  });

  it('keeps its options to itself: the caller’s object and the one returned are copies', () => {
    const options = { algorithm: 'cncur', params: { delta: 1.5 } };
    const session = createSession(options);
    options.params.delta = 3;
    expect(session.options).toMatchObject({ algorithm: 'cncur', params: { delta: 1.5 } });
    session.options.params!.delta = 4;
    expect(session.options.params).toEqual({ delta: 1.5 });
    const next = { algorithm: 'nn-crust', params: {} as Record<string, number> };
    session.setOptions(next);
    next.params.x = 1;
    expect(session.options).toMatchObject({ algorithm: 'nn-crust', params: {} });
    expect(session.options.params).toEqual({});
    expect(session.incremental).toBe(true);
    session.setOptions({ algorithm: 'crust' });
    expect(session.incremental).toBe(false);
  });

  it('keeps its options when new ones are refused', () => {
    const session = createSession({ algorithm: 'cncur', params: { delta: 1.5 } });
    expect(() => session.setOptions({ algorithm: 'cncur', params: { delta: 0.1 } })).toThrow(
      RecurveError,
    );
    expect(session.options).toMatchObject({ algorithm: 'cncur', params: { delta: 1.5 } });
    expect(session.incremental).toBe(true);
  });

  it('refuses every call after dispose(), and a second dispose() is harmless', () => {
    const session = engine().createSession({ algorithm: 'cncur' });
    session.insert(circle(6));
    expect(session.disposed).toBe(false);
    session.dispose();
    session.dispose();
    expect(session.disposed).toBe(true);
    const calls: [string, () => unknown][] = [
      ['insert', () => session.insert(Float64Array.of(0, 0))],
      ['move', () => session.move(0, 1, 1)],
      ['moveMany', () => session.moveMany([0], Float64Array.of(1, 1))],
      ['remove', () => session.remove([0])],
      ['setOptions', () => session.setOptions({ algorithm: 'crust' })],
      ['result', () => session.result()],
      ['changes', () => session.changes()],
      ['delaunayEdges', () => session.delaunayEdges()],
      ['info', () => session.info()],
    ];
    for (const [name, call] of calls) {
      expect(call, name).toThrow('this session has been disposed');
    }
  });
});
