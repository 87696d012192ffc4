// Compare mode's overlay: the other side's curves drawn over the main canvas in a colour
// of their own, dashed, on a transparent 2D canvas (the main renderer is left as is).
import type { Reconstruction } from '../core/types';
import type { Viewport } from '../editor/viewport';
import { fitBackingStore } from './scene';

/** The two sides' colours in overlay mode: left (A) blue, right (B) orange. */
export const sideColours: [string, string] = ['#2563eb', '#ea580c'];

export class CompareLayer {
  readonly canvas: HTMLCanvasElement;
  private readonly ctx: CanvasRenderingContext2D;
  private dpr = 1;

  constructor(canvas: HTMLCanvasElement) {
    this.canvas = canvas;
    const ctx = canvas.getContext('2d');
    if (!ctx) throw new Error('this browser has no 2D canvas');
    this.ctx = ctx;
  }

  resize(cssWidth: number, cssHeight: number): void {
    this.dpr = fitBackingStore(this.canvas, cssWidth, cssHeight);
  }

  clear(): void {
    this.ctx.setTransform(1, 0, 0, 1, 0, 0);
    this.ctx.clearRect(0, 0, this.canvas.width, this.canvas.height);
  }

  draw(result: Reconstruction | null, xy: Float64Array, view: Viewport, colour: string): void {
    this.clear();
    if (!result) return;
    const ctx = this.ctx;
    ctx.setTransform(this.dpr, 0, 0, this.dpr, 0, 0);
    ctx.strokeStyle = colour;
    ctx.lineWidth = 2;
    ctx.lineCap = 'round';
    ctx.setLineDash([6, 4]);
    ctx.beginPath();
    const edges = result.edges;
    const n = xy.length / 2;
    for (let k = 0; k + 1 < edges.length; k += 2) {
      if (edges[k] >= n || edges[k + 1] >= n) continue;
      const a = 2 * edges[k];
      const b = 2 * edges[k + 1];
      ctx.moveTo(view.toScreenX(xy[a]), view.toScreenY(xy[a + 1]));
      ctx.lineTo(view.toScreenX(xy[b]), view.toScreenY(xy[b + 1]));
    }
    ctx.stroke();
    ctx.setLineDash([]);
  }
}
