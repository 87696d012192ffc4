// A 2D canvas over the drawing for what follows the pointer (the lasso, the ring around
// the point under it), so those redraw without touching the drawing's layers.
import { fitBackingStore } from './scene';
import type { Palette } from './theme';

export class Overlay {
  readonly canvas: HTMLCanvasElement;
  private readonly ctx: CanvasRenderingContext2D;
  private dpr = 1;
  private drawn = false;

  constructor(canvas: HTMLCanvasElement) {
    this.canvas = canvas;
    this.ctx = canvas.getContext('2d')!;
  }

  resize(cssWidth: number, cssHeight: number): void {
    this.dpr = fitBackingStore(this.canvas, cssWidth, cssHeight);
    this.drawn = true;
  }

  /** Draws the lasso (CSS pixels, flat x, y) and a ring at `hover` (CSS pixels). */
  draw(lasso: number[] | null, hover: [number, number] | null, palette: Palette): void {
    const ctx = this.ctx;
    if (!lasso && !hover && !this.drawn) return;
    ctx.setTransform(1, 0, 0, 1, 0, 0);
    ctx.clearRect(0, 0, this.canvas.width, this.canvas.height);
    this.drawn = false;
    ctx.setTransform(this.dpr, 0, 0, this.dpr, 0, 0);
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
}
