// The Editor in Node, without a page: a fake client (answered by the real engine in
// process, or held to test superseding), a host that records what the page would show,
// manual timers (tests/web/helpers/editorFixture.ts) and a Map-backed storage. Live
// editing runs against the session host in process, as in live.test.ts.
import { beforeAll, describe, expect, it } from 'vitest';
import type { Engine } from '../../../web/src/core/engine';
import { SessionClient } from '../../../web/src/core/sessionClient';
import type { Score } from '../../../web/src/core/types';
import { defaultExampleId, findExample } from '../../../web/src/editor/examples';
import { Editor } from '../../../web/src/editor/editor';
import { encodeHash } from '../../../web/src/io/url';
import { takeFrameChanges } from '../../../web/src/model/scene';
import {
  autosave,
  FakeClient,
  flush,
  ManualTimers,
  MapStorage,
  RecordingHost,
  setUpEditor,
} from '../helpers/editorFixture';
import { InProcessWorker } from '../helpers/inProcessWorker';
import { loadEngine } from '../helpers/wasmModule';

let engine: Engine;
beforeAll(async () => {
  engine = await loadEngine();
});

function setUp(options: { storage?: MapStorage; tab?: MapStorage; sessions?: SessionClient } = {}) {
  return setUpEditor(engine, options);
}

/** Starts a drag of point `index` (left open) in `steps` small moves and checks that the
 * live session followed it without a full reconstruction. Returns the request count from
 * before the drag. */
async function dragLive(
  { client, host, editor }: Pick<ReturnType<typeof setUp>, 'client' | 'host' | 'editor'>,
  index: number,
  steps: number,
): Promise<number> {
  const before = client.requests.length;
  editor.pointer.gesture(true);
  for (let k = 0; k < steps; ++k) {
    const { points } = editor.drawing;
    editor.drawing.move(index, points.x(index) + 0.002, points.y(index), 99);
    await flush();
  }
  await editor.settled();
  await flush();
  expect(client.requests.length).toBe(before);
  expect(host.stats).toMatch(/^Editing · 210 points · \d+ edges$/);
  expect(editor.frames.scene().live).not.toBeNull();
  return before;
}

describe('Editor', () => {
  it('starts on the default example with the app defaults, reconstructed and scored', async () => {
    const { client, host, editor } = setUp();
    await editor.loader.start('');
    await flush();
    const example = findExample(defaultExampleId)!.build();
    expect(editor.drawing.points.view()).toEqual(example.xy);
    expect(editor.scoring.unmodifiedExample).toBe(defaultExampleId);
    expect(host.algorithm).toBe('auto');
    expect(host.params.denoise).toEqual({ value: 1, enabled: true });
    expect(client.requests).toHaveLength(1);
    expect(client.requests[0].options).toEqual({
      algorithm: 'auto',
      params: { denoise: 1, outliers: 1 },
    });
    expect(client.requests[0].request.truth).toBe(editor.scoring.applicableTruth);
    expect(host.stats).toMatch(/210 points/);
    expect(host.detail).toMatch(/1 closed, 1 open/);
    expect(host.score).toMatchObject({ state: 'shown', moved: false });
    expect(host.score.value?.exact).toBe(true);
    expect(host.layers.available).toEqual({
      graph: false,
      proxy: false,
      outliers: false,
      // Offered up to the points it can be derived for without holding up the page.
      voronoi: true,
      truth: true,
      errors: true,
    });
    expect(editor.shown.fresh()).toBe(editor.shown.result);
  });

  it('leaves a stray point out by default, says so, and offers the layer that rings it', async () => {
    const { editor, host } = setUp();
    await editor.loader.start('');
    await flush();
    const xy: number[] = [];
    for (let k = 0; k < 120; ++k)
      xy.push(Math.cos((2 * Math.PI * k) / 120), Math.sin((2 * Math.PI * k) / 120));
    xy.push(1.6, 0.2);
    editor.loader.importPoints(Float64Array.from(xy), 'a circle and a stray point');
    await flush();
    expect([...(editor.shown.result?.outliers ?? [])]).toEqual([120]);
    expect(host.detail).toMatch(/1 outlier left out/);
    expect(host.layers.available?.outliers).toBe(true);
    editor.choice.setParam('outliers', { value: 0, enabled: true });
    await flush();
    expect(editor.shown.result?.outliers).toBeUndefined();
    expect(host.detail).not.toMatch(/left out/);
    expect(host.layers.available?.outliers).toBe(false);
  });

  it('sends the edits of one event as one request and drops a superseded answer', async () => {
    const { client, editor } = setUp();
    editor.loader.loadExample(defaultExampleId, false);
    await flush();
    client.hold = true;
    editor.drawing.add([5, 5]);
    editor.drawing.add([6, 6]);
    await flush();
    expect(client.requests).toHaveLength(2);
    const stale = client.requests[1];
    editor.drawing.add([7, 7]);
    await flush();
    expect(client.requests).toHaveLength(3);
    // The newer request answers first; the older answer, arriving late, is ignored.
    const latest = client.requests[2];
    client.reply(latest);
    await flush();
    const shown = editor.shown.result;
    expect(shown?.stats.points).toBe(213);
    client.reply(stale);
    await flush();
    expect(editor.shown.result).toBe(shown);
    expect(editor.shown.fresh()).toBe(shown);
  });

  it('keeps the truth while points move, drops it when points are added, and undo brings it back', async () => {
    const { host, editor } = setUp();
    editor.loader.loadExample(defaultExampleId, true);
    await flush();
    expect(host.score.state).toBe('shown');
    editor.drawing.move(0, editor.drawing.points.x(0) + 0.01, editor.drawing.points.y(0));
    await flush();
    expect(editor.scoring.applicableTruth).not.toBeNull();
    expect(host.score).toMatchObject({ state: 'shown', moved: true });
    editor.drawing.add([9, 9]);
    await flush();
    expect(editor.scoring.applicableTruth).toBeNull();
    expect(host.score.state).toBe('unavailable');
    expect(host.layers.available?.truth).toBe(false);
    editor.undo();
    await flush();
    expect(host.score.state).toBe('shown');
    editor.clear();
    await flush();
    expect(host.score.state).toBe('hidden');
    expect(host.history).toEqual({ canUndo: true, canRedo: false });
  });

  it('opens an imported case with its truth and score, one undo step from the drawing before', async () => {
    const { client, host, editor } = setUp();
    editor.loader.loadExample(defaultExampleId, false);
    await flush();
    const before = editor.drawing.points.view().slice();
    const xy = Float64Array.from([0, 0, 1, 0, 1, 1, 0, 1]);
    const truth = Uint32Array.from([0, 1, 1, 2, 2, 3, 0, 3]);
    editor.loader.importCase(xy, truth, 'square');
    await flush();
    expect(editor.drawing.points.view()).toEqual(xy);
    expect(editor.scoring.applicableTruth).toBe(truth);
    expect(editor.scoring.example?.title).toBe('square');
    expect(client.requests.at(-1)?.request.truth).toBe(truth);
    expect(host.score.state).toBe('shown');
    expect(host.layers.available?.truth).toBe(true);
    editor.undo();
    await flush();
    expect(editor.drawing.points.view()).toEqual(before);
  });

  it('refuses a state with anything wrong in it and changes nothing', async () => {
    const { host, editor } = setUp();
    editor.loader.loadExample(defaultExampleId, false);
    await flush();
    const version = editor.drawing.version;
    const points = new Float64Array([0, 0, 1, 0, 1, 1]);
    const bad = [
      [{ algorithm: 'nope', params: {}, points }, /unknown algorithm \(“nope”\)/],
      [{ algorithm: 'cncur', params: { delta: -5 }, points }, /sets .* to -5, outside/],
      [{ algorithm: 'cncur', params: { wobble: 1 }, points }, /unknown parameters \(wobble\)/],
      [{ algorithm: 'cncur', params: {}, example: 'missing' }, /names an example that does not/],
    ] as const;
    for (const [state, message] of bad) {
      host.messages = [];
      expect(editor.loader.applyState(state, true, 'this link')).toBe(false);
      expect(host.messages).toHaveLength(1);
      expect(host.messages[0].kind).toBe('error');
      expect(host.messages[0].text).toMatch(message);
      expect(editor.drawing.version).toBe(version);
    }
    expect(await editor.loader.openHash('#v=1&pts=%%%', true)).toBe(false);
    expect(host.messages.at(-1)?.text).toMatch(/The drawing was left as it was\.$/);
    expect(editor.drawing.version).toBe(version);
  });

  it('opens a link: its points, algorithm, parameters and view, as one undo step', async () => {
    const { client, host, editor } = setUp();
    editor.loader.loadExample(defaultExampleId, false);
    await flush();
    const points = new Float64Array([0, 0, 1, 0, 1, 1, 0, 1]);
    const view = { cx: 0.5, cy: 0.5, span: 3 };
    const hash = await encodeHash({ algorithm: 'crust', params: {}, points, view }, 24);
    expect(await editor.loader.openHash(hash, true)).toBe(true);
    await flush();
    expect(editor.choice.algorithm).toBe('crust');
    expect(host.algorithm).toBe('crust');
    expect(editor.drawing.points.count).toBe(4);
    expect(editor.scoring.example).toBeNull();
    expect(editor.viewport.describe().span).toBeCloseTo(3, 9);
    expect(client.requests.at(-1)?.options.algorithm).toBe('crust');
    editor.undo();
    expect(editor.drawing.points.count).toBe(210);
  });

  it("refuses links past the core's limits, keeping the drawing, its stats and its result", async () => {
    const { host, editor } = setUp();
    editor.loader.loadExample(defaultExampleId, false);
    await flush();
    const before = {
      points: editor.drawing.points.snapshot(),
      version: editor.drawing.version,
      stats: host.stats,
      result: editor.shown.result,
    };
    // Each a hash a person could paste: views no viewport can show, points the core refuses.
    const linkOf = (...xy: number[]) =>
      encodeHash({ algorithm: 'cncur', params: {}, points: Float64Array.from(xy) });
    const hashes = [
      '#ex=blob&alg=cncur&view=0,0,1e-320',
      '#ex=blob&alg=cncur&view=1e308,1e308,1',
      await linkOf(1e200, 0, 1e200, 1, 0, 0),
      await linkOf(0, 0, 1e308, 0, 2, 2),
    ];
    for (const hash of hashes) {
      host.messages = [];
      expect(await editor.loader.openHash(hash, true), hash).toBe(false);
      await flush();
      expect(host.messages.at(-1)?.kind, hash).toBe('error');
      expect(editor.drawing.version).toBe(before.version);
      expect(editor.drawing.points.snapshot()).toEqual(before.points);
      expect(host.stats).toBe(before.stats);
      expect(editor.shown.result).toBe(before.result);
    }
    // The same check holds for any state, an autosaved one included.
    const saved = { algorithm: 'cncur', params: {}, points: Float64Array.of(0, 0, 1e151, 0) };
    expect(editor.loader.applyState(saved, true, 'the autosaved drawing')).toBe(false);
    expect(host.messages.at(-1)?.text).toMatch(/point 1 beyond/);
    expect(editor.drawing.version).toBe(before.version);
  });

  it('never records a view it could not show again', async () => {
    const tab = setUp();
    const { storage, editor } = tab;
    editor.loader.loadExample(defaultExampleId, false);
    await flush();
    editor.drawing.add([3, 3]);
    // A viewport pushed to an infinite scale describes itself with NaN and a zero span.
    editor.viewport.restore({ cx: 0, cy: 0, span: 1e-320 });
    editor.viewChanged();
    const state = editor.snapshotState();
    expect(state.view).toBeUndefined();
    await autosave(tab);
    expect(storage.drawings()).toHaveLength(1);
    expect(storage.drawings()[0]).not.toHaveProperty('view');
    // The link for it opens (and fits the drawing).
    const other = setUp();
    expect(await other.editor.loader.openHash(await encodeHash(state), false)).toBe(true);
  });

  it('keeps the autosaved drawing when a link opens, and restores it on request', async () => {
    const first = setUp();
    first.editor.loader.loadExample(defaultExampleId, false);
    await flush();
    first.editor.drawing.add([3, 3]);
    await autosave(first);
    const [own] = first.storage.drawings();
    expect(own.n).toBe(211);
    const ownPoints = first.editor.drawing.points.snapshot();

    // A new tab opened on someone's link: nothing of it is saved until it is changed.
    const tab = setUp({ storage: first.storage });
    const link = await encodeHash({
      algorithm: 'crust',
      params: {},
      points: Float64Array.of(0, 0, 1, 0, 1, 1, 0, 1),
    });
    await tab.editor.loader.start(link);
    await autosave(tab);
    expect(tab.editor.drawing.points.count).toBe(4);
    expect(tab.host.ownDrawing).toBe(true);
    expect(first.storage.drawings()).toEqual([own]);

    expect(await tab.editor.loader.restoreOwnDrawing()).toBe(true);
    await flush();
    expect(tab.editor.drawing.points.snapshot()).toEqual(ownPoints);
    expect(tab.editor.choice.algorithm).toBe('auto'); // the own drawing's algorithm, the default
    expect(tab.host.ownDrawing).toBe(false);
    tab.editor.undo();
    expect(tab.editor.drawing.points.count).toBe(4);
    expect(tab.host.ownDrawing).toBe(true);
  });

  it('saves a link drawing once it is changed, as a drawing of its own', async () => {
    const first = setUp();
    first.editor.loader.loadExample(defaultExampleId, false);
    await flush();
    first.editor.drawing.add([3, 3]);
    await autosave(first);
    const [own] = first.storage.drawings();

    const tab = setUp({ storage: first.storage });
    await tab.editor.loader.start(
      await encodeHash({
        algorithm: 'crust',
        params: {},
        points: Float64Array.of(0, 0, 1, 0, 1, 1),
      }),
    );
    await flush();
    tab.editor.drawing.add([0.5, 2]);
    await autosave(tab);
    // The edited link is the person's now: saved beside the earlier drawing, not over it.
    const saved = first.storage.drawings();
    expect(saved).toHaveLength(2);
    expect(saved.find((d) => d.id === own.id)).toEqual(own);
    expect(saved.find((d) => d.id !== own.id)?.n).toBe(4);
    expect(tab.host.ownDrawing).toBe(false);

    // A new tab at the bare address opens the newest drawing: the edited link.
    const next = setUp({ storage: first.storage });
    await next.editor.loader.start('');
    expect(next.editor.drawing.points.count).toBe(4);
    expect(next.editor.choice.algorithm).toBe('crust');
  });

  it('after a link, a cleared and redrawn drawing is autosaved and opens in a new tab', async () => {
    const tab = setUp();
    await tab.editor.loader.start('#ex=blob&alg=cncur');
    await flush();
    tab.editor.clear();
    await autosave(tab);
    // Empty, it is nothing to keep yet.
    expect(tab.storage.drawings()).toEqual([]);
    for (let k = 0; k < 12; ++k) {
      tab.editor.drawing.add([Math.cos(k / 2), Math.sin(k / 2)]);
      await flush();
    }
    await autosave(tab);
    expect(tab.storage.drawings().map((d) => d.n)).toEqual([12]);
    const next = setUp({ storage: tab.storage });
    await next.editor.loader.start('');
    expect(next.editor.drawing.points.snapshot()).toEqual(tab.editor.drawing.points.snapshot());
  });

  it('undo back from a link to the own drawing goes on saving into it', async () => {
    const tab = setUp();
    await tab.editor.loader.start('');
    await flush();
    tab.editor.clear();
    for (let k = 0; k < 14; ++k) tab.editor.drawing.add([k, (k * k) % 5]);
    await autosave(tab);
    expect(tab.storage.drawings().map((d) => d.n)).toEqual([14]);
    const id = tab.storage.drawings()[0].id;

    const link = await encodeHash({ algorithm: 'cncur', params: {}, example: 'blob' });
    expect(await tab.editor.loader.openHash(link, true)).toBe(true);
    await flush();
    expect(tab.host.ownDrawing).toBe(true);
    tab.editor.undo();
    await flush();
    expect(tab.editor.drawing.points.count).toBe(14);
    expect(tab.host.ownDrawing).toBe(false);
    for (let k = 0; k < 6; ++k) tab.editor.drawing.add([k, 10]);
    await autosave(tab);
    expect(tab.storage.drawings().map((d) => [d.id, d.n])).toEqual([[id, 20]]);
  });

  it('saves the points on show before a replacement, however soon it follows the edit', async () => {
    const tab = setUp();
    await tab.editor.loader.start('');
    await flush();
    tab.editor.clear();
    for (let k = 0; k < 5; ++k) tab.editor.drawing.add([k, k * k]);
    // No pause before the clear: the five points are written all the same.
    tab.editor.clear();
    await tab.editor.provenance.settled();
    expect(tab.storage.drawings().map((d) => d.n)).toEqual([5]);
    // Three points drawn on the cleared canvas and, at once, a link opened over them.
    for (let k = 0; k < 3; ++k) tab.editor.drawing.add([k, -k]);
    const link = await encodeHash({ algorithm: 'cncur', params: {}, example: 'blob' });
    expect(await tab.editor.loader.openHash(link, true)).toBe(true);
    await tab.editor.provenance.settled();
    expect(tab.storage.drawings().map((d) => d.n)).toEqual([5, 3]);
    // A point added to the link and an undo back past it, with no pause between.
    tab.editor.drawing.add([7, 7]);
    tab.editor.undo();
    tab.editor.undo();
    await tab.editor.provenance.settled();
    expect(tab.editor.drawing.points.count).toBe(3);
    expect(tab.storage.drawings()).toContainEqual(expect.objectContaining({ ex: 'blob' }));
  });

  it('a tab closed right after an edit writes it at once, and no older state over it', async () => {
    const tab = setUp();
    await tab.editor.loader.start('');
    await flush();
    tab.editor.clear();
    tab.editor.drawing.add([1, 2]);
    // A save of one point is under way (compressing) when a second point is added and
    // the tab closes before its pause is over.
    tab.timers.runAll();
    tab.editor.drawing.add([3, 4]);
    tab.editor.provenance.closing();
    expect(tab.storage.drawings().map((d) => d.n)).toEqual([2]);
    await tab.editor.provenance.settled();
    await flush();
    expect(tab.storage.drawings().map((d) => d.n)).toEqual([2]);
    const next = setUp({ storage: tab.storage });
    await next.editor.loader.start('');
    expect([...next.editor.drawing.points.view()]).toEqual([1, 2, 3, 4]);
  });

  it('two tabs that change one saved drawing each keep their version, and say so', async () => {
    const first = setUp();
    await first.editor.loader.start('');
    await flush();
    first.editor.clear();
    for (let k = 0; k < 8; ++k) first.editor.drawing.add([k, k % 3]);
    await autosave(first);

    // A second tab opens the same drawing (the newest) and both go on editing.
    const second = setUp({ storage: first.storage });
    await second.editor.loader.start('');
    await flush();
    expect(second.editor.drawing.points.count).toBe(8);
    first.editor.drawing.add([20, 0]);
    await autosave(first);
    second.editor.drawing.add([-20, 0]);
    second.editor.drawing.add([-21, 0]);
    await autosave(second);

    const counts = first.storage
      .drawings()
      .map((d) => d.n)
      .sort();
    expect(counts).toEqual([10, 9]);
    expect(second.host.messages.some((m) => /another tab.*both are kept/.test(m.text))).toBe(true);
    // Each tab goes on saving into its own version.
    first.editor.drawing.add([21, 0]);
    await autosave(first);
    second.editor.drawing.add([-22, 0]);
    await autosave(second);
    expect(
      first.storage
        .drawings()
        .map((d) => d.n)
        .sort(),
    ).toEqual([10, 11]);
  });

  it('a storage event for the drawing on show says at once that another tab changed it', async () => {
    const first = setUp();
    await first.editor.loader.start('');
    await flush();
    first.editor.drawing.add([3, 3]);
    await autosave(first);
    const second = setUp({ storage: first.storage });
    await second.editor.loader.start('');
    first.editor.drawing.add([4, 4]);
    await autosave(first);
    second.editor.provenance.storageChanged(`recurve.drawing.${first.storage.drawings()[0].id}`);
    expect(second.host.messages.filter((m) => /changed in another tab/.test(m.text))).toHaveLength(
      1,
    );
    // Its next change goes to a drawing of its own; the first tab's is untouched.
    const theirs = first.storage.drawings()[0];
    second.editor.drawing.add([5, 5]);
    await autosave(second);
    expect(first.storage.drawings()).toHaveLength(2);
    expect(first.storage.drawings().find((d) => d.id === theirs.id)).toEqual(theirs);
  });

  it("takes a reload of its own drawing's link as the user's own, restored exactly", async () => {
    const first = setUp();
    first.editor.loader.loadExample(defaultExampleId, false);
    await flush();
    first.editor.drawing.add([3.123456789, 3]);
    await autosave(first);
    const hash = await encodeHash(first.editor.snapshotState(), 12);

    // The same tab, reloaded: its session storage names the drawing.
    const reloaded = setUp({ storage: first.storage, tab: first.tab });
    await reloaded.editor.loader.start(hash);
    await flush();
    expect(reloaded.editor.drawing.points.snapshot()).toEqual(
      first.editor.drawing.points.snapshot(),
    );
    expect(reloaded.host.ownDrawing).toBe(false);
    // Its edits keep autosaving into the same drawing.
    reloaded.editor.drawing.add([9, 9]);
    await autosave(reloaded);
    expect(first.storage.drawings().map((d) => [d.n, d.rev])).toEqual([[212, 2]]);
  });

  it('autosaves a change after a pause, and starts from it next time', async () => {
    const first = setUp();
    first.editor.loader.loadExample(defaultExampleId, false);
    await flush();
    // An example as loaded is not the person's drawing.
    await autosave(first);
    expect(first.storage.drawings()).toEqual([]);
    first.editor.drawing.add([3, 3]);
    await flush();
    expect(first.storage.drawings()).toEqual([]);
    expect(first.timers.pending).toBe(1);
    await autosave(first);
    expect(first.storage.drawings()).toHaveLength(1);

    const second = setUp({ storage: first.storage });
    await second.editor.loader.start('');
    expect(second.editor.drawing.points.view()).toEqual(first.editor.drawing.points.view());
    expect(second.editor.scoring.example).toBeNull();

    // A change of algorithm on an example is saved, by the example's name.
    const third = setUp();
    await third.editor.loader.start('');
    await flush();
    third.editor.choice.select('cncur');
    await autosave(third);
    expect(third.storage.drawings()).toMatchObject([{ ex: defaultExampleId, alg: 'cncur' }]);
  });

  it('says once when the browser refuses the autosave', async () => {
    const storage = new MapStorage();
    storage.refuse = true;
    const tab = setUp({ storage });
    tab.editor.loader.loadExample(defaultExampleId, false);
    await flush();
    for (let k = 0; k < 2; ++k) {
      tab.editor.drawing.add([k, k]);
      await autosave(tab);
    }
    expect(tab.host.messages.filter((m) => /refused to autosave/.test(m.text))).toHaveLength(1);
  });

  it('reports a failed reconstruction and clears the message on the next success', async () => {
    const { client, host, editor } = setUp();
    client.failWith = 'the worker fell over';
    editor.loader.loadExample(defaultExampleId, false);
    await flush();
    expect(editor.shown.result).toBeNull();
    expect(host.stats).toBe('210 points · no result');
    expect(host.messages.at(-1)).toEqual({
      text: 'The reconstruction failed: the worker fell over',
      kind: 'error',
    });
    client.failWith = null;
    editor.drawing.add([4, 4]);
    await flush();
    expect(editor.shown.result?.stats.points).toBe(211);
    expect(host.messages).toEqual([]);
  });

  it('asks for the Delaunay edges when the layer is first shown, and shows them fresh only', async () => {
    const { client, editor } = setUp();
    editor.loader.loadExample(defaultExampleId, false);
    await flush();
    expect(editor.frames.scene().delaunay).toBeNull();
    editor.layerControl.set('delaunay', true);
    await flush();
    expect(client.requests.at(-1)?.request.delaunay).toBe(true);
    expect(editor.frames.scene().delaunay?.length).toBeGreaterThan(0);
    client.hold = true;
    editor.drawing.add([8, 8]);
    // Stale: the old triangulation is not drawn over the new points.
    expect(editor.frames.scene().delaunay).toBeNull();
  });

  it('draws a stale result only while it fits the points', async () => {
    const { client, editor } = setUp();
    editor.loader.loadExample(defaultExampleId, false);
    await flush();
    client.hold = true;
    editor.drawing.add([8, 8]);
    expect(editor.frames.scene().result).toBe(editor.shown.result);
    editor.drawing.remove([0, 1, 2]);
    expect(editor.frames.scene().result).toBeNull();
  });

  it('selects all, deletes the selection, and clears it', async () => {
    const { editor, host } = setUp();
    editor.loader.loadExample(defaultExampleId, false);
    await flush();
    editor.pointer.selectAll();
    expect(editor.frames.scene().selection?.length).toBe(210);
    editor.pointer.clearSelection();
    expect(editor.frames.scene().selection).toBeNull();
    editor.pointer.deleteSelection();
    expect(editor.drawing.points.count).toBe(210);
    editor.pointer.selectAll();
    editor.pointer.deleteSelection();
    expect(editor.drawing.points.count).toBe(0);
    expect(host.history.canUndo).toBe(true);
  });

  it('applies a parameter change and an algorithm switch to the next request', async () => {
    const { client, editor } = setUp();
    editor.loader.loadExample(defaultExampleId, false);
    await flush();
    editor.choice.select('cncur');
    await flush();
    editor.choice.setParam('delta', { value: 1.8, enabled: false });
    await flush();
    expect(client.requests.at(-1)?.options).toEqual({ algorithm: 'cncur', params: {} });
    editor.choice.select('nn-crust');
    await flush();
    expect(client.requests.at(-1)?.options.algorithm).toBe('nn-crust');
    editor.choice.select('no-such-algorithm');
    expect(editor.choice.algorithm).toBe('nn-crust');
  });

  it('says when the first curves are shown, and edits live once given sessions later', async () => {
    const { client, host, editor } = setUp();
    let shown = false;
    void editor.shown.firstShown.then(() => (shown = true));
    client.hold = true;
    editor.loader.loadExample(defaultExampleId, false);
    editor.choice.select('cncur');
    await flush();
    expect(shown).toBe(false);
    client.hold = false;
    client.reply(client.requests.at(-1)!);
    await flush();
    expect(shown).toBe(true);
    // Without sessions a drag reconstructs in full.
    editor.pointer.gesture(true);
    editor.drawing.move(3, editor.drawing.points.x(3) + 0.002, editor.drawing.points.y(3), 99);
    await flush();
    editor.pointer.gesture(false);
    await flush();
    expect(editor.frames.scene().live).toBeNull();
    // Sessions given now mirror the drawing as it is, and take over the next drag.
    const sessions = await SessionClient.start(() => new InProcessWorker(engine));
    editor.useSessions(sessions);
    await editor.settled();
    await flush();
    await dragLive({ client, host, editor }, 5, 1);
    editor.pointer.gesture(false);
    editor.dispose();
    sessions.dispose();
  });

  it('holds the full reconstruction back during a live drag and runs it once on release', async () => {
    const sessions = await SessionClient.start(() => new InProcessWorker(engine));
    const { client, host, editor } = setUp({ sessions });
    editor.loader.loadExample(defaultExampleId, false);
    await flush();
    // A local algorithm: its session patches the result while the drag lasts.
    editor.choice.select('cncur');
    await flush();
    await editor.settled();
    await flush();
    const before = await dragLive({ client, host, editor }, 3, 5);
    editor.pointer.gesture(false);
    await flush();
    expect(client.requests.length).toBe(before + 1);
    expect(editor.shown.fresh()).not.toBeNull();
    editor.dispose();
    sessions.dispose();
  });
});

describe('Editor: undo of a replacement, loading, links without an algorithm, errors', () => {
  it('undoing an import brings back the example: its truth, score, link and view', async () => {
    const { host, editor } = setUp();
    editor.loader.loadExample('blob', true);
    await flush();
    editor.zoomCentre(3);
    const view = editor.viewport.describe();
    const truth = editor.scoring.applicableTruth;
    expect(truth).not.toBeNull();
    editor.loader.importPoints(Float64Array.from([10, 10, 20, 10, 20, 20, 10, 20]), 'import a.xy');
    await flush();
    expect(editor.scoring.applicableTruth).toBeNull();
    expect(host.score.state).toBe('hidden');
    expect(editor.snapshotState().example).toBeUndefined();
    expect(editor.viewport.describe()).not.toEqual(view);

    editor.undo();
    await flush();
    expect(editor.scoring.unmodifiedExample).toBe('blob');
    expect(editor.scoring.applicableTruth).toBe(truth);
    expect(editor.snapshotState()).toMatchObject({ example: 'blob' });
    expect(editor.snapshotState().points).toBeUndefined();
    expect(editor.viewport.describe()).toEqual(view);
    expect(host.score).toMatchObject({ state: 'shown', moved: false });
    expect(host.score.value?.exact).toBe(true);
    expect(host.layers.available?.truth).toBe(true);

    // Redo returns to the import as it was shown, without truth.
    const importedView = { ...editor.viewport.describe() };
    editor.redo();
    await flush();
    expect(editor.scoring.applicableTruth).toBeNull();
    expect(host.score.state).toBe('hidden');
    expect(editor.viewport.describe()).not.toEqual(importedView);
    editor.undo();
    await flush();
    expect(editor.scoring.unmodifiedExample).toBe('blob');
  });

  it('undoing a gallery pick or a benchmark case brings back what was shown before', async () => {
    const { host, editor } = setUp();
    editor.loader.loadExample('spiral', false);
    await flush();
    const spiralView = editor.viewport.describe();
    editor.loader.loadExample('blob', true);
    await flush();
    const c = engine.generateDataset(1)[0];
    editor.loader.loadCase(c);
    await flush();
    expect(editor.scoring.applicableTruth).toBe(c.truth);
    editor.undo();
    await flush();
    expect(editor.scoring.unmodifiedExample).toBe('blob');
    editor.undo();
    await flush();
    expect(editor.scoring.unmodifiedExample).toBe('spiral');
    expect(editor.viewport.describe()).toEqual(spiralView);
    expect(host.score.state).toBe('shown');
    editor.redo();
    editor.redo();
    await flush();
    expect(editor.scoring.example?.id).toBe(c.name);
    expect(editor.scoring.applicableTruth).toBe(c.truth);
    expect(host.score.state).toBe('shown');
  });

  it('while new points are reconstructed, shows their count, not the old result', async () => {
    const { client, host, editor } = setUp();
    editor.loader.loadExample(defaultExampleId, false);
    await flush();
    expect(editor.frames.scene().result).not.toBeNull();
    client.hold = true;
    editor.loader.loadExample('blob', true);
    await flush();
    // The old drawing's result (and its open-end rings) is gone, its counts too.
    expect(editor.frames.scene().result).toBeNull();
    expect(host.stats).toBe('Reconstructing 160 points…');
    expect(host.detail).toBe('');
    const pending = client.requests.at(-1)!;
    client.reply(pending);
    await flush();
    expect(host.stats).toMatch(/^160 points · 160 edges/);
  });

  it('opens the README link #ex=hundred-thousand, with no algorithm, on the default one', async () => {
    const { client, host, editor } = setUp();
    client.hold = true;
    await editor.loader.start('#ex=hundred-thousand');
    await flush();
    expect(host.messages).toEqual([]);
    expect(editor.scoring.unmodifiedExample).toBe('hundred-thousand');
    expect(editor.drawing.points.count).toBe(100_000);
    expect(editor.choice.algorithm).toBe(client.algorithms[0].id);
    expect(client.requests.at(-1)?.options.algorithm).toBe('auto');
  });

  it('splits the fresh result against the truth, and only while the truth applies', async () => {
    const { client, editor } = setUp();
    editor.choice.select('cncur');
    editor.choice.setParam('delta', { value: 1.8, enabled: false });
    editor.loader.loadExample('spiral', false, false);
    await flush();
    // Without δ CNCUR closes the open spiral: extra edges, none missing.
    const errors = editor.frames.scene().errors!;
    const answer = client.answer(client.requests.at(-1)!) as { score: Promise<Score> };
    const score = await answer.score;
    expect(errors.correct.length / 2).toBe(score.matchedEdges);
    expect(errors.missing.length / 2).toBe(score.truthEdges - score.matchedEdges);
    expect(errors.extra.length / 2).toBe(score.edges - score.matchedEdges);
    expect(errors.extra.length).toBeGreaterThan(0);
    expect(editor.frames.scene().errors).toBe(errors);
    editor.layerControl.set('errors', false);
    expect(editor.frames.scene().errors).toBeNull();
    editor.layerControl.set('errors', true);
    editor.drawing.add([9, 9]);
    await flush();
    expect(editor.frames.scene().errors).toBeNull();
  });
});

describe('Editor: parameters a link names or leaves out', () => {
  it('gives an algorithm a link names its app preset, unless the link turns it off', async () => {
    const { editor } = setUp();
    await editor.loader.start('#ex=noise&alg=cncur');
    await flush();
    expect(editor.choice.options()).toEqual({ algorithm: 'cncur', params: { delta: 1.8 } });
    // Turned off in the app, the link says so, and opens so.
    editor.choice.setParam('delta', { value: 1.8, enabled: false });
    const hash = await encodeHash(editor.snapshotState());
    expect(hash).toContain('alg=cncur&p.delta=off');
    const other = setUp().editor;
    await other.loader.start(hash);
    await flush();
    expect(other.choice.options()).toEqual({ algorithm: 'cncur', params: {} });
    // A value the link names is kept.
    const third = setUp().editor;
    await third.loader.start('#ex=noise&alg=cncur&p.delta=3');
    expect(third.choice.options()).toEqual({ algorithm: 'cncur', params: { delta: 3 } });
  });

  it('turns off, on the compared side too, what the link turns off', async () => {
    const { editor } = setUp();
    await editor.loader.start('#ex=noise&alg=auto&cmp=split&cmp.alg=cncur');
    await flush();
    expect(editor.compare.comparison?.inactive.params.delta).toEqual({ value: 1.8, enabled: true });
    const off = setUp().editor;
    await off.loader.start('#ex=noise&alg=auto&cmp=split&cmp.alg=cncur&cmp.p.delta=off');
    await flush();
    expect(off.compare.comparison?.inactive.params.delta.enabled).toBe(false);
    expect(await encodeHash(off.snapshotState())).toContain('cmp.alg=cncur&cmp.p.delta=off');
  });
});

describe('Editor: a link of points with a truth', () => {
  it('carries a benchmark case’s truth, so that the receiver is scored', async () => {
    const { editor } = setUp();
    await editor.loader.start('');
    const c = engine.generateDataset(1)[0];
    editor.loader.loadCase(c);
    await flush();
    const state = editor.snapshotState();
    expect(state.truth).toEqual({ name: c.name, edges: c.truth });
    const other = setUp();
    await other.editor.loader.start(await encodeHash(state, 24));
    await flush();
    expect(other.editor.scoring.applicableTruth).toEqual(c.truth);
    expect(other.editor.scoring.example?.title).toBe(c.name);
    expect(other.host.score.state).toBe('shown');
    // An unchanged gallery example is named instead; moved, its points carry its truth;
    // added points drop it.
    editor.loader.loadExample('blob', true);
    expect(editor.snapshotState().truth).toBeUndefined();
    editor.drawing.move(0, 0.5, 0.5);
    expect(editor.snapshotState().truth?.edges).toBe(editor.scoring.applicableTruth);
    editor.drawing.add([5, 5]);
    expect(editor.snapshotState().truth).toBeUndefined();
  });
});

/** An Editor on the default example with a host of one's own (setUpEditor's is fixed). */
async function onExampleWith(host: RecordingHost) {
  const client = new FakeClient(engine);
  const editor = new Editor({
    client,
    algorithms: client.algorithms,
    host,
    timers: new ManualTimers(),
    storage: null,
  });
  editor.viewport.resize(800, 600);
  editor.loader.loadExample(defaultExampleId, false);
  await flush();
  return { client, editor };
}

async function onExample(options: Parameters<typeof setUp>[0] = {}) {
  const set = setUp(options);
  set.editor.loader.loadExample(defaultExampleId, false);
  await flush();
  return set;
}

describe('Editor: layers, view and what the renderer is told', () => {
  it('starts with the points, result, outliers and errors layers on and the rest off', () => {
    const { editor, host } = setUp();
    editor.showAll();
    expect(host.layers.layers).toEqual({
      points: true,
      delaunay: false,
      voronoi: false,
      graph: false,
      proxy: false,
      result: true,
      outliers: true,
      truth: false,
      errors: true,
      grid: false,
    });
  });

  it('zooms about the middle of the view, and the link follows', async () => {
    const { editor, host } = await onExample();
    const before = editor.viewport.describe();
    const changes = host.stateChanges;
    editor.zoomCentre(2);
    const after = editor.viewport.describe();
    expect(after.cx).toBeCloseTo(before.cx, 9);
    expect(after.cy).toBeCloseTo(before.cy, 9);
    expect(after.span).toBeCloseTo(before.span / 2, 9);
    expect(host.stateChanges).toBe(changes + 1);
  });

  it('asks for a reconstruction only when the Delaunay layer is turned on without its edges', async () => {
    const { client, editor } = await onExample();
    const asked = client.requests.length;
    editor.layerControl.set('graph', true);
    editor.layerControl.set('delaunay', false);
    await flush();
    expect(client.requests.length).toBe(asked);
    editor.layerControl.set('delaunay', true);
    await flush();
    expect(client.requests.length).toBe(asked + 1);
    expect(client.requests.at(-1)?.request.delaunay).toBe(true);
    // Off and on again: the edges are still there.
    editor.layerControl.set('delaunay', false);
    editor.layerControl.set('delaunay', true);
    await flush();
    expect(client.requests.length).toBe(asked + 1);
  });

  it('asks for the Delaunay edges for the Voronoi layer too, and draws its diagram from them', async () => {
    const { client, editor, host } = await onExample();
    const asked = client.requests.length;
    const changes = host.stateChanges;
    editor.layerControl.set('voronoi', true);
    await flush();
    expect(client.requests.length).toBe(asked + 1);
    expect(client.requests.at(-1)?.request.delaunay).toBe(true);
    const scene = editor.frames.scene();
    expect(scene.voronoi?.vertices.length).toBeGreaterThan(0);
    // The triangulation itself stays off; the link names the layer.
    expect(scene.layers.delaunay).toBe(false);
    expect(host.stateChanges).toBeGreaterThan(changes);
    expect(editor.snapshotState().layers).toContain('voronoi');
  });

  it('tells the renderer which points changed: the moved one, the added ones, or all', async () => {
    const { editor } = await onExample();
    const changed = () => takeFrameChanges(editor.frames.scene()).points;
    changed();
    expect(changed()).toBeNull();
    editor.drawing.move(5, 0.1, 0.2);
    expect(changed()).toEqual({ from: 5, to: 6 });
    editor.drawing.add([1, 1, 2, 2]);
    expect(changed()).toEqual({ from: 210, to: 212 });
    editor.drawing.remove([0]);
    expect(changed()).toBe('all');
    editor.undo();
    expect(changed()).toBe('all');
  });

  it('says a run is of the result on show and of a gesture when they are', async () => {
    const { host, editor } = await onExample();
    editor.layerControl.set('delaunay', true);
    await flush();
    expect(host.runs.filter((r) => r.phase === 'running').at(-1)).toMatchObject({
      stale: false,
      gesture: false,
    });
    editor.pointer.gesture(true);
    editor.drawing.move(3, 0.5, 0.5, 9);
    await flush();
    expect(host.runs.filter((r) => r.phase === 'running').at(-1)).toMatchObject({
      stale: true,
      gesture: true,
    });
    editor.pointer.gesture(false);
  });

  it('shows the layers a case’s truth makes available before its result arrives', async () => {
    const { client, host, editor } = await onExample();
    client.hold = true;
    const xy = Float64Array.from([0, 0, 1, 0, 1, 1, 0, 1]);
    editor.loader.importCase(xy, Uint32Array.from([0, 1, 1, 2, 2, 3, 0, 3]), 'square');
    expect(host.layers.available).toMatchObject({ truth: true, errors: true });
  });
});

describe('Editor: watchers, the stage bar and the host’s optional parts', () => {
  it('tells a watcher of edits and option changes until it stops watching', async () => {
    const { editor } = await onExample();
    let calls = 0;
    const stop = editor.watch(() => ++calls);
    editor.drawing.add([1, 1]);
    editor.choice.select('crust');
    expect(calls).toBe(2);
    stop();
    editor.drawing.add([2, 2]);
    editor.choice.select('cncur');
    expect(calls).toBe(2);
  });

  it('asks for stages when the bar is turned on before any result, and keeps an answer without them', async () => {
    const { client, host, editor } = setUp();
    client.hold = true;
    editor.loader.loadExample(defaultExampleId, false);
    await flush();
    const plain = client.requests.at(-1)!;
    editor.setStagesOn(true);
    await flush();
    const staged = client.requests.at(-1)!;
    expect(staged).not.toBe(plain);
    expect(staged.options.stages).toBe(true);
    // The answer asked for before the bar was on comes first: shown, with no stages yet.
    const changes = host.stateChanges;
    client.reply(plain);
    await flush();
    expect(editor.shown.result?.stages).toBeUndefined();
    expect(editor.stages.view().count).toBe(0);
    expect(host.stateChanges).toBe(changes + 1);
    client.reply(staged);
    await flush();
    expect(editor.stages.view().count).toBeGreaterThan(2);
  });

  it('works with a host that shows no stage bar and one that shows the selection', async () => {
    class SelectionHost extends RecordingHost {
      selections: number[] = [];
      showSelection(count: number): void {
        this.selections.push(count);
      }
    }
    const host = new SelectionHost();
    (host as { showStages?: unknown }).showStages = undefined;
    const { editor } = await onExampleWith(host);
    editor.pointer.selectAll();
    editor.pointer.clearSelection();
    expect(host.selections).toEqual([210, 0]);
    editor.setStagesOn(true);
    await flush();
    expect(editor.stages.view()).toMatchObject({ on: true });
    expect(editor.stages.view().count).toBeGreaterThan(2);
  });

  it('without a live session, settles at once and on dispose drops the pending autosave', async () => {
    const tab = await onExample();
    const { editor, timers, storage } = tab;
    editor.drawing.add([3, 3]);
    await editor.settled();
    expect(timers.pending).toBe(1);
    editor.dispose();
    expect(timers.pending).toBe(0);
    await editor.provenance.settled();
    expect(storage.drawings()).toEqual([]);
  });
});

describe('Editor: when undo and redo save at once', () => {
  it('leaves a pending change to the pause when an undo or a redo steps within the same points', async () => {
    const { editor, storage } = await onExample();
    editor.drawing.add([3, 3]);
    editor.undo();
    editor.choice.select('crust');
    editor.redo();
    await editor.provenance.settled();
    // An ordinary step: the change waits for the pause.
    expect(storage.drawings()).toEqual([]);
  });

  it('saves a pending change at once before a redo brings other points', async () => {
    const { editor, storage } = await onExample();
    editor.loader.importPoints(Float64Array.of(0, 0, 1, 0, 1, 1), 'import a.xy');
    await flush();
    editor.undo();
    await flush();
    editor.choice.select('cncur');
    editor.redo();
    await editor.provenance.settled();
    // The change made on the points a redo replaced is saved before they go.
    expect(storage.drawings()).toContainEqual(
      expect.objectContaining({ ex: defaultExampleId, alg: 'cncur' }),
    );
  });

  it('saves a pending change at once before an undo brings other points back', async () => {
    const { editor, storage } = await onExample();
    editor.loader.importPoints(Float64Array.of(0, 0, 1, 0, 1, 1), 'import a.xy');
    await flush();
    editor.drawing.add([2, 2]);
    await flush();
    editor.undo();
    await editor.provenance.settled();
    expect(storage.drawings()).toEqual([]);
    editor.choice.select('crust');
    editor.undo();
    await editor.provenance.settled();
    expect(storage.drawings()).toMatchObject([{ n: 3, alg: 'crust' }]);
  });
});

describe('Editor: a reload of the same tab', () => {
  it('opens the drawing this tab had on show, not the newest of another tab', async () => {
    const first = await onExample();
    first.editor.drawing.add([3, 3]);
    await autosave(first);
    const other = await onExample({ storage: first.storage });
    other.editor.drawing.add([4, 4]);
    other.editor.drawing.add([5, 5]);
    await autosave(other);
    expect(first.storage.drawings()).toHaveLength(2);

    const reloaded = setUp({ storage: first.storage, tab: first.tab });
    await reloaded.editor.loader.start('');
    expect(reloaded.editor.drawing.points.snapshot()).toEqual(
      first.editor.drawing.points.snapshot(),
    );
  });
});

describe('Editor with a live session: what it says and mirrors', () => {
  it('says that each edit recomputes in full only for an algorithm the session cannot patch', async () => {
    const auto = engine.algorithms().find((a) => a.id === 'auto');
    const sigdt = engine.algorithms().find((a) => a.id === 'sigdt');
    expect(auto?.incremental).toBe(true);
    expect(sigdt?.incremental).toBe(false);
    // Without sessions nothing is incremental, so there is nothing to say.
    const plain = await onExample();
    plain.editor.choice.select('sigdt');
    await flush();
    expect(plain.host.detail).not.toMatch(/recomputes in full/);
    const sessions = await SessionClient.start(() => new InProcessWorker(engine));
    const { host, editor } = await onExample({ sessions });
    expect(host.detail).not.toMatch(/recomputes in full/);
    editor.choice.select('sigdt');
    await flush();
    expect(host.detail).toMatch(/each edit recomputes in full/);
    editor.choice.select('cncur');
    await flush();
    expect(host.detail).not.toMatch(/recomputes in full/);
    editor.dispose();
    sessions.dispose();
  });

  it('counts the live edges only while a gesture goes on', async () => {
    const sessions = await SessionClient.start(() => new InProcessWorker(engine));
    const { client, host, editor } = await onExample({ sessions });
    editor.choice.select('cncur');
    await flush();
    await editor.settled();
    client.hold = true;
    const stats = host.stats;
    editor.drawing.add([0.3, 0.3]);
    await editor.settled();
    await flush();
    expect(host.stats).toBe(stats);
    editor.dispose();
    sessions.dispose();
  });

  it('mirrors the Delaunay layer into the session, and no other layer', async () => {
    const sessions = await SessionClient.start(() => new InProcessWorker(engine));
    const { editor } = await onExample({ sessions });
    editor.choice.select('cncur');
    await flush();
    await editor.settled();
    const dragged = async () => {
      await flush();
      await editor.settled();
      editor.pointer.gesture(true);
      editor.drawing.move(4, editor.drawing.points.x(4) + 0.002, editor.drawing.points.y(4), 5);
      await editor.settled();
      await flush();
      const scene = editor.frames.scene();
      editor.pointer.gesture(false);
      await flush();
      return scene;
    };
    editor.layerControl.set('delaunay', true);
    expect((await dragged()).liveDelaunay).not.toBeNull();
    editor.layerControl.set('delaunay', false);
    editor.layerControl.set('graph', true);
    expect((await dragged()).liveDelaunay).toBeNull();
    editor.dispose();
    sessions.dispose();
  });

  it('with the stage bar on, reconstructs in full during a live drag', async () => {
    const sessions = await SessionClient.start(() => new InProcessWorker(engine));
    const { client, editor } = await onExample({ sessions });
    editor.choice.select('cncur');
    editor.setStagesOn(true);
    await flush();
    await editor.settled();
    const before = client.requests.length;
    editor.pointer.gesture(true);
    editor.drawing.move(4, editor.drawing.points.x(4) + 0.002, editor.drawing.points.y(4), 5);
    await editor.settled();
    await flush();
    expect(client.requests.length).toBe(before + 1);
    expect(client.requests.at(-1)?.options.stages).toBe(true);
    editor.pointer.gesture(false);
    editor.dispose();
    sessions.dispose();
  });
});
