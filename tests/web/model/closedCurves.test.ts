// Where "closed" comes from (a new user saw the 3-point remnant of a lasso-erased circle
// called closed): the core's polyline extraction calls a curve closed only when it is a
// real cycle of the result's edges, on batch results and on a session's after removals
// alike. The remnant is called closed because it is one: the SIG rule under auto (and
// sigdt) joins any three points that are not collinear into a triangle, since the spheres
// of influence of the two outer ones always touch (|AC| <= |AB| + |BC| = r_A + r_C), and
// the open-end caps (sig::openCappedEnds) only cut such a chord at the end of a longer
// curve. The fix belongs in the core (see the `fails` test below).
import { beforeAll, describe, expect, it } from 'vitest';
import type { Engine } from '../../../web/src/core/engine';
import type { Reconstruction } from '../../../web/src/core/types';
import { presetParams } from '../helpers/registry';
import { loadEngine } from '../helpers/wasmModule';

let engine: Engine;
beforeAll(async () => {
  engine = await loadEngine();
});

/** Every curve called closed is a cycle of the edges: three or more distinct points, each
 * joined to the next and the last to the first. */
function expectClosedAreCycles(r: Reconstruction, label: string): void {
  const edges = new Set<string>();
  for (let k = 0; k < r.edges.length; k += 2) edges.add(`${r.edges[k]} ${r.edges[k + 1]}`);
  const joined = (a: number, b: number) => edges.has(`${Math.min(a, b)} ${Math.max(a, b)}`);
  for (const line of r.polylines) {
    if (!line.closed) continue;
    const ix = Array.from(line.indices);
    expect(ix.length, label).toBeGreaterThanOrEqual(3);
    expect(new Set(ix).size, label).toBe(ix.length);
    ix.forEach((a, i) => expect(joined(a, ix[(i + 1) % ix.length]), label).toBe(true));
  }
}

/** `n` points clicked evenly around a circle, slightly off (a hand is not exact). */
function clickedCircle(n: number): Float64Array {
  const xy = new Float64Array(2 * n);
  for (let k = 0; k < n; ++k) {
    const t = (2 * Math.PI * k) / n;
    xy[2 * k] = 200 * Math.cos(t) + 2 * Math.sin(7 * k);
    xy[2 * k + 1] = 200 * Math.sin(t) + 2 * Math.cos(5 * k);
  }
  return xy;
}

const local = ['auto', 'cncur', 'nn-crust', 'sigdt', 'crust'];
const options = (algorithm: string) => ({ algorithm, params: presetParams(algorithm) });

describe('a curve is called closed only when it is a cycle', () => {
  it('for every remnant of a clicked circle erased down point by point, batch and session', () => {
    for (const algorithm of local) {
      for (const n of [8, 12, 16, 20]) {
        const xy = clickedCircle(n);
        const session = engine.createSession(options(algorithm));
        const ids = session.insert(xy);
        for (let keep = n - 1; keep >= 2; --keep) {
          session.remove([ids[keep]]);
          const label = `${algorithm}, ${keep} of ${n}`;
          expectClosedAreCycles(session.result(), `${label} (session)`);
          expectClosedAreCycles(
            engine.reconstruct(xy.slice(0, 2 * keep), options(algorithm)),
            label,
          );
        }
        session.dispose();
      }
    }
  });

  it('for three clicks at the corners of a triangle, which stay one closed curve', () => {
    const triangle = Float64Array.of(0, 0, 200, 0, 100, 170);
    for (const algorithm of ['auto', 'cncur', 'sigdt']) {
      const r = engine.reconstruct(triangle, options(algorithm));
      expectClosedAreCycles(r, algorithm);
      expect(
        r.polylines.map((p) => p.closed),
        algorithm,
      ).toEqual([true]);
    }
  });

  it('CNCUR (the live session path) leaves the 3-point remnant of a circle open', () => {
    for (const n of [8, 12, 16, 20]) {
      const r = engine.reconstruct(clickedCircle(n).slice(0, 6), options('cncur'));
      expect(r.edges.length / 2, `${n}`).toBe(2);
      expect(r.polylines.map((p) => p.closed)).toEqual([false]);
    }
  });

  // sig::openCappedEnds cuts the side opposite an angle of 120 degrees or more of a
  // three-sample piece (a turn of at most 60, as along a curve), leaving v, u, w open; the
  // triangle of three clicked corners above (angles under 120) stays closed.
  it('auto leaves the 3-point remnant of a clicked circle open', () => {
    for (const n of [8, 12, 16, 20]) {
      const r = engine.reconstruct(clickedCircle(n).slice(0, 6), options('auto'));
      expect(r.edges.length / 2, `${n}`).toBe(2);
      expect(r.polylines.map((p) => p.closed)).toEqual([false]);
    }
  });
});
