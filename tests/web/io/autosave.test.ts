import { describe, expect, it, vi } from 'vitest';
import {
  DrawingStore,
  type DrawingRef,
  legacyAutosaveKey,
  maxSavedDrawings,
  type SavedState,
} from '../../../web/src/io/autosave';
import { MapStorage } from '../helpers/editorFixture';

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

describe('autosave entries read back only when whole', () => {
  /** A saved square's entry, as stored: compressed (save) or raw (saveNow, on closing). */
  async function entryOf(compressed: boolean) {
    const storage = new MapStorage();
    const store = storeOn(storage);
    const result = compressed ? await store.save(null, square) : store.saveNow(null, square);
    if (result.outcome !== 'saved') throw new Error(result.outcome);
    const key = DrawingStore.keyOf(result.ref.id);
    const entry = JSON.parse(storage.getItem(key)!) as Record<string, unknown>;
    /** Loads the entry with `change` applied to it. */
    const loadWith = async (change: Record<string, unknown>) => {
      storage.setItem(key, JSON.stringify({ ...entry, ...change }));
      return (await store.load(result.ref.id))?.state ?? null;
    };
    /** Loads the entry as `text`. */
    const loadText = async (text: string) => {
      storage.setItem(key, text);
      return (await store.load(result.ref.id))?.state ?? null;
    };
    return { storage, store, entry, loadWith, loadText };
  }

  it('compresses the points of a save, and writes them as they are when the tab closes', async () => {
    const compressed = await entryOf(true);
    expect(compressed.entry).toHaveProperty('pts');
    expect(compressed.entry).not.toHaveProperty('raw');
    const raw = await entryOf(false);
    expect(raw.entry).toHaveProperty('raw');
    expect(raw.entry).not.toHaveProperty('pts');
    for (const { loadWith } of [compressed, raw]) {
      expect((await loadWith({}))?.points).toEqual(square.points);
    }
  });

  it('refuses parameters that are not finite numbers, or not an object', async () => {
    const { entry, loadWith, loadText } = await entryOf(true);
    expect(await loadWith({ params: { delta: 1.5 } })).toMatchObject({ params: { delta: 1.5 } });
    // A number too large for a double reads as Infinity.
    const text = JSON.stringify({ ...entry, params: { delta: 0 } });
    expect(await loadText(text.replace('"delta":0', '"delta":1e999'))).toBeNull();
    for (const params of [{ delta: '1' }, [], null, undefined]) {
      expect(await loadWith({ params }), JSON.stringify(params)).toBeNull();
    }
  });

  it('refuses a point count that is missing, fractional, negative or past the limit', async () => {
    const { loadWith } = await entryOf(true);
    for (const n of [undefined, '4', 4.5, -4, 4_000_001]) {
      expect(await loadWith({ n }), String(n)).toBeNull();
    }
    // A count that does not match the points.
    expect(await loadWith({ n: 3 })).toBeNull();
    expect(await loadWith({ n: 5 })).toBeNull();
  });

  it('reads an empty drawing, which has no points to refuse', async () => {
    const { loadWith } = await entryOf(false);
    expect((await loadWith({ n: 0, raw: '' }))?.points).toEqual(new Float64Array(0));
  });

  it('refuses points that are not base64url, not deflate, missing, or not finite', async () => {
    const { loadWith } = await entryOf(true);
    expect(await loadWith({ pts: 'not*base64' })).toBeNull();
    expect(await loadWith({ pts: '____' })).toBeNull();
    expect(await loadWith({ pts: undefined })).toBeNull();
    const raw = await entryOf(false);
    expect(await raw.loadWith({ raw: 'not*base64' })).toBeNull();
    expect(await raw.loadWith({ raw: 17 })).toBeNull();
    const withNaN = Float64Array.of(0, 0, 1, 0, 1, NaN, 0, 1);
    const bytes = new Uint8Array(withNaN.buffer);
    expect(await raw.loadWith({ raw: Buffer.from(bytes).toString('base64url') })).toBeNull();
  });

  it('lists an example saved by name with its name, and points without one', async () => {
    const storage = new MapStorage();
    const store = storeOn(storage);
    await saved(store, { example: 'blob', algorithm: 'crust', params: {} });
    await saved(store, square);
    const [points, example] = store.list();
    expect(example).toMatchObject({ example: 'blob', points: 0, algorithm: 'crust' });
    expect(points).not.toHaveProperty('example');
    expect(points.points).toBe(4);
  });

  it('leaves damaged entries out of the list', async () => {
    const storage = new MapStorage();
    const store = storeOn(storage);
    const { ref } = await saved(store, square);
    storage.setItem(DrawingStore.keyOf('broken'), 'not json');
    storage.setItem(DrawingStore.keyOf('no-algorithm'), '{"params":{},"ex":"blob"}');
    storage.setItem('another app', '{"alg":"cncur","params":{},"ex":"blob"}');
    expect(store.list().map((d) => d.id)).toEqual([ref.id]);
  });

  it('lists drawings saved in the same millisecond in one order, by id', async () => {
    const storage = new MapStorage();
    const store = new DrawingStore(storage, () => 5000);
    const ids: string[] = [];
    for (let k = 0; k < 4; ++k) ids.push((await saved(store, { ...square, params: { k } })).ref.id);
    expect(new Set(ids).size).toBe(4);
    expect(store.list().map((d) => d.id)).toEqual([...ids].sort());
  });

  it('gives a new drawing an id of its own even when time and random digits repeat', async () => {
    const storage = new MapStorage();
    const store = new DrawingStore(storage, () => 5000);
    const random = vi.spyOn(Math, 'random');
    try {
      random.mockReturnValueOnce(0.5).mockReturnValueOnce(0.5).mockReturnValueOnce(0.25);
      const first = await saved(store, square);
      const second = await saved(store, { ...square, algorithm: 'crust' });
      expect(second.ref.id).not.toBe(first.ref.id);
      expect((await store.load(first.ref.id))?.state.algorithm).toBe('cncur');
    } finally {
      random.mockRestore();
    }
  });

  it('drops a state whose save was overtaken while it was compressed', async () => {
    const storage = new MapStorage();
    const store = storeOn(storage);
    expect(await store.save(null, square, () => false)).toEqual({ outcome: 'superseded' });
    expect(storage.length).toBe(0);
  });

  it('refuses a drawing too large for the storage', () => {
    // 300,000 points written as they are (as a closing tab does): 6.4 M characters, past
    // the 4.5 M the storage is given.
    let seed = 1;
    const points = Float64Array.from(
      { length: 600_000 },
      () => (seed = (seed * 48271) % 2147483647),
    );
    const state = { points, algorithm: 'cncur', params: {} };
    const storage = new MapStorage();
    const store = storeOn(storage);
    expect(store.saveNow(null, state)).toEqual({ outcome: 'too-large' });
    expect(storage.length).toBe(0);
  });

  it('drops a damaged entry of earlier versions instead of taking it over', () => {
    const storage = new MapStorage();
    storage.setItem(legacyAutosaveKey, '{"params":{}}');
    expect(storeOn(storage).list()).toEqual([]);
    expect(storage.length).toBe(0);
  });
});
