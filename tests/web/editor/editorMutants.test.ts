// The Editor in Node (as in editor.test.ts): how a reload's link is matched to the
// autosave. A link is the user's own saved drawing only when everything it names matches.
import { beforeAll, describe, expect, it } from 'vitest';
import type { Engine } from '../../../web/src/core/engine';
import { defaultExampleId } from '../../../web/src/editor/examples';
import { encodeHash } from '../../../web/src/io/url';
import { flush, MapStorage, autosave, setUpEditor } from '../helpers/editorFixture';
import { loadEngine } from '../helpers/wasmModule';

let engine: Engine;
beforeAll(async () => {
  engine = await loadEngine();
});

function setUp(options: { storage?: MapStorage; tab?: MapStorage } = {}) {
  return setUpEditor(engine, options);
}

describe('Editor: a reload whose link differs from the autosave', () => {
  it('opens with the link’s algorithm when only the algorithm differs', async () => {
    const first = setUp();
    first.editor.loader.loadExample(defaultExampleId, false);
    await flush();
    first.editor.choice.select('crust');
    first.editor.drawing.add([3.123456789, 3]);
    await autosave(first);
    // Same points, another algorithm (neither has parameters).
    const state = first.editor.snapshotState();
    expect(state.algorithm).toBe('crust');
    const hash = await encodeHash({ ...state, algorithm: 'nn-crust' }, 12);

    const reloaded = setUp({ storage: first.storage, tab: first.tab });
    await reloaded.editor.loader.start(hash);
    await flush();
    expect(reloaded.host.algorithm).toBe('nn-crust');
    expect(reloaded.client.requests.at(-1)?.options.algorithm).toBe('nn-crust');
    // The link's own (quantised) points are on show, not the autosave's exact ones.
    expect(reloaded.editor.drawing.points.count).toBe(first.editor.drawing.points.count);
    expect(reloaded.editor.drawing.points.snapshot()).not.toEqual(
      first.editor.drawing.points.snapshot(),
    );
  });

  it('is restored from the autosave when everything matches (the same check, as a control)', async () => {
    const first = setUp();
    first.editor.loader.loadExample(defaultExampleId, false);
    await flush();
    first.editor.choice.select('crust');
    first.editor.drawing.add([3.123456789, 3]);
    await autosave(first);
    const hash = await encodeHash(first.editor.snapshotState(), 12);

    const reloaded = setUp({ storage: first.storage, tab: first.tab });
    await reloaded.editor.loader.start(hash);
    await flush();
    expect(reloaded.host.algorithm).toBe('crust');
    expect(reloaded.editor.drawing.points.snapshot()).toEqual(
      first.editor.drawing.points.snapshot(),
    );
  });
});
