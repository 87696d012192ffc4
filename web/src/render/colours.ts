// Colour classes of result curves, shared by both renderers and the live layer: closed
// curves cycle through the palette's cool colours, open ones through its warm colours.
import type { Reconstruction } from '../core/types';
import { unknownColour } from './liveEdges';
import type { Palette } from './theme';

/** Colours per kind (closed, open); class c < resultClasses is closed, the rest open. */
export const resultClasses = 6;

/** The palette slot of each polyline: closed and open ones cycle through their colours. */
export function polylineColours(r: Reconstruction): Uint8Array {
  const out = new Uint8Array(r.polylines.length);
  r.polylines.forEach((line, k) => {
    out[k] = line.closed ? k % resultClasses : resultClasses + (k % resultClasses);
  });
  return out;
}

/** The palette slot of each point's polyline (unknownColour for points on none). */
export function pointColours(r: Reconstruction, points: number): Uint8Array {
  const out = new Uint8Array(points).fill(unknownColour);
  const colours = polylineColours(r);
  r.polylines.forEach((line, k) => {
    for (const i of line.indices) if (i < points) out[i] = colours[k];
  });
  return out;
}

/** The CSS colour of a colour class (unknownColour: the first closed colour). */
export function resultColour(palette: Palette, c: number): string {
  if (c === unknownColour || c < resultClasses) {
    const k = c === unknownColour ? 0 : c;
    return palette.closed[k % palette.closed.length];
  }
  return palette.open[(c - resultClasses) % palette.open.length];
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
