// The gallery's parts that need no page: thumbnails fitted from the points, and the
// benchmark cases' scores, one at a time and superseded when the algorithm changes.
import { describe, expect, it } from 'vitest';
import type { DatasetCase, ReconstructOptions, Score } from '../../web/src/core/types';
import { CaseScores } from '../../web/src/editor/caseScores';
import { examples } from '../../web/src/editor/examples';
import { thumbnail } from '../../web/src/editor/thumbnail';

/** The bounding box of the set pixels. */
function inked(t: { width: number; height: number; pixels: Uint8Array }) {
  let [minX, minY, maxX, maxY, count] = [Infinity, Infinity, -Infinity, -Infinity, 0];
  t.pixels.forEach((v, i) => {
    if (!v) return;
    const x = i % t.width;
    const y = Math.floor(i / t.width);
    [minX, minY, maxX, maxY] = [
      Math.min(minX, x),
      Math.min(minY, y),
      Math.max(maxX, x),
      Math.max(maxY, y),
    ];
    ++count;
  });
  return { minX, minY, maxX, maxY, count };
}

describe('thumbnail', () => {
  it('fits the points into the box with the aspect kept, centred, y up', () => {
    // A 4 × 1 rectangle's corners, plus a point at the top middle.
    const xy = Float64Array.from([0, 0, 4, 0, 4, 1, 0, 1, 2, 1]);
    const t = thumbnail(xy, null, 96, 64, { padding: 4 });
    const box = inked(t);
    expect(box.minX).toBe(4);
    expect(box.maxX).toBe(91);
    // 87 pixels for 4 units: the 1-unit height is about 22 pixels, centred vertically.
    expect(box.maxY - box.minY).toBeGreaterThanOrEqual(21);
    expect(box.maxY - box.minY).toBeLessThanOrEqual(23);
    expect(Math.abs((box.minY + box.maxY) / 2 - 31.5)).toBeLessThanOrEqual(1);
    // y up: the top-middle point is on the upper row.
    expect(t.pixels[box.minY * 96 + Math.round(47.5)]).toBe(1);
  });

  it('does not depend on the point order, and scales with the points', () => {
    const ex = examples.find((e) => e.id === 'corners')!.build();
    const n = ex.xy.length / 2;
    const reversed = new Float64Array(ex.xy.length);
    for (let i = 0; i < n; ++i) reversed.set([ex.xy[2 * i], ex.xy[2 * i + 1]], 2 * (n - 1 - i));
    const scaled = ex.xy.map((v) => 1000 * v + 5);
    const a = thumbnail(ex.xy, null, 96, 64).pixels;
    expect(thumbnail(reversed, null, 96, 64).pixels).toEqual(a);
    expect(thumbnail(scaled, null, 96, 64).pixels).toEqual(a);
  });

  it('strokes the truth of small sets, and plots only the points of large ones', () => {
    const small = examples.find((e) => e.id === 'blob')!.build();
    expect(thumbnail(small.xy, small.truth, 96, 64).segments?.length).toBe(2 * small.truth.length);
    const large = examples.find((e) => e.id === 'large')!;
    const preview = large.preview!();
    expect(preview.xy.length / 2).toBeLessThan(10_000);
    const t = thumbnail(preview.xy, preview.truth, 96, 64, { maxEdges: 1000 });
    expect(t.segments).toBeNull();
    expect(inked(t).count).toBeGreaterThan(100);
  });

  it('has a cheap preview for every example above 10,000 points', () => {
    for (const ex of examples) {
      if (ex.preview) expect(ex.preview().xy.length / 2, ex.id).toBeLessThan(10_000);
    }
    for (const id of ['large', 'hundred-thousand']) {
      expect(examples.find((e) => e.id === id)?.preview, id).toBeDefined();
    }
  });
});

function fakeCase(name: string): DatasetCase {
  return {
    name,
    featureClass: 'smooth',
    shape: name,
    sampling: 'dense',
    noise: 0,
    xy: new Float64Array(0),
    truth: new Uint32Array(0),
    outliers: new Uint32Array(0),
  };
}

const scoreWithF1 = (f1: number) => ({ exact: f1 === 1, f1 }) as Score;

describe('CaseScores', () => {
  it('scores one case at a time, each once per algorithm, and drops answers for an old one', async () => {
    const calls: { name: string; algorithm: string; answer(s: Score | null): void }[] = [];
    const scores = new CaseScores(
      (c: DatasetCase, options: ReconstructOptions) =>
        new Promise((resolve) =>
          calls.push({ name: c.name, algorithm: options.algorithm, answer: resolve }),
        ),
    );
    const seen: [string, Score | string][] = [];
    scores.onScore = (name, s) => seen.push([name, s]);
    scores.setOptions({ algorithm: 'cncur', params: { delta: 1.8 } });
    scores.want(fakeCase('a'));
    scores.want(fakeCase('b'));
    scores.want(fakeCase('a'));
    expect(calls.map((c) => c.name)).toEqual(['a']);
    calls[0].answer(scoreWithF1(1));
    await Promise.resolve();
    await Promise.resolve();
    expect(calls.map((c) => c.name)).toEqual(['a', 'b']);
    expect(seen).toEqual([['a', scoreWithF1(1)]]);

    // The algorithm changes while b runs: b's answer is dropped, b is asked again under
    // the new algorithm (at once, superseding the old run), a too.
    scores.setOptions({ algorithm: 'auto', params: {} });
    scores.want(fakeCase('b'));
    scores.want(fakeCase('a'));
    expect(calls.at(-1)).toMatchObject({ name: 'b', algorithm: 'auto' });
    calls[1].answer(scoreWithF1(0.5));
    await Promise.resolve();
    await Promise.resolve();
    expect(seen).toHaveLength(1);
    expect(scores.get('b')).toBeUndefined();
    calls[2].answer(scoreWithF1(0.25));
    await Promise.resolve();
    await Promise.resolve();
    expect(scores.get('b')).toEqual(scoreWithF1(0.25));
    expect(calls.at(-1)).toMatchObject({ name: 'a', algorithm: 'auto' });
    calls[3].answer(scoreWithF1(0.75));
    await Promise.resolve();
    await Promise.resolve();

    // Back to the first algorithm: its scores are known, no new run.
    scores.setOptions({ algorithm: 'cncur', params: { delta: 1.8 } });
    const before = calls.length;
    scores.want(fakeCase('a'));
    expect(calls.length).toBe(before);
    expect(seen.at(-1)).toEqual(['a', scoreWithF1(1)]);
    expect(scores.busy).toBe(false);
  });

  it('reports a failed case with its message and goes on', async () => {
    let n = 0;
    const scores = new CaseScores(() =>
      ++n === 1 ? Promise.reject(new Error('bad case')) : Promise.resolve(scoreWithF1(1)),
    );
    const seen: [string, Score | string][] = [];
    scores.onScore = (name, s) => seen.push([name, s]);
    scores.setOptions({ algorithm: 'auto' });
    scores.want(fakeCase('a'));
    scores.want(fakeCase('b'));
    for (let k = 0; k < 6; ++k) await Promise.resolve();
    expect(seen).toEqual([
      ['a', 'bad case'],
      ['b', scoreWithF1(1)],
    ]);
  });
});
