// A 2D canvas over the drawing for what follows the pointer (the lasso, the ring around
// the point under it), so those redraw without touching the drawing's layers, and for the
// denoised proxy and an algorithm stage's circles and points, which are not the drawing's
// own points and so fit neither renderer's point buffers.
import type { Viewport } from '../model/viewport';
import { Canvas2D } from './canvas2d';
import type { Scene } from '../model/scene';
import type { Palette } from '../model/colours';

/** A stage's circles (flat x, y, r) and points (flat x, y), in drawing coordinates. */
export interface StageMarks {
  circles: Float64Array;
  points: Float64Array;
}

export class Overlay extends Canvas2D {
  private drawn = false;

  /** After a resize the next draw clears and repaints, whatever it has to show. */
  override resize(cssWidth: number, cssHeight: number): void {
    super.resize(cssWidth, cssHeight);
    this.drawn = true;
  }

  /** Draws the proxy (when its layer is on), the lasso (CSS pixels, flat x, y) and a ring
   * at `hover` (CSS pixels). */
  draw(
    lasso: number[] | null,
    hover: [number, number] | null,
    palette: Palette,
    proxy: Scene['proxy'] = null,
    view: Viewport | null = null,
    marks: StageMarks | null = null,
  ): void {
    const ctx = this.ctx;
    if (!lasso && !hover && !proxy && !marks && !this.drawn) return;
    this.clearAll();
    this.drawn = false;
    this.useCssPixels();
    if (proxy && view) {
      const { points, edges } = proxy;
      ctx.strokeStyle = palette.proxy;
      ctx.lineWidth = 2;
      ctx.beginPath();
      for (let k = 0; k + 1 < edges.length; k += 2) {
        const a = edges[k],
          b = edges[k + 1];
        ctx.moveTo(view.toScreenX(points[2 * a]), view.toScreenY(points[2 * a + 1]));
        ctx.lineTo(view.toScreenX(points[2 * b]), view.toScreenY(points[2 * b + 1]));
      }
      ctx.stroke();
      ctx.fillStyle = palette.proxy;
      for (let i = 0; i + 1 < points.length; i += 2) {
        ctx.beginPath();
        ctx.arc(view.toScreenX(points[i]), view.toScreenY(points[i + 1]), 2.5, 0, 2 * Math.PI);
        ctx.fill();
      }
      this.drawn = true;
    }
    if (marks && view) {
      this.drawMarks(marks, view, palette);
      this.drawn = true;
    }
    if (hover) {
      ctx.strokeStyle = palette.pointSelected;
      ctx.lineWidth = 2;
      ctx.beginPath();
      ctx.arc(hover[0], hover[1], 7, 0, 2 * Math.PI);
      ctx.stroke();
      this.drawn = true;
    }
    if (lasso && lasso.length >= 4) {
      ctx.strokeStyle = palette.lasso;
      ctx.lineWidth = 1.5;
      ctx.setLineDash([5, 4]);
      ctx.beginPath();
      ctx.moveTo(lasso[0], lasso[1]);
      for (let i = 2; i < lasso.length; i += 2) ctx.lineTo(lasso[i], lasso[i + 1]);
      ctx.closePath();
      ctx.stroke();
      ctx.setLineDash([]);
      this.drawn = true;
    }
  }

  /** Circles as thin rings and points as dots in the proxy's colour; those off screen or
   * under half a pixel across are skipped, so a large drawing's spheres stay cheap. */
  private drawMarks(marks: StageMarks, view: Viewport, palette: Palette): void {
    const ctx = this.ctx;
    const { circles, points } = marks;
    const w = view.width;
    const h = view.height;
    ctx.strokeStyle = palette.proxy;
    ctx.lineWidth = 1;
    ctx.globalAlpha = 0.6;
    ctx.beginPath();
    for (let i = 0; i + 2 < circles.length; i += 3) {
      const r = circles[i + 2] * view.scale;
      if (!(r >= 0.5)) continue;
      const x = view.toScreenX(circles[i]);
      const y = view.toScreenY(circles[i + 1]);
      if (x + r < 0 || y + r < 0 || x - r > w || y - r > h) continue;
      ctx.moveTo(x + r, y);
      ctx.arc(x, y, r, 0, 2 * Math.PI);
    }
    ctx.stroke();
    ctx.globalAlpha = 1;
    ctx.fillStyle = palette.proxy;
    ctx.beginPath();
    for (let i = 0; i + 1 < points.length; i += 2) {
      const x = view.toScreenX(points[i]);
      const y = view.toScreenY(points[i + 1]);
      if (x < -3 || y < -3 || x > w + 3 || y > h + 3) continue;
      ctx.moveTo(x + 3, y);
      ctx.arc(x, y, 3, 0, 2 * Math.PI);
    }
    ctx.fill();
  }
}
