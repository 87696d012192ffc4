// What a frame shows, shared by the WebGL2 renderer and the 2D canvas fallback.
import type { Reconstruction } from '../core/types';
import type { EdgeErrors } from '../editor/edgeErrors';
import type { DirtyRange } from './dirtyRange';
import type { LiveEdges } from './liveEdges';
import type { Palette } from './theme';
import type { Viewport } from '../editor/viewport';

export interface Layers {
  points: boolean;
  delaunay: boolean;
  graph: boolean;
  /** The denoised proxy an algorithm ordered noisy samples along (auto). */
  proxy: boolean;
  result: boolean;
  truth: boolean;
  /** The result's edges coloured against the truth (correct, extra), plus the missing
   * ones; drawn with the result layer only. */
  errors: boolean;
}

export interface Scene {
  xy: Float64Array;
  /** The points changed since the last frame (renderers that keep GPU copies read it). */
  pointChanges: DirtyRange;
  /** The settled reconstruction, over drawing indices, or null. */
  result: Reconstruction | null;
  /** The session's edges, patched live while editing; drawn when `result` is null. */
  live: LiveEdges | null;
  delaunay: Uint32Array | null;
  /** The session's Delaunay edges while editing; drawn when `delaunay` is null. */
  liveDelaunay: LiveEdges | null;
  graph: Uint32Array | null;
  /** The denoised proxy: its own points (flat x, y) and edges over them, or null. */
  proxy: { points: Float64Array; edges: Uint32Array } | null;
  truth: Uint32Array | null;
  /** The fresh result's edges split against the truth, or null (no truth, or stale). */
  errors: EdgeErrors | null;
  /** 1 for selected points, or null. */
  selection: Uint8Array | null;
  layers: Layers;
}

export interface SceneRenderer {
  readonly kind: 'webgl2' | '2d';
  resize(cssWidth: number, cssHeight: number): void;
  /** `viewMoving`: the view is being panned or zoomed and a real frame follows once it
   * rests, so a renderer may show an approximation meanwhile. */
  draw(scene: Scene, view: Viewport, palette: Palette, viewMoving?: boolean): void;
}

/** Sizes a canvas's backing store to its CSS size at the device pixel ratio (capped at 3,
 * which is sharp enough and bounds memory); returns the ratio used. */
export function fitBackingStore(
  canvas: HTMLCanvasElement,
  cssWidth: number,
  cssHeight: number,
): number {
  const dpr = Math.max(1, Math.min(3, globalThis.devicePixelRatio || 1));
  const w = Math.max(1, Math.round(cssWidth * dpr));
  const h = Math.max(1, Math.round(cssHeight * dpr));
  if (canvas.width !== w || canvas.height !== h) {
    canvas.width = w;
    canvas.height = h;
  }
  return dpr;
}
