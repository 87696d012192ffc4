// A 2D canvas over the drawing for what follows the pointer (the lasso, the ring around
// the point under it), so those redraw without touching the drawing's layers, and for the
// denoised proxy and an algorithm stage's circles and points, which are not the drawing's
// own points and so fit neither renderer's point buffers.
import type { Viewport } from '../model/viewport';
import { Canvas2D } from './canvas2d';
import { fillPath, strokePath, traceCircle, traceEdges, tracePolygon, tracePolyline } from './draw';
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
  ): void {
    const ctx = this.ctx;
    if (!lasso && !hover && !proxy && !marks && !inspected && !this.drawn) return;
    this.clearAll();
    this.drawn = false;
    this.useCssPixels();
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
