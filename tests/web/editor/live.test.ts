// Live editing: LiveEdges keeps its slots, its id table and its dirty range
// consistent under random changes, and LiveSession keeps the session's edges equal to a
// fresh reconstruction of the drawing through random edits, undo, redo and imports.
import { beforeAll, describe, expect, it } from 'vitest';
import type { Engine } from '../../../web/src/core/engine';
import { SessionClient } from '../../../web/src/core/sessionClient';
import { Drawing } from '../../../web/src/editor/drawing';
import { LiveEdges, unknownColour } from '../../../web/src/model/liveEdges';
import { LiveSession } from '../../../web/src/editor/liveSession';
import { InProcessWorker } from '../helpers/inProcessWorker';
import { random } from '../helpers/shapes';
import { loadEngine } from '../helpers/wasmModule';

let engine: Engine;
beforeAll(async () => {
  engine = await loadEngine();
});

/** Sorted "a-b" keys of flat pairs, a < b, skipping hidden (equal) pairs. */
function keys(flat: ArrayLike<number>, count = flat.length / 2): string[] {
  const out: string[] = [];
  for (let k = 0; k < count; ++k) {
    const a = flat[2 * k];
    const b = flat[2 * k + 1];
    if (a !== b) out.push(a < b ? `${a}-${b}` : `${b}-${a}`);
  }
  return out.sort();
}

describe('LiveEdges', () => {
  it('matches a set model, and uploading only the dirty slots reproduces every slot', () => {
    const rand = random(5);
    const live = new LiveEdges();
    const model = new Set<string>();
    // What a renderer holds: updated only from the dirty ranges.
    let gpu = new Uint32Array(0);
    for (let step = 0; step < 20_000; ++step) {
      const a = Math.floor(rand() * 60);
      const b = a + 1 + Math.floor(rand() * 60);
      const key = `${a}-${b}`;
      if (rand() < 0.55) {
        live.add(a, b, a + 1000, b + 1000, a % 7);
        model.add(key);
      } else {
        expect(live.remove(a, b)).toBe(model.delete(key));
      }
      expect(live.has(a, b)).toBe(model.has(key));
      if (step % 97 === 0) {
        const dirty = live.dirty.take();
        if (dirty === 'all' || gpu.length < live.pairs.length) {
          gpu = live.pairs.slice();
        } else if (dirty) {
          gpu.set(live.pairs.subarray(2 * dirty.from, 2 * dirty.to), 2 * dirty.from);
        }
        expect(keys(gpu, live.count)).toEqual(keys(live.pairs, live.count));
      }
    }
    expect(live.count).toBe(model.size);
    expect(keys(live.idPairs())).toEqual([...model].sort());
    // Slots hold the drawing indices they were given.
    expect(keys(live.pairs, live.count)).toEqual(
      [...model]
        .map((k) =>
          k
            .split('-')
            .map((v) => Number(v) + 1000)
            .join('-'),
        )
        .sort(),
    );
  });

  it('hides edges whose points are gone after a remap, and recolours from indices', () => {
    const live = new LiveEdges();
    live.add(0, 1, 0, 1, unknownColour);
    live.add(1, 2, 1, 2, unknownColour);
    live.remap(Int32Array.of(0, -1, 1));
    expect(keys(live.pairs, live.count)).toEqual([]);
    live.remap(Int32Array.of(2, 0, 1));
    expect(keys(live.pairs, live.count)).toEqual(['0-1', '0-2']);
    live.recolour(Uint8Array.of(3, 4, 5));
    expect([...live.colours.subarray(0, 2)].sort()).toEqual([3, 5]);
  });
});

describe('LiveEdges.openEnds', () => {
  it('lists the points of degree one, and recomputes only after a change', () => {
    const live = new LiveEdges();
    live.add(0, 1, 0, 1, 0);
    live.add(1, 2, 1, 2, 0);
    live.add(5, 6, 5, -1, 0); // hidden: its second point is gone
    const ends = live.openEnds(7);
    expect([...ends]).toEqual([0, 2]);
    expect(live.openEnds(7)).toBe(ends);
    live.add(0, 2, 0, 2, 0); // closes the triangle
    expect([...live.openEnds(7)]).toEqual([]);
    live.remove(1, 2);
    expect([...live.openEnds(7)]).toEqual([1, 2]);
  });
});

describe('LiveSession', () => {
  async function start(algorithm: string, params: Record<string, number> = {}) {
    const client = await SessionClient.start(() => new InProcessWorker(engine));
    const drawing = new Drawing();
    const live = new LiveSession(client, drawing, { algorithm, params }, engine.algorithms());
    drawing.onChange((change) => live.apply(change));
    return { client, drawing, live };
  }

  function expectFresh(drawing: Drawing, live: LiveSession, options: object, context: string) {
    const expected = engine.reconstruct(drawing.points.view(), options);
    expect(live.current, context).toBe(true);
    expect(keys(live.edges.pairs, live.edges.count), context).toEqual(keys(expected.edges));
    const d = live.delaunayEdges;
    if (d) {
      const triangulation = engine.delaunayEdges(drawing.points.view());
      expect(keys(d.pairs, d.count), `${context}: Delaunay`).toEqual(keys(triangulation));
    }
  }

  for (const [algorithm, params] of [
    ['cncur', { delta: 1.8 }],
    ['nn-crust', {}],
  ] as const) {
    it(`${algorithm}: the live edges equal a fresh reconstruction after random editing`, async () => {
      const { client, drawing, live } = await start(algorithm, params);
      const options = { algorithm, params };
      const rand = random(algorithm.length);
      const curve = (n: number, cx: number) =>
        Float64Array.from({ length: 2 * n }, (_, k) =>
          k % 2 === 0 ? cx + Math.cos((k >> 1) * 0.3) : Math.sin((k >> 1) * 0.3) + rand() * 1e-3,
        );
      drawing.reset(curve(40, 0));
      await live.settled();
      expectFresh(drawing, live, options, 'initial');
      // The Delaunay layer on for the second half of the edits, off and on again once.
      const delaunayFrom = 100;
      let group = 1;
      for (let step = 0; step < 250; ++step) {
        const n = drawing.points.count;
        const r = rand();
        let label: string;
        if (r < 0.25 || n < 5) {
          label = 'stroke';
          const g = group++;
          for (let k = 0; k < 4; ++k) drawing.add([rand() * 4 - 1, rand() * 3 - 1.5], g);
        } else if (r < 0.38) {
          label = 'drag of a selection';
          const picked = new Set<number>();
          for (let k = 0; k < 4; ++k) picked.add(Math.floor(rand() * n));
          const indices = Uint32Array.from([...picked].sort((p, q) => p - q));
          const g = group++;
          for (let k = 1; k <= 3; ++k) {
            const xy = new Float64Array(2 * indices.length);
            indices.forEach((i, j) => {
              xy[2 * j] = drawing.points.x(i) + 0.02 * k;
              xy[2 * j + 1] = drawing.points.y(i) - 0.01 * k;
            });
            drawing.moveMany(indices, xy, g);
          }
        } else if (r < 0.5) {
          label = 'drag';
          const i = Math.floor(rand() * n);
          const g = group++;
          for (let k = 0; k < 5; ++k) {
            drawing.move(i, drawing.points.x(i) + (rand() - 0.5) * 0.1, drawing.points.y(i), g);
          }
        } else if (r < 0.62) {
          label = 'remove';
          drawing.remove([Math.floor(rand() * n), Math.floor(rand() * n)]);
        } else if (r < 0.8) {
          label = 'undo';
          drawing.undo();
        } else if (r < 0.95) {
          label = 'redo';
          drawing.redo();
        } else {
          label = 'replace';
          drawing.replace(curve(30 + Math.floor(rand() * 20), rand()), 'import');
        }
        if (step === delaunayFrom || step === delaunayFrom + 60) live.setDelaunay(true);
        if (step === delaunayFrom + 40) live.setDelaunay(false);
        // Half the time several edits queue before the session answers.
        if (rand() < 0.5) {
          await live.settled();
          expectFresh(drawing, live, options, `step ${step} (${label})`);
        }
      }
      await live.settled();
      expect(live.delaunayEdges).not.toBeNull();
      expectFresh(drawing, live, options, 'final');
      live.dispose();
      client.dispose();
    });
  }

  it('turns off for a global algorithm and back on for a local one', async () => {
    const { client, drawing, live } = await start('cncur');
    drawing.reset(Float64Array.from({ length: 60 }, (_, k) => (k % 2 ? Math.sin(k) : Math.cos(k))));
    await live.settled();
    expect(live.active).toBe(true);
    live.setOptions({ algorithm: 'sig-connect2d', params: {} });
    await live.settled();
    await live.settled();
    expect(live.active).toBe(false);
    expect(live.isLocal('sig-connect2d')).toBe(false);
    drawing.add([0.5, 0.5]); // ignored while off
    live.setOptions({ algorithm: 'nn-crust', params: {} });
    await live.settled();
    expectFresh(drawing, live, { algorithm: 'nn-crust', params: {} }, 'back on');
    live.dispose();
    client.dispose();
  });
});
