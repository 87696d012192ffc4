// Where the drawing on show came from, and keeping it: whatever the person changed is
// theirs and is autosaved, whichever link, example or tab it started from. Each set of
// points the drawing holds (an origin, in Drawing's terms: a load, a link, a clear, an
// import) is one saved drawing once changed, so opening a link or clearing never
// overwrites an earlier drawing, and undo back to it goes on saving into it. Two tabs
// that change one saved drawing each keep their own version, and are told so. What went
// with each set of points besides them (its truth and view, the editor's `Shown`) is kept
// too, so that undoing or redoing a replacement brings that back, not only the points.
import {
  DrawingStore,
  type DrawingRef,
  type SavedDrawing,
  type SavedState,
  type SaveResult,
  type StateStorage,
} from '../io/autosave';
import { plural } from '../model/format';

/** What provenance needs of the editor. */
export interface ProvenanceHost {
  /** The origin id of the points on show. */
  origin(): number;
  /** The state to save: the drawing, algorithm, parameters and view on show. */
  snapshot(): SavedState;
  showMessage(text: string, kind: 'error' | 'note'): void;
  /** Whether "Restore my drawing" can bring back a saved drawing. */
  showRestore(available: boolean): void;
}

/** Timers for the debounced autosave. */
export interface Timers {
  setTimeout(run: () => void, ms: number): unknown;
  clearTimeout(handle: unknown): void;
}

/** The page's own timers. */
export const globalTimers: Timers = {
  setTimeout: (run, ms) => setTimeout(run, ms),
  clearTimeout: (handle) => clearTimeout(handle as ReturnType<typeof setTimeout>),
};

/** Per tab, the id of the saved drawing on show, so a reload continues in it. */
export interface TabStorage {
  getItem(key: string): string | null;
  setItem(key: string, value: string): void;
}

/** How long after the last change the autosave writes. */
export const saveDelayMs = 500;
const tabDrawingKey = 'recurve.tab.drawing';

interface OriginRecord {
  /** The saved drawing these points are, once saved or restored. */
  ref: DrawingRef | null;
  /** Changed by the person since it was loaded or restored here. */
  changed: boolean;
  /** Opened from a link and not changed since. */
  link: boolean;
  /** States taken to save so far, and the newest of them written. */
  taken: number;
  written: number;
}

export class Provenance<Shown = unknown> {
  readonly store: DrawingStore | null;
  private readonly records = new Map<number, OriginRecord>();
  /** What went with each set of points the drawing replaced, by origin. */
  private readonly replaced = new Map<number, Shown>();
  /** The origin of the points on show. */
  private shownOrigin = 0;
  private timer: unknown = null;
  /** Saves run one after another, so each knows the revision the last one wrote. */
  private chain: Promise<void> = Promise.resolve();
  private warnedUnsaved = false;
  /** Saved drawings another tab changed after this tab read them (by id). */
  private readonly changedElsewhere = new Set<string>();
  /** Of those, the ones the person was told about. */
  private readonly told = new Set<string>();
  private savedCount = 0;
  /** Saves queued and not yet finished. */
  private inFlight = 0;

  constructor(
    storage: StateStorage | null,
    private readonly tab: TabStorage | null,
    private readonly timers: Timers,
    private readonly host: ProvenanceHost,
    now?: () => number,
  ) {
    this.store = storage ? new DrawingStore(storage, now) : null;
  }

  /** The saved drawings to start from: this tab's own first, then the newest. */
  candidates(): SavedDrawing[] {
    const all = this.store?.list() ?? [];
    this.savedCount = all.length;
    const mine = this.read(tabDrawingKey);
    return [...all.filter((d) => d.id === mine), ...all.filter((d) => d.id !== mine)];
  }

  /** The drawings saved in this browser, newest first (the saved-drawings list). */
  savedDrawings(): SavedDrawing[] {
    return this.candidates().sort((a, b) => b.savedAt - a.savedAt);
  }

  /** The id of the saved drawing on show, or null. */
  onShow(): string | null {
    return this.current().ref?.id ?? null;
  }

  /** The points on show are that saved drawing (restored, or reloaded). */
  bind(drawing: SavedDrawing): void {
    const r = this.current();
    r.ref = { id: drawing.id, rev: drawing.rev };
    r.changed = false;
    r.link = false;
    this.changedElsewhere.delete(drawing.id);
    this.write(tabDrawingKey, drawing.id);
    this.refresh();
  }

  /** The points on show came from a link (someone else's, until changed). */
  markLink(): void {
    const r = this.current();
    r.link = true;
    r.changed = false;
    this.refresh();
  }

  /** The person changed what is on show: it is theirs, and is saved. */
  markChanged(): void {
    const r = this.current();
    r.changed = true;
    r.link = false;
    this.refresh();
    this.schedule();
  }

  /** The view moved: saved with a drawing of the person's, not with a link's. */
  viewChanged(): void {
    if (this.current().changed) this.schedule();
  }

  /** Other points are on show (a replacement, or its undo or redo); `leaving` went with
   * the points before. Returns what went with the points now on show when they were
   * replaced, if they were. With no history left, only the records of the points on
   * show can matter again. */
  originChanged(historyEmpty: boolean, leaving: Shown): Shown | undefined {
    if (historyEmpty) this.replaced.clear();
    else this.replaced.set(this.shownOrigin, leaving);
    this.shownOrigin = this.host.origin();
    if (historyEmpty) {
      const keep = this.records.get(this.host.origin());
      this.records.clear();
      if (keep) this.records.set(this.host.origin(), keep);
    }
    const ref = this.current().ref;
    if (ref) this.write(tabDrawingKey, ref.id);
    this.refresh();
    return this.replaced.get(this.shownOrigin);
  }

  /** Saves a pending change now, from the points on show (before they are replaced). */
  flush(): Promise<void> {
    if (this.timer === null) return this.chain;
    this.timers.clearTimeout(this.timer);
    this.timer = null;
    return this.saveNow();
  }

  /** Another tab wrote a saved drawing (a storage event; null when it cleared them all). */
  storageChanged(key: string | null): void {
    if (!this.store) return;
    for (const r of this.records.values()) {
      if (r.ref && (key === null || key === DrawingStore.keyOf(r.ref.id))) {
        if (!this.told.has(r.ref.id) && r === this.current()) {
          this.told.add(r.ref.id);
          this.host.showMessage(
            'This drawing was changed in another tab. Changes made here are saved as a separate drawing, so both are kept.',
            'note',
          );
        }
        this.changedElsewhere.add(r.ref.id);
      }
    }
    this.savedCount = this.store.list().length;
    this.refresh();
  }

  /** Resolves when every save started so far has finished (for tests). */
  settled(): Promise<void> {
    return this.chain;
  }

  dispose(): void {
    if (this.timer !== null) this.timers.clearTimeout(this.timer);
    this.timer = null;
  }

  private current(): OriginRecord {
    const origin = this.host.origin();
    let r = this.records.get(origin);
    if (!r) {
      r = { ref: null, changed: false, link: false, taken: 0, written: 0 };
      this.records.set(origin, r);
    }
    return r;
  }

  private refresh(): void {
    this.host.showRestore(this.current().link && this.savedCount > 0);
  }

  private schedule(): void {
    if (!this.store) return;
    if (this.timer !== null) this.timers.clearTimeout(this.timer);
    this.timer = this.timers.setTimeout(() => {
      this.timer = null;
      void this.saveNow();
    }, saveDelayMs);
  }

  /** What is on show, to save, or null when there is nothing of the person's to keep. */
  private take(): { r: OriginRecord; state: SavedState; seq: number } | null {
    const r = this.current();
    if (!r.changed || !this.store) return null;
    const state = this.host.snapshot();
    // An empty drawing never saved is nothing to keep.
    const empty = state.example === undefined && (state.points?.length ?? 0) === 0;
    if (empty && !r.ref) return null;
    return { r, state, seq: ++r.taken };
  }

  /** Queues a save of what is on show, taken now. */
  private saveNow(): Promise<void> {
    const taken = this.take();
    if (!taken) return this.chain;
    ++this.inFlight;
    this.chain = this.chain
      .then(() => this.save(taken.r, taken.state, taken.seq, false))
      .finally(() => --this.inFlight);
    return this.chain;
  }

  /** The page is going away: writes a pending change at once, uncompressed. */
  closing(): void {
    if (this.timer === null && this.inFlight === 0) return;
    this.dispose();
    const taken = this.take();
    if (taken) void this.save(taken.r, taken.state, taken.seq, true);
  }

  /** Saves a state taken as number `seq` of its record, unless a newer one was written.
   * With `now` the writes happen synchronously or in this task's microtasks, before the
   * page can go away. */
  private async save(r: OriginRecord, state: SavedState, seq: number, now: boolean): Promise<void> {
    const store = this.store!;
    const before = r.ref;
    const wanted = () => seq > r.written;
    const write = (ref: DrawingRef | null): SaveResult | Promise<SaveResult> =>
      now ? store.saveNow(ref, state) : store.save(ref, state, wanted);
    if (!wanted()) return;
    // Known to be changed elsewhere: write a new drawing at once instead of trying.
    let result: SaveResult =
      before && this.changedElsewhere.has(before.id)
        ? { outcome: 'conflict' }
        : await write(before);
    const separate = result.outcome === 'conflict';
    // Both versions are the person's: keep this one as a drawing of its own.
    if (separate) result = await write(null);
    if (result.outcome === 'superseded') return;
    if (result.outcome === 'saved') {
      r.written = seq;
      if (separate && before && !this.told.has(before.id)) {
        this.host.showMessage(
          'This drawing was also changed in another tab; the version here is saved as a separate drawing, so both are kept.',
          'note',
        );
      }
      r.ref = result.ref;
      if (r === this.current()) this.write(tabDrawingKey, result.ref.id);
      const count = store.list().length;
      this.savedCount = count;
      this.refresh();
      if (result.evicted.length > 0) {
        const when = new Date(result.evicted[0].savedAt).toLocaleString('en');
        this.host.showMessage(
          `The browser keeps ${plural(count, 'autosaved drawing')}: the oldest (${when}) was removed to make room.`,
          'note',
        );
      }
      return;
    }
    if (this.warnedUnsaved) return;
    this.warnedUnsaved = true;
    this.host.showMessage(
      result.outcome === 'too-large'
        ? 'This drawing is too large to autosave in the browser; export it to keep it.'
        : 'The browser refused to autosave this drawing; export it to keep it.',
      'note',
    );
  }

  private read(key: string): string | null {
    try {
      return this.tab?.getItem(key) ?? null;
    } catch {
      return null;
    }
  }

  private write(key: string, value: string): void {
    try {
      this.tab?.setItem(key, value);
    } catch {
      // Without per-tab storage a reload starts from the newest drawing instead.
    }
  }
}
