// ShownResult on its own over a real drawing and a recording status bar: a result is
// fresh for the drawing it was computed for and current for the options too, its counts
// and description go to the status, a failure's message goes at the next success, and
// replacing the points drops the old result at once.
import { describe, expect, it } from 'vitest';
import type { Reconstruction, Score } from '../../../web/src/core/types';
import { Drawing } from '../../../web/src/editor/drawing';
import { ShownResult } from '../../../web/src/editor/shownResult';
import { RecordingHost } from '../helpers/editorFixture';

function setUp() {
  const drawing = new Drawing();
  drawing.reset(Float64Array.of(0, 0, 1, 0, 1, 1));
  const page = new RecordingHost();
  const state = { options: 0, score: null as Score | null, global: false };
  const seen = { arrived: [] as Reconstruction[], draws: 0 };
  const shown = new ShownResult({
    drawing,
    status: page.status,
    optionsVersion: () => state.options,
    score: () => state.score,
    notIncremental: () => state.global,
    algorithmName: () => 'Crust',
    arrived: (result) => seen.arrived.push(result),
    requestDraw: () => ++seen.draws,
  });
  return { drawing, page, state, seen, shown };
}

const result = {
  edges: Uint32Array.of(0, 1, 1, 2),
  polylines: [{ indices: Uint32Array.of(0, 1, 2), closed: false }],
  warnings: [],
  stats: { points: 3, edges: 2, curves: 1, milliseconds: 1.5, duplicatesMerged: 0 },
} as unknown as Reconstruction;

describe('ShownResult', () => {
  it('is fresh for its drawing and current for its drawing and options', () => {
    const { drawing, state, shown } = setUp();
    expect(shown.fresh()).toBeNull();
    expect(shown.current()).toBeNull();
    state.score = { exact: true } as Score;
    shown.arrived(result, null, Promise.resolve(null));
    expect(shown.fresh()).toBe(result);
    expect(shown.current()).toEqual({ result, score: state.score });
    ++state.options;
    expect(shown.fresh()).toBe(result);
    expect(shown.current()).toBeNull();
    drawing.add([2, 2]);
    expect(shown.fresh()).toBeNull();
    // Kept, to be drawn while its indices exist.
    expect(shown.result).toBe(result);
  });

  it('shows the counts and the description, and says when edits recompute in full', () => {
    const { page, state, seen, shown } = setUp();
    const delaunay = Uint32Array.of(0, 1);
    state.global = true;
    shown.arrived(result, delaunay, Promise.resolve(null));
    expect(shown.delaunay).toBe(delaunay);
    expect(page.stats).toBe('3 points · 2 edges · 1 curve · 1.5 ms');
    expect(page.detail).toBe('0 closed, 1 open · 1 piece, 0 loops · each edit recomputes in full');
    // The text alternative says the same, with the algorithm and each curve.
    expect(page.description).toBe(
      'Crust: 3 points, 1 curve (0 closed, 1 open), 1 piece, 0 loops. Curve 1: open, 3 points.',
    );
    expect(seen.arrived).toEqual([result]);
    expect(seen.draws).toBe(1);
  });

  it('shows a failure until the next result, and resolves firstShown on either', async () => {
    const { page, seen, shown } = setUp();
    page.messages.push({ text: 'an earlier note', kind: 'note' });
    shown.failed('out of memory');
    await shown.firstShown;
    expect(shown.result).toBeNull();
    expect(shown.isFresh()).toBe(true);
    expect(page.stats).toBe('3 points · no result');
    expect(page.description).toBe('3 points, no result: out of memory');
    expect(page.score.state).toBe('hidden');
    expect(page.messages.at(-1)).toEqual({
      text: 'The reconstruction failed: out of memory',
      kind: 'error',
    });
    expect(seen.draws).toBe(1);
    shown.arrived(result, null, Promise.resolve(null));
    expect(page.messages).toEqual([]);
    // A message of another kind stays when no failure was on show.
    page.messages.push({ text: 'a note', kind: 'note' });
    shown.arrived(result, null, Promise.resolve(null));
    expect(page.messages).toHaveLength(1);
  });

  it('drops the result when the points are replaced, and says a new one is coming', () => {
    const { drawing, page, shown } = setUp();
    shown.arrived(result, Uint32Array.of(0, 1), Promise.resolve(null));
    drawing.replace(Float64Array.of(0, 0, 2, 2), 'import');
    shown.replaced();
    expect(shown.result).toBeNull();
    expect(shown.delaunay).toBeNull();
    expect(page.stats).toBe('Reconstructing 2 points…');
    expect(page.detail).toBe('');
  });
});
