// The live layer's bookkeeping on its own: what a partial redraw is told (the journal of
// drawn edges added and removed), which slots an upload must refresh, how hidden edges
// (a point the drawing no longer has) stay out of both, and the colours and open ends the
// renderer reads. The random comparison with a set model is in live.test.ts.
import { describe, expect, it } from 'vitest';
import { DirtyRange } from '../../../web/src/model/dirtyRange';
import { edgeColour, LiveEdges, unknownColour } from '../../../web/src/model/liveEdges';
import { random } from '../helpers/shapes';

/** The slots as "ia-ib:colour" strings, in slot order. */
function slots(live: LiveEdges): string[] {
  const out: string[] = [];
  for (let s = 0; s < live.count; ++s)
    out.push(`${live.pairs[2 * s]}-${live.pairs[2 * s + 1]}:${live.colours[s]}`);
  return out;
}

describe('LiveEdges journal', () => {
  it('keeps nothing until asked, then hands out each drawn addition and removal once', () => {
    const live = new LiveEdges();
    live.add(0, 1, 0, 1, 2);
    expect(live.takeChanges()).toBeNull();
    live.trackChanges();
    expect(live.takeChanges()).toEqual([]);
    live.add(1, 2, 1, 2, 3);
    live.add(2, 3, 2, 3, 4);
    expect(live.remove(0, 1)).toBe(true);
    expect(live.takeChanges()).toEqual([1, 2, 3, 1, 2, 3, 4, 1, 0, 1, 2, -1]);
    expect(live.takeChanges()).toEqual([]);
  });

  it('leaves hidden edges out, added or removed', () => {
    const live = new LiveEdges();
    live.trackChanges();
    live.add(0, 1, -1, 4, 0);
    live.add(1, 2, 4, -1, 0);
    live.add(2, 3, 5, 5, 0);
    live.add(3, 4, 0, 7, 1);
    expect(live.takeChanges()).toEqual([0, 7, 1, 1]);
    live.remove(0, 1);
    live.remove(2, 3);
    expect(live.takeChanges()).toEqual([]);
    live.remove(3, 4);
    expect(live.takeChanges()).toEqual([0, 7, 1, -1]);
  });

  it('says null (everything may have changed) after a clear, a remap or a recolour', () => {
    const live = new LiveEdges();
    live.trackChanges();
    live.add(0, 1, 0, 1, 0);
    live.clear();
    expect(live.takeChanges()).toBeNull();
    expect(live.takeChanges()).toEqual([]);
    live.add(0, 1, 0, 1, 0);
    live.remap(Int32Array.of(1, 0));
    expect(live.takeChanges()).toBeNull();
    live.recolour(Uint8Array.of(4, 4));
    expect(live.takeChanges()).toBeNull();
    expect(live.takeChanges()).toEqual([]);
  });

  it('a second trackChanges keeps what the journal already holds', () => {
    const live = new LiveEdges();
    live.trackChanges();
    live.add(0, 1, 0, 1, 0);
    live.trackChanges();
    expect(live.takeChanges()).toEqual([0, 1, 0, 1]);
  });
});

describe('LiveEdges slots', () => {
  it('adding an edge twice keeps one slot, and removing an absent one changes nothing', () => {
    const live = new LiveEdges();
    live.add(0, 1, 0, 1, 0);
    live.dirty.take();
    const version = live.version;
    live.add(0, 1, 5, 6, 3);
    expect(live.count).toBe(1);
    expect(slots(live)).toEqual(['0-1:0']);
    expect(live.remove(1, 2)).toBe(false);
    expect(live.version).toBe(version);
    expect(live.dirty.take()).toBeNull();
  });

  it('moves the last slot into a removed one and marks both for upload', () => {
    const live = new LiveEdges();
    for (let k = 0; k < 5; ++k) live.add(k, k + 1, 10 + k, 11 + k, k);
    live.dirty.take();
    live.remove(1, 2);
    expect(slots(live)).toEqual(['10-11:0', '14-15:4', '12-13:2', '13-14:3']);
    expect(live.dirty.take()).toEqual({ from: 1, to: 5 });
    expect(live.has(4, 5)).toBe(true);
    live.remove(4, 5); // now in slot 1
    expect(slots(live)).toEqual(['10-11:0', '13-14:3', '12-13:2']);
    // Removing the last slot moves nothing: only it is marked.
    live.dirty.take();
    live.remove(2, 3);
    expect(live.dirty.take()).toEqual({ from: 2, to: 3 });
  });

  it('grows past its first capacity and keeps every edge findable after removals', () => {
    const live = new LiveEdges();
    const n = 300;
    for (let k = 0; k < n; ++k) live.add(k, k + 7, k, k + 7, k % 9);
    expect(live.count).toBe(n);
    for (let k = 0; k < n; k += 3) expect(live.remove(k, k + 7)).toBe(true);
    for (let k = 0; k < n; ++k) expect(live.has(k, k + 7)).toBe(k % 3 !== 0);
    expect(live.count).toBe(n - Math.ceil(n / 3));
    for (let s = 0; s < live.count; ++s) {
      const a = live.pairs[2 * s];
      expect(live.pairs[2 * s + 1]).toBe(a + 7);
      expect(live.colours[s]).toBe(a % 9);
    }
  });

  it('finds every edge of a dense id range through many deletions (probe runs that wrap)', () => {
    const live = new LiveEdges();
    const present = new Set<string>();
    // All pairs of 40 ids fill the table to half, so probe runs are long and wrap its end.
    for (let a = 0; a < 40; ++a)
      for (let b = a + 1; b < 40; ++b) {
        live.add(a, b, a, b, 0);
        present.add(`${a}-${b}`);
      }
    for (let a = 0; a < 40; ++a)
      for (let b = a + 1; b < 40; b += 2) {
        expect(live.remove(a, b)).toBe(true);
        present.delete(`${a}-${b}`);
        if ((a * 40 + b) % 37 === 0)
          for (const key of present) {
            const [x, y] = key.split('-').map(Number);
            expect(live.has(x, y), key).toBe(true);
          }
      }
    for (let a = 0; a < 40; ++a)
      for (let b = a + 1; b < 40; ++b) expect(live.has(a, b)).toBe(present.has(`${a}-${b}`));
  });

  it('finds what is left after removals from a half-full table, in many random sets', () => {
    // 31 edges fill the first table (64 entries) to half: runs of probes often wrap past
    // its end, where a removal must move the run's later entries back across the wrap.
    let seed = 12345;
    const next = () => (seed = (Math.imul(seed, 1103515245) + 12345) >>> 0) / 2 ** 32;
    for (let trial = 0; trial < 400; ++trial) {
      const live = new LiveEdges();
      const edges: [number, number][] = [];
      while (edges.length < 31) {
        const a = Math.floor(next() * 1000);
        const b = a + 1 + Math.floor(next() * 1000);
        if (live.has(a, b)) continue;
        live.add(a, b, 0, 1, 0);
        edges.push([a, b]);
      }
      const kept: [number, number][] = [];
      for (const [a, b] of edges) {
        if (next() < 0.5) kept.push([a, b]);
        else live.remove(a, b);
      }
      for (const [a, b] of kept) expect(live.has(a, b), `trial ${trial}: ${a}-${b}`).toBe(true);
      expect(live.count).toBe(kept.length);
    }
  });

  it('lists its edges as id pairs in ascending order', () => {
    const live = new LiveEdges();
    live.add(5, 9, 0, 1, 0);
    live.add(2, 7, 0, 1, 0);
    live.add(2, 3, 0, 1, 0);
    live.add(10, 11, 0, 1, 0);
    expect([...live.idPairs()]).toEqual([2, 3, 2, 7, 5, 9, 10, 11]);
  });

  it('remaps every slot, hiding ids the table does not reach or maps to -1', () => {
    const live = new LiveEdges();
    live.add(0, 1, 0, 1, 0);
    live.add(1, 2, 1, 2, 0);
    live.add(2, 5, 2, 5, 0);
    live.add(0, 2, 0, 2, 0);
    live.dirty.take();
    live.remap(Int32Array.of(3, 4, 1));
    expect(slots(live)).toEqual(['3-4:0', '4-1:0', '0-0:0', '3-1:0']);
    expect(live.dirty.take()).toBe('all');
    live.remap(Int32Array.of(0, 1, 2, 3, 4));
    expect(slots(live)).toEqual(['0-1:0', '1-2:0', '0-0:0', '0-2:0']);
    live.remap(Int32Array.of(0, 1, 2, 3, 4, 5));
    expect(slots(live)[2]).toBe('2-5:0');
  });

  it('recolours every slot from its points, first point first', () => {
    const live = new LiveEdges();
    live.add(0, 1, 0, 1, 9);
    live.add(1, 2, 1, 2, 9);
    live.add(2, 3, 2, 3, 9);
    live.dirty.take();
    live.recolour(Uint8Array.of(unknownColour, 1, 2, 3));
    expect(slots(live)).toEqual(['0-1:1', '1-2:1', '2-3:2']);
    expect(live.dirty.take()).toBe('all');
  });
});

describe('edgeColour', () => {
  const table = Uint8Array.of(4, unknownColour, 7);
  it("is the first point's class, else the second's, else unknown", () => {
    expect(edgeColour(table, 0, 2)).toBe(4);
    expect(edgeColour(table, 1, 2)).toBe(7);
    expect(edgeColour(table, 2, 0)).toBe(7);
    expect(edgeColour(table, -1, 0)).toBe(4);
    expect(edgeColour(table, 3, 0)).toBe(4);
    expect(edgeColour(table, 1, 1)).toBe(unknownColour);
    expect(edgeColour(table, 0, -1)).toBe(4);
    expect(edgeColour(table, -1, -1)).toBe(unknownColour);
    expect(edgeColour(table, -1, 3)).toBe(unknownColour);
    expect(edgeColour(table, 3, 3)).toBe(unknownColour);
    expect(edgeColour(table, 5, 2)).toBe(7);
  });
});

describe('LiveEdges.openEnds', () => {
  it('counts a point with many edges as no end, however many (257 included)', () => {
    const live = new LiveEdges();
    for (let k = 1; k <= 257; ++k) live.add(0, k, 0, k, 0);
    const ends = [...live.openEnds(258)];
    expect(ends).not.toContain(0);
    expect(ends).toHaveLength(257);
  });

  it('ignores edges past the points asked about and is recomputed for another count', () => {
    const live = new LiveEdges();
    live.add(0, 1, 0, 1, 0);
    live.add(1, 2, 1, 2, 0);
    live.add(2, 3, 2, 3, 0);
    expect([...live.openEnds(4)]).toEqual([0, 3]);
    expect([...live.openEnds(3)]).toEqual([0, 2]);
    expect([...live.openEnds(2)]).toEqual([0, 1]);
    expect([...live.openEnds(8)]).toEqual([0, 3]);
  });

  it('is recomputed after a remove, a clear and a remap', () => {
    const live = new LiveEdges();
    live.add(0, 1, 0, 1, 0);
    live.add(1, 2, 1, 2, 0);
    expect([...live.openEnds(3)]).toEqual([0, 2]);
    live.remove(0, 1);
    expect([...live.openEnds(3)]).toEqual([1, 2]);
    live.remap(Int32Array.of(0, 0, 2));
    expect([...live.openEnds(3)]).toEqual([0, 2]);
    live.clear();
    expect([...live.openEnds(3)]).toEqual([]);
  });
});

describe('LiveEdges.openEnds kept up as edges change', () => {
  /** The ends counted afresh from the edges as drawing-index pairs (-1: hidden). */
  function recount(edges: Map<string, [number, number]>, points: number): number[] {
    const degree = new Map<number, number>();
    for (const [ia, ib] of edges.values()) {
      if (ia < 0 || ib < 0 || ia === ib || ia >= points || ib >= points) continue;
      degree.set(ia, (degree.get(ia) ?? 0) + 1);
      degree.set(ib, (degree.get(ib) ?? 0) + 1);
    }
    const ends = [...degree].filter(([, d]) => d === 1).map(([i]) => i);
    return ends.sort((p, q) => p - q);
  }

  it('matches a recount after random adds, removes, renumberings and clears', () => {
    for (let seed = 1; seed <= 5; ++seed) {
      const rand = random(seed);
      const live = new LiveEdges();
      /** Session id -> drawing index, or -1 for a point the drawing no longer has. */
      let indexOfId = Int32Array.from({ length: 80 }, (_, id) => (id % 13 === 12 ? -1 : id));
      const edges = new Map<string, [number, number]>();
      const ids = new Map<string, [number, number]>();
      for (let step = 0; step < 600; ++step) {
        const op = rand();
        if (op < 0.55) {
          const a = Math.floor(rand() * 79);
          const b = a + 1 + Math.floor(rand() * Math.min(6, 79 - a));
          const key = `${a}-${b}`;
          live.add(a, b, indexOfId[a], indexOfId[b], 0);
          if (!edges.has(key)) {
            edges.set(key, [indexOfId[a], indexOfId[b]]);
            ids.set(key, [a, b]);
          }
        } else if (op < 0.9 && ids.size > 0) {
          const keys = [...ids.keys()];
          const key = keys[Math.floor(rand() * keys.length)];
          const [a, b] = ids.get(key)!;
          expect(live.remove(a, b)).toBe(true);
          edges.delete(key);
          ids.delete(key);
        } else if (op < 0.98) {
          // The drawing renumbered: some points gone, two sharing an index at times.
          indexOfId = indexOfId.map(() => (rand() < 0.1 ? -1 : Math.floor(rand() * 90)));
          live.remap(indexOfId);
          for (const [key, [a, b]] of ids) edges.set(key, [indexOfId[a], indexOfId[b]]);
        } else {
          live.clear();
          edges.clear();
          ids.clear();
        }
        // Mostly every point; at times fewer (edges past them do not count).
        const points = rand() < 0.8 ? 100 : Math.floor(rand() * 95);
        const ends = live.openEnds(points);
        const want = recount(edges, points);
        expect([...ends], `seed ${seed} step ${step} points ${points}`).toEqual(want);
        expect(live.openEnds(points)).toBe(ends);
      }
    }
  });

  it('hands out the same array after changes that leave the ends as they were', () => {
    const live = new LiveEdges();
    for (let i = 0; i < 4; ++i) live.add(i, i + 1, i, i + 1, 0);
    const ends = live.openEnds(10);
    expect([...ends]).toEqual([0, 4]);
    // A chord between inner points (degrees 2 -> 3), a hidden edge, an edge whose ids
    // share an index, a recolouring, more points asked about: no end comes or goes.
    live.add(1, 3, 1, 3, 0);
    live.add(6, 7, -1, 7, 0);
    live.add(8, 9, 8, 8, 0);
    live.recolour(Uint8Array.of(1, 1, 1, 1, 1));
    expect(live.openEnds(10)).toBe(ends);
    expect(live.openEnds(20)).toBe(ends);
    live.remove(3, 4);
    expect([...live.openEnds(20)]).toEqual([0]);
  });
});

describe('DirtyRange', () => {
  it('starts as everything, then nothing, then the hull of what was marked', () => {
    const d = new DirtyRange();
    d.mark(3, 5);
    expect(d.take()).toBe('all');
    expect(d.take()).toBeNull();
    d.mark(7);
    expect(d.take()).toEqual({ from: 7, to: 8 });
    d.mark(0, 1);
    d.mark(9, 12);
    d.mark(4, 5);
    expect(d.take()).toEqual({ from: 0, to: 12 });
    expect(d.take()).toBeNull();
  });

  it('ignores empty ranges, and one at 0 after nothing marked', () => {
    const d = new DirtyRange();
    d.take();
    d.mark(4, 4);
    d.mark(6, 2);
    expect(d.take()).toBeNull();
    d.mark(0, 2);
    expect(d.take()).toEqual({ from: 0, to: 2 });
    d.mark(5, 6);
    d.mark(5, 5);
    expect(d.take()).toEqual({ from: 5, to: 6 });
  });

  it('markAll covers any range marked before or after it', () => {
    const d = new DirtyRange();
    d.take();
    d.mark(2, 3);
    d.markAll();
    d.mark(8, 9);
    expect(d.take()).toBe('all');
    expect(d.take()).toBeNull();
  });

  it('add() takes what another range handed out', () => {
    const d = new DirtyRange();
    d.take();
    d.add(null);
    expect(d.take()).toBeNull();
    d.add({ from: 2, to: 6 });
    d.add({ from: 1, to: 3 });
    expect(d.take()).toEqual({ from: 1, to: 6 });
    d.add('all');
    expect(d.take()).toBe('all');
  });
});
