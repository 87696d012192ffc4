import { describe, expect, it } from 'vitest';
import {
  DrawingStore,
  type DrawingRef,
  legacyAutosaveKey,
  maxSavedDrawings,
  type SavedState,
} from '../../web/src/io/autosave';
import { MapStorage } from './fixtures/editorFixture';

/** A store whose clock moves on by a second at every write. */
function storeOn(storage: MapStorage) {
  let t = 1_700_000_000_000;
  return new DrawingStore(storage, () => (t += 1000));
}

const square: SavedState = {
  points: Float64Array.of(0, 0, 1, 0, 1, 1, 0, 1),
  algorithm: 'cncur',
  params: {},
};

async function saved(store: DrawingStore, state: SavedState, ref: DrawingRef | null = null) {
  const result = await store.save(ref, state);
  if (result.outcome !== 'saved') throw new Error(result.outcome);
  return result;
}

describe('autosave', () => {
  it('restores points exactly, with algorithm, parameters and view', async () => {
    const store = storeOn(new MapStorage());
    const points = Float64Array.of(0.1 + 0.2, Math.PI, -1e-300, 1e300);
    const state = {
      points,
      algorithm: 'cncur',
      params: { delta: 1.8 },
      view: { cx: 1, cy: 2, span: 3 },
    };
    const { ref } = await saved(store, state);
    expect((await store.load(ref.id))?.state).toEqual(state);
    expect(store.list()).toMatchObject([{ id: ref.id, rev: 1, points: 2, algorithm: 'cncur' }]);
  });

  it('stores an unedited example by name', async () => {
    const storage = new MapStorage();
    const store = storeOn(storage);
    const { ref } = await saved(store, { example: 'blob', algorithm: 'cncur', params: {} });
    expect(storage.getItem(DrawingStore.keyOf(ref.id))!.length).toBeLessThan(100);
    expect((await store.load(ref.id))?.state.example).toBe('blob');
  });

  it('ignores a missing or damaged entry', async () => {
    const storage = new MapStorage();
    const store = storeOn(storage);
    expect(await store.load('none')).toBeNull();
    for (const bad of [
      'not json',
      '[]',
      '{"alg":"cncur","params":{},"n":2,"pts":"AAAA"}',
      '{"alg":"cncur","params":{"delta":"x"},"ex":"blob"}',
    ]) {
      storage.setItem(DrawingStore.keyOf('bad'), bad);
      expect(await store.load('bad')).toBeNull();
    }
  });

  it('leaves out a view it could not show again, and ignores one on reading', async () => {
    const storage = new MapStorage();
    const store = storeOn(storage);
    const points = Float64Array.of(0, 0, 1, 1);
    const broken = { cx: NaN, cy: NaN, span: 0 };
    const { ref } = await saved(store, { points, algorithm: 'cncur', params: {}, view: broken });
    const key = DrawingStore.keyOf(ref.id);
    const entry = JSON.parse(storage.getItem(key)!) as Record<string, unknown>;
    expect(entry).not.toHaveProperty('view');
    for (const view of [
      { cx: null, cy: null, span: 0 },
      { cx: 1e308, cy: 0, span: 1 },
      { cx: 0, cy: 0, span: 1e-320 },
    ]) {
      storage.setItem(key, JSON.stringify({ ...entry, view }));
      const back = await store.load(ref.id);
      expect(back?.state.points).toEqual(points);
      expect(back?.state.view).toBeUndefined();
    }
  });

  it('reports a full storage instead of throwing', async () => {
    const storage = new MapStorage();
    storage.refuse = true;
    expect(await storeOn(storage).save(null, square)).toEqual({ outcome: 'failed' });
  });

  it('refuses to write over a revision another writer made since', async () => {
    const storage = new MapStorage();
    const store = storeOn(storage);
    const { ref } = await saved(store, square);
    // Two tabs read revision 1; the first to write makes revision 2.
    const first = await saved(store, { ...square, algorithm: 'crust' }, ref);
    expect(first.ref).toEqual({ id: ref.id, rev: 2 });
    expect(await store.save(ref, { ...square, algorithm: 'auto' })).toEqual({
      outcome: 'conflict',
    });
    expect((await store.load(ref.id))?.state.algorithm).toBe('crust');
    // Removed meanwhile, it is written again: it is still on show in the writer's tab.
    store.remove(ref.id);
    expect((await saved(store, square, first.ref)).ref).toEqual({ id: ref.id, rev: 3 });
  });

  it('keeps the newest drawings, and names the one it removed to make room', async () => {
    const store = storeOn(new MapStorage());
    const ids: string[] = [];
    for (let k = 0; k < maxSavedDrawings; ++k) {
      const result = await saved(store, { ...square, params: { k } });
      expect(result.evicted).toEqual([]);
      ids.push(result.ref.id);
    }
    const last = await saved(store, square);
    expect(last.evicted.map((d) => d.id)).toEqual([ids[0]]);
    expect(store.list()).toHaveLength(maxSavedDrawings);
    expect(store.list()[0].id).toBe(last.ref.id);
    expect(store.list().at(-1)?.id).toBe(ids[1]);
  });

  it('takes over the single autosave of earlier versions as the oldest drawing', async () => {
    const storage = new MapStorage();
    const store = storeOn(storage);
    storage.setItem(legacyAutosaveKey, '{"alg":"cncur","params":{},"ex":"blob"}');
    const { ref } = await saved(store, square);
    expect(store.list().map((d) => d.id)).toEqual([ref.id, 'legacy']);
    expect(storage.getItem(legacyAutosaveKey)).toBeNull();
    expect((await store.load('legacy'))?.state).toEqual({
      algorithm: 'cncur',
      params: {},
      example: 'blob',
    });
  });
});
