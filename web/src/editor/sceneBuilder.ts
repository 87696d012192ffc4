// What a frame shows, from the editor's state: the points, the result (a stale one only
// while its indices still exist, and not while the live session's edges follow the
// edits), the live edges, the Delaunay edges, the truth and its errors, the selection, and
// with a stage on show its edges in place of the result. No DOM.
import type { Stage } from '../core/types';
import type { DirtyRange } from '../model/dirtyRange';
import type { LiveEdges } from '../model/liveEdges';
import type { Layers, Scene } from '../model/scene';
import type { Viewport } from '../model/viewport';
import { voronoiFromDelaunay, voronoiPointLimit, type VoronoiDiagram } from '../model/voronoi';
import type { Drawing } from './drawing';
import type { CurveInspector } from './inspector';
import type { PointerState } from './pointer';
import type { Scoring } from './scoring';
import type { ShownResult } from './shownResult';
import type { StageStepper } from './stages';

/** What a frame is built from (the editor has it). */
export interface SceneSource {
  readonly drawing: Drawing;
  readonly viewport: Viewport;
  readonly layers: Layers;
  /** The points changed since the last frame (the renderer takes them). */
  readonly pointChanges: DirtyRange;
  /** The last result with its Delaunay edges, and whether it is the current drawing's. */
  readonly shown: Pick<ShownResult, 'result' | 'delaunay' | 'isFresh'>;
  /** The truth and the fresh result's errors against it. */
  readonly scoring: Pick<Scoring, 'applicableTruth' | 'edgeErrors'>;
  readonly pointer: Pick<PointerState, 'selection' | 'hover'>;
  /** The stage the stage bar shows, if any. */
  readonly stages: Pick<StageStepper, 'current'>;
  /** What the select tool inspects, if anything. */
  readonly inspector: Pick<CurveInspector, 'report'>;
  /** The live session's edges and Delaunay edges while it follows the drawing, else null. */
  live(): { edges: LiveEdges; delaunay: LiveEdges | null } | null;
}

export class SceneBuilder {
  /** The last diagram made, and the Delaunay edges it was made from. */
  private voronoiCache: { from: Uint32Array; diagram: VoronoiDiagram } | null = null;

  constructor(private readonly source: SceneSource) {}

  scene(): Scene {
    const s = this.source;
    const fresh = s.shown.isFresh();
    const live = s.live();
    const last = s.shown.result;
    // A stale result may index points that no longer exist; draw it only when safe, and
    // not at all when the live session's edges follow the edits.
    const result = last && (fresh || (!live && this.resultFits())) ? last : null;
    const xy = s.drawing.points.view();
    const delaunay = fresh ? s.shown.delaunay : null;
    const scene: Scene = {
      xy,
      pointChanges: s.pointChanges,
      result,
      live: live?.edges ?? null,
      delaunay,
      voronoi:
        s.layers.voronoi && delaunay && xy.length / 2 <= voronoiPointLimit
          ? this.voronoi(xy, delaunay)
          : null,
      liveDelaunay: fresh ? null : (live?.delaunay ?? null),
      graph: result?.graphEdges ?? null,
      proxy:
        result?.proxyPoints && result.proxyEdges
          ? { points: result.proxyPoints, edges: result.proxyEdges }
          : null,
      truth: s.scoring.applicableTruth,
      errors: fresh && s.layers.errors && s.layers.result ? s.scoring.edgeErrors() : null,
      selection: s.pointer.selection,
      layers: s.layers,
    };
    return this.withStage(scene);
  }

  /** The Voronoi diagram of fresh Delaunay edges, made again only when they change. */
  private voronoi(xy: Float64Array, delaunay: Uint32Array): VoronoiDiagram {
    if (this.voronoiCache?.from !== delaunay) {
      this.voronoiCache = { from: delaunay, diagram: voronoiFromDelaunay(xy, delaunay) };
    }
    return this.voronoiCache.diagram;
  }

  /** The circles and points of the stage on show (for the overlay), or null. */
  stageMarks(): { circles: Float64Array; points: Float64Array } | null {
    const stage = this.stageOnShow();
    return stage ? { circles: stage.circles, points: stage.points } : null;
  }

  /** The inspected curve (or outlier) in drawing coordinates, flat x, y, with its ends,
   * or null. */
  inspected(): { path: Float64Array; closed: boolean; ends: Float64Array } | null {
    const report = this.source.inspector.report;
    const points = this.source.drawing.points;
    if (!report) return null;
    const indices = report.kind === 'curve' ? report.indices : Uint32Array.of(report.point);
    const ends = report.kind === 'curve' ? report.ends.map((e) => e.point) : [report.point];
    const at = (ix: ArrayLike<number>) => {
      const out = new Float64Array(2 * ix.length);
      for (let k = 0; k < ix.length; ++k) {
        if (ix[k] >= points.count) return null;
        out[2 * k] = points.x(ix[k]);
        out[2 * k + 1] = points.y(ix[k]);
      }
      return out;
    };
    const path = at(indices);
    const endXy = at(ends);
    if (!path || !endXy) return null;
    return { path, closed: report.kind === 'curve' && report.closed, ends: endXy };
  }

  /** The hovered point in screen coordinates, or null. */
  hoverOnScreen(): [number, number] | null {
    const { drawing, viewport } = this.source;
    const h = this.source.pointer.hover;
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
    const stage = this.source.stages.current;
    // Like a stale result, stale stages are drawn only while their indices still exist.
    return stage && this.resultFits() ? stage : null;
  }

  private resultFits(): boolean {
    const result = this.source.shown.result;
    return result !== null && result.stats.points <= this.source.drawing.points.count;
  }
}
