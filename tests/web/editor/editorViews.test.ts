// The Editor in Node (as in editor.test.ts): what the tools see of it (the hovered point,
// the lasso, fitting the view), the saved-drawings list and opening one, and options set
// from outside (compare mode swapping sides).
import { beforeAll, describe, expect, it } from 'vitest';
import type { Engine } from '../../../web/src/core/engine';
import { defaultExampleId } from '../../../web/src/editor/examples';
import {
  autosave,
  flush,
  MapStorage,
  setUpEditor,
  setUpOnDefaultExample,
} from '../helpers/editorFixture';
import { loadEngine } from '../helpers/wasmModule';

let engine: Engine;
beforeAll(async () => {
  engine = await loadEngine();
});

const onExample = () => setUpOnDefaultExample(engine);

describe('Editor: what the tools see', () => {
  it('gives the hovered point on screen, redrawing only when the hover changes', async () => {
    const { editor, host } = await onExample();
    expect(editor.frames.hoverOnScreen()).toBeNull();
    const draws = host.draws;
    editor.pointer.setHover(3);
    expect(host.draws).toBe(draws + 1);
    editor.pointer.setHover(3);
    expect(host.draws).toBe(draws + 1);
    const { points } = editor.drawing;
    expect(editor.frames.hoverOnScreen()).toEqual([
      editor.viewport.toScreenX(points.x(3)),
      editor.viewport.toScreenY(points.y(3)),
    ]);
    // The last point, and none past it.
    editor.pointer.setHover(points.count - 1);
    expect(editor.frames.hoverOnScreen()).not.toBeNull();
    editor.pointer.setHover(points.count);
    expect(editor.frames.hoverOnScreen()).toBeNull();
    editor.pointer.setHover(-1);
    expect(editor.frames.hoverOnScreen()).toBeNull();
  });

  it('forgets the hovered point when the points are replaced', async () => {
    const { editor } = await onExample();
    editor.pointer.setHover(3);
    editor.loader.importPoints(Float64Array.of(0, 0, 1, 0, 1, 1, 0, 1, 0.5, 2), 'import');
    expect(editor.frames.hoverOnScreen()).toBeNull();
  });

  it('keeps the lasso being dragged, and redraws for it', async () => {
    const { editor, host } = await onExample();
    const draws = host.draws;
    editor.pointer.setLasso([0, 0, 10, 0, 10, 10]);
    expect(editor.pointer.lasso).toEqual([0, 0, 10, 0, 10, 10]);
    editor.pointer.setLasso(null);
    expect(editor.pointer.lasso).toBeNull();
    expect(host.draws).toBe(draws + 2);
  });

  it('fits the view to the points, and the link follows the view', async () => {
    const { editor, host } = await onExample();
    const fitted = editor.viewport.describe();
    editor.zoomCentre(4);
    expect(editor.viewport.describe().span).toBeCloseTo(fitted.span / 4, 9);
    const changes = host.stateChanges;
    editor.fit();
    expect(editor.viewport.describe()).toEqual(fitted);
    expect(host.stateChanges).toBe(changes + 1);
    expect(editor.snapshotState().view).toEqual(fitted);
  });
});

describe('Editor: saved drawings', () => {
  it('lists them newest first and opens one as an undo step', async () => {
    const storage = new MapStorage();
    const first = setUpEditor(engine, { storage });
    first.editor.loader.loadExample(defaultExampleId, false);
    await flush();
    first.editor.drawing.add([3, 3]);
    await autosave(first);

    const second = setUpEditor(engine, { storage });
    second.editor.loader.importPoints(Float64Array.of(0, 0, 1, 0, 1, 1), 'three');
    await autosave(second);

    const list = second.editor.provenance.savedDrawings();
    expect(list.map((d) => d.points)).toEqual([3, 211]);
    expect(list[0].savedAt).toBeGreaterThanOrEqual(list[1].savedAt);
    expect(second.editor.provenance.onShow()).toBe(list[0].id);

    expect(await second.editor.loader.openSaved(list[1].id)).toBe(true);
    await flush();
    expect(second.editor.drawing.points.count).toBe(211);
    expect(second.editor.provenance.onShow()).toBe(list[1].id);
    expect(second.host.messages.at(-1)).toEqual({
      text: 'Opened the saved drawing (undo returns to the one before).',
      kind: 'note',
    });
    second.editor.undo();
    expect(second.editor.drawing.points.count).toBe(3);
    expect(second.editor.provenance.onShow()).toBe(list[0].id);
  });

  it('says so and changes nothing when the saved drawing is gone', async () => {
    const { editor, host } = await onExample();
    const before = editor.drawing.points.snapshot();
    expect(await editor.loader.openSaved('gone')).toBe(false);
    expect(host.messages.at(-1)).toEqual({
      text: 'That saved drawing is gone or damaged; nothing was changed.',
      kind: 'error',
    });
    expect(editor.drawing.points.snapshot()).toEqual(before);
    expect(host.history.canUndo).toBe(false);
  });

  it('says when there is no drawing of the person’s own to restore', async () => {
    const { editor, host } = await onExample();
    expect(await editor.loader.restoreOwnDrawing()).toBe(false);
    expect(host.messages.at(-1)).toEqual({
      text: 'There is no drawing of your own to restore.',
      kind: 'note',
    });
  });
});

describe('Editor: options set from outside', () => {
  it('takes an algorithm with its parameters, and ignores an unknown algorithm', async () => {
    const { editor, host, client } = await onExample();
    editor.choice.use('cncur', { delta: { value: 2.5, enabled: true } });
    expect(editor.choice.algorithm).toBe('cncur');
    expect(host.algorithm).toBe('cncur');
    expect(host.params).toEqual({ delta: { value: 2.5, enabled: true } });
    await flush();
    expect(client.requests.at(-1)?.options).toEqual({
      algorithm: 'cncur',
      params: { delta: 2.5 },
    });
    editor.choice.use('no-such-algorithm', {});
    editor.choice.select('no-such-algorithm');
    expect(editor.choice.algorithm).toBe('cncur');
  });

  it('shows the algorithm and layers on request', async () => {
    const { editor, host } = await onExample();
    host.algorithm = '';
    host.layers = {};
    editor.showAll();
    expect(host.algorithm).toBe(editor.choice.algorithm);
    expect(host.layers.layers).toEqual(editor.layerControl.layers);
  });
});
