// The robustness actions in the editor: each is one undo step and is autosaved, noise and
// outliers repeat exactly for the same seed, noise keeps an example's truth (it only moves
// points), and a bad setting is refused with a message that names it.
import { beforeAll, describe, expect, it } from 'vitest';
import type { Engine } from '../../../web/src/core/engine';
import { outlierBounds } from '../../../web/src/model/perturb';
import { autosave, flush, setUpOnDefaultExample } from '../helpers/editorFixture';
import { loadEngine } from '../helpers/wasmModule';

let engine: Engine;
beforeAll(async () => {
  engine = await loadEngine();
});

const onExample = () => setUpOnDefaultExample(engine);

describe('Robustness', () => {
  it('adds noise as one undo step that keeps the truth, autosaved, the same for the same seed', async () => {
    const set = await onExample();
    const { editor, host, storage } = set;
    const before = editor.drawing.points.snapshot();
    expect(editor.robustness.apply({ kind: 'noise', sigma: 0.01, seed: 42 })).toBe(true);
    const noisy = editor.drawing.points.snapshot();
    expect(noisy).not.toEqual(before);
    expect(host.messages.at(-1)).toEqual({
      text: 'Added gaussian noise, σ 1 % of the diagonal, seed 42 (Undo takes it back)',
      kind: 'note',
    });
    await flush();
    // The points moved, so the example's truth still scores them.
    expect(host.score).toMatchObject({ state: 'shown', moved: true });
    await autosave(set);
    expect(storage.drawings()).toHaveLength(1);
    editor.undo();
    expect(editor.drawing.points.snapshot()).toEqual(before);
    expect(editor.drawing.canUndo).toBe(false);
    editor.robustness.apply({ kind: 'noise', sigma: 0.01, seed: 42 });
    expect(editor.drawing.points.snapshot()).toEqual(noisy);
  });

  it('adds outliers inside the padded bounds as one undo step', async () => {
    const { editor } = await onExample();
    const before = editor.drawing.points.snapshot();
    const bounds = outlierBounds(before)!;
    editor.robustness.apply({ kind: 'outliers', share: 0.05, seed: 3 });
    const after = editor.drawing.points.snapshot();
    // 5 % of 210 points.
    expect(after.length / 2).toBe(210 + 11);
    expect(after.subarray(0, before.length)).toEqual(before);
    for (let i = before.length; i < after.length; i += 2) {
      expect(after[i]).toBeGreaterThanOrEqual(bounds.minX);
      expect(after[i]).toBeLessThanOrEqual(bounds.maxX);
      expect(after[i + 1]).toBeGreaterThanOrEqual(bounds.minY);
      expect(after[i + 1]).toBeLessThanOrEqual(bounds.maxY);
    }
    editor.undo();
    expect(editor.drawing.points.snapshot()).toEqual(before);
  });

  it('resamples the curves on show as one undo step, and autosaves the result', async () => {
    const set = await onExample();
    const { editor, host, storage } = set;
    const before = editor.drawing.points.snapshot();
    expect(editor.robustness.apply({ kind: 'resample', spacing: 0.05 })).toBe(true);
    const after = editor.drawing.points.count;
    expect(after).toBeGreaterThan(10);
    expect(after).toBeLessThan(before.length / 2);
    expect(host.messages.at(-1)!.text).toMatch(
      new RegExp(`^Resampled 2 curves at 5 % of the diagonal: 210 points became ${after} `),
    );
    await autosave(set);
    expect(storage.drawings().map((d) => d.n)).toContain(after);
    editor.undo();
    expect(editor.drawing.points.snapshot()).toEqual(before);
  });

  it('refuses bad settings, and resampling without curves, and changes nothing', async () => {
    const { editor, host, client } = await onExample();
    const before = editor.drawing.points.snapshot();
    const refused = (action: Parameters<typeof editor.robustness.apply>[0], text: RegExp) => {
      expect(editor.robustness.apply(action)).toBe(false);
      expect(host.messages.at(-1)?.kind).toBe('error');
      expect(host.messages.at(-1)?.text).toMatch(text);
      expect(editor.drawing.points.snapshot()).toEqual(before);
    };
    refused({ kind: 'noise', sigma: 0, seed: 1 }, /^Add noise: σ must be above 0/);
    refused({ kind: 'noise', sigma: Number.NaN, seed: 1 }, /^Add noise: σ/);
    refused({ kind: 'noise', sigma: 0.01, seed: 1.5 }, /seed must be a whole number/);
    refused({ kind: 'outliers', share: 2, seed: 1 }, /^Add outliers: the share/);
    refused({ kind: 'resample', spacing: -1 }, /^Resample: the spacing/);
    // While the curves of the points on show are not there yet.
    client.hold = true;
    editor.drawing.move(0, 0.5, 0.5);
    const moved = editor.drawing.points.snapshot();
    expect(editor.robustness.apply({ kind: 'resample', spacing: 0.05 })).toBe(false);
    expect(host.messages.at(-1)!.text).toMatch(/wait for them/);
    expect(editor.drawing.points.snapshot()).toEqual(moved);
    editor.drawing.reset(Float64Array.of(1, 1));
    expect(editor.robustness.apply({ kind: 'noise', sigma: 0.01, seed: 1 })).toBe(false);
    expect(host.messages.at(-1)!.text).toBe('Add noise needs at least two points apart');
  });
});
