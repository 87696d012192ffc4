// The canvas's palette, and the colour classes of result curves, shared by both renderers
// and the live layer: closed curves cycle through the palette's cool colours, open ones
// through its warm colours.
import type { Reconstruction } from '../core/types';
import { unknownColour } from './liveEdges';

/** The canvas's colours in one theme (render/theme.ts holds the light and the dark one). */
export interface Palette {
  background: string;
  /** The grid layer's lines, and its axes and their labels. */
  grid: string;
  axis: string;
  point: string;
  pointSelected: string;
  delaunay: string;
  voronoi: string;
  graph: string;
  proxy: string;
  truth: string;
  /** The errors layer: result edges in the truth, truth edges the result lacks (drawn
   * dashed), result edges the truth lacks. */
  errorCorrect: string;
  errorMissing: string;
  errorExtra: string;
  closed: string[];
  open: string[];
  openEnd: string;
  /** The rings around stray points the result left out. */
  outlier: string;
  lasso: string;
}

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
