// Text shown in the status bar, the score panel, the results table and the compare
// captions, and the one definition of the counts they share (see shape.ts): curves,
// closed and open, pieces and loops, with the words the About dialog and the tooltips use.
import type { Reconstruction, Score, Stats } from '../core/types';
import { shapeOf, type CurveCounts, type ShapeCounts } from './shape';

/** What each count means, in the order the About dialog explains them. */
export const countTerms: readonly { term: string; meaning: string }[] = [
  {
    term: 'curve',
    meaning:
      'A chain of edges through points that have two edges each. It ends where a point has one edge (an end) or three or more (a junction).',
  },
  {
    term: 'closed, open',
    meaning:
      'A closed curve comes back to its first point: a cycle, drawn in the closed colours. An open curve does not: it has two ends (ringed) or ends at junctions.',
  },
  {
    term: 'piece',
    meaning:
      'Points joined to each other by edges (a connected component of the edges). A point with no edge is a piece of its own, a lone point; outliers left out are not counted. A piece with no junction is one curve, open or closed; a piece with a junction branches: several curves meet there, so there are more curves than pieces.',
  },
  {
    term: 'loop',
    meaning:
      'An independent cycle: the edges that could be cut without splitting a piece, edges − points + pieces. A closed curve is one loop; a figure eight is one piece with two loops, and three curves between two junctions.',
  },
];

/** The counts' meanings as lines of text (for tooltips). */
export function describeCountTerms(): string {
  return countTerms.map((t) => `${t.term}: ${t.meaning}`).join('\n');
}

/** "6 closed, 17 open": a result's curves, everywhere they are shown. */
export function formatCurves(c: CurveCounts): string {
  return `${formatCount(c.closed)} closed, ${formatCount(c.open)} open`;
}

/** "12 pieces, 8 loops", everywhere pieces and loops are shown. */
export function formatPieces(pieces: number, loops: number): string {
  return `${plural(pieces, 'piece')}, ${plural(loops, 'loop')}`;
}

/** What sets pieces apart from curves, e.g. ["5 pieces branch", "2 lone points"]; empty
 * when every piece is one curve. */
export function describePieces(c: ShapeCounts): string[] {
  const out: string[] = [];
  if (c.branching > 0)
    out.push(`${plural(c.branching, 'piece')} ${c.branching === 1 ? 'branches' : 'branch'}`);
  if (c.lonePoints > 0) out.push(plural(c.lonePoints, 'lone point'));
  return out;
}

/** An integer with thousands separators, as "1,000,000". Written out rather than with
 * toLocaleString, whose first call loads the locale data: tens of milliseconds of the
 * page's first status line. */
export function formatCount(n: number): string {
  const digits = String(Math.abs(Math.trunc(n)));
  let out = '';
  for (let end = digits.length; end > 0; end -= 3)
    out = (end > 3 ? ',' : '') + digits.slice(Math.max(0, end - 3), end) + out;
  return (n < 0 && digits !== '0' ? '-' : '') + out;
}

export function plural(count: number, one: string, many = `${one}s`): string {
  return `${formatCount(count)} ${count === 1 ? one : many}`;
}

export function formatMilliseconds(ms: number): string {
  if (ms < 10) return `${ms.toFixed(1)} ms`;
  if (ms < 10_000) return `${Math.round(ms)} ms`;
  return `${(ms / 1000).toFixed(1)} s`;
}

/** e.g. "120 points · 120 edges · 1 curve · 0.4 ms" */
export function formatStats(stats: Stats): string {
  return [
    plural(stats.points, 'point'),
    plural(stats.edges, 'edge'),
    plural(stats.curves, 'curve'),
    formatMilliseconds(stats.milliseconds),
  ].join(' · ');
}

/** The status bar's detail on a result: its curves, pieces and loops (and which pieces
 * are not one curve), merged duplicates, outliers left out and warnings, and whether each
 * edit recomputes in full (a global algorithm). */
export function describeResult(
  r: Reconstruction,
  recomputesInFull: boolean,
  shape: ShapeCounts = shapeOf(r),
): string {
  const parts: string[] = [];
  if (r.polylines.length > 0) {
    parts.push(formatCurves(shape), formatPieces(shape.pieces, shape.loops));
    parts.push(...describePieces(shape));
  }
  if (r.stats.duplicatesMerged > 0) {
    parts.push(`${plural(r.stats.duplicatesMerged, 'duplicate')} merged`);
  }
  if (r.outliers?.length) parts.push(`${plural(r.outliers.length, 'outlier')} left out`);
  parts.push(...r.warnings);
  if (recomputesInFull) parts.push('each edit recomputes in full');
  return parts.join(' · ');
}

/** Curves the text alternative lists one by one; past this it counts the rest. */
export const listedCurves = 12;

/** The drawing's text alternative, for screen readers: what `algorithm` made of the
 * points, in the counts' own words, then each curve with its points, e.g. "Auto: 120
 * points, 2 curves (1 closed, 1 open), 1 piece, 1 loop. Curve 1: closed, 80 points.
 * Curve 2: open, 40 points." */
export function describeForReader(
  algorithm: string,
  r: Reconstruction,
  shape: ShapeCounts = shapeOf(r),
): string {
  const counts = [plural(r.stats.points, 'point')];
  if (r.polylines.length === 0) counts.push('no curves');
  else {
    counts.push(
      `${plural(shape.curves, 'curve')} (${formatCurves(shape)})`,
      formatPieces(shape.pieces, shape.loops),
    );
  }
  if (r.outliers?.length) counts.push(`${plural(r.outliers.length, 'outlier')} left out`);
  const sentences = [`${algorithm}: ${counts.join(', ')}.`];
  r.polylines.slice(0, listedCurves).forEach((line, k) => {
    const kind = line.closed ? 'closed' : 'open';
    sentences.push(`Curve ${k + 1}: ${kind}, ${plural(line.indices.length, 'point')}.`);
  });
  const rest = r.polylines.length - listedCurves;
  if (rest > 0) sentences.push(`And ${plural(rest, 'more curve')}.`);
  return sentences.join(' ');
}

/** The score panel's figures: edge F1 to three decimals, Hausdorff as a percentage of
 * the bounding-box diagonal. */
export function formatScore(score: Score): {
  exact: string;
  topology: string;
  f1: string;
  hausdorff: string;
  /** Null when the truth has no outliers. */
  outliers: string | null;
} {
  const percent = score.hausdorff * 100;
  const shape = formatPieces(score.components, score.cycles);
  return {
    exact: score.exact ? '✓ exact' : '✗ not exact',
    topology: score.topologyCorrect
      ? `✓ ${shape}`
      : `✗ ${shape} (truth ${formatPieces(score.truthComponents, score.truthCycles)})`,
    f1: `F1 ${score.f1.toFixed(3)}`,
    hausdorff: `Hausdorff ${percent < 10 ? percent.toFixed(2) : percent.toFixed(1)} %`,
    outliers:
      score.truthOutliers > 0
        ? `${score.outliersLeftOut === score.truthOutliers ? '✓' : '✗'} ${formatCount(score.outliersLeftOut)} of ${plural(score.truthOutliers, 'outlier')} left out`
        : null,
  };
}

/** The longer account behind the panel (its tooltip). */
export function describeScore(score: Score): string {
  const lines = [
    `${formatCount(score.matchedEdges)} of ${plural(score.truthEdges, 'true edge')} found, ${plural(score.edges - score.matchedEdges, 'extra edge')}.`,
    `Precision ${score.precision.toFixed(3)}, recall ${score.recall.toFixed(3)}.`,
    `Hausdorff ${score.hausdorff.toPrecision(3)} and RMS ${score.rms.toPrecision(3)} of the bounding-box diagonal.`,
    `Topology ${score.topologyCorrect ? 'right' : 'wrong'}: ${formatPieces(score.components, score.cycles)} (truth ${formatPieces(score.truthComponents, score.truthCycles)}); a loop is an independent cycle.`,
    `${plural(score.curves, 'curve')} (truth ${score.truthCurves}), ${plural(score.openEnds, 'open end')} (truth ${score.truthOpenEnds})${score.manifold ? '' : ', some points with more than two edges'}.`,
  ];
  if (score.truthOutliers > 0)
    lines.push(
      `${formatCount(score.outliersLeftOut)} of the truth's ${plural(score.truthOutliers, 'outlier')} (points on no true edge) left out; exactness and topology set them aside. Of the points left out, ${(100 * score.outlierPrecision).toFixed(0)}% are outliers.`,
    );
  return lines.join('\n');
}

/** The score panel's edge counts against the truth (what the errors layer colours) and
 * precision and recall, as text. */
export function formatEdgeCounts(score: Score): {
  correct: string;
  missing: string;
  extra: string;
  precision: string;
  recall: string;
} {
  return {
    correct: `${formatCount(score.matchedEdges)} correct`,
    missing: `${formatCount(score.truthEdges - score.matchedEdges)} missing`,
    extra: `${formatCount(score.edges - score.matchedEdges)} extra`,
    precision: `precision ${score.precision.toFixed(3)}`,
    recall: `recall ${score.recall.toFixed(3)}`,
  };
}

/** A noise level, σ as a share of the bounding-box diagonal: "σ 0.3 %", "σ 1 %". */
export function formatNoise(sigma: number): string {
  return `σ ${Number((sigma * 100).toPrecision(2))} %`;
}

/** A benchmark case's gallery label in full: its shape, then its sampling and noise level
 * (so the three noise levels of a shape differ on screen), and a title with the rest. */
export function describeCase(c: {
  name: string;
  shape: string;
  sampling: string;
  noise: number;
  xy: Float64Array;
  outliers?: Uint32Array;
}): { shape: string; detail: string; title: string } {
  const detail = c.noise > 0 ? `${c.sampling} · ${formatNoise(c.noise)}` : c.sampling;
  const parts = [plural(c.xy.length / 2, 'point')];
  if (c.noise > 0) parts.push(`gaussian noise ${formatNoise(c.noise)} of the diagonal`);
  if (c.outliers?.length) parts.push(plural(c.outliers.length, 'outlier'));
  return { shape: c.shape, detail, title: `${c.name}: ${parts.join(', ')}` };
}
