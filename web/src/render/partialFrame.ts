// Partial redraws of the 2D canvas while a stroke or drag edits a large drawing: the view
// holds still during such a gesture, and an edit changes a few points and the edges
// around them. So a full frame of the live layer also records what it drew (point
// positions, edges, a grid of screen cells listing them), and the following frames
// repaint only the rectangle around what changed, with what the grid lists there: their
// cost follows the edit, not the drawing's size. Anything else (a new view, a new result,
// a changed layer, edits spread far) falls back to a full frame.
import type { Palette } from '../model/colours';
import type { LiveEdges } from '../model/liveEdges';
import type { FrameChanges, Scene } from '../model/scene';
import type { Viewport } from '../model/viewport';
import {
  DotLayer,
  EdgesByClass,
  openEndMarker,
  paintLiveEdges,
  paintMarkers,
  type PixelRect,
} from './draw';

/** Screen cell size of the grid, in CSS pixels. */
const cellSize = 8;
/** Edges spanning more cells than this are kept in one list, checked every time. */
const maxEdgeCells = 256;
/** Past this many edits since the full frame, a full frame is cheaper to reason about. */
const maxDynamic = 20_000;
/** A repaint larger than this fraction of the canvas is done as a full frame. */
const maxAreaFraction = 0.3;

export interface FrameGeometry {
  dpr: number;
  /** Backing store size in device pixels. */
  width: number;
  height: number;
}

/** Key of what a full frame depends on besides points and live edges. */
function frameKey(scene: Scene, view: Viewport, palette: Palette, g: FrameGeometry): string {
  const l = scene.layers;
  return JSON.stringify([
    view.scale,
    view.offsetX,
    view.offsetY,
    view.width,
    view.height,
    g.dpr,
    g.width,
    g.height,
    l.points,
    l.result,
    palette,
  ]);
}

/** Whether a frame shows only points and live edges (what partial frames can redraw). */
export function livePartialScene(scene: Scene): boolean {
  const l = scene.layers;
  return (
    scene.live !== null &&
    scene.result === null &&
    scene.selection === null &&
    !(l.delaunay && (scene.delaunay || scene.liveDelaunay)) &&
    !(l.graph && scene.graph) &&
    !(l.truth && scene.truth) &&
    !(l.errors && scene.errors)
  );
}

const edgeKey = (a: number, b: number) => (a < b ? a * 4194304 + b : b * 4194304 + a);

export class PartialFrames {
  /** Partial frames drawn since the renderer was made (tests read it). */
  count = 0;
  private key = '';
  private live: LiveEdges | null = null;
  /** Point positions as last drawn (flat x, y); grows with appended points. */
  private drawn = new Float64Array(0);
  private drawnCount = 0;
  /** Points in the full frame. */
  private staticCount = 0;
  // Edges of the full frame: ends, colour, removed since.
  private ea = new Uint32Array(0);
  private eb = new Uint32Array(0);
  private ec = new Uint8Array(0);
  private removed = new Uint8Array(0);
  private stamp = new Uint32Array(0);
  private frame = 0;
  // Per point of the full frame: its edges (CSR), whether it moved since.
  private adjStart = new Uint32Array(0);
  private adjEdge = new Uint32Array(0);
  private moved = new Uint8Array(0);
  /** The open ends as last drawn (LiveEdges.openEnds: ascending). */
  private drawnEnds: Uint32Array = new Uint32Array(0);
  // Screen grid (CSR): edges and points of the full frame per cell.
  private cols = 0;
  private rows = 0;
  private cellEdgeStart = new Uint32Array(0);
  private cellEdges = new Uint32Array(0);
  private cellPointStart = new Uint32Array(0);
  private cellPoints = new Uint32Array(0);
  private longEdges: number[] = [];
  // Since the full frame: edges added (key -> [a, b, colour]), points moved or added.
  private added = new Map<number, [number, number, number]>();
  private addedAt = new Map<number, number[]>();
  private dynamicPoints: number[] = [];
  private dynamicMark = new Set<number>();
  private ready = false;
  private readonly dots = new DotLayer();
  private readonly byClass = new EdgesByClass();
  private cellMark = new Uint32Array(0);
  private cellFrame = 0;

  /** Forget the baseline (a frame this class cannot follow was drawn). */
  reset(): void {
    this.ready = false;
    this.live = null;
  }

  /** Records a full frame of a live scene (see livePartialScene) as the baseline. */
  baseline(scene: Scene, view: Viewport, palette: Palette, g: FrameGeometry): void {
    const live = scene.live!;
    // The frame changes from here on list the edges added and removed.
    live.trackChanges();
    this.key = frameKey(scene, view, palette, g);
    this.live = live;
    const n = scene.xy.length / 2;
    this.staticCount = n;
    this.drawnCount = n;
    if (this.drawn.length < 2 * n + 1024) this.drawn = new Float64Array(2 * n + 4096);
    this.drawn.set(scene.xy);
    // Edges.
    let m = 0;
    const ea = (this.ea = new Uint32Array(live.count));
    const eb = (this.eb = new Uint32Array(live.count));
    const ec = (this.ec = new Uint8Array(live.count));
    for (let s = 0; s < live.count; ++s) {
      const a = live.pairs[2 * s];
      const b = live.pairs[2 * s + 1];
      if (a === b || a >= n || b >= n) continue;
      ea[m] = a;
      eb[m] = b;
      ec[m] = live.colours[s];
      ++m;
    }
    this.ea = ea.subarray(0, m);
    this.eb = eb.subarray(0, m);
    this.ec = ec.subarray(0, m);
    this.removed = new Uint8Array(m);
    this.stamp = new Uint32Array(m);
    this.frame = 0;
    this.drawnEnds = live.openEnds(n);
    // Adjacency.
    const start = (this.adjStart = new Uint32Array(n + 1));
    for (let e = 0; e < m; ++e) {
      ++start[ea[e] + 1];
      ++start[eb[e] + 1];
    }
    for (let i = 0; i < n; ++i) start[i + 1] += start[i];
    const fill = start.slice(0, n);
    const adj = (this.adjEdge = new Uint32Array(2 * m));
    for (let e = 0; e < m; ++e) {
      adj[fill[ea[e]]++] = e;
      adj[fill[eb[e]]++] = e;
    }
    this.moved = new Uint8Array(n);
    // Grid.
    this.cols = Math.max(1, Math.ceil(view.width / cellSize));
    this.rows = Math.max(1, Math.ceil(view.height / cellSize));
    const cells = this.cols * this.rows;
    const xy = scene.xy;
    const cellOf = (i: number) =>
      this.cellAt(view.toScreenX(xy[2 * i]), view.toScreenY(xy[2 * i + 1]));
    const pointStart = (this.cellPointStart = new Uint32Array(cells + 1));
    const cellOfPoint = new Int32Array(n);
    for (let i = 0; i < n; ++i) {
      const c = cellOf(i);
      cellOfPoint[i] = c;
      if (c >= 0) ++pointStart[c + 1];
    }
    for (let c = 0; c < cells; ++c) pointStart[c + 1] += pointStart[c];
    const pointFill = pointStart.slice(0, cells);
    const points = (this.cellPoints = new Uint32Array(pointStart[cells]));
    for (let i = 0; i < n; ++i) if (cellOfPoint[i] >= 0) points[pointFill[cellOfPoint[i]]++] = i;
    // Edges by the cells their bounding box covers (most edges lie in one cell).
    this.longEdges = [];
    const edgeStart = (this.cellEdgeStart = new Uint32Array(cells + 1));
    const span = new Int32Array(4 * m);
    for (let e = 0; e < m; ++e) {
      const r = this.cellRange(view, xy, ea[e], eb[e]);
      span.set(r, 4 * e);
      if (r[0] > r[2] || r[1] > r[3]) continue;
      if ((r[2] - r[0] + 1) * (r[3] - r[1] + 1) > maxEdgeCells) {
        this.longEdges.push(e);
        span[4 * e] = 1;
        span[4 * e + 2] = 0;
        continue;
      }
      for (let y = r[1]; y <= r[3]; ++y)
        for (let x = r[0]; x <= r[2]; ++x) ++edgeStart[y * this.cols + x + 1];
    }
    for (let c = 0; c < cells; ++c) edgeStart[c + 1] += edgeStart[c];
    const edgeFill = edgeStart.slice(0, cells);
    const cellEdges = (this.cellEdges = new Uint32Array(edgeStart[cells]));
    for (let e = 0; e < m; ++e) {
      const x0 = span[4 * e];
      const y0 = span[4 * e + 1];
      const x1 = span[4 * e + 2];
      const y1 = span[4 * e + 3];
      for (let y = y0; y <= y1; ++y)
        for (let x = x0; x <= x1; ++x) cellEdges[edgeFill[y * this.cols + x]++] = e;
    }
    this.added.clear();
    this.addedAt.clear();
    this.dynamicPoints = [];
    this.dynamicMark.clear();
    this.ready = true;
  }

  /** Repaints what changed since the last frame, if this frame can follow the baseline;
   * false when a full frame is needed. */
  draw(
    ctx: CanvasRenderingContext2D,
    scene: Scene,
    frameChanges: FrameChanges,
    view: Viewport,
    palette: Palette,
    g: FrameGeometry,
  ): boolean {
    const live = this.live;
    if (!this.ready || !live || scene.live !== live || !livePartialScene(scene)) return false;
    const changes = frameChanges.liveEdits;
    const pointChange = frameChanges.points;
    if (changes === null || pointChange === 'all') return false;
    if (frameKey(scene, view, palette, g) !== this.key) return false;
    const xy = scene.xy;
    const n = xy.length / 2;
    if (n < this.drawnCount) return false;
    const moves = pointChange ? pointChange.to - pointChange.from : 0;
    if (this.added.size + this.dynamicPoints.length + changes.length / 4 + moves > maxDynamic)
      return false;
    if (2 * n > this.drawn.length) return false;
    // Rings go where a point's being an end changed, and with a moved end.
    const ends = live.openEnds(n);
    const wasEnd = (i: number) => includes(this.drawnEnds, i);
    const isEnd = (i: number) => includes(ends, i);

    const box = new Damage(g);
    const dpr = g.dpr;
    const ringPad = (openEndMarker.radius + openEndMarker.width) * dpr + 2;
    const dot = (x: number, y: number) => {
      const px = Math.floor(view.toScreenX(x) * dpr);
      const py = Math.floor(view.toScreenY(y) * dpr);
      box.add(px - 1, py - 1, px + 3, py + 3);
    };
    const ring = (x: number, y: number) => {
      const px = view.toScreenX(x) * dpr;
      const py = view.toScreenY(y) * dpr;
      box.add(px - ringPad, py - ringPad, px + ringPad, py + ringPad);
    };
    const drawnX = (i: number) => this.drawn[2 * i];
    const drawnY = (i: number) => this.drawn[2 * i + 1];
    const segment = (ax: number, ay: number, bx: number, by: number) => {
      const x0 = view.toScreenX(ax) * dpr;
      const y0 = view.toScreenY(ay) * dpr;
      const x1 = view.toScreenX(bx) * dpr;
      const y1 = view.toScreenY(by) * dpr;
      box.segment(x0, y0, x1, y1, 2);
    };
    const endChanged = (i: number) => {
      if (wasEnd(i) !== isEnd(i)) {
        if (i < this.drawnCount) ring(drawnX(i), drawnY(i));
        ring(xy[2 * i], xy[2 * i + 1]);
      }
    };

    // Points that moved or arrived: their dots, rings and edges, before and after.
    const from = pointChange ? pointChange.from : 0;
    const to = pointChange ? Math.min(pointChange.to, n) : 0;
    for (let i = from; i < to; ++i) {
      const had = i < this.drawnCount;
      if (had) dot(drawnX(i), drawnY(i));
      dot(xy[2 * i], xy[2 * i + 1]);
      if (wasEnd(i) || isEnd(i)) {
        if (had) ring(drawnX(i), drawnY(i));
        ring(xy[2 * i], xy[2 * i + 1]);
      }
      this.forEachEdge(i, (a, b) => {
        if (had) segment(drawnX(a), drawnY(a), drawnX(b), drawnY(b));
        segment(xy[2 * a], xy[2 * a + 1], xy[2 * b], xy[2 * b + 1]);
      });
      if (i < this.staticCount) this.moved[i] = 1;
      if (!this.dynamicMark.has(i)) {
        this.dynamicMark.add(i);
        this.dynamicPoints.push(i);
      }
    }
    // Edges that came and went: where they were drawn, and where they are now.
    for (let k = 0; k + 3 < changes.length; k += 4) {
      const a = changes[k];
      const b = changes[k + 1];
      if (a >= n || b >= n) return false;
      const key = edgeKey(a, b);
      if (changes[k + 3] > 0) {
        this.added.set(key, [a, b, changes[k + 2]]);
        for (const i of [a, b]) {
          const list = this.addedAt.get(i);
          if (list) list.push(key);
          else this.addedAt.set(i, [key]);
        }
        segment(xy[2 * a], xy[2 * a + 1], xy[2 * b], xy[2 * b + 1]);
      } else {
        if (!this.added.delete(key)) {
          const e = this.staticEdge(a, b);
          if (e < 0) return false;
          this.removed[e] = 1;
        }
        if (a < this.drawnCount && b < this.drawnCount)
          segment(drawnX(a), drawnY(a), drawnX(b), drawnY(b));
      }
      endChanged(a);
      endChanged(b);
    }
    for (let i = from; i < to; ++i) {
      this.drawn[2 * i] = xy[2 * i];
      this.drawn[2 * i + 1] = xy[2 * i + 1];
    }
    this.drawnCount = Math.max(this.drawnCount, to);
    if (box.area() > maxAreaFraction * g.width * g.height) return false;
    this.drawnEnds = ends;
    this.repaint(ctx, scene, view, palette, g, box.rectangles());
    ++this.count;
    return true;
  }

  /** Calls visit(a, b) for each present edge at point i (a, b: drawing indices). */
  private forEachEdge(i: number, visit: (a: number, b: number) => void): void {
    if (i < this.staticCount) {
      for (let k = this.adjStart[i]; k < this.adjStart[i + 1]; ++k) {
        const e = this.adjEdge[k];
        if (!this.removed[e]) visit(this.ea[e], this.eb[e]);
      }
    }
    for (const key of this.addedAt.get(i) ?? []) {
      const edge = this.added.get(key);
      if (edge) visit(edge[0], edge[1]);
    }
  }

  /** The full frame's edge between a and b, or -1. */
  private staticEdge(a: number, b: number): number {
    if (a >= this.staticCount || b >= this.staticCount) return -1;
    for (let k = this.adjStart[a]; k < this.adjStart[a + 1]; ++k) {
      const e = this.adjEdge[k];
      if (
        !this.removed[e] &&
        ((this.ea[e] === a && this.eb[e] === b) || (this.ea[e] === b && this.eb[e] === a))
      )
        return e;
    }
    return -1;
  }

  private cellAt(sx: number, sy: number): number {
    if (!(sx >= 0 && sy >= 0)) return -1;
    const x = Math.floor(sx / cellSize);
    const y = Math.floor(sy / cellSize);
    if (x >= this.cols || y >= this.rows) return -1;
    return y * this.cols + x;
  }

  /** The cells [x0, y0, x1, y1] (inclusive, clipped) an edge's bounding box covers, with
   * a margin for the line width. */
  private cellRange(view: Viewport, xy: Float64Array, a: number, b: number): number[] {
    const ax = view.toScreenX(xy[2 * a]);
    const ay = view.toScreenY(xy[2 * a + 1]);
    const bx = view.toScreenX(xy[2 * b]);
    const by = view.toScreenY(xy[2 * b + 1]);
    const pad = 2;
    const x0 = Math.max(0, Math.floor((Math.min(ax, bx) - pad) / cellSize));
    const y0 = Math.max(0, Math.floor((Math.min(ay, by) - pad) / cellSize));
    const x1 = Math.min(this.cols - 1, Math.floor((Math.max(ax, bx) + pad) / cellSize));
    const y1 = Math.min(this.rows - 1, Math.floor((Math.max(ay, by) + pad) / cellSize));
    // NaN-safe: a comparison with NaN fails, leaving an empty range.
    return Number.isFinite(x0 + y0 + x1 + y1) ? [x0, y0, x1, y1] : [1, 1, 0, 0];
  }

  /** Repaints the device-pixel rectangles (disjoint) as a full frame would paint them. */
  private repaint(
    ctx: CanvasRenderingContext2D,
    scene: Scene,
    view: Viewport,
    palette: Palette,
    g: FrameGeometry,
    rects: PixelRect[],
  ): void {
    if (rects.length === 0) return;
    const xy = scene.xy;
    const dpr = g.dpr;
    // The grid cells that reach into a rectangle (edges and dots extend 2 px past it).
    const cellStamp = ++this.cellFrame;
    if (this.cellMark.length < this.cols * this.rows)
      this.cellMark = new Uint32Array(this.cols * this.rows);
    const cells: number[] = [];
    for (const r of rects) {
      const x0 = Math.max(0, Math.floor((r.x0 / dpr - 2) / cellSize));
      const y0 = Math.max(0, Math.floor((r.y0 / dpr - 2) / cellSize));
      const x1 = Math.min(this.cols - 1, Math.floor((r.x1 / dpr + 2) / cellSize));
      const y1 = Math.min(this.rows - 1, Math.floor((r.y1 / dpr + 2) / cellSize));
      for (let y = y0; y <= y1; ++y) {
        for (let x = x0; x <= x1; ++x) {
          const c = y * this.cols + x;
          if (this.cellMark[c] === cellStamp) continue;
          this.cellMark[c] = cellStamp;
          cells.push(c);
        }
      }
    }
    const stamp = ++this.frame;
    // The edges to draw again, as index pairs and their colour classes.
    const pairs: number[] = [];
    const classes: number[] = [];
    const take = (a: number, b: number, c: number) => {
      pairs.push(a, b);
      classes.push(c);
    };
    const staticEdge = (e: number) => {
      // An edge at a moved point is drawn where it is now, from that point's list below.
      if (this.moved[this.ea[e]] || this.moved[this.eb[e]]) return;
      if (this.stamp[e] === stamp || this.removed[e]) return;
      this.stamp[e] = stamp;
      take(this.ea[e], this.eb[e], this.ec[e]);
    };
    for (const c of cells) {
      for (let k = this.cellEdgeStart[c]; k < this.cellEdgeStart[c + 1]; ++k)
        staticEdge(this.cellEdges[k]);
    }
    for (const e of this.longEdges) staticEdge(e);
    for (const [, [a, b, c]] of this.added) take(a, b, c);
    for (const i of this.dynamicPoints) {
      if (i >= this.staticCount) continue;
      for (let k = this.adjStart[i]; k < this.adjStart[i + 1]; ++k) {
        const e = this.adjEdge[k];
        if (this.stamp[e] === stamp || this.removed[e]) continue;
        this.stamp[e] = stamp;
        take(this.ea[e], this.eb[e], this.ec[e]);
      }
    }

    // As a full frame paints them (a dense live layer), under a clip to the rectangles.
    ctx.save();
    ctx.setTransform(1, 0, 0, 1, 0, 0);
    ctx.beginPath();
    for (const r of rects) ctx.rect(r.x0, r.y0, r.x1 - r.x0, r.y1 - r.y0);
    ctx.clip();
    ctx.fillStyle = palette.background;
    for (const r of rects) ctx.fillRect(r.x0, r.y0, r.x1 - r.x0, r.y1 - r.y0);
    ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
    if (scene.layers.result) {
      this.byClass.sort(pairs, classes, classes.length);
      paintLiveEdges(ctx, this.byClass, xy, view, palette, true, dpr);
      // Open ends are few (the ends of open curves): all of them, the clip keeps the rest.
      paintMarkers(ctx, this.drawnEnds, xy, view, openEndMarker, palette.openEnd);
    }
    if (scene.layers.points) {
      // One image over the rectangles' bounding box; the clip keeps the rectangles.
      const box = { x0: Infinity, y0: Infinity, x1: -Infinity, y1: -Infinity };
      for (const r of rects) {
        box.x0 = Math.min(box.x0, r.x0);
        box.y0 = Math.min(box.y0, r.y0);
        box.x1 = Math.max(box.x1, r.x1);
        box.y1 = Math.max(box.y1, r.y1);
      }
      this.dots.draw(ctx, box, palette.point, xy, view, dpr, (plot) => {
        for (const c of cells) {
          for (let k = this.cellPointStart[c]; k < this.cellPointStart[c + 1]; ++k) {
            const i = this.cellPoints[k];
            if (!this.moved[i]) plot(i);
          }
        }
        for (const i of this.dynamicPoints) plot(i);
      });
    }
    ctx.restore();
  }
}

/** Whether ascending `sorted` holds i. */
function includes(sorted: Uint32Array, i: number): boolean {
  let lo = 0;
  let hi = sorted.length;
  while (lo < hi) {
    const mid = (lo + hi) >>> 1;
    if (sorted[mid] < i) lo = mid + 1;
    else hi = mid;
  }
  return lo < sorted.length && sorted[lo] === i;
}

/** Tile size of the damage mask, in device pixels. */
const tile = 8;

/** What changed on the canvas, as a mask of device-pixel tiles, handed out as rectangles
 * (runs of tiles merged across rows), so that separate edits and long thin edges damage
 * only the tiles they cross. */
class Damage {
  private readonly cols: number;
  private readonly rows: number;
  private readonly g: FrameGeometry;
  private readonly mask: Uint8Array;
  private marked = 0;

  constructor(g: FrameGeometry) {
    this.g = g;
    this.cols = Math.ceil(g.width / tile);
    this.rows = Math.ceil(g.height / tile);
    this.mask = new Uint8Array(this.cols * this.rows);
  }

  add(x0: number, y0: number, x1: number, y1: number): void {
    if (!Number.isFinite(x0 + y0 + x1 + y1)) return;
    const tx0 = Math.max(0, Math.floor(x0 / tile));
    const ty0 = Math.max(0, Math.floor(y0 / tile));
    const tx1 = Math.min(this.cols - 1, Math.floor(x1 / tile));
    const ty1 = Math.min(this.rows - 1, Math.floor(y1 / tile));
    for (let y = ty0; y <= ty1; ++y) {
      for (let x = tx0; x <= tx1; ++x) {
        const k = y * this.cols + x;
        if (!this.mask[k]) {
          this.mask[k] = 1;
          ++this.marked;
        }
      }
    }
  }

  /** The tiles within `pad` of the segment, walked in steps of at most half a tile. */
  segment(x0: number, y0: number, x1: number, y1: number, pad: number): void {
    if (!Number.isFinite(x0 + y0 + x1 + y1)) return;
    // Clip to the canvas (with margin) first: a segment far off screen damages nothing.
    const w = this.g.width + tile;
    const h = this.g.height + tile;
    if ((x0 < -tile && x1 < -tile) || (y0 < -tile && y1 < -tile)) return;
    if ((x0 > w && x1 > w) || (y0 > h && y1 > h)) return;
    const length = Math.hypot(x1 - x0, y1 - y0);
    const steps = Math.min(4096, Math.max(1, Math.ceil(length / (tile / 2))));
    for (let k = 0; k <= steps; ++k) {
      const x = x0 + ((x1 - x0) * k) / steps;
      const y = y0 + ((y1 - y0) * k) / steps;
      if (x < -tile || y < -tile || x > w || y > h) continue;
      this.add(x - pad, y - pad, x + pad, y + pad);
    }
  }

  /** Damaged area in device pixels (whole tiles). */
  area(): number {
    return this.marked * tile * tile;
  }

  /** Disjoint rectangles covering the damaged tiles, clipped to the canvas. */
  rectangles(): PixelRect[] {
    const out: PixelRect[] = [];
    // Runs per tile row; a run equal to one in the row above extends that rectangle.
    let above = new Map<number, PixelRect>();
    for (let y = 0; y < this.rows; ++y) {
      const here = new Map<number, PixelRect>();
      for (let x = 0; x < this.cols;) {
        if (!this.mask[y * this.cols + x]) {
          ++x;
          continue;
        }
        const start = x;
        while (x < this.cols && this.mask[y * this.cols + x]) ++x;
        const key = start * 65536 + x;
        const x0 = start * tile;
        const x1 = Math.min(this.g.width, x * tile);
        const y1 = Math.min(this.g.height, (y + 1) * tile);
        const previous = above.get(key);
        if (previous) {
          previous.y1 = y1;
          here.set(key, previous);
        } else {
          const r = { x0, y0: y * tile, x1, y1 };
          out.push(r);
          here.set(key, r);
        }
      }
      above = here;
    }
    return out;
  }
}
