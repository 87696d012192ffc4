// Compare mode's overlay: the other side's curves drawn over the main canvas in a colour
// of their own, dashed, on a transparent 2D canvas (the main renderer is left as is).
import type { Reconstruction } from '../core/types';
import type { Viewport } from '../model/viewport';
import { Canvas2D } from './canvas2d';
import { strokePath, traceEdges } from './draw';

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
    strokePath(this.ctx, { colour, width: 2, dash: [6, 4], caps: 'round' }, (path) =>
      traceEdges(path, result.edges, xy, view),
    );
  }
}
