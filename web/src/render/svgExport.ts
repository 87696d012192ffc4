// The curves (and the points) as an SVG file, drawn by the same tracing as the canvas: an
// SvgShapes is the PathContext that writes each subpath as an SVG element.
import type { Reconstruction } from '../core/types';
import { boundsOf } from '../model/viewport';
import { traceMarkers, tracePolyline, type PathContext, type Projection } from './draw';

/** A PathContext that writes SVG elements: a closed subpath as a polygon, an open one as
 * a polyline, a full circle as a circle and a rectangle as a rect, coordinates to two
 * decimals. take() hands out the elements written since the last call. */
export class SvgShapes implements PathContext {
  private elements: { tag: string; body: string }[] = [];
  /** The current subpath's points, as "x,y". */
  private points: string[] = [];

  moveTo(x: number, y: number): void {
    this.endSubpath();
    this.points.push(coordinates(x, y));
  }

  lineTo(x: number, y: number): void {
    this.points.push(coordinates(x, y));
  }

  closePath(): void {
    if (this.points.length > 0) this.write('polygon', `points="${this.points.join(' ')}"`);
    this.points = [];
  }

  /** Full circles only (all that the drawing module traces). */
  arc(x: number, y: number, radius: number, startAngle: number, endAngle: number): void {
    if (Math.abs(endAngle - startAngle) < 2 * Math.PI)
      throw new Error('SvgShapes writes full circles only');
    // A lone point before the circle only moved the pen to where the circle starts.
    if (this.points.length === 1) this.points = [];
    this.endSubpath();
    this.write('circle', `cx="${x.toFixed(2)}" cy="${y.toFixed(2)}" r="${radius}"`);
  }

  rect(x: number, y: number, width: number, height: number): void {
    this.endSubpath();
    const box = [x, y, width, height].map((v) => v.toFixed(2));
    this.write('rect', `x="${box[0]}" y="${box[1]}" width="${box[2]}" height="${box[3]}"`);
  }

  /** The elements written so far, each with `attributes` (such as a stroke) first. */
  take(attributes = ''): string[] {
    this.endSubpath();
    const lead = attributes ? ` ${attributes}` : '';
    const out = this.elements.map((e) => `<${e.tag}${lead} ${e.body}/>`);
    this.elements = [];
    return out;
  }

  private endSubpath(): void {
    if (this.points.length > 0) this.write('polyline', `points="${this.points.join(' ')}"`);
    this.points = [];
  }

  private write(tag: string, body: string): void {
    this.elements.push({ tag, body });
  }
}

function coordinates(x: number, y: number): string {
  return `${x.toFixed(2)},${y.toFixed(2)}`;
}

/** An SVG of the curves (and the points) with y pointing up, as in the app: scaled to
 * 1000 units on the longer side, with a 20 unit margin. */
export function exportSVG(
  xy: Float64Array,
  r: Reconstruction | null,
  colours: { closed: string; open: string; point: string },
): string {
  const { minX, minY, maxX, maxY } = boundsOf(xy) ?? { minX: 0, minY: 0, maxX: 1, maxY: 1 };
  const size = Math.max(maxX - minX, maxY - minY) || 1;
  const scale = 1000 / size;
  const pad = 20;
  const w = (maxX - minX) * scale + 2 * pad;
  const h = (maxY - minY) * scale + 2 * pad;
  const page: Projection = {
    toScreenX: (x) => (x - minX) * scale + pad,
    toScreenY: (y) => (maxY - y) * scale + pad,
  };
  const shapes = new SvgShapes();
  const out: string[] = [
    `<svg xmlns="http://www.w3.org/2000/svg" width="${w.toFixed(0)}" height="${h.toFixed(0)}" viewBox="0 0 ${w.toFixed(2)} ${h.toFixed(2)}">`,
    `<g fill="none" stroke-width="2" stroke-linejoin="round" stroke-linecap="round">`,
  ];
  for (const p of r?.polylines ?? []) {
    // Every vertex kept (no pixel to merge them on).
    tracePolyline(shapes, p.indices, p.closed, xy, page, 0);
    out.push(...shapes.take(`stroke="${p.closed ? colours.closed : colours.open}"`));
  }
  out.push('</g>', `<g fill="${colours.point}">`);
  traceMarkers(shapes, 'all', xy, page, { shape: 'disc', radius: 2 });
  out.push(...shapes.take(), '</g>', '</svg>');
  return out.join('\n') + '\n';
}
