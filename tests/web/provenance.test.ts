// Provenance on its own, over a real drawing, in-memory storages and manual timers: only
// what the person changed is saved, after a pause or at once when asked; each set of
// points is a saved drawing of its own, with what went with it coming back on undo; a
// link offers the person's own drawing back; another tab's change is kept apart.
import { describe, expect, it } from 'vitest';
import { Drawing } from '../../web/src/editor/drawing';
import { Provenance, saveDelayMs } from '../../web/src/editor/provenance';
import { DrawingStore } from '../../web/src/io/autosave';
import { flush, ManualTimers, MapStorage } from './fixtures/editorFixture';

function setUp(options: { storage?: MapStorage; tab?: MapStorage; none?: boolean } = {}) {
  const drawing = new Drawing();
  const storage = options.storage ?? new MapStorage();
  const tab = options.tab ?? new MapStorage();
  const timers = new ManualTimers();
  const seen = { messages: [] as string[], restore: [] as boolean[], snapshots: 0 };
  let clock = 1_000;
  const provenance = new Provenance<string>(
    options.none ? null : storage,
    tab,
    timers,
    {
      origin: () => drawing.origin,
      snapshot: () => {
        ++seen.snapshots;
        return { points: drawing.points.snapshot(), algorithm: 'auto', params: {} };
      },
      showMessage: (text) => seen.messages.push(text),
      showRestore: (available) => seen.restore.push(available),
    },
    () => (clock += 1_000),
  );
  // As the editor tells it of every replacement of the points.
  drawing.reset(Float64Array.of(0, 0, 1, 0, 1, 1));
  provenance.originChanged(true, '');
  /** Runs the pending autosave and waits until it is written. */
  const save = async () => {
    timers.runAll();
    await provenance.settled();
  };
  return { drawing, storage, tab, timers, seen, provenance, save };
}

describe('Provenance: what is saved', () => {
  it('saves a change of the person’s once the edits pause, as one saved drawing', async () => {
    const { drawing, storage, tab, timers, provenance, save } = setUp();
    // Loaded and not changed: nothing to keep, not even when the view moves.
    provenance.viewChanged();
    expect(timers.pending).toBe(0);
    drawing.add([2, 2]);
    provenance.markChanged();
    provenance.markChanged();
    expect(timers.pending).toBe(1);
    expect(timers.delays.at(-1)).toBe(saveDelayMs);
    expect(storage.drawings()).toEqual([]);
    await save();
    const [saved] = storage.drawings();
    expect(saved).toMatchObject({ rev: 1, n: 4 });
    expect(provenance.onShow()).toBe(saved.id);
    expect([...tab.map.values()]).toContain(saved.id);
    // Once it is the person's, the view is saved with it; into the same drawing.
    provenance.viewChanged();
    await save();
    expect(storage.drawings()).toMatchObject([{ id: saved.id, rev: 2 }]);
  });

  it('writes a pending change at once when flushed, and when the page goes away', async () => {
    const { storage, timers, provenance } = setUp();
    provenance.markChanged();
    await provenance.flush();
    expect(timers.pending).toBe(0);
    expect(storage.drawings()).toHaveLength(1);
    provenance.markChanged();
    provenance.closing();
    // Synchronously: the page may be gone before a promise settles.
    expect(storage.drawings()[0].rev).toBe(2);
    expect(timers.pending).toBe(0);
  });

  it('keeps no empty drawing that was never saved, and nothing without storage', async () => {
    const empty = setUp();
    empty.drawing.clear();
    empty.provenance.markChanged();
    await empty.save();
    expect(empty.storage.drawings()).toEqual([]);
    const none = setUp({ none: true });
    none.provenance.markChanged();
    expect(none.timers.pending).toBe(0);
    expect(none.provenance.savedDrawings()).toEqual([]);
  });
});

describe('Provenance: sets of points', () => {
  it('saves each set of points apart, and gives back what went with earlier points', async () => {
    const { drawing, storage, provenance, save } = setUp();
    provenance.markChanged();
    await save();
    const first = provenance.onShow();
    drawing.replace(Float64Array.of(5, 5, 6, 6), 'import');
    expect(provenance.originChanged(false, 'first view')).toBeUndefined();
    expect(provenance.onShow()).toBeNull();
    provenance.markChanged();
    await save();
    const second = provenance.onShow();
    expect(second).not.toBe(first);
    expect(storage.drawings()).toHaveLength(2);
    // Undo brings back the first points with what went with them, and saves into them.
    drawing.undo();
    expect(provenance.originChanged(false, 'second view')).toBe('first view');
    expect(provenance.onShow()).toBe(first);
    drawing.redo();
    expect(provenance.originChanged(false, 'first view')).toBe('second view');
    // With no history left, nothing earlier can come back.
    drawing.reset(Float64Array.of(0, 0));
    expect(provenance.originChanged(true, 'second view')).toBeUndefined();
  });

  it('lists the saved drawings newest first', async () => {
    const { drawing, provenance, save } = setUp();
    const ids: string[] = [];
    for (const x of [1, 2, 3]) {
      drawing.replace(Float64Array.of(x, x), `import ${x}`);
      provenance.originChanged(false, '');
      provenance.markChanged();
      await save();
      ids.push(provenance.onShow()!);
    }
    expect(provenance.savedDrawings().map((d) => d.id)).toEqual(ids.reverse());
  });

  it('offers the person’s own drawing back while a link is on show', async () => {
    const storage = new MapStorage();
    const mine = setUp({ storage });
    mine.provenance.markChanged();
    await mine.save();
    const { provenance, seen } = setUp({ storage });
    provenance.candidates();
    provenance.markLink();
    expect(seen.restore.at(-1)).toBe(true);
    // Changed, the link's points are the person's own drawing now.
    provenance.markChanged();
    expect(seen.restore.at(-1)).toBe(false);
  });
});

describe('Provenance: other tabs', () => {
  it('says once that another tab changed the drawing, and keeps both versions', async () => {
    const storage = new MapStorage();
    const { provenance, seen, save } = setUp({ storage });
    provenance.markChanged();
    await save();
    const id = provenance.onShow()!;
    // The other tab writes the same drawing.
    const other = new DrawingStore(storage);
    const [listed] = other.list();
    expect(
      other.saveNow(listed, { points: Float64Array.of(9, 9), algorithm: 'auto', params: {} }),
    ).toMatchObject({ outcome: 'saved' });
    provenance.storageChanged(DrawingStore.keyOf(id));
    provenance.storageChanged(DrawingStore.keyOf(id));
    expect(seen.messages.filter((m) => m.includes('another tab'))).toHaveLength(1);
    provenance.markChanged();
    await save();
    await flush();
    const saved = storage.drawings();
    expect(saved).toHaveLength(2);
    expect(saved.find((d) => d.id === id)?.n).toBe(1);
    expect(provenance.onShow()).not.toBe(id);
  });
});
