// SceneBuilder on its own, over a real drawing and viewport with the rest of the editor's
// state set by hand: a stale result is drawn only while its indices exist and no live
// edges follow the edits, the Delaunay edges and the errors only with a fresh result,
// a stage replaces the result, and the hovered point is given on screen.
import { describe, expect, it } from 'vitest';
import type { Reconstruction, Stage } from '../../../web/src/core/types';
import { Drawing } from '../../../web/src/editor/drawing';
import { SceneBuilder } from '../../../web/src/editor/sceneBuilder';
import type { Inspection } from '../../../web/src/model/curveInspection';
import { DirtyRange } from '../../../web/src/model/dirtyRange';
import type { EdgeErrors } from '../../../web/src/model/edgeErrors';
import { LiveEdges } from '../../../web/src/model/liveEdges';
import type { Layers } from '../../../web/src/model/scene';
import { Viewport } from '../../../web/src/model/viewport';
import { voronoiPointLimit } from '../../../web/src/model/voronoi';

const square = [0, 0, 1, 0, 1, 1, 0, 1];

/** A result over `points` points with these edges (and what else is given). */
function resultOf(points: number, edges: number[], extra: Partial<Reconstruction> = {}) {
  return {
    edges: Uint32Array.from(edges),
    polylines: [],
    warnings: [],
    stats: { points },
    ...extra,
  } as unknown as Reconstruction;
}

function setUp() {
  const drawing = new Drawing();
  drawing.reset(Float64Array.from(square));
  const viewport = new Viewport();
  viewport.resize(400, 300);
  viewport.fit({ minX: 0, minY: 0, maxX: 1, maxY: 1 });
  const layers: Layers = {
    points: true,
    delaunay: true,
    voronoi: false,
    graph: false,
    proxy: false,
    result: true,
    outliers: true,
    truth: true,
    errors: true,
    grid: false,
  };
  const errors = { correct: new Uint32Array(0) } as unknown as EdgeErrors;
  const state = {
    shown: {
      result: null as Reconstruction | null,
      delaunay: null as Uint32Array | null,
      fresh: true,
      isFresh: () => state.shown.fresh,
    },
    scoring: {
      applicableTruth: null as Uint32Array | null,
      edgeErrors: () => errors as EdgeErrors | null,
    },
    pointer: { selection: null as Uint8Array | null, hover: -1 },
    stages: { current: null as Stage | null },
    inspector: { report: null as Inspection | null },
    live: null as { edges: LiveEdges; delaunay: LiveEdges | null } | null,
  };
  const builder = new SceneBuilder({
    drawing,
    viewport,
    layers,
    pointChanges: new DirtyRange(),
    shown: state.shown,
    scoring: state.scoring,
    pointer: state.pointer,
    stages: state.stages,
    inspector: state.inspector,
    live: () => state.live,
  });
  return { drawing, viewport, layers, errors, state, builder };
}

describe('SceneBuilder', () => {
  it('shows a fresh result with its Delaunay edges, graph, proxy, truth and errors', () => {
    const { state, builder, errors } = setUp();
    const graph = Uint32Array.of(0, 2);
    const proxyPoints = Float64Array.of(0, 0, 1, 1);
    const proxyEdges = Uint32Array.of(0, 1);
    const result = resultOf(4, [0, 1, 1, 2], { graphEdges: graph, proxyPoints, proxyEdges });
    state.shown.result = result;
    state.shown.delaunay = Uint32Array.of(0, 1, 1, 2, 2, 3);
    state.scoring.applicableTruth = Uint32Array.of(0, 1);
    state.pointer.selection = Uint8Array.of(1, 0, 0, 1);
    const scene = builder.scene();
    expect(scene.result).toBe(result);
    expect(scene.xy).toEqual(Float64Array.from(square));
    expect(scene.delaunay).toBe(state.shown.delaunay);
    expect(scene.graph).toBe(graph);
    expect(scene.proxy).toEqual({ points: proxyPoints, edges: proxyEdges });
    expect(scene.truth).toBe(state.scoring.applicableTruth);
    expect(scene.errors).toBe(errors);
    expect(scene.selection).toBe(state.pointer.selection);
  });

  it('shows errors only while the errors and result layers are both on', () => {
    const { state, layers, builder } = setUp();
    state.shown.result = resultOf(4, [0, 1]);
    layers.errors = false;
    expect(builder.scene().errors).toBeNull();
    layers.errors = true;
    layers.result = false;
    expect(builder.scene().errors).toBeNull();
    layers.result = true;
    expect(builder.scene().errors).not.toBeNull();
  });

  it('draws a stale result while its indices exist, without its Delaunay edges or errors', () => {
    const { drawing, state, builder } = setUp();
    const result = resultOf(4, [0, 1, 1, 2, 2, 3]);
    state.shown.result = result;
    state.shown.delaunay = Uint32Array.of(0, 1);
    state.shown.fresh = false;
    drawing.add([2, 2]);
    let scene = builder.scene();
    expect(scene.result).toBe(result);
    expect(scene.delaunay).toBeNull();
    expect(scene.errors).toBeNull();
    // Once points are removed the result may index points that no longer exist.
    drawing.remove([4, 3]);
    scene = builder.scene();
    expect(scene.result).toBeNull();
    expect(scene.graph).toBeNull();
  });

  it('draws the live edges instead of a stale result while the live session follows', () => {
    const { state, builder } = setUp();
    const result = resultOf(4, [0, 1]);
    state.shown.result = result;
    state.shown.delaunay = Uint32Array.of(0, 1);
    const live = { edges: new LiveEdges(), delaunay: new LiveEdges() };
    state.live = live;
    // A fresh result is shown, with its own Delaunay edges rather than the live ones.
    let scene = builder.scene();
    expect(scene.result).toBe(result);
    expect(scene.live).toBe(live.edges);
    expect(scene.liveDelaunay).toBeNull();
    state.shown.fresh = false;
    scene = builder.scene();
    expect(scene.result).toBeNull();
    expect(scene.live).toBe(live.edges);
    expect(scene.delaunay).toBeNull();
    expect(scene.liveDelaunay).toBe(live.delaunay);
  });

  it('draws the stage on show in place of the result, as the graph, with its marks', () => {
    const { state, layers, builder } = setUp();
    state.shown.result = resultOf(4, [0, 1], {
      proxyPoints: Float64Array.of(0, 0),
      proxyEdges: Uint32Array.of(),
    });
    const stage = {
      edges: Uint32Array.of(0, 3),
      circles: Float64Array.of(0.5, 0.5, 0.2),
      points: Float64Array.of(0.5, 0.5),
    } as unknown as Stage;
    expect(builder.stageMarks()).toBeNull();
    state.stages.current = stage;
    const scene = builder.scene();
    expect(scene.result).toBeNull();
    expect(scene.live).toBeNull();
    expect(scene.proxy).toBeNull();
    expect(scene.graph).toBe(stage.edges);
    expect(scene.layers).toMatchObject({ graph: true, result: false });
    // The editor's own layers are left as they are.
    expect(layers).toMatchObject({ graph: false, result: true });
    expect(builder.stageMarks()).toEqual({ circles: stage.circles, points: stage.points });
  });

  it('leaves out a stage whose result indexes points that no longer exist', () => {
    const { drawing, state, builder } = setUp();
    state.shown.result = resultOf(4, [0, 1]);
    state.stages.current = {
      edges: Uint32Array.of(0, 3),
      circles: new Float64Array(0),
      points: new Float64Array(0),
    } as unknown as Stage;
    drawing.remove([3]);
    expect(builder.stageMarks()).toBeNull();
    expect(builder.scene().graph).toBeNull();
    expect(builder.scene().layers.result).toBe(true);
  });

  it('gives the hovered point on screen, and none beyond the points', () => {
    const { drawing, viewport, state, builder } = setUp();
    expect(builder.hoverOnScreen()).toBeNull();
    state.pointer.hover = 2;
    const { points } = drawing;
    expect(builder.hoverOnScreen()).toEqual([
      viewport.toScreenX(points.x(2)),
      viewport.toScreenY(points.y(2)),
    ]);
    state.pointer.hover = 4;
    expect(builder.hoverOnScreen()).toBeNull();
  });

  it('gives the inspected curve and its ends in drawing coordinates while its points exist', () => {
    const { drawing, state, builder } = setUp();
    expect(builder.inspected()).toBeNull();
    drawing.reset(Float64Array.of(0, 0, 1, 0, 2, 1, 5, 5));
    const end = (point: number) => ({ point, edges: 1, rule: 'open' as const, outliersBeside: [] });
    state.inspector.report = {
      kind: 'curve',
      curve: 0,
      curves: 1,
      indices: Uint32Array.of(0, 1, 2),
      length: 1 + Math.SQRT2,
      closed: false,
      ends: [end(0), end(2)],
      closedBy: null,
      gaps: [],
      noisy: 0,
      staged: true,
    };
    expect(builder.inspected()).toEqual({
      path: Float64Array.of(0, 0, 1, 0, 2, 1),
      closed: false,
      ends: Float64Array.of(0, 0, 2, 1),
    });
    state.inspector.report = { kind: 'outlier', point: 3 };
    expect(builder.inspected()).toEqual({
      path: Float64Array.of(5, 5),
      closed: false,
      ends: Float64Array.of(5, 5),
    });
    // A point that is gone draws nothing.
    drawing.reset(Float64Array.of(0, 0));
    expect(builder.inspected()).toBeNull();
  });
});

describe('SceneBuilder: the Voronoi layer', () => {
  it('derives the diagram from fresh Delaunay edges while its layer is on, once per edge set', () => {
    const { state, builder, layers, drawing } = setUp();
    // The square's triangulation: its four sides and one diagonal.
    const delaunay = Uint32Array.of(0, 1, 0, 2, 0, 3, 1, 2, 2, 3);
    state.shown.delaunay = delaunay;
    expect(builder.scene().voronoi).toBeNull();
    layers.voronoi = true;
    const first = builder.scene().voronoi;
    // Both triangles of the square have its centre as circumcentre; four rays leave it.
    expect([...first!.vertices]).toEqual([0.5, 0.5, 0.5, 0.5]);
    expect(first!.rays.length / 4).toBe(4);
    expect(builder.scene().voronoi).toBe(first);
    state.shown.delaunay = Uint32Array.from(delaunay);
    expect(builder.scene().voronoi).not.toBe(first);
    // Stale edges are not the points' any more: no diagram.
    state.shown.fresh = false;
    expect(builder.scene().voronoi).toBeNull();
    // Past the limit there is none either (it would hold up the page).
    state.shown.fresh = true;
    const many = new Float64Array(2 * (voronoiPointLimit + 1)).map(Math.random);
    drawing.reset(many);
    expect(builder.scene().voronoi).toBeNull();
  });
});
