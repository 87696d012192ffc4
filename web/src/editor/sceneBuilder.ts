// What a frame shows, from the editor's state: the points, the result (a stale one only
// while its indices still exist, and not while the live session's edges follow the
// edits), the live edges, the Delaunay edges, the truth and its errors, the selection, and
// with a stage on show its edges in place of the result. No DOM.
import type { Reconstruction, Stage } from '../core/types';
import type { DirtyRange } from '../model/dirtyRange';
import type { EdgeErrors } from '../model/edgeErrors';
import type { LiveEdges } from '../model/liveEdges';
import type { Layers, Scene } from '../model/scene';
import type { Viewport } from '../model/viewport';
import type { Drawing } from './drawing';

/** What a frame is built from (the editor has it). */
export interface SceneSource {
  readonly drawing: Drawing;
  readonly viewport: Viewport;
  readonly layers: Layers;
  readonly pointChanges: DirtyRange;
  /** The last result, and whether it is the current drawing's. */
  result(): Reconstruction | null;
  fresh(): boolean;
  /** The Delaunay edges that came with the result. */
  delaunay(): Uint32Array | null;
  /** The live session's edges and Delaunay edges while it follows the drawing, else null. */
  live(): { edges: LiveEdges; delaunay: LiveEdges | null } | null;
  truth(): Uint32Array | null;
  errors(): EdgeErrors | null;
  selection(): Uint8Array | null;
  hover(): number;
  /** The stage the stage bar shows, or null. */
  stage(): Stage | null;
}

export class SceneBuilder {
  constructor(private readonly source: SceneSource) {}

  scene(): Scene {
    const s = this.source;
    const fresh = s.fresh();
    const live = s.live();
    const last = s.result();
    // A stale result may index points that no longer exist; draw it only when safe, and
    // not at all when the live session's edges follow the edits.
    const result = last && (fresh || (!live && this.resultFits())) ? last : null;
    const scene: Scene = {
      xy: s.drawing.points.view(),
      pointChanges: s.pointChanges,
      result,
      live: live?.edges ?? null,
      delaunay: fresh ? s.delaunay() : null,
      liveDelaunay: fresh ? null : (live?.delaunay ?? null),
      graph: result?.graphEdges ?? null,
      proxy:
        result?.proxyPoints && result.proxyEdges
          ? { points: result.proxyPoints, edges: result.proxyEdges }
          : null,
      truth: s.truth(),
      errors: fresh && s.layers.errors && s.layers.result ? s.errors() : null,
      selection: s.selection(),
      layers: s.layers,
    };
    return this.withStage(scene);
  }

  /** The circles and points of the stage on show (for the overlay), or null. */
  stageMarks(): { circles: Float64Array; points: Float64Array } | null {
    const stage = this.stageOnShow();
    return stage ? { circles: stage.circles, points: stage.points } : null;
  }

  /** The hovered point in screen coordinates, or null. */
  hoverOnScreen(): [number, number] | null {
    const { drawing, viewport } = this.source;
    const h = this.source.hover();
    if (h < 0 || h >= drawing.points.count) return null;
    return [viewport.toScreenX(drawing.points.x(h)), viewport.toScreenY(drawing.points.y(h))];
  }

  /** With a stage on show, its edges in place of the result (drawn as the intermediate
   * graph is), and no proxy: the stages show auto's. */
  private withStage(scene: Scene): Scene {
    const stage = this.stageOnShow();
    if (!stage) return scene;
    return {
      ...scene,
      result: null,
      live: null,
      graph: stage.edges,
      proxy: null,
      layers: { ...scene.layers, graph: true, result: false },
    };
  }

  private stageOnShow(): Stage | null {
    const stage = this.source.stage();
    // Like a stale result, stale stages are drawn only while their indices still exist.
    return stage && this.resultFits() ? stage : null;
  }

  private resultFits(): boolean {
    const result = this.source.result();
    return result !== null && result.stats.points <= this.source.drawing.points.count;
  }
}
