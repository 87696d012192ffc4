// Compare mode's overlay: the other side's curves drawn over the main canvas in a colour
// of their own, dashed, on a transparent 2D canvas (the main renderer is left as is).
import type { Reconstruction } from '../core/types';
import type { Viewport } from '../model/viewport';
import { Canvas2D } from './canvas2d';

/** The two sides' colours in overlay mode: left (A) blue, right (B) orange. */
export const sideColours: [string, string] = ['#2563eb', '#ea580c'];

export class CompareLayer extends Canvas2D {
  clear(): void {
    this.clearAll();
  }

  draw(result: Reconstruction | null, xy: Float64Array, view: Viewport, colour: string): void {
    this.clear();
    if (!result) return;
    this.useCssPixels();
    const ctx = this.ctx;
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
