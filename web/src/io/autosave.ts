// Autosave to localStorage, one entry per drawing: the points exactly (float64,
// deflate-raw, base64url), the algorithm, its parameters and the view. Each entry carries
// a revision, so a tab that writes a drawing another tab changed since it last read it
// learns so and keeps its own version apart instead of overwriting the other. A saved
// entry that does not read back cleanly is ignored, never half-applied.
import { deflateRaw, fromBase64Url, inflateRaw, toBase64Url } from './bytes';
import { viewProblem, type ViewState } from './url';

export interface SavedState {
  example?: string;
  points?: Float64Array;
  algorithm: string;
  params: Record<string, number>;
  view?: ViewState;
}

/** Where each drawing's entry lives: this prefix and the drawing's id. */
export const drawingKeyPrefix = 'recurve.drawing.';
/** The single entry of earlier versions, taken over as one drawing when first listed. */
export const legacyAutosaveKey = 'recurve.autosave.v1';
/** localStorage holds about 5 M characters per origin; stay below it. */
const maxChars = 4_500_000;
const maxPoints = 4_000_000;
/** Drawings kept; saving one more removes the one saved longest ago (and says so). */
export const maxSavedDrawings = 16;

/** What the autosave needs of localStorage (a Map-backed stand-in serves in tests). */
export interface StateStorage {
  getItem(key: string): string | null;
  setItem(key: string, value: string): void;
  removeItem(key: string): void;
  key(index: number): string | null;
  readonly length: number;
}

/** A saved drawing as listed: enough to choose one without decoding its points. */
export interface SavedDrawing {
  id: string;
  /** Grows by one on every write; a writer names the revision it last knew. */
  rev: number;
  /** When it was last written (ms since the epoch). */
  savedAt: number;
  /** Its point count, or 0 for an example saved by name. */
  points: number;
  example?: string;
  algorithm: string;
}

/** Which saved drawing a tab's drawing is, and the revision the tab last read or wrote. */
export interface DrawingRef {
  id: string;
  rev: number;
}

export type SaveResult =
  | { outcome: 'saved'; ref: DrawingRef; evicted: SavedDrawing[] }
  /** Another tab wrote this drawing after this tab last read or wrote it. */
  | { outcome: 'conflict' }
  /** A newer state of the drawing was written meanwhile; this one was dropped. */
  | { outcome: 'superseded' }
  | { outcome: 'too-large' }
  | { outcome: 'failed' };

function isRecord(v: unknown): v is Record<string, unknown> {
  return typeof v === 'object' && v !== null && !Array.isArray(v);
}

/** The entry of a state (without id, revision and time), or null when it is too large.
 * The points are compressed, or with `compress` false stored as they are: a tab that is
 * closing cannot wait for compression. */
function encodeEntry(state: SavedState, compress: false): Record<string, unknown> | null;
function encodeEntry(state: SavedState, compress: true): Promise<Record<string, unknown> | null>;
function encodeEntry(
  state: SavedState,
  compress: boolean,
): Record<string, unknown> | null | Promise<Record<string, unknown> | null> {
  const entry: Record<string, unknown> = { alg: state.algorithm, params: state.params };
  // A view that could not be shown again is left out (the drawing is fitted instead).
  if (state.view && !viewProblem(state.view)) entry.view = state.view;
  if (state.example !== undefined) {
    entry.ex = state.example;
    return compress ? Promise.resolve(entry) : entry;
  }
  const points = state.points ?? new Float64Array(0);
  // Rough pre-check so a huge drawing is not encoded for nothing.
  if (points.length / 2 > maxPoints || points.length * 8 > maxChars * 3) {
    return compress ? Promise.resolve(null) : null;
  }
  const bytes = new Uint8Array(points.buffer, points.byteOffset, points.byteLength);
  entry.n = points.length / 2;
  if (!compress) {
    entry.raw = toBase64Url(bytes);
    return entry;
  }
  return deflateRaw(bytes).then((packed) => ({ ...entry, pts: toBase64Url(packed) }));
}

/** The state an entry holds, or null when it is damaged. */
async function decodeEntry(entry: unknown): Promise<SavedState | null> {
  if (!isRecord(entry) || typeof entry.alg !== 'string' || !isRecord(entry.params)) return null;
  const params: Record<string, number> = {};
  for (const [k, v] of Object.entries(entry.params)) {
    if (typeof v !== 'number' || !Number.isFinite(v)) return null;
    params[k] = v;
  }
  const state: SavedState = { algorithm: entry.alg, params };
  if (isRecord(entry.view)) {
    const { cx, cy, span } = entry.view;
    if (!viewProblem({ cx, cy, span })) {
      state.view = { cx: cx as number, cy: cy as number, span: span as number };
    }
  }
  if (typeof entry.ex === 'string') {
    state.example = entry.ex;
    return state;
  }
  if (typeof entry.n !== 'number') return null;
  const n = entry.n;
  if (!Number.isInteger(n) || n < 0 || n > maxPoints) return null;
  let raw: Uint8Array | null;
  if (typeof entry.raw === 'string') raw = fromBase64Url(entry.raw);
  else if (typeof entry.pts === 'string') {
    const compressed = fromBase64Url(entry.pts);
    if (!compressed) return null;
    try {
      raw = await inflateRaw(compressed, n * 16);
    } catch {
      return null;
    }
  } else return null;
  if (!raw || raw.length !== n * 16) return null;
  const points = new Float64Array(raw.buffer.slice(raw.byteOffset, raw.byteOffset + raw.length));
  // Points past the core's limits are the editor's to refuse, with a message.
  if (!points.every(Number.isFinite)) return null;
  state.points = points;
  return state;
}

function parse(text: string | null): Record<string, unknown> | null {
  if (!text) return null;
  try {
    const entry: unknown = JSON.parse(text);
    return isRecord(entry) ? entry : null;
  } catch {
    return null;
  }
}

/** The listing of an entry, or null when its header is damaged. */
function headerOf(id: string, entry: Record<string, unknown> | null): SavedDrawing | null {
  if (!entry || typeof entry.alg !== 'string') return null;
  const rev = Number.isSafeInteger(entry.rev) ? (entry.rev as number) : 0;
  const savedAt = Number.isFinite(entry.at) ? (entry.at as number) : 0;
  const points = Number.isSafeInteger(entry.n) ? (entry.n as number) : 0;
  const drawing: SavedDrawing = { id, rev, savedAt, points, algorithm: entry.alg };
  if (typeof entry.ex === 'string') drawing.example = entry.ex;
  return drawing;
}

/** Newest first; equal times by id, so every tab lists them alike. */
function newestFirst(a: SavedDrawing, b: SavedDrawing): number {
  return b.savedAt - a.savedAt || (a.id < b.id ? -1 : a.id > b.id ? 1 : 0);
}

/** A fresh id: the time and random digits, unique enough across an origin's tabs. */
function newId(now: number): string {
  const random = Math.floor(Math.random() * 36 ** 8).toString(36);
  return `${now.toString(36)}-${random.padStart(8, '0')}`;
}

export class DrawingStore {
  constructor(
    private readonly storage: StateStorage,
    private readonly now: () => number = () => Date.now(),
  ) {}

  static keyOf(id: string): string {
    return drawingKeyPrefix + id;
  }

  /** The saved drawings, newest first (damaged entries left out). */
  list(): SavedDrawing[] {
    this.adoptLegacy();
    const found: SavedDrawing[] = [];
    for (const key of this.keys()) {
      const id = key.slice(drawingKeyPrefix.length);
      const header = headerOf(id, parse(this.read(key)));
      if (header) found.push(header);
    }
    return found.sort(newestFirst);
  }

  /** A saved drawing's state and listing, or null when it is gone or damaged. */
  async load(id: string): Promise<{ state: SavedState; drawing: SavedDrawing } | null> {
    const entry = parse(this.read(DrawingStore.keyOf(id)));
    const drawing = headerOf(id, entry);
    const state = drawing ? await decodeEntry(entry) : null;
    return state && drawing ? { state, drawing } : null;
  }

  /** Writes `state` as the drawing `ref` (a new one for null). Refused as a conflict when
   * another tab wrote that drawing after revision `ref.rev`. */
  async save(
    ref: DrawingRef | null,
    state: SavedState,
    wanted: () => boolean = () => true,
  ): Promise<SaveResult> {
    const body = await encodeEntry(state, true);
    // A newer state may have been written while this one was compressed.
    return wanted() ? this.write(ref, body) : { outcome: 'superseded' };
  }

  /** As save, at once and uncompressed (for a tab that is being closed). */
  saveNow(ref: DrawingRef | null, state: SavedState): SaveResult {
    return this.write(ref, encodeEntry(state, false));
  }

  /** Writes an encoded entry; nothing in here awaits, so no other write of this page
   * comes in between the revision check and the write. */
  private write(ref: DrawingRef | null, body: Record<string, unknown> | null): SaveResult {
    if (!body) return { outcome: 'too-large' };
    const now = this.now();
    let id: string;
    let rev = 1;
    if (ref) {
      const current = headerOf(ref.id, parse(this.read(DrawingStore.keyOf(ref.id))));
      // A drawing removed meanwhile is written again: it is still on show here.
      if (current && current.rev !== ref.rev) return { outcome: 'conflict' };
      id = ref.id;
      rev = ref.rev + 1;
    } else {
      do id = newId(now);
      while (this.read(DrawingStore.keyOf(id)) !== null);
    }
    const text = JSON.stringify({ rev, at: now, ...body });
    if (text.length > maxChars) return { outcome: 'too-large' };
    try {
      this.storage.setItem(DrawingStore.keyOf(id), text);
    } catch {
      return { outcome: 'failed' };
    }
    const evicted = this.list()
      .filter((d) => d.id !== id)
      .slice(maxSavedDrawings - 1);
    for (const d of evicted) this.remove(d.id);
    return { outcome: 'saved', ref: { id, rev }, evicted };
  }

  remove(id: string): void {
    try {
      this.storage.removeItem(DrawingStore.keyOf(id));
    } catch {
      // A storage that cannot remove cannot have grown either.
    }
  }

  private keys(): string[] {
    const keys: string[] = [];
    try {
      for (let i = 0; i < this.storage.length; ++i) {
        const key = this.storage.key(i);
        if (key?.startsWith(drawingKeyPrefix)) keys.push(key);
      }
    } catch {
      // A storage the browser blocks lists nothing.
    }
    return keys;
  }

  private read(key: string): string | null {
    try {
      return this.storage.getItem(key);
    } catch {
      return null;
    }
  }

  /** Takes over an earlier version's single entry as a drawing saved before any other. */
  private adoptLegacy(): void {
    const text = this.read(legacyAutosaveKey);
    if (text === null) return;
    const entry = parse(text);
    try {
      if (headerOf('legacy', entry)) {
        this.storage.setItem(
          DrawingStore.keyOf('legacy'),
          JSON.stringify({ ...entry, rev: 1, at: 0 }),
        );
      }
      this.storage.removeItem(legacyAutosaveKey);
    } catch {
      // Left where it is; it is read again next time.
    }
  }
}
