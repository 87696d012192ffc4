// Provenance on its own, over a real drawing, in-memory storages and manual timers: only
// what the person changed is saved, after a pause or at once when asked; each set of
// points is a saved drawing of its own, with what went with it coming back on undo; a
// link offers the person's own drawing back; another tab's change is kept apart.
import { describe, expect, it } from 'vitest';
import { Drawing } from '../../../web/src/editor/drawing';
import { Provenance, saveDelayMs } from '../../../web/src/editor/provenance';
import { DrawingStore, maxSavedDrawings, type SavedState } from '../../../web/src/io/autosave';
import { flush, ManualTimers, MapStorage } from '../helpers/editorFixture';

function setUp(
  options: {
    storage?: MapStorage;
    tab?: MapStorage;
    none?: boolean;
    snapshot?: () => SavedState;
    clock?: number;
  } = {},
) {
  const drawing = new Drawing();
  const storage = options.storage ?? new MapStorage();
  const tab = options.tab ?? new MapStorage();
  const timers = new ManualTimers();
  const seen = {
    messages: [] as string[],
    kinds: [] as string[],
    restore: [] as boolean[],
    snapshots: 0,
  };
  let clock = options.clock ?? 1_000;
  const provenance = new Provenance<string>(
    options.none ? null : storage,
    tab,
    timers,
    {
      origin: () => drawing.origin,
      snapshot: () => {
        ++seen.snapshots;
        if (options.snapshot) return options.snapshot();
        return { points: drawing.points.snapshot(), algorithm: 'auto', params: {} };
      },
      showMessage: (text, kind) => {
        seen.messages.push(text);
        seen.kinds.push(kind);
      },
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
    // Another tab's write means nothing to a tab that saves nothing.
    expect(() => none.provenance.storageChanged(null)).not.toThrow();
    expect(none.seen.messages).toEqual([]);
  });

  it('saves later changes into the same drawing, without a word', async () => {
    const { drawing, storage, seen, provenance, save } = setUp();
    provenance.markChanged();
    await save();
    const id = provenance.onShow();
    drawing.add([7, 7]);
    provenance.markChanged();
    await save();
    expect(storage.drawings()).toMatchObject([{ id, rev: 2, n: 4 }]);
    expect(seen.messages).toEqual([]);
  });

  it('writes nothing more when flushed or closed with everything saved', async () => {
    const { storage, seen, provenance, save } = setUp();
    provenance.markChanged();
    await save();
    await provenance.flush();
    provenance.closing();
    await provenance.settled();
    expect(storage.drawings()).toMatchObject([{ rev: 1 }]);
    expect(seen.messages).toEqual([]);
  });

  it('keeps the change written as the page goes away over an older one still being saved', async () => {
    const { drawing, storage, seen, provenance } = setUp();
    provenance.markChanged();
    const older = provenance.flush();
    drawing.add([7, 7]);
    provenance.markChanged();
    provenance.closing();
    expect(storage.drawings()).toMatchObject([{ rev: 1, n: 4 }]);
    await older;
    await provenance.settled();
    // The older state, compressed after the newer one was written, is dropped quietly.
    expect(storage.drawings()).toMatchObject([{ rev: 1, n: 4 }]);
    expect(seen.messages).toEqual([]);
  });

  it('keeps nothing of new, unchanged points when the page goes away during a save', async () => {
    const { drawing, storage, provenance } = setUp();
    provenance.markChanged();
    const saving = provenance.flush();
    // An example replaces the points while the person's drawing is still being saved.
    drawing.replace(Float64Array.of(5, 5, 6, 6), 'example');
    provenance.originChanged(false, '');
    expect(() => provenance.closing()).not.toThrow();
    await saving;
    await provenance.settled();
    expect(storage.drawings()).toMatchObject([{ n: 3 }]);
  });

  it('keeps nothing of a state with neither points nor an example', async () => {
    const { storage, provenance, save } = setUp({
      snapshot: () => ({ algorithm: 'auto', params: {} }),
    });
    provenance.markChanged();
    await save();
    expect(storage.drawings()).toEqual([]);
  });

  it('says once, as a note, that a drawing too large for the browser is not autosaved', async () => {
    const { drawing, storage, seen, provenance, save } = setUp();
    drawing.reset(new Float64Array(2 * 1_000_000));
    provenance.originChanged(true, '');
    provenance.markChanged();
    await save();
    drawing.add([1, 1]);
    provenance.markChanged();
    await save();
    expect(storage.drawings()).toEqual([]);
    expect(seen.messages).toEqual([
      'This drawing is too large to autosave in the browser; export it to keep it.',
    ]);
    expect(seen.kinds).toEqual(['note']);
  });

  it('says once, as a note, that the browser refused to autosave', async () => {
    const { drawing, storage, seen, provenance, save } = setUp();
    storage.refuse = true;
    provenance.markChanged();
    await save();
    drawing.add([1, 1]);
    provenance.markChanged();
    await save();
    expect(seen.messages).toEqual([
      'The browser refused to autosave this drawing; export it to keep it.',
    ]);
    expect(seen.kinds).toEqual(['note']);
  });

  it('says when the oldest saved drawing was removed to make room for a new one', async () => {
    const { drawing, storage, seen, provenance, save } = setUp({
      clock: Date.UTC(2026, 5, 15, 12),
    });
    const ids: string[] = [];
    for (let k = 0; k <= maxSavedDrawings; ++k) {
      drawing.replace(Float64Array.of(k, k), `import ${k}`);
      provenance.originChanged(false, '');
      provenance.markChanged();
      await save();
      ids.push(provenance.onShow()!);
      if (k < maxSavedDrawings) expect(seen.messages).toEqual([]);
    }
    expect(storage.drawings()).toHaveLength(maxSavedDrawings);
    expect(storage.drawings().map((d) => d.id)).not.toContain(ids[0]);
    expect(seen.messages).toHaveLength(1);
    expect(seen.messages[0]).toMatch(
      /^The browser keeps 16 autosaved drawings: the oldest \(.*2026.*\) was removed to make room\.$/,
    );
    expect(seen.kinds).toEqual(['note']);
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

  it('saves no link while unchanged, not even when its view moves', () => {
    const { timers, seen, provenance } = setUp();
    expect(provenance.candidates()).toEqual([]);
    provenance.markLink();
    // Nothing of the person's is saved to offer back.
    expect(seen.restore.at(-1)).toBe(false);
    provenance.viewChanged();
    expect(timers.pending).toBe(0);
  });

  it('saves a restored drawing again only once changed, and into itself', async () => {
    const storage = new MapStorage();
    const theirs = setUp({ storage });
    theirs.provenance.markChanged();
    await theirs.save();
    const { timers, provenance, save } = setUp({ storage });
    const [listed] = provenance.candidates();
    provenance.bind(listed);
    expect(provenance.onShow()).toBe(listed.id);
    provenance.viewChanged();
    expect(timers.pending).toBe(0);
    provenance.markChanged();
    await save();
    expect(storage.drawings()).toMatchObject([{ id: listed.id, rev: 2 }]);
  });

  it('lists this tab’s drawing first and all newest first, after undo back to an older one', async () => {
    const { drawing, storage, tab, provenance, save } = setUp();
    const ids: string[] = [];
    provenance.markChanged();
    await save();
    ids.push(provenance.onShow()!);
    for (const x of [1, 2]) {
      drawing.replace(Float64Array.of(x, x), `import ${x}`);
      provenance.originChanged(false, '');
      provenance.markChanged();
      await save();
      ids.push(provenance.onShow()!);
    }
    drawing.undo();
    provenance.originChanged(false, '');
    drawing.undo();
    provenance.originChanged(false, '');
    expect(provenance.onShow()).toBe(ids[0]);
    // A reload of this tab starts from the drawing it was showing, the oldest.
    const reload = setUp({ storage, tab });
    expect(reload.provenance.candidates()[0].id).toBe(ids[0]);
    expect(reload.provenance.savedDrawings().map((d) => d.id)).toEqual([...ids].reverse());
  });

  it('continues after a reload in the drawing on show, not in one left while saving', async () => {
    const storage = new MapStorage();
    const theirs = setUp({ storage });
    theirs.provenance.markChanged();
    await theirs.save();
    const restored = theirs.provenance.onShow()!;
    const { drawing, tab, provenance } = setUp({ storage });
    provenance.markChanged();
    const saving = provenance.flush();
    // The saved drawing is opened while the person's change is still being written.
    const listed = provenance.candidates().find((d) => d.id === restored)!;
    drawing.replace(Float64Array.of(0, 0, 1, 0, 1, 1), 'restore');
    provenance.originChanged(false, '');
    provenance.bind(listed);
    await saving;
    await provenance.settled();
    expect(storage.drawings()).toHaveLength(2);
    expect(setUp({ storage, tab }).provenance.candidates()[0].id).toBe(restored);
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

  it('pays no heed to another tab writing a different drawing', async () => {
    const { drawing, storage, seen, provenance, save } = setUp();
    expect(() => provenance.storageChanged(DrawingStore.keyOf('elsewhere'))).not.toThrow();
    provenance.markChanged();
    await save();
    const id = provenance.onShow();
    provenance.storageChanged(DrawingStore.keyOf('elsewhere'));
    drawing.add([7, 7]);
    provenance.markChanged();
    await save();
    expect(seen.messages).toEqual([]);
    expect(storage.drawings()).toMatchObject([{ id, rev: 2 }]);
  });

  it('keeps changes as a new drawing, with a note, after another tab cleared the saved ones', async () => {
    const { storage, seen, provenance, save } = setUp();
    provenance.markChanged();
    await save();
    const id = provenance.onShow()!;
    storage.removeItem(DrawingStore.keyOf(id));
    provenance.storageChanged(null);
    expect(seen.messages).toEqual([
      'This drawing was changed in another tab. Changes made here are saved as a separate drawing, so both are kept.',
    ]);
    expect(seen.kinds).toEqual(['note']);
    provenance.markChanged();
    await save();
    expect(provenance.onShow()).not.toBe(id);
    expect(storage.drawings().map((d) => d.id)).toEqual([provenance.onShow()]);
  });

  it('keeps both versions, with a note, when the other tab’s change is found on writing', async () => {
    const { storage, seen, provenance, save } = setUp();
    provenance.markChanged();
    await save();
    const id = provenance.onShow()!;
    // No storage event has arrived yet when this tab writes.
    const [listed] = new DrawingStore(storage).list();
    new DrawingStore(storage).saveNow(listed, {
      points: Float64Array.of(9, 9),
      algorithm: 'auto',
      params: {},
    });
    provenance.markChanged();
    await save();
    expect(seen.messages).toEqual([
      'This drawing was also changed in another tab; the version here is saved as a separate drawing, so both are kept.',
    ]);
    expect(seen.kinds).toEqual(['note']);
    expect(storage.drawings()).toHaveLength(2);
    expect(provenance.onShow()).not.toBe(id);
  });
});
