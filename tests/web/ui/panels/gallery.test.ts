// The gallery's parts that need no page: thumbnails fitted from the points and drawn at
// the screen's resolution, the cases' labels, and the benchmark cases' scores, one at a
// time and superseded when the algorithm changes.
import { describe, expect, it } from 'vitest';
import type { Outcome, ReconstructionClient } from '../../../../web/src/core/client';
import type {
  DatasetCase,
  ReconstructOptions,
  Reconstruction,
  Score,
} from '../../../../web/src/core/types';
import { CaseScores, galleryChannel } from '../../../../web/src/editor/caseScores';
import { examples } from '../../../../web/src/editor/examples';
import { thumbnail, thumbnailBacking } from '../../../../web/src/editor/thumbnail';
import { describeCase, formatNoise } from '../../../../web/src/model/format';
import { flush } from '../../helpers/editorFixture';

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

  it('is drawn at its laid-out size times the pixel ratio, not scaled up', () => {
    const fallback = { width: 96, height: 64 };
    // A card shows it 220 CSS pixels wide; a 2x screen has two device pixels to each.
    expect(thumbnailBacking({ width: 220, height: 146.67 }, 2, fallback)).toEqual({
      width: 440,
      height: 293,
      scale: 2,
    });
    expect(thumbnailBacking({ width: 96, height: 64 }, 1, fallback)).toEqual({
      ...fallback,
      scale: 1,
    });
    expect(thumbnailBacking({ width: 96, height: 64 }, 1.5, fallback).width).toBe(144);
    // Not laid out (a closed gallery), or a bad ratio: the default size, unscaled.
    expect(thumbnailBacking({ width: 0, height: 0 }, 2, fallback)).toEqual({
      ...fallback,
      scale: 1,
    });
    expect(thumbnailBacking({ width: 96, height: 64 }, NaN, fallback).scale).toBe(1);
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

/** A benchmark case whose one point's x is its name's first character code (so a request
 * tells which case it scores). */
function fakeCase(name: string): DatasetCase {
  return {
    name,
    featureClass: 'smooth',
    shape: name,
    sampling: 'dense',
    noise: 0,
    xy: Float64Array.of(name.charCodeAt(0), 0),
    truth: new Uint32Array(0),
    outliers: new Uint32Array(0),
  };
}

const scoreWithF1 = (f1: number) => ({ exact: f1 === 1, f1 }) as Score;

/** What the worker answers a case with: a result, and `score` to follow it. */
function scored(score: Promise<Score>): Outcome {
  return {
    status: 'done',
    result: {} as Reconstruction,
    delaunayEdges: null,
    score,
    elapsedMs: 0,
  };
}

/** A client whose requests wait until answered by hand, each recorded with its case. */
function heldClient() {
  const calls: {
    name: string;
    algorithm: string;
    params: ReconstructOptions['params'];
    channel: string | undefined;
    truth: Uint32Array | null | undefined;
    answer(score: Score | null): void;
  }[] = [];
  const client: ReconstructionClient = {
    reconstruct: (xy, options, request = {}) =>
      new Promise<Outcome>((resolve) =>
        calls.push({
          name: String.fromCharCode(xy[0]),
          algorithm: options.algorithm,
          params: options.params,
          channel: request.channel,
          truth: request.truth,
          answer: (s) => resolve(s ? scored(Promise.resolve(s)) : { status: 'superseded' }),
        }),
      ),
  };
  return { client, calls };
}

describe('CaseScores', () => {
  it('scores one case at a time, each once per algorithm, and drops answers for an old one', async () => {
    const { client, calls } = heldClient();
    const scores = new CaseScores(client);
    const seen: [string, Score | string][] = [];
    scores.onScore = (name, s) => seen.push([name, s]);
    scores.setOptions({ algorithm: 'cncur', params: { delta: 1.8 } });
    scores.want(fakeCase('a'));
    scores.want(fakeCase('b'));
    scores.want(fakeCase('a'));
    expect(calls.map((c) => c.name)).toEqual(['a']);
    expect(calls[0].channel).toBe(galleryChannel);
    calls[0].answer(scoreWithF1(1));
    await flush();
    expect(calls.map((c) => c.name)).toEqual(['a', 'b']);
    expect(seen).toEqual([['a', scoreWithF1(1)]]);

    // The algorithm changes while b runs: b's answer is dropped, b is asked again under
    // the new algorithm (at once, superseding the old run), a too.
    scores.setOptions({ algorithm: 'auto', params: {} });
    scores.want(fakeCase('b'));
    scores.want(fakeCase('a'));
    expect(calls.at(-1)).toMatchObject({ name: 'b', algorithm: 'auto' });
    calls[1].answer(scoreWithF1(0.5));
    await flush();
    expect(seen).toHaveLength(1);
    expect(scores.get('b')).toBeUndefined();
    calls[2].answer(scoreWithF1(0.25));
    await flush();
    expect(scores.get('b')).toEqual(scoreWithF1(0.25));
    expect(calls.at(-1)).toMatchObject({ name: 'a', algorithm: 'auto' });
    calls[3].answer(scoreWithF1(0.75));
    await flush();

    // Back to the first algorithm: its scores are known, no new run.
    scores.setOptions({ algorithm: 'cncur', params: { delta: 1.8 } });
    const before = calls.length;
    scores.want(fakeCase('a'));
    expect(calls.length).toBe(before);
    expect(seen.at(-1)).toEqual(['a', scoreWithF1(1)]);
    expect(scores.busy).toBe(false);
  });

  it('asks again for a case superseded by another request on its channel', async () => {
    const { client, calls } = heldClient();
    const scores = new CaseScores(client);
    const seen: [string, Score | string][] = [];
    scores.onScore = (name, s) => seen.push([name, s]);
    scores.setOptions({ algorithm: 'auto' });
    scores.want(fakeCase('a'));
    calls[0].answer(null);
    await flush();
    expect(calls.map((c) => c.name)).toEqual(['a', 'a']);
    calls[1].answer(scoreWithF1(1));
    await flush();
    expect(seen).toEqual([['a', scoreWithF1(1)]]);
  });

  it('reports a failed case with its message and goes on', async () => {
    let n = 0;
    const client: ReconstructionClient = {
      reconstruct: () =>
        ++n === 1
          ? Promise.reject(new Error('bad case'))
          : n === 2
            ? Promise.resolve(scored(Promise.reject(new Error('truth does not fit'))))
            : Promise.resolve(scored(Promise.resolve(scoreWithF1(1)))),
    };
    const scores = new CaseScores(client);
    const seen: [string, Score | string][] = [];
    scores.onScore = (name, s) => seen.push([name, s]);
    scores.setOptions({ algorithm: 'auto' });
    scores.want(fakeCase('a'));
    scores.want(fakeCase('b'));
    scores.want(fakeCase('c'));
    await flush();
    expect(seen).toEqual([
      ['a', 'bad case'],
      ['b', 'truth does not fit'],
      ['c', scoreWithF1(1)],
    ]);
  });
});

describe('CaseScores, asked more than once', () => {
  it('is idle until a case is asked for, busy while one runs or waits, idle once done', async () => {
    const { client, calls } = heldClient();
    const scores = new CaseScores(client);
    expect(scores.busy).toBe(false);
    // Asked for before any options: it waits (and is dropped once options are set).
    scores.want(fakeCase('a'));
    expect(scores.busy).toBe(true);
    expect(calls).toHaveLength(0);
    scores.setOptions({ algorithm: 'auto' });
    expect(scores.busy).toBe(false);
    scores.want(fakeCase('a'));
    expect(scores.busy).toBe(true);
    scores.want(fakeCase('b'));
    calls[0].answer(scoreWithF1(1));
    await flush();
    // a is done, b runs with nothing queued behind it.
    expect(calls.map((c) => c.name)).toEqual(['a', 'b']);
    expect(scores.busy).toBe(true);
    calls[1].answer(scoreWithF1(1));
    await flush();
    expect(scores.busy).toBe(false);
  });

  it('scores a case asked for again while it runs or waits only once', async () => {
    const { client, calls } = heldClient();
    const scores = new CaseScores(client);
    scores.setOptions({ algorithm: 'auto' });
    scores.want(fakeCase('a'));
    scores.want(fakeCase('a'));
    scores.want(fakeCase('b'));
    scores.want(fakeCase('b'));
    calls[0].answer(scoreWithF1(1));
    await flush();
    calls[1].answer(scoreWithF1(0.5));
    await flush();
    expect(calls.map((c) => c.name)).toEqual(['a', 'b']);
    expect(scores.busy).toBe(false);
  });

  it('keeps every case scored under the options, not only the latest', async () => {
    const { client, calls } = heldClient();
    const scores = new CaseScores(client);
    scores.setOptions({ algorithm: 'auto' });
    scores.want(fakeCase('a'));
    scores.want(fakeCase('b'));
    calls[0].answer(scoreWithF1(1));
    await flush();
    calls[1].answer(scoreWithF1(0.5));
    await flush();
    expect(scores.get('a')).toEqual(scoreWithF1(1));
    expect(scores.get('b')).toEqual(scoreWithF1(0.5));
  });

  it('sends the case with its truth under the options’ parameters', () => {
    const { client, calls } = heldClient();
    const scores = new CaseScores(client);
    scores.setOptions({ algorithm: 'cncur', params: { delta: 2.5 } });
    const c = fakeCase('a');
    scores.want(c);
    expect(calls[0]).toMatchObject({ algorithm: 'cncur', params: { delta: 2.5 } });
    expect(calls[0].truth).toBe(c.truth);
  });

  it('keeps the case running when the same options are set again, in any order', async () => {
    const { client, calls } = heldClient();
    const scores = new CaseScores(client);
    const seen: string[] = [];
    scores.onScore = (name) => seen.push(name);
    scores.setOptions({ algorithm: 'cncur', params: { delta: 2, tau: 1, alpha: 3 } });
    scores.want(fakeCase('a'));
    scores.want(fakeCase('b'));
    // The gallery sets the options on each refresh: the same ones supersede nothing.
    scores.setOptions({ algorithm: 'cncur', params: { delta: 2, tau: 1, alpha: 3 } });
    scores.setOptions({ algorithm: 'cncur', params: { tau: 1, alpha: 3, delta: 2 } });
    scores.setOptions({ algorithm: 'cncur', params: { alpha: 3, delta: 2, tau: 1 } });
    calls[0].answer(scoreWithF1(1));
    await flush();
    expect(seen).toEqual(['a']);
    expect(calls.map((c) => c.name)).toEqual(['a', 'b']);
  });

  it('scores the cases without anyone listening, and reports them when asked later', async () => {
    const { client, calls } = heldClient();
    const scores = new CaseScores(client);
    scores.setOptions({ algorithm: 'auto' });
    scores.want(fakeCase('a'));
    scores.want(fakeCase('b'));
    calls[0].answer(scoreWithF1(1));
    await flush();
    calls[1].answer(scoreWithF1(0.5));
    await flush();
    expect(scores.get('b')).toEqual(scoreWithF1(0.5));
    scores.want(fakeCase('a'));
    const seen: [string, Score | string][] = [];
    scores.onScore = (name, s) => seen.push([name, s]);
    scores.want(fakeCase('a'));
    expect(seen).toEqual([['a', scoreWithF1(1)]]);
  });

  it('drops the cases waiting when the queue is cleared, finishing the one running', async () => {
    const { client, calls } = heldClient();
    const scores = new CaseScores(client);
    scores.setOptions({ algorithm: 'auto' });
    scores.want(fakeCase('a'));
    scores.want(fakeCase('b'));
    scores.clearQueue();
    calls[0].answer(scoreWithF1(1));
    await flush();
    expect(calls.map((c) => c.name)).toEqual(['a']);
    expect(scores.get('a')).toEqual(scoreWithF1(1));
    expect(scores.busy).toBe(false);
    // Asked for again, b is scored.
    scores.want(fakeCase('b'));
    expect(calls.map((c) => c.name)).toEqual(['a', 'b']);
  });
});

describe('benchmark case labels', () => {
  const noisy = (name: string, noise: number) => ({
    name,
    shape: 'circle',
    sampling: 'dense',
    noise,
    xy: new Float64Array(2 * 111),
  });

  it('say the noise level, so that the three levels of a shape differ', () => {
    const levels = [
      describeCase(noisy('noise-low-circle-dense', 0.003)),
      describeCase(noisy('noise-mid-circle-dense', 0.01)),
      describeCase(noisy('noise-high-circle-dense', 0.03)),
    ];
    expect(levels.map((l) => l.detail)).toEqual([
      'dense · σ 0.3 %',
      'dense · σ 1 %',
      'dense · σ 3 %',
    ]);
    expect(levels.map((l) => l.shape)).toEqual(['circle', 'circle', 'circle']);
    expect(levels[0].title).toBe(
      'noise-low-circle-dense: 111 points, gaussian noise σ 0.3 % of the diagonal',
    );
  });

  it('say only the sampling of a clean case, and count the outliers in the title', () => {
    const clean = { ...noisy('smooth-circle-sparse', 0), sampling: 'sparse' };
    expect(describeCase(clean)).toEqual({
      shape: 'circle',
      detail: 'sparse',
      title: 'smooth-circle-sparse: 111 points',
    });
    expect(describeCase({ ...clean, outliers: Uint32Array.of(1, 2) }).title).toBe(
      'smooth-circle-sparse: 111 points, 2 outliers',
    );
    expect(formatNoise(0.0025)).toBe('σ 0.25 %');
  });
});
