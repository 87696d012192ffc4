// The layers on their own: what turning one on asks for, and what the page is told.
import { describe, expect, it } from 'vitest';
import type { Reconstruction } from '../../../web/src/core/types';
import { LayerControl, type LayerHost } from '../../../web/src/editor/layerControl';
import type { Layers } from '../../../web/src/model/scene';
import { voronoiPointLimit } from '../../../web/src/model/voronoi';

function setUp(points = 100) {
  const told = {
    runs: 0,
    draws: 0,
    links: 0,
    live: [] as boolean[],
    shown: [] as { layers: Layers; available: Partial<Record<keyof Layers, boolean>> }[],
    delaunay: false,
    result: null as Reconstruction | null,
    truth: false,
  };
  const host: LayerHost = {
    result: () => told.result,
    hasDelaunay: () => told.delaunay,
    pointCount: () => points,
    hasTruth: () => told.truth,
    setLiveDelaunay: (on) => told.live.push(on),
    requestRun: () => ++told.runs,
    showLayers: (layers, available) => told.shown.push({ layers: { ...layers }, available }),
    requestDraw: () => ++told.draws,
    stateChanged: () => ++told.links,
  };
  return { control: new LayerControl(host), told };
}

describe('LayerControl', () => {
  it('asks once for the Delaunay edges that the triangulation or the Voronoi layer needs', () => {
    const { control, told } = setUp();
    control.set('voronoi', true);
    expect(control.wantsDelaunay).toBe(true);
    expect(told.runs).toBe(1);
    expect(told.live).toEqual([true]);
    told.delaunay = true;
    control.set('delaunay', true);
    expect(told.runs).toBe(1);
    control.set('voronoi', false);
    control.set('delaunay', false);
    expect(control.wantsDelaunay).toBe(false);
    expect(told.live.at(-1)).toBe(false);
    // Every change redraws and the link follows.
    expect(told.draws).toBe(4);
    expect(told.links).toBe(4);
  });

  it('turns on exactly the layers named, and tells the page which a result makes available', () => {
    const { control, told } = setUp();
    told.truth = true;
    told.result = { graphEdges: new Uint32Array(2), outliers: [] } as unknown as Reconstruction;
    control.setOn(['points', 'graph']);
    const last = told.shown.at(-1)!;
    expect(Object.entries(last.layers).filter(([, on]) => on)).toEqual([
      ['points', true],
      ['graph', true],
    ]);
    expect(last.available).toEqual({
      graph: true,
      proxy: false,
      outliers: false,
      voronoi: true,
      truth: true,
      errors: true,
    });
  });

  it('offers the Voronoi layer only up to its point limit', () => {
    const { control, told } = setUp(voronoiPointLimit + 1);
    control.refresh();
    expect(told.shown.at(-1)!.available.voronoi).toBe(false);
    const small = setUp(voronoiPointLimit);
    small.control.refresh();
    expect(small.told.shown.at(-1)!.available.voronoi).toBe(true);
  });
});
