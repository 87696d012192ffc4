// What every 2D canvas the page draws on shares: the context, and a backing store kept at
// the CSS size times the device pixel ratio, so drawing code works in CSS pixels.
import { fitBackingStore } from './sceneRenderer';

export abstract class Canvas2D {
  readonly canvas: HTMLCanvasElement;
  protected readonly ctx: CanvasRenderingContext2D;
  /** Device pixels per CSS pixel, as the last resize set the backing store. */
  protected dpr = 1;

  constructor(canvas: HTMLCanvasElement) {
    this.canvas = canvas;
    const ctx = canvas.getContext('2d');
    if (!ctx) throw new Error('this browser has no 2D canvas');
    this.ctx = ctx;
  }

  /** Matches the backing store to the CSS size and device pixel ratio. */
  resize(cssWidth: number, cssHeight: number): void {
    this.dpr = fitBackingStore(this.canvas, cssWidth, cssHeight);
  }

  /** Clears the whole backing store to transparent. */
  protected clearAll(): void {
    this.ctx.setTransform(1, 0, 0, 1, 0, 0);
    this.ctx.clearRect(0, 0, this.canvas.width, this.canvas.height);
  }

  /** From here on, drawing coordinates are CSS pixels. */
  protected useCssPixels(): void {
    this.ctx.setTransform(this.dpr, 0, 0, this.dpr, 0, 0);
  }
}
