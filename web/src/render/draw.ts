// The one 2D drawing module: how every layer is drawn, as paths traced on a PathContext
// (the part of a 2D canvas context that builds paths). Full frames, partial frames (the
// same calls under a clip), compare mode's layer and the pointer overlay all draw
// through it, so a layer looks the same wherever it appears. (SVG files are written by
// the core, src/io/svg.cpp, which the CLI shares.) Tracing is separate from styling: trace* functions add geometry
// to a path, strokePath and fillPath give it a style on a canvas.
import type { Reconstruction } from '../core/types';
import { polylineColours, resultColour, type Palette } from '../model/colours';
import type { Scene } from '../model/scene';
import type { Viewport } from '../model/viewport';

/** What drawing needs of a path: CanvasRenderingContext2D has it. */
export interface PathContext {
  moveTo(x: number, y: number): void;
  lineTo(x: number, y: number): void;
  arc(x: number, y: number, radius: number, startAngle: number, endAngle: number): void;
  rect(x: number, y: number, width: number, height: number): void;
  closePath(): void;
}

/** Drawing coordinates to CSS pixels (a Viewport, or the SVG export's page). */
export type Projection = Pick<Viewport, 'toScreenX' | 'toScreenY'>;

/** What traceEdges leaves out of a dense layer: edges off the screen (width x height CSS
 * pixels) on one side, edges with equal ends (hidden slots), and with `devicePixel` set
 * (device pixels per CSS pixel) edges whose ends share a device pixel (a dot at most). */
export interface EdgeCull {
  width: number;
  height: number;
  devicePixel: number | null;
}

/** Adds edges (flat pairs of point indices, pairs `from / 2` up to `to / 2`) as separate
 * segments; edges with an end past the points are left out. */
export function traceEdges(
  path: PathContext,
  edges: ArrayLike<number>,
  xy: ArrayLike<number>,
  view: Projection,
  cull: EdgeCull | null = null,
  from = 0,
  to = edges.length,
): void {
  const n = xy.length / 2;
  const w = cull?.width ?? 0;
  const h = cull?.height ?? 0;
  const d = cull?.devicePixel ?? null;
  for (let k = from; k + 1 < to; k += 2) {
    const ia = edges[k];
    const ib = edges[k + 1];
    if (ia >= n || ib >= n) continue;
    const ax = view.toScreenX(xy[2 * ia]);
    const ay = view.toScreenY(xy[2 * ia + 1]);
    const bx = view.toScreenX(xy[2 * ib]);
    const by = view.toScreenY(xy[2 * ib + 1]);
    if (cull) {
      if (ia === ib) continue;
      if ((ax < 0 && bx < 0) || (ay < 0 && by < 0) || (ax > w && bx > w) || (ay > h && by > h))
        continue;
      if (
        d !== null &&
        Math.floor(ax * d) === Math.floor(bx * d) &&
        Math.floor(ay * d) === Math.floor(by * d)
      )
        continue;
    }
    path.moveTo(ax, ay);
    path.lineTo(bx, by);
  }
}

/** Adds segments given by their ends in drawing coordinates, flat [x0, y0, x1, y1, ...]. */
export function traceSegments(
  path: PathContext,
  segments: ArrayLike<number>,
  view: Projection,
): void {
  for (let k = 0; k + 3 < segments.length; k += 4) {
    path.moveTo(view.toScreenX(segments[k]), view.toScreenY(segments[k + 1]));
    path.lineTo(view.toScreenX(segments[k + 2]), view.toScreenY(segments[k + 3]));
  }
}

/** Adds one polyline, skipping inner vertices within `minStep` CSS pixels of the last
 * one drawn (0 keeps them all). */
export function tracePolyline(
  path: PathContext,
  indices: ArrayLike<number>,
  closed: boolean,
  xy: ArrayLike<number>,
  view: Projection,
  minStep = 0.5,
): void {
  const n = indices.length;
  if (n === 0) return;
  let lastX = view.toScreenX(xy[2 * indices[0]]);
  let lastY = view.toScreenY(xy[2 * indices[0] + 1]);
  path.moveTo(lastX, lastY);
  for (let k = 1; k < n; ++k) {
    const sx = view.toScreenX(xy[2 * indices[k]]);
    const sy = view.toScreenY(xy[2 * indices[k] + 1]);
    if (k < n - 1 && Math.abs(sx - lastX) < minStep && Math.abs(sy - lastY) < minStep) continue;
    path.lineTo(sx, sy);
    lastX = sx;
    lastY = sy;
  }
  if (closed) path.closePath();
}

/** Adds a closed polygon through flat screen coordinates (x0, y0, x1, y1, ...). */
export function tracePolygon(path: PathContext, points: ArrayLike<number>): void {
  if (points.length < 2) return;
  path.moveTo(points[0], points[1]);
  for (let i = 2; i + 1 < points.length; i += 2) path.lineTo(points[i], points[i + 1]);
  path.closePath();
}

/** Adds a full circle as a subpath of its own. */
export function traceCircle(path: PathContext, x: number, y: number, radius: number): void {
  path.moveTo(x + radius, y);
  path.arc(x, y, radius, 0, 2 * Math.PI);
}

/** How a point layer marks its points: filled discs or squares, or hollow rings (stroked
 * `width` wide). `radius` is in CSS pixels (half the side, for a square). */
export interface Marker {
  shape: 'disc' | 'square' | 'ring';
  radius: number;
  /** Line width of a ring. */
  width?: number;
}

/** Which points a layer marks: all, those listed, or those a mask sets to nonzero. */
export type PointSubset = 'all' | Iterable<number> | { mask: Uint8Array };

/** Adds a marker's outline at each point of `which` (past the points: left out). */
export function traceMarkers(
  path: PathContext,
  which: PointSubset,
  xy: ArrayLike<number>,
  view: Projection,
  marker: Marker,
): void {
  const n = xy.length / 2;
  const r = marker.radius;
  const square = marker.shape === 'square';
  const add = (i: number) => {
    const sx = view.toScreenX(xy[2 * i]);
    const sy = view.toScreenY(xy[2 * i + 1]);
    if (square) path.rect(sx - r, sy - r, 2 * r, 2 * r);
    else traceCircle(path, sx, sy, r);
  };
  if (which === 'all') {
    for (let i = 0; i < n; ++i) add(i);
  } else if ('mask' in which) {
    const mask = which.mask;
    const count = Math.min(mask.length, n);
    for (let i = 0; i < count; ++i) if (mask[i]) add(i);
  } else {
    for (const i of which) if (i < n) add(i);
  }
}

/** The lines of a grid over the view, in drawing coordinates: every `step` units, a
 * round step (1, 2 or 5 times a power of ten) that keeps lines at least `minGap` CSS
 * pixels apart. `xs` are the vertical lines' x and `ys` the horizontal lines' y, each
 * ascending; the axes are the lines at 0, when on the view. */
export interface GridLines {
  step: number;
  xs: number[];
  ys: number[];
}

/** Lines of the grid at least this far apart, in CSS pixels. */
export const gridGap = 64;

/** The grid lines over `view` (see GridLines). */
export function gridLines(
  view: Pick<Viewport, 'width' | 'height' | 'scale' | 'toWorld'>,
  minGap = gridGap,
): GridLines {
  const span = minGap / view.scale;
  let step = Math.pow(10, Math.floor(Math.log10(span)));
  for (const m of [1, 2, 5, 10]) {
    if (m * step >= span * (1 - 1e-9)) {
      step *= m;
      break;
    }
  }
  const [x0, y1] = view.toWorld(0, 0);
  const [x1, y0] = view.toWorld(view.width, view.height);
  const along = (from: number, to: number) => {
    const out: number[] = [];
    const first = Math.ceil(from / step);
    const last = Math.floor(to / step);
    // Multiples of the step, so that 0 is exactly 0 and the labels read round.
    for (let k = first; k <= last && out.length < 1000; ++k) out.push(k === 0 ? 0 : k * step);
    return out;
  };
  return { step, xs: along(x0, x1), ys: along(y0, y1) };
}

/** Adds the grid's lines (those in `which`: the axes at 0, or the others) across the view. */
export function traceGrid(
  path: PathContext,
  grid: GridLines,
  view: Pick<Viewport, 'width' | 'height' | 'toScreenX' | 'toScreenY'>,
  which: 'axes' | 'lines',
): void {
  const wanted = (v: number) => (v === 0) === (which === 'axes');
  for (const x of grid.xs) {
    if (!wanted(x)) continue;
    // On the pixel's middle, so that a one-pixel line stays sharp.
    const sx = Math.round(view.toScreenX(x)) + 0.5;
    path.moveTo(sx, 0);
    path.lineTo(sx, view.height);
  }
  for (const y of grid.ys) {
    if (!wanted(y)) continue;
    const sy = Math.round(view.toScreenY(y)) + 0.5;
    path.moveTo(0, sy);
    path.lineTo(view.width, sy);
  }
}

/** A stroke's look. `caps` round: round caps and joins; butt: butt caps and mitre joins
 * (the canvas's defaults, and what hairlines use, which Skia draws faster). */
export interface StrokeStyle {
  colour: string;
  width: number;
  dash?: readonly number[];
  caps: 'round' | 'butt';
}

const noDash: number[] = [];

/** Strokes what `trace` adds to a fresh path in `style` (dash and caps reset each time, so
 * no stroke inherits another's). */
export function strokePath(
  ctx: CanvasRenderingContext2D,
  style: StrokeStyle,
  trace: (path: PathContext) => void,
): void {
  ctx.strokeStyle = style.colour;
  ctx.lineWidth = style.width;
  ctx.setLineDash(style.dash ? [...style.dash] : noDash);
  ctx.lineCap = style.caps;
  ctx.lineJoin = style.caps === 'round' ? 'round' : 'miter';
  ctx.beginPath();
  trace(ctx);
  ctx.stroke();
}

/** Fills what `trace` adds to a fresh path. */
export function fillPath(
  ctx: CanvasRenderingContext2D,
  colour: string,
  trace: (path: PathContext) => void,
): void {
  ctx.fillStyle = colour;
  ctx.beginPath();
  trace(ctx);
  ctx.fill();
}

/** Marks points of `which` with `marker` in `colour`: rings stroked, discs and squares
 * filled, all in one path. */
export function paintMarkers(
  ctx: CanvasRenderingContext2D,
  which: PointSubset,
  xy: ArrayLike<number>,
  view: Projection,
  marker: Marker,
  colour: string,
): void {
  const trace = (path: PathContext) => traceMarkers(path, which, xy, view, marker);
  if (marker.shape === 'ring') {
    strokePath(ctx, { colour, width: marker.width ?? 1, caps: 'round' }, trace);
  } else fillPath(ctx, colour, trace);
}

/** Above this many points, curves are hairlines (see paintCurves) and live edges too. */
export const denseThreshold = 20_000;
/** Above this many points, dots are plotted into pixels instead of traced (DotLayer). */
export const pixelPlotThreshold = 20_000;

/** The ring around an open end of a curve (the WebGL renderer draws the same ring). */
export const openEndMarker: Readonly<Marker> & { width: number } = {
  shape: 'ring',
  radius: 6,
  width: 2,
};
/** Selected points: a square over the point's dot. */
export const selectionMarker: Readonly<Marker> = { shape: 'square', radius: 2.5 };

/** A point the result left out as stray: a hollow ring around its dot, thinner and
 * smaller than an open end's so the two read apart. */
export const outlierMarker: Readonly<Marker> & { width: number } = {
  shape: 'ring',
  radius: 5,
  width: 1.5,
};

/** The drawing's own points, by their count: round dots, smaller squares from 3,000 on. */
export function pointMarker(points: number): Marker {
  return points > 3000 ? { shape: 'square', radius: 1.5 } : { shape: 'disc', radius: 2.75 };
}

/** Width of result curves and live edges: hairlines (one device pixel) for dense
 * drawings, whose antialiased wide strokes are the 2D canvas's dearest operation (at 1e5
 * points in headless Chromium, 16.7 ms frames instead of 40 ms). */
function curveStroke(colour: string, dense: boolean, dpr: number): StrokeStyle {
  return dense ? { colour, width: 1 / dpr, caps: 'butt' } : { colour, width: 2.25, caps: 'round' };
}

/** Edges (flat index pairs) grouped by colour class with a counting sort into buffers
 * kept from call to call, so a frame of a drag at 1e6 points allocates nothing. */
export class EdgesByClass {
  /** The pairs of class c are pairs[2 * start[c]] up to pairs[2 * start[c + 1]]. */
  pairs = new Uint32Array(0);
  readonly start = new Uint32Array(257);

  /** Sorts the first `count` edges (pairs[2k], pairs[2k + 1]) by colours[k]. */
  sort(pairs: ArrayLike<number>, colours: ArrayLike<number>, count: number): void {
    const start = this.start;
    start.fill(0);
    for (let s = 0; s < count; ++s) ++start[colours[s] + 1];
    for (let c = 1; c < 257; ++c) start[c] += start[c - 1];
    if (this.pairs.length < 2 * count) this.pairs = new Uint32Array(4 * count);
    const next = start.slice(0, 256);
    for (let s = 0; s < count; ++s) {
      const k = 2 * next[colours[s]]++;
      this.pairs[k] = pairs[2 * s];
      this.pairs[k + 1] = pairs[2 * s + 1];
    }
  }
}

/** Live edges sorted by class: one path per colour class, in class order (each edge keeps
 * the colour of the curve it belonged to), leaving out those off screen and, when dense,
 * those whose ends share a device pixel. */
export function paintLiveEdges(
  ctx: CanvasRenderingContext2D,
  edges: EdgesByClass,
  xy: ArrayLike<number>,
  view: Viewport,
  palette: Palette,
  dense: boolean,
  dpr: number,
): void {
  const cull = { width: view.width, height: view.height, devicePixel: dense ? dpr : null };
  const start = edges.start;
  for (let c = 0; c < 256; ++c) {
    if (start[c + 1] === start[c]) continue;
    strokePath(ctx, curveStroke(resultColour(palette, c), dense, dpr), (path) =>
      traceEdges(path, edges.pairs, xy, view, cull, 2 * start[c], 2 * start[c + 1]),
    );
  }
}

/** The result's polylines, one path per CSS colour: each in its class colour (closed
 * curves in cool colours, open ones in warm colours, consecutive ones in different
 * shades), or all in `colour`. */
export function paintCurves(
  ctx: CanvasRenderingContext2D,
  r: Reconstruction,
  xy: ArrayLike<number>,
  view: Projection,
  palette: Palette,
  dense: boolean,
  dpr: number,
  colour: string | null = null,
): void {
  const groups = new Map<string, number[]>();
  const classes = polylineColours(r);
  r.polylines.forEach((_, k) => {
    const c = colour ?? resultColour(palette, classes[k]);
    let list = groups.get(c);
    if (!list) groups.set(c, (list = []));
    list.push(k);
  });
  for (const [c, lines] of groups) {
    strokePath(ctx, curveStroke(c, dense, dpr), (path) => {
      for (const k of lines)
        tracePolyline(path, r.polylines[k].indices, r.polylines[k].closed, xy, view);
    });
  }
}

/** The ends of the result's open polylines (both ends of each). */
export function openPolylineEnds(r: Reconstruction): number[] {
  const ends: number[] = [];
  for (const line of r.polylines) {
    if (line.closed || line.indices.length === 0) continue;
    ends.push(line.indices[0], line.indices[line.indices.length - 1]);
  }
  return ends;
}

/** A device-pixel rectangle [x0, x1) x [y0, y1) of the canvas. */
export interface PixelRect {
  x0: number;
  y0: number;
  x1: number;
  y1: number;
}

/** Plots points as 2 x 2 device-pixel dots into an image over `window` of a canvas of
 * `canvasWidth` x `canvasHeight` device pixels (RGBA words, row by row), as
 * plot(i) is called for each point i; a dot must lie wholly on the canvas. */
export function dotPlotter(
  pixels: Uint32Array,
  window: PixelRect,
  canvasWidth: number,
  canvasHeight: number,
  rgba: number,
  xy: ArrayLike<number>,
  view: Projection,
  dpr: number,
): (i: number) => void {
  const { x0, y0 } = window;
  const w = window.x1 - x0;
  const h = window.y1 - y0;
  return (i: number) => {
    const px = Math.floor(view.toScreenX(xy[2 * i]) * dpr);
    const py = Math.floor(view.toScreenY(xy[2 * i + 1]) * dpr);
    if (px < 0 || py < 0 || px >= canvasWidth - 1 || py >= canvasHeight - 1) return;
    const x = px - x0;
    const y = py - y0;
    if (x >= 0 && y >= 0 && x < w - 1 && y < h - 1) {
      const o = y * w + x;
      pixels[o] = rgba;
      pixels[o + 1] = rgba;
      pixels[o + w] = rgba;
      pixels[o + w + 1] = rgba;
      return;
    }
    // Across the window's edge: the pixels inside it.
    for (let oy = 0; oy < 2; ++oy) {
      if (y + oy < 0 || y + oy >= h) continue;
      for (let ox = 0; ox < 2; ++ox) {
        if (x + ox >= 0 && x + ox < w) pixels[(y + oy) * w + x + ox] = rgba;
      }
    }
  };
}

/** Dots plotted straight into pixel memory and drawn in one call: for dense drawings,
 * where a path of a million dots is far slower. Keeps its scratch canvas, and its image
 * while the window's size stays (a fresh one is megabytes of new memory per frame). */
export class DotLayer {
  private layer: HTMLCanvasElement | null = null;
  private image: ImageData | null = null;

  /** Draws the dots `plotAll` plots (through the plot function it is given) over the
   * device-pixel `window` of ctx's canvas, in `colour`. */
  draw(
    ctx: CanvasRenderingContext2D,
    window: PixelRect,
    colour: string,
    xy: ArrayLike<number>,
    view: Projection,
    dpr: number,
    plotAll: (plot: (i: number) => void) => void,
  ): void {
    const w = window.x1 - window.x0;
    const h = window.y1 - window.y0;
    if (w <= 0 || h <= 0) return;
    this.layer ??= document.createElement('canvas');
    const layer = this.layer;
    if (layer.width < w || layer.height < h) {
      layer.width = Math.max(layer.width, w);
      layer.height = Math.max(layer.height, h);
    }
    const lctx = layer.getContext('2d')!;
    if (this.image?.width !== w || this.image.height !== h) {
      this.image = lctx.createImageData(w, h);
    }
    const pixels = new Uint32Array(this.image.data.buffer);
    pixels.fill(0);
    const canvas = ctx.canvas;
    const rgba = colourToRGBA(lctx, colour);
    plotAll(dotPlotter(pixels, window, canvas.width, canvas.height, rgba, xy, view, dpr));
    lctx.putImageData(this.image, 0, 0);
    ctx.save();
    ctx.setTransform(1, 0, 0, 1, 0, 0);
    ctx.drawImage(layer, 0, 0, w, h, window.x0, window.y0, w, h);
    ctx.restore();
  }
}

/** What paintScene keeps from frame to frame. */
export class SceneScratch {
  readonly liveEdges = new EdgesByClass();
  readonly dots = new DotLayer();
}

/** A full frame of the scene: the background, then each layer that is on, bottom up. */
export function paintScene(
  ctx: CanvasRenderingContext2D,
  scene: Scene,
  view: Viewport,
  palette: Palette,
  dpr: number,
  scratch: SceneScratch,
): void {
  const canvas = ctx.canvas;
  ctx.setTransform(1, 0, 0, 1, 0, 0);
  ctx.fillStyle = palette.background;
  ctx.fillRect(0, 0, canvas.width, canvas.height);
  ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
  const { xy, layers } = scene;
  const n = xy.length / 2;
  const dense = n > denseThreshold;
  const edges = (list: ArrayLike<number>, colour: string, width: number, dash?: number[]) =>
    strokePath(ctx, { colour, width, dash, caps: 'round' }, (path) =>
      traceEdges(path, list, xy, view),
    );
  if (layers.delaunay && scene.delaunay) edges(scene.delaunay, palette.delaunay, 1);
  else if (layers.delaunay && scene.liveDelaunay) {
    const live = scene.liveDelaunay;
    edges(live.pairs.subarray(0, 2 * live.count), palette.delaunay, 1);
  }
  if (layers.graph && scene.graph) edges(scene.graph, palette.graph, 1.5);
  if (layers.truth && scene.truth) edges(scene.truth, palette.truth, 1.5, [4, 4]);
  // The errors layer colours the result's edges by the truth (correct and extra ones)
  // and adds the missing ones; hiding the result hides them too.
  const errors = layers.errors && layers.result && scene.result ? scene.errors : null;
  if (errors && scene.result) {
    // The result's curves in the correct colour (the fast polyline path), then the
    // missing edges over them, dashed, and the extra ones.
    paintCurves(ctx, scene.result, xy, view, palette, dense, dpr, palette.errorCorrect);
    const width = dense ? 1 / dpr : 3;
    edges(errors.missing, palette.errorMissing, width, dense ? undefined : [4, 3]);
    edges(errors.extra, palette.errorExtra, width);
  }
  if (layers.result && scene.result) {
    if (!errors) paintCurves(ctx, scene.result, xy, view, palette, dense, dpr);
    paintMarkers(ctx, openPolylineEnds(scene.result), xy, view, openEndMarker, palette.openEnd);
  } else if (layers.result && scene.live) {
    const live = scene.live;
    scratch.liveEdges.sort(live.pairs, live.colours, live.count);
    paintLiveEdges(ctx, scratch.liveEdges, xy, view, palette, dense, dpr);
    paintMarkers(ctx, live.openEnds(n), xy, view, openEndMarker, palette.openEnd);
  }
  if (layers.points) {
    if (n > pixelPlotThreshold) {
      const whole = { x0: 0, y0: 0, x1: canvas.width, y1: canvas.height };
      scratch.dots.draw(ctx, whole, palette.point, xy, view, dpr, (plot) => {
        for (let i = 0; i < n; ++i) plot(i);
      });
    } else paintMarkers(ctx, 'all', xy, view, pointMarker(n), palette.point);
  }
  if (layers.outliers && scene.result?.outliers?.length) {
    paintMarkers(ctx, scene.result.outliers, xy, view, outlierMarker, palette.outlier);
  }
  if (scene.selection) {
    const selected = { mask: scene.selection };
    paintMarkers(ctx, selected, xy, view, selectionMarker, palette.pointSelected);
  }
}

const resolved = new Map<string, number>();

/** A CSS colour as a little-endian RGBA word for a Uint32Array over ImageData, as the
 * canvas resolves it (one pixel drawn and read back, then cleared), once per colour: a
 * read-back waits for the canvas's pending drawing, tens of milliseconds on a full frame. */
export function colourToRGBA(ctx: CanvasRenderingContext2D, colour: string): number {
  let rgba = resolved.get(colour);
  if (rgba === undefined) resolved.set(colour, (rgba = readBack(ctx, colour)));
  return rgba;
}

function readBack(ctx: CanvasRenderingContext2D, colour: string): number {
  ctx.save();
  ctx.fillStyle = colour;
  ctx.fillRect(0, 0, 1, 1);
  const [r, g, b] = ctx.getImageData(0, 0, 1, 1).data;
  ctx.clearRect(0, 0, 1, 1);
  ctx.restore();
  return ((255 << 24) | (b << 16) | (g << 8) | r) >>> 0;
}
