// The curve being inspected: which one (by an edge of it, so that a new result of the
// same points finds it again), what it is, and whether the runs must ask for stages to
// say which rule made its ends. An edit that renumbers the points ends the inspection; a
// move keeps it, and the next result updates it. No DOM.
import type { Reconstruction } from '../core/types';
import {
  curveAt,
  describeInspection,
  findCurve,
  inspectCurve,
  type Inspection,
} from '../model/curveInspection';
import type { Viewport } from '../model/viewport';
import type { DrawingChange } from './drawing';

/** Hit radius for picking a curve or an outlier, in CSS pixels (the tools' for points). */
const pickRadius = 12;

export interface InspectorHost {
  /** The result on show while it is the current drawing's, else null. */
  fresh(): Reconstruction | null;
  /** The drawing's points, flat x, y. */
  points(): Float64Array;
  readonly viewport: Pick<Viewport, 'toScreenX' | 'toScreenY'>;
  /** Asks for a run that reports stages (the result on show has none). */
  requestStages(): void;
  /** Shows the inspection as lines of text, or hides it (null). */
  show(lines: string[] | null): void;
  requestDraw(): void;
}

type Target = { kind: 'curve'; a: number; b: number } | { kind: 'outlier'; point: number };

export class CurveInspector {
  /** What is inspected, or null. */
  report: Inspection | null = null;
  private target: Target | null = null;
  /** Stages were asked for and have not come yet. */
  private awaiting = false;

  constructor(private readonly host: InspectorHost) {}

  /** Whether the runs should report stages: while something is inspected. */
  get wantsStages(): boolean {
    return this.target !== null;
  }

  /** Inspects the curve (or the outlier) at (sx, sy), CSS pixels, of the result on show;
   * a click on neither ends the inspection. Returns whether something was found. */
  inspectAt(sx: number, sy: number): boolean {
    const result = this.host.fresh();
    const xy = this.host.points();
    const view = this.host.viewport;
    const hit = result ? curveAt(result.polylines, xy, view, sx, sy, pickRadius) : null;
    let target: Target | null = hit ? { kind: 'curve', a: hit.a, b: hit.b } : null;
    if (!target && result?.outliers) {
      let bestD = pickRadius * pickRadius;
      for (const i of result.outliers) {
        const d = (view.toScreenX(xy[2 * i]) - sx) ** 2 + (view.toScreenY(xy[2 * i + 1]) - sy) ** 2;
        if (d <= bestD) {
          bestD = d;
          target = { kind: 'outlier', point: i };
        }
      }
    }
    if (!target || !result) {
      this.close();
      return false;
    }
    this.target = target;
    this.awaiting = !result.stages;
    if (this.awaiting) this.host.requestStages();
    this.update(result);
    return true;
  }

  close(): void {
    if (!this.target && !this.report) return;
    this.target = null;
    this.report = null;
    this.awaiting = false;
    this.host.show(null);
    this.host.requestDraw();
  }

  /** A new result is on show: read the inspected curve from it. */
  resultArrived(result: Reconstruction): void {
    if (!this.target) return;
    if (result.stages) this.awaiting = false;
    this.update(result);
  }

  /** The drawing changed: after anything but a move the indices name other points. */
  drawingChanged(change: DrawingChange): void {
    if (change.kind !== 'move' && change.kind !== 'moveMany') this.close();
  }

  private update(result: Reconstruction): void {
    const target = this.target!;
    let report: Inspection | null = null;
    if (target.kind === 'outlier') {
      if (result.outliers?.includes(target.point)) report = target;
    } else {
      const curve = findCurve(result.polylines, target);
      if (curve >= 0) {
        report = inspectCurve(result, this.host.points(), curve);
        // Follow the curve as it is now, so that the next result finds it by its own edge.
        const ix = report.indices;
        if (!hasEdge(ix, report.closed, target.a, target.b)) {
          this.target = { kind: 'curve', a: ix[0], b: ix[1] };
        }
      }
    }
    if (!report) return this.close();
    this.report = report;
    this.host.show(describeInspection(report, this.awaiting));
    this.host.requestDraw();
  }
}

function hasEdge(ix: Uint32Array, closed: boolean, a: number, b: number): boolean {
  for (let k = 0; k + 1 < ix.length; ++k) {
    if ((ix[k] === a && ix[k + 1] === b) || (ix[k] === b && ix[k + 1] === a)) return true;
  }
  const last = ix[ix.length - 1];
  return closed && ((last === a && ix[0] === b) || (last === b && ix[0] === a));
}
