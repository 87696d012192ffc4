// Parameter sliders show the value in use, and every algorithm has an "About" note that
// covers each of its parameters.
import { beforeAll, describe, expect, it } from 'vitest';
import type { AlgorithmInfo } from '../../../web/src/core/types';
import { aboutOf } from '../../../web/src/core/builtAlgorithms';
import { formatParamValue, sliderStep } from '../../../web/src/editor/parameters';
import { loadEngine } from '../helpers/wasmModule';

let algorithms: AlgorithmInfo[];
beforeAll(async () => {
  algorithms = (await loadEngine()).algorithms();
});

/** What a range input does with a value: min + k·step, nearest k, clamped (HTML spec). */
function snap(value: number, min: number, max: number, step: number): number {
  const k = Math.round((value - min) / step);
  return Math.min(max, Math.max(min, min + k * step));
}

describe('parameter sliders', () => {
  it("hold every parameter's starting value exactly (OTR's relevance 1 stays 1, not 1.01)", () => {
    const otr = algorithms.find((a) => a.id === 'otr')!;
    const relevance = otr.params.find((p) => p.name === 'relevance')!;
    expect(relevance).toMatchObject({ min: 0.01, defaultValue: 1 });
    const step = sliderStep(relevance);
    expect(formatParamValue(snap(1, relevance.min, relevance.max, step))).toBe('1');
    for (const a of algorithms) {
      for (const p of a.params) {
        const s = sliderStep(p);
        expect(s, `${a.id}.${p.name}`).toBeGreaterThan(0);
        // Fine enough to move smoothly, not so fine that the slider is all noise.
        expect((p.max - p.min) / s, `${a.id}.${p.name}`).toBeGreaterThanOrEqual(20);
        for (const start of [p.defaultValue, p.preset]) {
          if (start === undefined) continue;
          const shown = snap(start, p.min, p.max, s);
          expect(formatParamValue(shown), `${a.id}.${p.name}`).toBe(formatParamValue(start));
        }
      }
    }
  });

  it('show a value without float noise', () => {
    expect(formatParamValue(0.1 + 0.2)).toBe('0.3');
    expect(formatParamValue(0.01 + 99 * 0.01)).toBe('1');
    expect(formatParamValue(1.8)).toBe('1.8');
  });
});

describe('About this algorithm', () => {
  it('has a note for every algorithm, on each of its parameters, with its source', () => {
    for (const a of algorithms) {
      const note = aboutOf(a.id);
      expect(note, a.id).toBeDefined();
      const sentences = note.summary.split(/(?<=[.!?])\s+/).length;
      expect(sentences, a.id).toBeGreaterThanOrEqual(2);
      expect(sentences, a.id).toBeLessThanOrEqual(3);
      expect(Object.keys(note.params).sort(), a.id).toEqual(a.params.map((p) => p.name).sort());
      expect(note.source.length, a.id).toBeGreaterThan(10);
    }
  });
});
