import { describe, expect, it } from 'vitest';
import { autosaveKey, loadState, saveState } from '../../web/src/io/autosave';

class MemoryStorage implements Storage {
  private map = new Map<string, string>();
  quota = Infinity;
  get length() {
    return this.map.size;
  }
  clear() {
    this.map.clear();
  }
  getItem(k: string) {
    return this.map.get(k) ?? null;
  }
  key(i: number) {
    return [...this.map.keys()][i] ?? null;
  }
  removeItem(k: string) {
    this.map.delete(k);
  }
  setItem(k: string, v: string) {
    if (v.length > this.quota) throw new DOMException('full', 'QuotaExceededError');
    this.map.set(k, v);
  }
}

describe('autosave', () => {
  it('restores points exactly, with algorithm, parameters and view', async () => {
    const storage = new MemoryStorage();
    const points = Float64Array.of(0.1 + 0.2, Math.PI, -1e-300, 1e300);
    const state = {
      points,
      algorithm: 'cncur',
      params: { delta: 1.8 },
      view: { cx: 1, cy: 2, span: 3 },
    };
    expect(await saveState(storage, state)).toBe('saved');
    expect(await loadState(storage)).toEqual(state);
  });

  it('stores an unedited example by name', async () => {
    const storage = new MemoryStorage();
    await saveState(storage, { example: 'blob', algorithm: 'cncur', params: {} });
    expect(storage.getItem(autosaveKey)!.length).toBeLessThan(100);
    expect((await loadState(storage))?.example).toBe('blob');
  });

  it('ignores a missing or damaged entry', async () => {
    const storage = new MemoryStorage();
    expect(await loadState(storage)).toBeNull();
    for (const bad of [
      'not json',
      '[]',
      '{"alg":"cncur","params":{},"n":2,"pts":"AAAA"}',
      '{"alg":"cncur","params":{"delta":"x"},"ex":"blob"}',
    ]) {
      storage.setItem(autosaveKey, bad);
      expect(await loadState(storage)).toBeNull();
    }
  });

  it('leaves out a view it could not show again, and ignores one on reading', async () => {
    const storage = new MemoryStorage();
    const points = Float64Array.of(0, 0, 1, 1);
    const broken = { cx: NaN, cy: NaN, span: 0 };
    expect(await saveState(storage, { points, algorithm: 'cncur', params: {}, view: broken })).toBe(
      'saved',
    );
    expect(JSON.parse(storage.getItem(autosaveKey)!)).not.toHaveProperty('view');
    const entry = JSON.parse(storage.getItem(autosaveKey)!) as Record<string, unknown>;
    for (const view of [
      { cx: null, cy: null, span: 0 },
      { cx: 1e308, cy: 0, span: 1 },
      { cx: 0, cy: 0, span: 1e-320 },
    ]) {
      storage.setItem(autosaveKey, JSON.stringify({ ...entry, view }));
      const back = await loadState(storage);
      expect(back?.points).toEqual(points);
      expect(back?.view).toBeUndefined();
    }
  });

  it('reports a full storage instead of throwing', async () => {
    const storage = new MemoryStorage();
    storage.quota = 10;
    expect(
      await saveState(storage, { points: Float64Array.of(1, 2), algorithm: 'cncur', params: {} }),
    ).toBe('failed');
  });
});
