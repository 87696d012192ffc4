// One curve of a result, looked at closely: its points, length, whether it is closed, and
// which rule made each of its ends, read from the result and from the stages the
// algorithm reported (auto's and the SIG's: leaf elimination, degree reduction and open
// ends; auto's repairs, noisy regions and outliers). Nothing here guesses a rule the
// stages do not show: without them an end is only "one edge" or "a junction". "Curve",
// "closed", "open", "end" and "junction" are shape.ts's. No DOM.
import type { Reconstruction, Stage } from '../core/types';
import { formatCount, plural } from './format';
import { curveEnds } from './shape';
import type { Viewport } from './viewport';

/** Which rule made an end of a curve. */
export type EndRule =
  /** Three or more edges, as degree reduction left them: curves meet here. */
  | 'junction'
  /** Three or more edges that a repair for crossing curves gave back or made. */
  | 'crossing'
  /** One edge: leaf elimination found no sample whose sphere of influence reaches it. */
  | 'open'
  /** One edge: the chord that cut off this last point was removed. */
  | 'capped'
  /** One edge, in a noisy region: the order along the denoised proxy ends here. */
  | 'noisy'
  /** The stages say nothing of it: one edge, or three or more. */
  | 'unknown';

export interface CurveEnd {
  /** The drawing's index of the end point. */
  point: number;
  /** Its edges in the result. */
  edges: number;
  rule: EndRule;
  /** Outliers left out that were Delaunay neighbours of this end. */
  outliersBeside: number[];
}

/** What closed a closed curve: the gap repair, the order along the proxy, or the clean
 * rule itself; null when the stages do not say. */
export type ClosedBy = 'gap' | 'noisy' | 'clean' | null;

export interface CurveReport {
  kind: 'curve';
  /** Its index among the result's polylines, and how many there are. */
  curve: number;
  curves: number;
  /** Its points (a closed curve's first point once). */
  indices: Uint32Array;
  length: number;
  closed: boolean;
  /** An open curve's two ends; none for a closed one. */
  ends: CurveEnd[];
  closedBy: ClosedBy;
  /** Edges of this curve that the gap repair made, as pairs of drawing indices. */
  gaps: [number, number][];
  /** How many of its points auto treated as noisy (ordered along the proxy). */
  noisy: number;
  /** Whether the result came with the stages that name the rules. */
  staged: boolean;
}

/** A point that auto left out as an outlier: on no curve. */
export interface OutlierReport {
  kind: 'outlier';
  point: number;
}

export type Inspection = CurveReport | OutlierReport;

/** Where a click landed on a curve: the curve and the edge (a, b) nearest to it. */
export interface CurveHit {
  curve: number;
  a: number;
  b: number;
}

type Polylines = Reconstruction['polylines'];

/** The edge of a curve nearest to (sx, sy) within `radius` CSS pixels, or null. */
export function curveAt(
  polylines: Polylines,
  xy: ArrayLike<number>,
  view: Pick<Viewport, 'toScreenX' | 'toScreenY'>,
  sx: number,
  sy: number,
  radius: number,
): CurveHit | null {
  let best: CurveHit | null = null;
  let bestD = radius * radius;
  polylines.forEach((line, curve) => {
    forEachEdge(line, (a, b) => {
      const d = squaredToSegment(
        sx,
        sy,
        view.toScreenX(xy[2 * a]),
        view.toScreenY(xy[2 * a + 1]),
        view.toScreenX(xy[2 * b]),
        view.toScreenY(xy[2 * b + 1]),
      );
      if (d <= bestD) {
        bestD = d;
        best = { curve, a, b };
      }
    });
  });
  return best;
}

/** The curve of a (new) result with the edge a–b, else one through point a, else -1. */
export function findCurve(polylines: Polylines, hit: Pick<CurveHit, 'a' | 'b'>): number {
  let through = -1;
  for (let k = 0; k < polylines.length; ++k) {
    let found = false;
    forEachEdge(polylines[k], (a, b) => {
      if ((a === hit.a && b === hit.b) || (a === hit.b && b === hit.a)) found = true;
    });
    if (found) return k;
    if (through < 0 && polylines[k].indices.includes(hit.a)) through = k;
  }
  return through;
}

/** Reads curve `curve` of `result` over the points `xy` (flat x, y). */
export function inspectCurve(
  result: Pick<Reconstruction, 'polylines' | 'edges' | 'outliers' | 'stages'>,
  xy: ArrayLike<number>,
  curve: number,
): CurveReport {
  const line = result.polylines[curve];
  const indices = line.indices;
  let length = 0;
  forEachEdge(line, (a, b) => {
    length += Math.hypot(xy[2 * b] - xy[2 * a], xy[2 * b + 1] - xy[2 * a + 1]);
  });
  const stages = new Map<string, Stage>((result.stages ?? []).map((s) => [s.id, s]));
  const staged = stages.has('leaves');
  const noisyAt = new CoordinateSet(stages.get('regions')?.points);
  let noisy = 0;
  for (const i of indices) if (noisyAt.has(xy[2 * i], xy[2 * i + 1])) ++noisy;
  const gaps = gapEdges(line, xy, stages.get('repairs'));
  const outliers = new Set(result.outliers ?? []);
  const delaunay = stages.get('delaunay');
  const ends = curveEnds(line).map((point): CurveEnd => {
    const edges = degree(result.edges, point);
    const beside =
      delaunay && outliers.size > 0
        ? neighbours(delaunay.edges, point).filter((v) => outliers.has(v))
        : [];
    return {
      point,
      edges,
      rule: staged
        ? endRule(point, edges, stages, noisyAt.has(xy[2 * point], xy[2 * point + 1]))
        : 'unknown',
      outliersBeside: beside.sort((p, q) => p - q),
    };
  });
  let closedBy: ClosedBy = null;
  if (line.closed && staged) {
    if (gaps.length > 0) closedBy = 'gap';
    else if (noisy === indices.length) closedBy = 'noisy';
    else closedBy = 'clean';
  }
  return {
    kind: 'curve',
    curve,
    curves: result.polylines.length,
    indices,
    length,
    closed: line.closed,
    ends,
    closedBy,
    gaps,
    noisy,
    staged,
  };
}

/** The rule that made an end with `edges` edges, from the stages of the clean rule. */
function endRule(
  point: number,
  edges: number,
  stages: ReadonlyMap<string, Stage>,
  noisy: boolean,
): EndRule {
  const at = (id: string) => {
    const stage = stages.get(id);
    return stage ? degree(stage.edges, point) : null;
  };
  if (edges >= 3) {
    const caps = at('caps');
    const crossings = at('crossings');
    const repairs = at('repairs');
    const repaired =
      (caps !== null && crossings !== null && crossings > caps) ||
      (crossings !== null && repairs !== null && repairs > crossings);
    return repaired ? 'crossing' : 'junction';
  }
  if (noisy) return 'noisy';
  const degrees = at('degrees');
  const caps = at('caps');
  if (degrees !== null && caps !== null && caps < degrees) return 'capped';
  const leaves = at('leaves');
  if (leaves !== null && leaves <= 1) return 'open';
  return 'unknown';
}

/** The curve's edges that the repairs stage marks as closed gaps (its points come in
 * pairs: the two ends of each gap). */
function gapEdges(
  line: Polylines[number],
  xy: ArrayLike<number>,
  repairs: Stage | undefined,
): [number, number][] {
  const marks = repairs?.points;
  if (!marks || marks.length < 4) return [];
  // Each marked end names the gaps it belongs to.
  const gapsAt = new CoordinateSet();
  for (let k = 0; 4 * k + 3 < marks.length; ++k) {
    gapsAt.add(marks[4 * k], marks[4 * k + 1], k);
    gapsAt.add(marks[4 * k + 2], marks[4 * k + 3], k);
  }
  const out: [number, number][] = [];
  forEachEdge(line, (a, b) => {
    const ofA = gapsAt.get(xy[2 * a], xy[2 * a + 1]);
    if (!ofA) return;
    const ofB = gapsAt.get(xy[2 * b], xy[2 * b + 1]);
    if (ofB && ofA.some((g) => ofB.includes(g))) out.push([Math.min(a, b), Math.max(a, b)]);
  });
  return out;
}

/** Calls `visit` with each edge of a polyline, a closed one's closing edge last. */
function forEachEdge(line: Polylines[number], visit: (a: number, b: number) => void): void {
  const ix = line.indices;
  for (let k = 0; k + 1 < ix.length; ++k) visit(ix[k], ix[k + 1]);
  if (line.closed && ix.length > 2) visit(ix[ix.length - 1], ix[0]);
}

/** How many of the flat pairs `edges` touch `v`. */
function degree(edges: Uint32Array, v: number): number {
  let n = 0;
  for (let k = 0; k < edges.length; ++k) if (edges[k] === v) ++n;
  return n;
}

function neighbours(edges: Uint32Array, v: number): number[] {
  const out: number[] = [];
  for (let k = 0; k + 1 < edges.length; k += 2) {
    if (edges[k] === v) out.push(edges[k + 1]);
    else if (edges[k + 1] === v) out.push(edges[k]);
  }
  return out;
}

function squaredToSegment(
  px: number,
  py: number,
  ax: number,
  ay: number,
  bx: number,
  by: number,
): number {
  const dx = bx - ax;
  const dy = by - ay;
  const span = dx * dx + dy * dy;
  const t = span > 0 ? Math.max(0, Math.min(1, ((px - ax) * dx + (py - ay) * dy) / span)) : 0;
  const ex = ax + t * dx - px;
  const ey = ay + t * dy - py;
  return ex * ex + ey * ey;
}

/** Exact coordinates, each with the tags added at it. A stage's points are samples'
 * coordinates as the caller gave them (the core scales by powers of two only), so they
 * match the drawing's exactly. */
class CoordinateSet {
  private readonly byX = new Map<number, Map<number, number[]>>();

  constructor(points?: Float64Array) {
    if (points)
      for (let i = 0; i + 1 < points.length; i += 2) this.add(points[i], points[i + 1], 0);
  }

  add(x: number, y: number, tag: number): void {
    let column = this.byX.get(x);
    if (!column) this.byX.set(x, (column = new Map<number, number[]>()));
    const tags = column.get(y);
    if (tags) tags.push(tag);
    else column.set(y, [tag]);
  }

  get(x: number, y: number): number[] | undefined {
    return this.byX.get(x)?.get(y);
  }

  has(x: number, y: number): boolean {
    return this.get(x, y) !== undefined;
  }
}

/** A length in at most four significant digits. */
function formatLength(length: number): string {
  return String(Number(length.toPrecision(4)));
}

const endWords: Record<EndRule, (edges: number) => string> = {
  junction: (edges) =>
    `a junction (${edges} edges): other curves meet it here, as degree reduction left them`,
  crossing: (edges) =>
    `a crossing (${edges} edges): a repair gave both crossing curves their pass through here`,
  open: () =>
    'an open end: its sphere of influence touches no further sample’s, so leaf elimination left it open',
  capped: () => 'an open end: the chord that cut off this last point was removed',
  noisy: () =>
    'the end of a noisy stretch: its samples were ordered along the denoised proxy, which ends here',
  unknown: (edges) => (edges >= 3 ? `a junction (${edges} edges)` : 'an open end (one edge)'),
};

const closedWords: Record<Exclude<ClosedBy, null>, string> = {
  gap: 'the gap repair closed it: both ends ran straight on into each other across a short gap',
  noisy: 'closed along the denoised proxy: all its samples lie in a noisy stretch',
  clean: 'the clean rule closed it: every point keeps two edges',
};

/** The inspection as lines of text: what the panel shows and a screen reader reads.
 * `pending`: the stages that name the rules were asked for and have not come yet. */
export function describeInspection(report: Inspection, pending = false): string[] {
  if (report.kind === 'outlier') {
    return [
      `Point ${formatCount(report.point)}: an outlier, left out`,
      'It lies further from every curve than the local spacing allows, so it is on no curve.',
    ];
  }
  const shape = report.closed ? 'closed' : 'open';
  const lines = [
    `Curve ${formatCount(report.curve + 1)} of ${formatCount(report.curves)}: ${shape}, ${plural(report.indices.length, 'point')}, length ${formatLength(report.length)}`,
  ];
  if (report.closed) {
    lines.push(report.closedBy ? `Closed: ${closedWords[report.closedBy]}.` : 'Closed: no ends.');
    for (const [a, b] of report.gaps) {
      lines.push(`Gap closed: the edge from point ${formatCount(a)} to ${formatCount(b)}.`);
    }
  }
  for (const end of report.ends) {
    let text = `End at point ${formatCount(end.point)}: ${endWords[end.rule](end.edges)}.`;
    if (end.outliersBeside.length > 0) {
      const list = end.outliersBeside.map(formatCount).join(', ');
      text += ` Beside it, ${end.outliersBeside.length === 1 ? 'point' : 'points'} ${list} ${end.outliersBeside.length === 1 ? 'was' : 'were'} left out as ${end.outliersBeside.length === 1 ? 'an outlier' : 'outliers'}.`;
    }
    lines.push(text);
  }
  if (report.noisy > 0 && report.closedBy !== 'noisy') {
    lines.push(
      `Noisy stretch: ${formatCount(report.noisy)} of its points were ordered along the denoised proxy.`,
    );
  }
  if (!report.staged) {
    lines.push(
      pending
        ? 'Asking the algorithm for its stages, to say which rule made each end…'
        : 'This algorithm’s stages do not say which rule made its ends.',
    );
  }
  return lines;
}
