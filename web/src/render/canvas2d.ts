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
