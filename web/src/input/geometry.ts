// Small geometric helpers for the tools, in screen space.
import { boundsOf, type Viewport } from '../model/viewport';

/** Even-odd test of (x, y) against a closed polygon given as flat [x0, y0, x1, y1, ...]. */
export function insidePolygon(polygon: ArrayLike<number>, x: number, y: number): boolean {
  let inside = false;
  const n = polygon.length / 2;
  for (let i = 0, j = n - 1; i < n; j = i++) {
    const xi = polygon[2 * i];
    const yi = polygon[2 * i + 1];
    const xj = polygon[2 * j];
    const yj = polygon[2 * j + 1];
    if (yi > y !== yj > y && x < ((xj - xi) * (y - yi)) / (yj - yi) + xi) inside = !inside;
  }
  return inside;
}

/** Indices of the points whose screen position lies inside the screen-space polygon. */
export function pointsInside(xy: Float64Array, view: Viewport, polygon: number[]): number[] {
  const box = polygon.length < 6 ? null : boundsOf(polygon);
  if (!box) return [];
  const { minX, minY, maxX, maxY } = box;
  const out: number[] = [];
  for (let i = 0; i < xy.length; i += 2) {
    const sx = view.toScreenX(xy[i]);
    const sy = view.toScreenY(xy[i + 1]);
    if (sx < minX || sx > maxX || sy < minY || sy > maxY) continue;
    if (insidePolygon(polygon, sx, sy)) out.push(i / 2);
  }
  return out;
}

/**
 * Lays points at an even `spacing` along a pointer path. `carry` is the distance already
 * travelled since the last laid point; returns the new points and the new carry.
 */
export function layAlong(
  from: [number, number],
  to: [number, number],
  spacing: number,
  carry: number,
): { points: [number, number][]; carry: number } {
  const dx = to[0] - from[0];
  const dy = to[1] - from[1];
  const length = Math.hypot(dx, dy);
  const points: [number, number][] = [];
  let travelled = spacing - carry;
  while (travelled <= length) {
    const f = travelled / length;
    points.push([from[0] + f * dx, from[1] + f * dy]);
    travelled += spacing;
  }
  return { points, carry: length - (travelled - spacing) };
}
