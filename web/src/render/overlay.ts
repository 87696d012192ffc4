// A 2D canvas over the drawing for what follows the pointer (the lasso, the ring around
// the point under it), so those redraw without touching the drawing's layers, and for the
// denoised proxy, the Voronoi diagram and an algorithm stage's circles and points, which
// are not the drawing's own points and so fit neither renderer's point buffers. The grid
// and axes are drawn here too, faint, over whichever renderer draws the drawing, and the
// keyboard's cursor.
import { formatCoordinate } from '../model/coordinateText';
import type { Viewport } from '../model/viewport';
import { voronoiSegments, type VoronoiDiagram } from '../model/voronoi';
import { Canvas2D } from './canvas2d';
import {
  fillPath,
  gridLines,
  strokePath,
  traceCircle,
  traceEdges,
  traceGrid,
  tracePolygon,
  tracePolyline,
  traceSegments,
} from './draw';
import type { Scene } from '../model/scene';
import type { Palette } from '../model/colours';

/** A stage's circles (flat x, y, r) and points (flat x, y), in drawing coordinates. */
export interface StageMarks {
  circles: Float64Array;
  points: Float64Array;
}

/** The inspected curve (or a single outlier), in drawing coordinates, with its ends. */
export interface InspectedMarks {
  path: Float64Array;
  closed: boolean;
  ends: Float64Array;
}

/** What else the overlay shows: the grid and axes, and the keyboard's cursor (CSS pixels). */
export interface OverlayExtras {
  grid?: boolean;
  cursor?: [number, number] | null;
  /** The Voronoi diagram, while its layer is on. */
  voronoi?: VoronoiDiagram | null;
}

/** Half the width of the keyboard cursor's cross, in CSS pixels. */
const cursorArm = 10;

export class Overlay extends Canvas2D {
  private drawn = false;

  /** After a resize the next draw clears and repaints, whatever it has to show. */
  override resize(cssWidth: number, cssHeight: number): void {
    super.resize(cssWidth, cssHeight);
    this.drawn = true;
  }

  /** Draws the proxy (when its layer is on), the lasso (CSS pixels, flat x, y) and a ring
   * at `hover` (CSS pixels). Strokes keep the canvas's default butt caps. */
  draw(
    lasso: number[] | null,
    hover: [number, number] | null,
    palette: Palette,
    proxy: Scene['proxy'] = null,
    view: Viewport | null = null,
    marks: StageMarks | null = null,
    inspected: InspectedMarks | null = null,
    extras: OverlayExtras = {},
  ): void {
    const ctx = this.ctx;
    const grid = extras.grid === true && view !== null;
    const cursor = extras.cursor ?? null;
    const voronoi = extras.voronoi ?? null;
    if (
      !lasso &&
      !hover &&
      !proxy &&
      !marks &&
      !inspected &&
      !grid &&
      !cursor &&
      !voronoi &&
      !this.drawn
    )
      return;
    this.clearAll();
    this.drawn = false;
    this.useCssPixels();
    if (grid && view) {
      this.drawGrid(view, palette);
      this.drawn = true;
    }
    if (voronoi && view) {
      // Its rays run off to infinity: only what the canvas shows, and a little around it.
      const [minX, maxY] = view.toWorld(-2, -2);
      const [maxX, minY] = view.toWorld(view.width + 2, view.height + 2);
      const segments = voronoiSegments(voronoi, { minX, minY, maxX, maxY });
      strokePath(ctx, { colour: palette.voronoi, width: 1.25, caps: 'butt' }, (path) =>
        traceSegments(path, segments, view),
      );
      this.drawn = true;
    }
    if (proxy && view) {
      const { points, edges } = proxy;
      strokePath(ctx, { colour: palette.proxy, width: 2, caps: 'butt' }, (path) =>
        traceEdges(path, edges, points, view),
      );
      // A fill per dot: where the translucent dots overlap, they darken.
      for (let i = 0; i + 1 < points.length; i += 2) {
        const x = view.toScreenX(points[i]);
        const y = view.toScreenY(points[i + 1]);
        fillPath(ctx, palette.proxy, (path) => traceCircle(path, x, y, 2.5));
      }
      this.drawn = true;
    }
    if (marks && view) {
      this.drawMarks(marks, view, palette);
      this.drawn = true;
    }
    if (inspected && view) {
      this.drawInspected(inspected, view, palette);
      this.drawn = true;
    }
    if (hover) {
      strokePath(ctx, { colour: palette.pointSelected, width: 2, caps: 'butt' }, (path) =>
        traceCircle(path, hover[0], hover[1], 7),
      );
      this.drawn = true;
    }
    if (lasso && lasso.length >= 4) {
      const style = { colour: palette.lasso, width: 1.5, dash: [5, 4], caps: 'butt' } as const;
      strokePath(ctx, style, (path) => tracePolygon(path, lasso));
      this.drawn = true;
    }
    if (cursor) {
      // A cross with a gap in the middle, so that the point under it stays visible.
      const [x, y] = cursor;
      strokePath(ctx, { colour: palette.lasso, width: 2, caps: 'butt' }, (path) => {
        for (const [dx, dy] of [
          [1, 0],
          [-1, 0],
          [0, 1],
          [0, -1],
        ]) {
          path.moveTo(x + 3 * dx, y + 3 * dy);
          path.lineTo(x + cursorArm * dx, y + cursorArm * dy);
        }
      });
      this.drawn = true;
    }
  }

  /** The grid's lines, the axes over them, and each line's value at the view's left and
   * bottom edges. */
  private drawGrid(view: Viewport, palette: Palette): void {
    const ctx = this.ctx;
    const grid = gridLines(view);
    strokePath(ctx, { colour: palette.grid, width: 1, caps: 'butt' }, (path) =>
      traceGrid(path, grid, view, 'lines'),
    );
    strokePath(ctx, { colour: palette.axis, width: 1, caps: 'butt' }, (path) =>
      traceGrid(path, grid, view, 'axes'),
    );
    ctx.fillStyle = palette.axis;
    ctx.font = '11px system-ui, sans-serif';
    ctx.textBaseline = 'bottom';
    ctx.textAlign = 'left';
    for (const x of grid.xs) {
      ctx.fillText(formatCoordinate(x, grid.step), view.toScreenX(x) + 3, view.height - 2);
    }
    ctx.textBaseline = 'top';
    for (const y of grid.ys) ctx.fillText(formatCoordinate(y, grid.step), 3, view.toScreenY(y) + 2);
  }

  /** The inspected curve as a wide translucent band under its edges, and a ring at each
   * of its ends (or at the outlier). */
  private drawInspected(inspected: InspectedMarks, view: Viewport, palette: Palette): void {
    const ctx = this.ctx;
    const n = inspected.path.length / 2;
    if (n >= 2) {
      const order = new Uint32Array(n);
      for (let k = 0; k < n; ++k) order[k] = k;
      ctx.globalAlpha = 0.45;
      strokePath(ctx, { colour: palette.pointSelected, width: 8, caps: 'round' }, (path) =>
        tracePolyline(path, order, inspected.closed, inspected.path, view),
      );
      ctx.globalAlpha = 1;
    }
    strokePath(ctx, { colour: palette.pointSelected, width: 2.5, caps: 'butt' }, (path) => {
      for (let i = 0; i + 1 < inspected.ends.length; i += 2) {
        traceCircle(
          path,
          view.toScreenX(inspected.ends[i]),
          view.toScreenY(inspected.ends[i + 1]),
          10,
        );
      }
    });
  }

  /** Circles as thin rings and points as dots in the proxy's colour; those off screen or
   * under half a pixel across are skipped, so a large drawing's spheres stay cheap. */
  private drawMarks(marks: StageMarks, view: Viewport, palette: Palette): void {
    const ctx = this.ctx;
    const { circles, points } = marks;
    const w = view.width;
    const h = view.height;
    ctx.globalAlpha = 0.6;
    strokePath(ctx, { colour: palette.proxy, width: 1, caps: 'butt' }, (path) => {
      for (let i = 0; i + 2 < circles.length; i += 3) {
        const r = circles[i + 2] * view.scale;
        if (!(r >= 0.5)) continue;
        const x = view.toScreenX(circles[i]);
        const y = view.toScreenY(circles[i + 1]);
        if (x + r < 0 || y + r < 0 || x - r > w || y - r > h) continue;
        traceCircle(path, x, y, r);
      }
    });
    ctx.globalAlpha = 1;
    fillPath(ctx, palette.proxy, (path) => {
      for (let i = 0; i + 1 < points.length; i += 2) {
        const x = view.toScreenX(points[i]);
        const y = view.toScreenY(points[i + 1]);
        if (x < -3 || y < -3 || x > w + 3 || y > h + 3) continue;
        traceCircle(path, x, y, 3);
      }
    });
  }
}
