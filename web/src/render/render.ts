// The 2D canvas renderer, for browsers without WebGL2 (glRender.ts is the usual path).
// Each layer is batched into one path per colour (a handful of fill/stroke calls however
// many points), polylines skip vertices that land on the same pixel, and above a
// threshold points are plotted straight into pixel memory.
import type { Reconstruction } from '../core/types';
import { polylineColours, resultColour } from '../model/colours';
import type { LiveEdges } from '../model/liveEdges';
import { CachedFrames } from './cachedFrame';
import { livePartialScene, PartialFrames } from './partialFrame';
import { Canvas2D, colourToRGBA } from './canvas2d';
import type { Scene } from '../model/scene';
import type { SceneRenderer } from './sceneRenderer';
import type { Palette } from '../model/colours';
import type { Viewport } from '../model/viewport';

/** Above this many points, dots are plotted into an ImageData instead of a path. */
const pixelPlotThreshold = 20_000;
/** Above this many points, curves are drawn with thin lines (see drawCurves). */
const denseThreshold = 20_000;

export class Renderer extends Canvas2D implements SceneRenderer {
  readonly kind = '2d' as const;
  private dotLayer: HTMLCanvasElement | null = null;
  private dotImage: ImageData | null = null;
  /** Live edge slots sorted by colour class (see drawLive). */
  private liveOrder = new Uint32Array(0);
  /** Repaints only what an edit changed while a gesture edits a large live drawing. */
  private readonly partial = new PartialFrames();
  /** Shows the last real frame moved while a slow drawing is panned or zoomed. */
  private readonly cached = new CachedFrames();

  draw(scene: Scene, view: Viewport, palette: Palette, viewMoving = false): void {
    if (viewMoving && this.cached.draw(this.ctx, scene, view, palette, this.dpr)) {
      // The canvas no longer shows a real frame for partial frames to patch.
      this.partial.reset();
      this.canvas.dataset.cachedFrames = String(this.cached.count);
      return;
    }
    const pointChange = scene.pointChanges.take();
    const geometry = { dpr: this.dpr, width: this.canvas.width, height: this.canvas.height };
    const followable = scene.xy.length / 2 > denseThreshold && livePartialScene(scene);
    let fullMs: number | null = null;
    if (!(followable && this.partial.draw(this.ctx, scene, view, palette, geometry, pointChange))) {
      const started = performance.now();
      this.drawAll(scene, view, palette);
      fullMs = performance.now() - started;
      if (followable) this.partial.baseline(scene, view, palette, geometry);
      else this.partial.reset();
    }
    // What a cached frame may reuse is what this frame showed: edits from here on count.
    scene.live?.dirty.take();
    scene.liveDelaunay?.dirty.take();
    this.cached.drewReal(scene, view, palette, this.canvas, this.dpr, fullMs);
  }

  private drawAll(scene: Scene, view: Viewport, palette: Palette): void {
    const ctx = this.ctx;
    ctx.setTransform(1, 0, 0, 1, 0, 0);
    ctx.fillStyle = palette.background;
    ctx.fillRect(0, 0, this.canvas.width, this.canvas.height);
    this.useCssPixels();
    ctx.lineJoin = 'round';
    ctx.lineCap = 'round';
    const { xy, layers } = scene;
    if (layers.delaunay && scene.delaunay) {
      this.strokeEdges(scene.delaunay, xy, view, palette.delaunay, 1);
    } else if (layers.delaunay && scene.liveDelaunay) {
      const live = scene.liveDelaunay;
      live.dirty.take();
      this.strokeEdges(live.pairs.subarray(0, 2 * live.count), xy, view, palette.delaunay, 1);
    }
    if (layers.graph && scene.graph) this.strokeEdges(scene.graph, xy, view, palette.graph, 1.5);
    if (layers.truth && scene.truth) {
      ctx.setLineDash([4, 4]);
      this.strokeEdges(scene.truth, xy, view, palette.truth, 1.5);
      ctx.setLineDash([]);
    }
    // The errors layer colours the result's edges by the truth (correct and extra ones)
    // and adds the missing ones; hiding the result hides them too.
    const errors = layers.errors && layers.result && scene.result ? scene.errors : null;
    if (errors && scene.result) {
      // The result's curves in the correct colour (the fast polyline path), then the
      // extra edges over them and the missing ones, dashed.
      this.drawLines(scene.result, xy, view, palette, palette.errorCorrect);
      const dense = xy.length / 2 > denseThreshold;
      if (!dense) ctx.setLineDash([4, 3]);
      this.strokeEdges(errors.missing, xy, view, palette.errorMissing, dense ? 1 / this.dpr : 3);
      ctx.setLineDash([]);
      this.strokeEdges(errors.extra, xy, view, palette.errorExtra, dense ? 1 / this.dpr : 3);
    }
    if (layers.result && scene.result) {
      this.drawCurves(scene.result, xy, view, palette, errors === null);
    } else if (layers.result && scene.live) this.drawLive(scene.live, xy, view, palette);
    if (layers.points) this.drawPoints(xy, view, palette.point);
    if (scene.selection) this.drawSelection(xy, scene.selection, view, palette.pointSelected);
  }

  /** The live session's edges, one path per colour class (each edge keeps the colour of
   * the curve it belonged to); hairlines for dense drawings, skipping edges whose ends
   * share a device pixel (they would draw as a dot at most). */
  private drawLive(live: LiveEdges, xy: Float64Array, view: Viewport, palette: Palette): void {
    live.dirty.take();
    const ctx = this.ctx;
    const dense = xy.length / 2 > denseThreshold;
    ctx.lineWidth = dense ? 1 / this.dpr : 2.25;
    if (dense) {
      ctx.lineJoin = 'miter';
      ctx.lineCap = 'butt';
    }
    // Slots grouped by colour class with a counting sort into a reused buffer: a frame
    // of a drag at 1e6 points allocates nothing.
    const bins = new Uint32Array(257);
    for (let s = 0; s < live.count; ++s) ++bins[live.colours[s] + 1];
    for (let c = 1; c < 257; ++c) bins[c] += bins[c - 1];
    if (this.liveOrder.length < live.count) this.liveOrder = new Uint32Array(2 * live.count);
    const order = this.liveOrder;
    const next = bins.slice(0, 256);
    for (let s = 0; s < live.count; ++s) order[next[live.colours[s]]++] = s;
    const pairs = live.pairs;
    const d = this.dpr;
    const w = view.width;
    const h = view.height;
    for (let c = 0; c < 256; ++c) {
      if (bins[c + 1] === bins[c]) continue;
      ctx.strokeStyle = resultColour(palette, c);
      ctx.beginPath();
      for (let k = bins[c]; k < bins[c + 1]; ++k) {
        const a = 2 * pairs[2 * order[k]];
        const b = 2 * pairs[2 * order[k] + 1];
        if (a === b) continue;
        const ax = view.toScreenX(xy[a]);
        const ay = view.toScreenY(xy[a + 1]);
        const bx = view.toScreenX(xy[b]);
        const by = view.toScreenY(xy[b + 1]);
        // Off screen on one side, or within one device pixel of a dense drawing.
        if ((ax < 0 && bx < 0) || (ay < 0 && by < 0) || (ax > w && bx > w) || (ay > h && by > h)) {
          continue;
        }
        const samePixel =
          Math.floor(ax * d) === Math.floor(bx * d) && Math.floor(ay * d) === Math.floor(by * d);
        if (dense && samePixel) continue;
        ctx.moveTo(ax, ay);
        ctx.lineTo(bx, by);
      }
      ctx.stroke();
    }
    ctx.lineJoin = 'round';
    ctx.lineCap = 'round';
    this.ringEnds(live.openEnds(xy.length / 2), xy, view, palette);
  }

  private strokeEdges(
    edges: Uint32Array,
    xy: Float64Array,
    view: Viewport,
    colour: string,
    width: number,
  ): void {
    const ctx = this.ctx;
    ctx.strokeStyle = colour;
    ctx.lineWidth = width;
    ctx.beginPath();
    for (let k = 0; k + 1 < edges.length; k += 2) {
      const a = 2 * edges[k];
      const b = 2 * edges[k + 1];
      ctx.moveTo(view.toScreenX(xy[a]), view.toScreenY(xy[a + 1]));
      ctx.lineTo(view.toScreenX(xy[b]), view.toScreenY(xy[b + 1]));
    }
    ctx.stroke();
  }

  /** The result's curves (unless `lines` is false) and the rings at their open ends. */
  private drawCurves(
    r: Reconstruction,
    xy: Float64Array,
    view: Viewport,
    palette: Palette,
    lines: boolean,
  ): void {
    if (lines) this.drawLines(r, xy, view, palette);
    // Open ends: a ring at both ends of every open polyline.
    const ends: number[] = [];
    for (const line of r.polylines) {
      if (line.closed || line.indices.length === 0) continue;
      ends.push(line.indices[0], line.indices[line.indices.length - 1]);
    }
    this.ringEnds(ends, xy, view, palette);
  }

  /** The result's polylines, each in its class colour or all in `colour`. */
  private drawLines(
    r: Reconstruction,
    xy: Float64Array,
    view: Viewport,
    palette: Palette,
    colour: string | null = null,
  ): void {
    const ctx = this.ctx;
    // One path per palette colour: closed curves in cool colours, open ones in warm
    // colours, consecutive components in different shades.
    const groups = new Map<string, number[]>();
    const classes = polylineColours(r);
    r.polylines.forEach((_, k) => {
      const c = colour ?? resultColour(palette, classes[k]);
      let list = groups.get(c);
      if (!list) groups.set(c, (list = []));
      list.push(k);
    });
    // Antialiased wide strokes are the 2D canvas's dearest operation; dense drawings get
    // one-device-pixel hairlines, which Skia rasterises several times faster (at 1e5
    // points in headless Chromium: 16.7 ms frames instead of 40 ms).
    const dense = xy.length / 2 > denseThreshold;
    ctx.lineWidth = dense ? 1 / this.dpr : 2.25;
    if (dense) {
      ctx.lineJoin = 'miter';
      ctx.lineCap = 'butt';
    }
    for (const [c, lines] of groups) {
      ctx.strokeStyle = c;
      ctx.beginPath();
      for (const k of lines)
        this.tracePolyline(r.polylines[k].indices, r.polylines[k].closed, xy, view);
      ctx.stroke();
    }
    ctx.lineJoin = 'round';
    ctx.lineCap = 'round';
  }

  private ringEnds(ends: ArrayLike<number>, xy: Float64Array, view: Viewport, palette: Palette) {
    const ctx = this.ctx;
    ctx.strokeStyle = palette.openEnd;
    ctx.lineWidth = 2;
    ctx.beginPath();
    for (let k = 0; k < ends.length; ++k) {
      const sx = view.toScreenX(xy[2 * ends[k]]);
      const sy = view.toScreenY(xy[2 * ends[k] + 1]);
      ctx.moveTo(sx + 6, sy);
      ctx.arc(sx, sy, 6, 0, 2 * Math.PI);
    }
    ctx.stroke();
  }

  /** Adds one polyline to the current path, skipping vertices within half a pixel. */
  private tracePolyline(
    indices: Uint32Array,
    closed: boolean,
    xy: Float64Array,
    view: Viewport,
  ): void {
    const ctx = this.ctx;
    const n = indices.length;
    if (n === 0) return;
    let lastX = view.toScreenX(xy[2 * indices[0]]);
    let lastY = view.toScreenY(xy[2 * indices[0] + 1]);
    ctx.moveTo(lastX, lastY);
    for (let k = 1; k < n; ++k) {
      const sx = view.toScreenX(xy[2 * indices[k]]);
      const sy = view.toScreenY(xy[2 * indices[k] + 1]);
      if (k < n - 1 && Math.abs(sx - lastX) < 0.5 && Math.abs(sy - lastY) < 0.5) continue;
      ctx.lineTo(sx, sy);
      lastX = sx;
      lastY = sy;
    }
    if (closed) ctx.closePath();
  }

  private drawPoints(xy: Float64Array, view: Viewport, colour: string): void {
    const n = xy.length / 2;
    if (n > pixelPlotThreshold) {
      this.plotPoints(xy, view, colour);
      return;
    }
    const ctx = this.ctx;
    const r = n > 3000 ? 1.5 : 2.75;
    ctx.fillStyle = colour;
    ctx.beginPath();
    for (let i = 0; i < xy.length; i += 2) {
      const sx = view.toScreenX(xy[i]);
      const sy = view.toScreenY(xy[i + 1]);
      if (n > 3000) ctx.rect(sx - r, sy - r, 2 * r, 2 * r);
      else {
        ctx.moveTo(sx + r, sy);
        ctx.arc(sx, sy, r, 0, 2 * Math.PI);
      }
    }
    ctx.fill();
  }

  /** Plots 2x2 device-pixel dots into an ImageData, then draws it in one call. */
  private plotPoints(xy: Float64Array, view: Viewport, colour: string): void {
    const w = this.canvas.width;
    const h = this.canvas.height;
    this.dotLayer ??= document.createElement('canvas');
    const layer = this.dotLayer;
    if (layer.width !== w || layer.height !== h) {
      layer.width = w;
      layer.height = h;
    }
    const lctx = layer.getContext('2d')!;
    // One image per canvas size, cleared each frame: a fresh one is megabytes of new
    // memory per frame.
    if (this.dotImage?.width !== w || this.dotImage.height !== h) {
      this.dotImage = lctx.createImageData(w, h);
    }
    const image = this.dotImage;
    const pixels = new Uint32Array(image.data.buffer);
    pixels.fill(0);
    const rgba = colourToRGBA(lctx, colour);
    const dpr = this.dpr;
    for (let i = 0; i < xy.length; i += 2) {
      const px = Math.floor(view.toScreenX(xy[i]) * dpr);
      const py = Math.floor(view.toScreenY(xy[i + 1]) * dpr);
      if (px < 0 || py < 0 || px >= w - 1 || py >= h - 1) continue;
      const o = py * w + px;
      pixels[o] = rgba;
      pixels[o + 1] = rgba;
      pixels[o + w] = rgba;
      pixels[o + w + 1] = rgba;
    }
    lctx.putImageData(image, 0, 0);
    const ctx = this.ctx;
    ctx.save();
    ctx.setTransform(1, 0, 0, 1, 0, 0);
    ctx.drawImage(layer, 0, 0);
    ctx.restore();
  }

  private drawSelection(xy: Float64Array, selection: Uint8Array, view: Viewport, colour: string) {
    const ctx = this.ctx;
    ctx.fillStyle = colour;
    ctx.beginPath();
    const n = Math.min(selection.length, xy.length / 2);
    for (let i = 0; i < n; ++i) {
      if (!selection[i]) continue;
      ctx.rect(view.toScreenX(xy[2 * i]) - 2.5, view.toScreenY(xy[2 * i + 1]) - 2.5, 5, 5);
    }
    ctx.fill();
  }
}
