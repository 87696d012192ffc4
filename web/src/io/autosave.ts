// Autosave to localStorage: the points exactly (float64, deflate-raw, base64url), the
// algorithm, its parameters and the view. Written only from a valid state; a saved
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

export const autosaveKey = 'recurve.autosave.v1';
/** localStorage holds about 5 M characters per origin; stay below it. */
const maxChars = 4_500_000;
const maxPoints = 4_000_000;

export type SaveOutcome = 'saved' | 'too-large' | 'failed';

/** What the autosave needs of localStorage (a Map-backed stand-in serves in tests). */
export interface StateStorage {
  getItem(key: string): string | null;
  setItem(key: string, value: string): void;
}

export async function saveState(storage: StateStorage, state: SavedState): Promise<SaveOutcome> {
  const entry: Record<string, unknown> = { alg: state.algorithm, params: state.params };
  // A view that could not be shown again is left out (the drawing is fitted instead).
  if (state.view && !viewProblem(state.view)) entry.view = state.view;
  if (state.example !== undefined) entry.ex = state.example;
  else {
    const points = state.points ?? new Float64Array(0);
    if (points.length / 2 > maxPoints) return 'too-large';
    // Rough pre-check so a huge drawing is not compressed for nothing.
    if (points.length * 8 > maxChars * 3) return 'too-large';
    const bytes = new Uint8Array(points.buffer, points.byteOffset, points.byteLength);
    entry.n = points.length / 2;
    entry.pts = toBase64Url(await deflateRaw(bytes));
  }
  const text = JSON.stringify(entry);
  if (text.length > maxChars) return 'too-large';
  try {
    storage.setItem(autosaveKey, text);
    return 'saved';
  } catch {
    return 'failed';
  }
}

function isRecord(v: unknown): v is Record<string, unknown> {
  return typeof v === 'object' && v !== null && !Array.isArray(v);
}

/** The saved state, or null when there is none or it is unreadable. */
export async function loadState(storage: StateStorage): Promise<SavedState | null> {
  let entry: unknown;
  try {
    const text = storage.getItem(autosaveKey);
    if (!text) return null;
    entry = JSON.parse(text);
  } catch {
    return null;
  }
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
  if (typeof entry.pts !== 'string' || typeof entry.n !== 'number') return null;
  const n = entry.n;
  if (!Number.isInteger(n) || n < 0 || n > maxPoints) return null;
  const compressed = fromBase64Url(entry.pts);
  if (!compressed) return null;
  let raw: Uint8Array | null;
  try {
    raw = await inflateRaw(compressed, n * 16);
  } catch {
    return null;
  }
  if (!raw || raw.length !== n * 16) return null;
  const points = new Float64Array(raw.buffer.slice(raw.byteOffset, raw.byteOffset + raw.length));
  // Points past the core's limits are the editor's to refuse, with a message.
  if (!points.every(Number.isFinite)) return null;
  state.points = points;
  return state;
}
