// Which layers are on, which a result makes available, and what turning one on needs:
// the Delaunay edges behind the triangulation and the Voronoi layers come with a
// reconstruction, so the first time either is shown one is asked for.
import { defaultLayers, layerNames, layersOn, type Layers } from '../model/scene';
import { voronoiPointLimit } from '../model/voronoi';
import type { Reconstruction } from '../core/types';

/** What the layers read and tell. */
export interface LayerHost {
  /** The result on show and whether its Delaunay edges came with it. */
  result(): Reconstruction | null;
  hasDelaunay(): boolean;
  pointCount(): number;
  /** Whether a ground truth applies to the points on show. */
  hasTruth(): boolean;
  /** The live session, if any, should (or need not) keep the Delaunay edges. */
  setLiveDelaunay(on: boolean): void;
  /** A reconstruction, now (for the Delaunay edges). */
  requestRun(): void;
  showLayers(layers: Layers, available: Partial<Record<keyof Layers, boolean>>): void;
  requestDraw(): void;
  /** The link names the layers on. */
  stateChanged(): void;
}

export class LayerControl {
  readonly layers: Layers = { ...defaultLayers };

  constructor(private readonly host: LayerHost) {}

  set(layer: keyof Layers, on: boolean): void {
    this.setOn(layersOn({ ...this.layers, [layer]: on }));
  }

  /** Turns on exactly the layers `on` (the others off). */
  setOn(on: readonly (keyof Layers)[]): void {
    for (const name of layerNames) this.layers[name] = on.includes(name);
    const triangulation = this.wantsDelaunay;
    this.host.setLiveDelaunay(triangulation);
    this.refresh();
    if (triangulation && !this.host.hasDelaunay()) this.host.requestRun();
    this.host.requestDraw();
    this.host.stateChanged();
  }

  /** Whether a layer on is drawn from the Delaunay edges (the triangulation, or the
   * Voronoi diagram dual to it). */
  get wantsDelaunay(): boolean {
    return this.layers.delaunay || this.layers.voronoi;
  }

  /** Tells the page which layers are on and which the result on show makes available. */
  refresh(): void {
    const result = this.host.result();
    const truth = this.host.hasTruth();
    this.host.showLayers(this.layers, {
      graph: Boolean(result?.graphEdges),
      proxy: Boolean(result?.proxyPoints),
      outliers: Boolean(result?.outliers?.length),
      voronoi: this.host.pointCount() <= voronoiPointLimit,
      truth,
      errors: truth,
    });
  }
}
