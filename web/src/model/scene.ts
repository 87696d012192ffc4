// What a frame shows: the editor and compare mode build it, the renderers draw it.
import type { Reconstruction } from '../core/types';
import type { EdgeErrors } from './edgeErrors';
import type { ChangedRange, DirtyRange } from './dirtyRange';
import type { LiveEdges } from './liveEdges';
import type { VoronoiDiagram } from './voronoi';

export interface Layers {
  points: boolean;
  delaunay: boolean;
  /** The Voronoi diagram, dual to the Delaunay triangulation (derived from its edges). */
  voronoi: boolean;
  graph: boolean;
  /** The denoised proxy an algorithm ordered noisy samples along (auto). */
  proxy: boolean;
  result: boolean;
  /** Rings around the points auto left out as stray (the result's outliers). */
  outliers: boolean;
  truth: boolean;
  /** The result's edges coloured against the truth (correct, extra), plus the missing
   * ones; drawn with the result layer only. */
  errors: boolean;
  /** A grid in drawing coordinates with the axes through 0, drawn faint on the overlay. */
  grid: boolean;
}

/** The layers a drawing opens with. */
export const defaultLayers: Readonly<Layers> = {
  points: true,
  delaunay: false,
  voronoi: false,
  graph: false,
  proxy: false,
  result: true,
  outliers: true,
  truth: false,
  // Shown whenever a truth applies: where the result goes wrong is what the truth is for.
  errors: true,
  grid: false,
};

/** Every layer's name, in a fixed order (a link lists them so). */
export const layerNames = Object.keys(defaultLayers) as (keyof Layers)[];

/** The layers on, in `layerNames` order. */
export function layersOn(layers: Readonly<Layers>): (keyof Layers)[] {
  return layerNames.filter((name) => layers[name]);
}

export interface Scene {
  xy: Float64Array;
  /** The points changed since the last frame (see takeFrameChanges). */
  pointChanges: DirtyRange;
  /** The settled reconstruction, over drawing indices, or null. */
  result: Reconstruction | null;
  /** The session's edges, patched live while editing; drawn when `result` is null. */
  live: LiveEdges | null;
  delaunay: Uint32Array | null;
  /** The session's Delaunay edges while editing; drawn when `delaunay` is null. */
  liveDelaunay: LiveEdges | null;
  /** The Voronoi diagram of the points, from `delaunay`, while its layer is on; else null. */
  voronoi: VoronoiDiagram | null;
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

/** What changed in a scene since its last frame, handed to the renderer with the scene:
 * renderers that keep copies (GPU buffers, a partial frame's record) patch them with it,
 * and read the scene without changing it. */
export interface FrameChanges {
  points: ChangedRange;
  /** Slots of `live` and of `liveDelaunay`. */
  live: ChangedRange;
  liveDelaunay: ChangedRange;
  /** The live edges added and removed (see LiveEdges.takeChanges), or null. */
  liveEdits: number[] | null;
}

/** Takes (and so resets) the scene's records of change, for the frame about to be drawn. */
export function takeFrameChanges(scene: Scene): FrameChanges {
  return {
    points: scene.pointChanges.take(),
    live: scene.live ? scene.live.dirty.take() : null,
    liveDelaunay: scene.liveDelaunay ? scene.liveDelaunay.dirty.take() : null,
    liveEdits: scene.live ? scene.live.takeChanges() : null,
  };
}
