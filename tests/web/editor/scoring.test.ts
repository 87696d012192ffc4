// Scoring on its own, over a real drawing and a recording score panel: the truth applies
// while points only move, a score is shown only while its result is on show, and edge
// errors are computed once per result.
import { describe, expect, it } from 'vitest';
import type { Reconstruction, Score } from '../../../web/src/core/types';
import { Drawing } from '../../../web/src/editor/drawing';
import { Scoring } from '../../../web/src/editor/scoring';
import { flush } from '../helpers/editorFixture';

function setUp() {
  const drawing = new Drawing();
  drawing.reset(Float64Array.from([0, 0, 1, 0, 1, 1]));
  const panel: string[] = [];
  const messages: string[] = [];
  const state = { result: null as Reconstruction | null, scored: 0 };
  const scoring = new Scoring(drawing, {
    score: {
      hide: () => panel.push('hidden'),
      show: (s, moved) => panel.push(`shown ${s.f1}${moved ? ' moved' : ''}`),
      unavailable: () => panel.push('unavailable'),
    },
    showMessage: (text) => messages.push(text),
    result: () => state.result,
    freshResult: () => state.result,
    scored: () => ++state.scored,
  });
  scoring.example = scoring.source('tri', 'Triangle', true, Uint32Array.from([0, 1, 1, 2]));
  return { drawing, scoring, panel, messages, state };
}

const result = (edges: number[]) =>
  ({ edges: Uint32Array.from(edges), stats: { duplicatesMerged: 0 } }) as Reconstruction;

describe('Scoring', () => {
  it('keeps the truth while points move, and drops it when points are added', () => {
    const { drawing, scoring, panel } = setUp();
    expect(scoring.unmodifiedExample).toBe('tri');
    drawing.move(0, 0.1, 0);
    expect(scoring.applicableTruth).not.toBeNull();
    expect(scoring.unmodifiedExample).toBeNull();
    drawing.add([5, 5]);
    expect(scoring.applicableTruth).toBeNull();
    scoring.show(null);
    expect(panel.at(-1)).toBe('unavailable');
    drawing.undo();
    expect(scoring.applicableTruth).not.toBeNull();
  });

  it('shows a score only while its result is the one on show', async () => {
    const { scoring, panel, state } = setUp();
    const first = result([0, 1]);
    state.result = first;
    let answer!: (s: Score) => void;
    void scoring.resultShown(first, new Promise((resolve) => (answer = resolve)));
    // A newer result comes before the first one's score.
    state.result = result([1, 2]);
    answer({ f1: 0.5 } as Score);
    await flush();
    expect(panel).not.toContain('shown 0.5');
    expect(scoring.score).toBeNull();
    void scoring.resultShown(state.result, Promise.resolve({ f1: 1 } as Score));
    await flush();
    expect(panel.at(-1)).toBe('shown 1');
    expect(scoring.score).toEqual({ f1: 1 });
    expect(state.scored).toBe(1);
  });

  it('says why a result was not scored when its score fails', async () => {
    const { scoring, messages, state } = setUp();
    state.result = result([0, 1]);
    void scoring.resultShown(state.result, Promise.reject(new Error('truth does not fit')));
    await flush();
    expect(messages).toEqual(['Not scored against the ground truth: truth does not fit']);
  });

  it('classifies the fresh result against the truth once per result', () => {
    const { scoring, state } = setUp();
    expect(scoring.edgeErrors()).toBeNull();
    state.result = result([0, 1, 0, 2]);
    const errors = scoring.edgeErrors();
    expect(errors).not.toBeNull();
    expect(scoring.edgeErrors()).toBe(errors);
    state.result = result([0, 1, 1, 2]);
    expect(scoring.edgeErrors()).not.toBe(errors);
  });
});
