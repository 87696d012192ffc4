// The Loader on its own: a real drawing, provenance over in-memory storage, scoring and
// the algorithm choice over the core's registry, with compare mode and the view recorded.
// Examples, cases and imports replace the points with their truth; a link or saved state
// is checked whole first, so a bad one changes nothing; starting takes the link, else the
// autosave, else the default example.
import { describe, expect, it } from 'vitest';
import { builtAlgorithms } from '../../../web/src/core/builtAlgorithms';
import { pointLimit } from '../../../web/src/core/limits';
import type { DatasetCase } from '../../../web/src/core/types';
import { AlgorithmChoice } from '../../../web/src/editor/algorithmChoice';
import type { Comparison, SideOptions } from '../../../web/src/editor/compare';
import { Drawing } from '../../../web/src/editor/drawing';
import { defaultExampleId, findExample } from '../../../web/src/editor/examples';
import { Loader, sameDrawing } from '../../../web/src/editor/loader';
import { Provenance } from '../../../web/src/editor/provenance';
import { Scoring } from '../../../web/src/editor/scoring';
import type { SavedState } from '../../../web/src/io/autosave';
import { encodeHash, type ShareState, type ViewState } from '../../../web/src/io/url';
import { defaultLayers, layerNames } from '../../../web/src/model/scene';
import { flush, ManualTimers, MapStorage } from '../helpers/editorFixture';

const points = Float64Array.of(0, 0, 4, 0, 4, 3, 0, 3, 2, 5);
const view: ViewState = { cx: 2, cy: 1.5, span: 8 };

function setUp(storage = new MapStorage(), options: { noStorage?: boolean } = {}) {
  const drawing = new Drawing();
  const timers = new ManualTimers();
  const seen = {
    messages: [] as string[],
    views: [] as (ShareState['view'] | null)[],
    layers: 0,
    shown: [] as string[],
    changed: 0,
    compare: [] as { mode: string; other: SideOptions; comparison: { active: number } }[],
    closed: 0,
    /** The layers and stage each link or state opened with. */
    layersOn: [] as string[][],
    stages: [] as (number | null)[],
  };
  const choice = new AlgorithmChoice(builtAlgorithms, {
    show: (info) => seen.shown.push(info.id),
    changed: () => ++seen.changed,
    edited: () => {},
  });
  const provenance = new Provenance(options.noStorage ? null : storage, new MapStorage(), timers, {
    origin: () => drawing.origin,
    snapshot: () => ({
      points: drawing.points.snapshot(),
      algorithm: choice.algorithm,
      params: choice.enabled(choice.algorithm),
    }),
    showMessage: (text) => seen.messages.push(text),
    showRestore: () => {},
  });
  const scoring = new Scoring(drawing, {
    score: { hide: () => {}, show: () => {}, unavailable: () => {} },
    showMessage: (text) => seen.messages.push(text),
    result: () => null,
    freshResult: () => null,
    scored: () => {},
  });
  const loader = new Loader({
    drawing,
    provenance,
    scoring,
    choice,
    compare: {
      open: (mode, other) => {
        const comparison = { active: 0 };
        seen.compare.push({ mode, other: other!, comparison });
        return comparison as Comparison;
      },
      close: () => ++seen.closed,
    },
    refreshLayers: () => ++seen.layers,
    showLayers: (on) => seen.layersOn.push([...on]),
    showStage: (stage) => seen.stages.push(stage),
    showView: (v) => seen.views.push(v),
    showMessage: (text) => seen.messages.push(text),
  });
  return { drawing, timers, storage, seen, choice, provenance, scoring, loader };
}

/** The drawing's points as a plain array. */
const xyOf = (drawing: Drawing) => [...drawing.points.view()];

describe('Loader: examples, cases and imports', () => {
  it('loads an example with its truth and the parameters that suit it', () => {
    const { drawing, seen, choice, scoring, loader } = setUp();
    choice.set('cncur');
    choice.paramsFor('cncur').delta = { value: 3, enabled: false };
    expect(loader.loadExample('blob', true)).toBe(true);
    const blob = findExample('blob')!.build();
    expect(xyOf(drawing)).toEqual([...blob.xy]);
    expect(drawing.canUndo).toBe(true);
    expect(scoring.unmodifiedExample).toBe('blob');
    expect(scoring.applicableTruth).toEqual(blob.truth);
    expect(choice.paramsFor('cncur').delta).toEqual({ value: 1.8, enabled: true });
    expect(seen.changed).toBe(1);
    expect(seen.shown).toEqual(['cncur']);
    expect(seen.views).toEqual([null]);
    expect(seen.layers).toBe(1);
  });

  it('keeps the parameters when asked to, starts a fresh history when not undoable', () => {
    const { drawing, choice, loader } = setUp();
    choice.set('cncur');
    choice.paramsFor('cncur').delta = { value: 3, enabled: false };
    expect(loader.loadExample('spiral', false, false)).toBe(true);
    expect(drawing.canUndo).toBe(false);
    expect(choice.paramsFor('cncur').delta).toEqual({ value: 3, enabled: false });
  });

  it('gives an example’s parameters only to an algorithm that has them', () => {
    const { choice, loader } = setUp();
    choice.set('crust');
    expect(loader.loadExample('blob', true)).toBe(true);
    expect(choice.paramsFor('crust')).toEqual({});
  });

  it('refuses an unknown example, changing nothing', () => {
    const { drawing, seen, loader } = setUp();
    const version = drawing.version;
    expect(loader.loadExample('no-such-example', true)).toBe(false);
    expect(drawing.version).toBe(version);
    expect(seen.changed).toBe(0);
    expect(seen.views).toEqual([]);
  });

  it('loads a benchmark case with its truth as one undo step', () => {
    const { drawing, seen, scoring, loader } = setUp();
    const c = { name: 'case-1', xy: points, truth: Uint32Array.of(0, 1, 1, 2) } as DatasetCase;
    loader.loadCase(c);
    expect(xyOf(drawing)).toEqual([...points]);
    expect(drawing.canUndo).toBe(true);
    expect(scoring.example).toMatchObject({ id: 'case-1', title: 'case-1', gallery: false });
    // Only gallery examples are named in links.
    expect(scoring.unmodifiedExample).toBeNull();
    expect(scoring.applicableTruth).toEqual(c.truth);
    expect(seen.views).toEqual([null]);
  });

  it('imports a case with its truth, and points, each autosaved as the person’s own', async () => {
    const { drawing, timers, storage, scoring, provenance, loader } = setUp();
    loader.importCase(points, Uint32Array.of(0, 1), 'walk.xy');
    expect(scoring.example).toMatchObject({ title: 'walk.xy', gallery: false });
    expect(scoring.applicableTruth).toEqual(Uint32Array.of(0, 1));
    expect(timers.pending).toBe(1);
    timers.runAll();
    await provenance.settled();
    expect(storage.drawings().map((d) => d.n)).toEqual([5]);
    loader.importPoints(Float64Array.of(1, 1, 2, 2), 'import');
    expect(xyOf(drawing)).toEqual([1, 1, 2, 2]);
    expect(drawing.canUndo).toBe(true);
    expect(timers.pending).toBe(1);
  });

  it('adds pasted points to the drawing as one undo step, keeping what was there', () => {
    const { drawing, seen, loader } = setUp();
    drawing.add([9, 9]);
    loader.addPoints(Float64Array.of(1, 1, 2, 2, 3, 3));
    expect(xyOf(drawing)).toEqual([9, 9, 1, 1, 2, 2, 3, 3]);
    expect(seen.views).toEqual([]);
    drawing.undo();
    expect(xyOf(drawing)).toEqual([9, 9]);
  });

  it('takes pasted points up to exactly the core’s limit', () => {
    const { drawing, loader } = setUp();
    drawing.add([9, 9]);
    loader.addPoints(new Float64Array(2 * (pointLimit - 1)));
    expect(drawing.points.count).toBe(pointLimit);
  });

  it('refuses points past the core’s limit, changing nothing', () => {
    const { drawing, loader } = setUp();
    drawing.add([9, 9]);
    const version = drawing.version;
    expect(() => loader.addPoints(new Float64Array(2 * pointLimit))).toThrow(
      '4,000,001 points would be more than the 4,000,000 the core takes',
    );
    expect(drawing.version).toBe(version);
    expect(xyOf(drawing)).toEqual([9, 9]);
  });
});

describe('Loader: states from links and the autosave', () => {
  const good: ShareState = { points, algorithm: 'otr', params: { tolerance: 0.5 }, view };

  it('refuses a state that does not check out whole, changing nothing', () => {
    const { drawing, seen, choice, loader } = setUp();
    loader.loadExample('blob', false);
    const before = { version: drawing.version, options: choice.version, changed: seen.changed };
    const bad: [ShareState, string][] = [
      [{ ...good, algorithm: 'nope' }, 'unknown algorithm (“nope”)'],
      [{ ...good, params: { tolerance: -1 } }, 'outside'],
      [{ ...good, params: { speed: 1 } }, 'unknown parameters (speed)'],
      [{ ...good, points: Float64Array.of(0, 0, 1e300, 0) }, 'has point 1 beyond'],
      [{ ...good, points: Float64Array.of(-1e300, 0, 1, 1) }, 'has point 0 beyond'],
      // Five points: index 5 is one past the last.
      [
        { ...good, truth: { name: 'walk', edges: Uint32Array.of(0, 1, 4, 5) } },
        'has a ground truth joining points it does not have',
      ],
      [{ ...good, points: undefined, example: 'no-such' }, 'names an example that does not'],
      [
        { ...good, compare: { mode: 'split', algorithm: 'nope', params: {}, active: 0 } },
        'compares with an unknown algorithm',
      ],
      [
        {
          ...good,
          compare: { mode: 'split', algorithm: 'crust', params: { speed: 1 }, active: 0 },
        },
        'unknown parameters (speed)',
      ],
    ];
    for (const [state, why] of bad) {
      expect(loader.applyState(state, true, 'this link')).toBe(false);
      expect(seen.messages.at(-1)).toContain(why);
      expect(seen.messages.at(-1)).toMatch(/^this link .*nothing was changed\.$/);
    }
    expect(drawing.version).toBe(before.version);
    expect(choice.version).toBe(before.options);
    expect(choice.algorithm).toBe('auto');
    expect(seen.changed).toBe(before.changed);
    expect(seen.compare).toEqual([]);
  });

  it('applies the options, points and view of a state, and closes compare mode', () => {
    const { drawing, seen, choice, loader } = setUp();
    expect(loader.applyState(good, true, 'this link')).toBe(true);
    expect(choice.algorithm).toBe('otr');
    expect(choice.paramsFor('otr').tolerance).toEqual({ value: 0.5, enabled: true });
    expect(xyOf(drawing)).toEqual([...points]);
    expect(drawing.canUndo).toBe(true);
    expect(seen.changed).toBe(1);
    expect(seen.views).toEqual([view]);
    expect(seen.closed).toBe(1);
    // A view that could not be opened again fits instead; no algorithm is the default.
    const unviewable = { ...good, algorithm: '', params: {}, view: { cx: 0, cy: 0, span: 0 } };
    expect(loader.applyState(unviewable, false, 'this link')).toBe(true);
    expect(choice.algorithm).toBe(builtAlgorithms[0].id);
    expect(drawing.canUndo).toBe(false);
    expect(seen.views.at(-1)).toBeNull();
  });

  it('takes a state’s ground truth over its own points, not as a gallery example', () => {
    const { seen, scoring, loader } = setUp();
    const truth = { name: 'walk', edges: Uint32Array.of(0, 1, 3, 4) };
    expect(loader.applyState({ ...good, truth }, false, 'this link')).toBe(true);
    expect(seen.messages).toEqual([]);
    expect(scoring.example).toMatchObject({ id: 'walk', title: 'walk', gallery: false });
    expect(scoring.unmodifiedExample).toBeNull();
    expect(scoring.applicableTruth).toEqual(truth.edges);
  });

  it('leaves the optional parameters an autosave does not list off, unlike a link', () => {
    const { choice, loader } = setUp();
    const state = { points, algorithm: 'cncur', params: {} };
    expect(loader.applyState(state, false, 'the autosaved drawing')).toBe(true);
    expect(choice.paramsFor('cncur').delta.enabled).toBe(false);
    expect(loader.applyState(state, false, 'this link', true)).toBe(true);
    expect(choice.paramsFor('cncur').delta).toEqual({ value: 1.8, enabled: true });
  });

  it('opens compare mode with the side being edited as the editor’s', () => {
    const { seen, choice, loader } = setUp();
    const compare = {
      mode: 'overlay' as const,
      algorithm: 'crust',
      params: {},
      active: 0 as const,
    };
    expect(loader.applyState({ ...good, compare }, false, 'this link')).toBe(true);
    expect(choice.algorithm).toBe('otr');
    expect(seen.compare).toHaveLength(1);
    expect(seen.compare[0]).toMatchObject({ mode: 'overlay', other: { algorithm: 'crust' } });
    expect(seen.compare[0].comparison.active).toBe(0);
    // Editing the right side: the editor takes it, the left side waits in compare mode.
    expect(loader.applyState({ ...good, compare: { ...compare, active: 1 } }, false, 'x')).toBe(
      true,
    );
    expect(choice.algorithm).toBe('crust');
    expect(seen.compare[1].other.algorithm).toBe('otr');
    expect(seen.compare[1].other.params.tolerance).toEqual({ value: 0.5, enabled: true });
    expect(seen.compare[1].comparison.active).toBe(1);
  });

  it('shows a link’s layers and stage, or the defaults without them; an autosave keeps them', () => {
    const { seen, loader } = setUp();
    const shown = { ...good, layers: ['points' as const, 'voronoi' as const], stage: 3 };
    expect(loader.applyState(shown, false, 'this link', true)).toBe(true);
    expect(seen.layersOn).toEqual([['points', 'voronoi']]);
    expect(seen.stages).toEqual([3]);
    expect(loader.applyState(good, false, 'this link', true)).toBe(true);
    expect(seen.layersOn[1]).toEqual(layerNames.filter((name) => defaultLayers[name]));
    expect(seen.stages[1]).toBeNull();
    expect(loader.applyState(good, false, 'the autosaved drawing')).toBe(true);
    expect(seen.layersOn).toHaveLength(2);
    expect(seen.stages).toHaveLength(2);
  });

  it('shows nothing of a link that does not check out', () => {
    const { seen, loader } = setUp();
    const bad = { ...good, algorithm: 'nope', layers: ['voronoi' as const], stage: 2 };
    expect(loader.applyState(bad, false, 'this link', true)).toBe(false);
    expect(seen.layersOn).toEqual([]);
    expect(seen.stages).toEqual([]);
  });

  it('opens a link, and leaves everything as it was for a malformed one', async () => {
    const { drawing, seen, choice, loader } = setUp();
    const version = drawing.version;
    expect(await loader.openHash('#v=1&alg=otr&pts=!!', true)).toBe(false);
    expect(seen.messages.at(-1)).toMatch(/The drawing was left as it was\.$/);
    expect(drawing.version).toBe(version);
    expect(await loader.openHash(await encodeHash(good), true)).toBe(true);
    expect(choice.algorithm).toBe('otr');
    expect(drawing.points.count).toBe(5);
  });
});

describe('Loader: starting and saved drawings', () => {
  const anotherLink: ShareState = {
    points: Float64Array.of(1, 1, 3, 1, 2, 4),
    algorithm: 'otr',
    params: {},
  };

  async function savedStorage(state: SavedState) {
    const storage = new MapStorage();
    const first = setUp(storage);
    const saved = first.provenance.store!.saveNow(null, state);
    if (saved.outcome !== 'saved') throw new Error('not saved');
    await flush();
    return { storage, id: saved.ref.id };
  }

  it('starts on the default example without a link or an autosave', async () => {
    const { drawing, scoring, loader } = setUp();
    await loader.start('');
    expect(scoring.example?.id).toBe(defaultExampleId);
    // A fresh start: nothing to undo back to.
    expect(drawing.canUndo).toBe(false);
  });

  it('starts from the newest autosave, as that saved drawing', async () => {
    const { storage, id } = await savedStorage({ points, algorithm: 'crust', params: {} });
    const { drawing, choice, provenance, loader } = setUp(storage);
    await loader.start('');
    expect(xyOf(drawing)).toEqual([...points]);
    expect(choice.algorithm).toBe('crust');
    expect(provenance.onShow()).toBe(id);
    expect(drawing.canUndo).toBe(false);
  });

  it('starts on the default example when the autosave does not check out', async () => {
    const { storage } = await savedStorage({ points, algorithm: 'nope', params: {} });
    const { seen, scoring, provenance, loader } = setUp(storage);
    await loader.start('');
    expect(seen.messages).toEqual([
      'the autosaved drawing uses an unknown algorithm (“nope”); nothing was changed.',
    ]);
    expect(scoring.example?.id).toBe(defaultExampleId);
    expect(provenance.onShow()).toBeNull();
  });

  it('starts from the autosave when the link does not check out, saying so', async () => {
    const { storage, id } = await savedStorage({ points, algorithm: 'crust', params: {} });
    const malformed = setUp(storage);
    await malformed.loader.start('#v=1&alg=otr&pts=!!');
    expect(malformed.seen.messages.at(-1)).toMatch(/The drawing was left as it was\.$/);
    expect(malformed.provenance.onShow()).toBe(id);
    const unknown = setUp(storage);
    await unknown.loader.start(await encodeHash({ ...anotherLink, algorithm: 'nope' }));
    expect(unknown.seen.messages).toEqual([
      'this link uses an unknown algorithm (“nope”); nothing was changed.',
    ]);
    expect(unknown.provenance.onShow()).toBe(id);
  });

  it('starts from a link of an example', async () => {
    const { storage } = await savedStorage({ points, algorithm: 'crust', params: {} });
    const { drawing, scoring, provenance, loader } = setUp(storage);
    await loader.start(await encodeHash({ example: 'spiral', algorithm: 'otr', params: {} }));
    expect(scoring.unmodifiedExample).toBe('spiral');
    expect(provenance.onShow()).toBeNull();
    expect(drawing.canUndo).toBe(false);
  });

  it('restores a reloaded link as the saved drawing, with the link’s compare mode and truth', async () => {
    const state = { points, algorithm: 'crust', params: {} };
    const { storage, id } = await savedStorage(state);
    const { seen, scoring, provenance, loader } = setUp(storage);
    const compare = { mode: 'split' as const, algorithm: 'otr', params: {}, active: 0 as const };
    const truth = { name: 'walk', edges: Uint32Array.of(0, 1, 1, 2) };
    await loader.start(await encodeHash({ ...state, compare, truth }, 12));
    expect(provenance.onShow()).toBe(id);
    expect(seen.compare).toHaveLength(1);
    expect(seen.compare[0]).toMatchObject({ mode: 'split', other: { algorithm: 'otr' } });
    expect(scoring.example).toMatchObject({ title: 'walk', gallery: false });
    expect(scoring.applicableTruth).toEqual(truth.edges);
  });

  it('opens a saved drawing, or the person’s own over a link, as one undo step', async () => {
    const { storage, id } = await savedStorage({ points, algorithm: 'crust', params: {} });
    const { drawing, seen, provenance, loader } = setUp(storage);
    await loader.start(await encodeHash(anotherLink));
    expect(await loader.openSaved(id)).toBe(true);
    expect(seen.messages.at(-1)).toBe('Opened the saved drawing (undo returns to the one before).');
    expect(xyOf(drawing)).toEqual([...points]);
    expect(provenance.onShow()).toBe(id);
    drawing.undo();
    expect(xyOf(drawing)).toEqual([...anotherLink.points!]);
    expect(await loader.restoreOwnDrawing()).toBe(true);
    expect(seen.messages.at(-1)).toBe('Your drawing is back (undo returns to the link).');
    expect(drawing.canUndo).toBe(true);
  });

  it('has no saved drawing to open without storage', async () => {
    const { seen, loader } = setUp(new MapStorage(), { noStorage: true });
    expect(await loader.openSaved('any')).toBe(false);
    expect(seen.messages.at(-1)).toMatch(/gone or damaged; nothing was changed\.$/);
  });

  it('starts from a link over the autosave, and from the autosave when the link is it', async () => {
    const state = { points, algorithm: 'crust', params: {} };
    const { storage, id } = await savedStorage(state);
    const other = setUp(storage);
    await other.loader.start(await encodeHash(anotherLink));
    expect(other.choice.algorithm).toBe('otr');
    expect(other.provenance.onShow()).toBeNull();
    expect(other.drawing.canUndo).toBe(false);
    // A reload keeps the drawing's own link: it is restored exactly, as the saved drawing.
    const reload = setUp(storage);
    await reload.loader.start(await encodeHash(state, 12));
    expect(reload.provenance.onShow()).toBe(id);
    expect(xyOf(reload.drawing)).toEqual([...points]);
  });

  it('says so when there is no drawing to restore or the saved one is gone', async () => {
    const { seen, loader } = setUp();
    expect(await loader.restoreOwnDrawing()).toBe(false);
    expect(seen.messages.at(-1)).toBe('There is no drawing of your own to restore.');
    expect(await loader.openSaved('gone')).toBe(false);
    expect(seen.messages.at(-1)).toMatch(/gone or damaged; nothing was changed\.$/);
  });
});

describe('sameDrawing', () => {
  const saved: SavedState = { points, algorithm: 'otr', params: { tolerance: 0.5 } };

  it('matches the points up to the link’s quantisation, with the same options', () => {
    // 12 bits over a box 5 wide: a step of about 0.0012.
    const near = Float64Array.from(points, (v) => v + 0.001);
    expect(sameDrawing({ ...saved, points: near }, saved)).toBe(true);
    const far = Float64Array.from(points, (v, i) => (i === 3 ? v + 0.01 : v));
    expect(sameDrawing({ ...saved, points: far }, saved)).toBe(false);
    expect(sameDrawing({ ...saved, params: { tolerance: 0.6 } }, saved)).toBe(false);
    expect(sameDrawing({ ...saved, params: {} }, saved)).toBe(false);
    expect(sameDrawing({ ...saved, algorithm: 'crust' }, saved)).toBe(false);
    expect(sameDrawing({ ...saved, points: points.subarray(2) }, saved)).toBe(false);
  });

  it('matches points that all lie at one place, and no points', () => {
    const one = { algorithm: 'otr', params: {} };
    const twice = Float64Array.of(3, 3, 3, 3);
    expect(sameDrawing({ ...one, points: twice }, { ...one, points: twice })).toBe(true);
    expect(sameDrawing({ ...one, points: new Float64Array(0) }, one)).toBe(true);
    expect(sameDrawing(one, one)).toBe(true);
  });

  it('tells apart fewer points that start the same', () => {
    expect(sameDrawing({ ...saved, points: points.subarray(0, 8) }, saved)).toBe(false);
  });

  it('allows one step of 12 bits over the larger side of the box, wherever it lies', () => {
    // The box is 5 high: a step of 5 / 4095 ≈ 0.0012210.
    const moved = (d: number) => Float64Array.from(points, (v, i) => (i === 3 ? v + d : v));
    expect(sameDrawing({ ...saved, points: moved(0.0012207) }, saved)).toBe(true);
    expect(sameDrawing({ ...saved, points: moved(0.0012213) }, saved)).toBe(false);
    // Far from the origin the step is still that of the box's size.
    const far = Float64Array.from(points, (v) => v + 100);
    const farSaved = { ...saved, points: far };
    const nudged = Float64Array.from(far, (v, i) => (i === 3 ? v + 0.01 : v));
    expect(sameDrawing({ ...saved, points: nudged }, farSaved)).toBe(false);
  });

  it('allows parameters to differ by rounding relative to their size', () => {
    const large = { ...saved, params: { relevance: 800 } };
    expect(sameDrawing({ ...large, params: { relevance: 800.000000004 } }, large)).toBe(true);
    expect(sameDrawing({ ...large, params: { relevance: 800.00000002 } }, large)).toBe(false);
  });

  it('matches an example by name', () => {
    const example = { example: 'blob', algorithm: 'auto', params: {} };
    expect(sameDrawing(example, example)).toBe(true);
    expect(sameDrawing(example, { ...example, example: 'spiral' })).toBe(false);
  });
});
