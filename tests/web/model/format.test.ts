import { describe, expect, it } from 'vitest';
import type { Reconstruction, Score } from '../../../web/src/core/types';
import type { ShapeCounts } from '../../../web/src/model/shape';
import {
  describeForReader,
  describeResult,
  listedCurves,
  describeScore,
  formatCount,
  formatEdgeCounts,
  formatMilliseconds,
  countTerms,
  describeCountTerms,
  formatCurves,
  formatPieces,
  formatScore,
  formatStats,
} from '../../../web/src/model/format';

const score: Score = {
  exact: false,
  edges: 10,
  truthEdges: 12,
  matchedEdges: 9,
  precision: 0.9,
  recall: 0.75,
  f1: 0.8181818,
  hausdorff: 0.0123,
  rms: 0.004,
  curves: 2,
  truthCurves: 1,
  openEnds: 2,
  truthOpenEnds: 0,
  manifold: true,
  components: 2,
  truthComponents: 1,
  cycles: 0,
  truthCycles: 1,
  topologyCorrect: false,
  truthOutliers: 0,
  outliersLeftOut: 0,
  outlierPrecision: 1,
};

describe('status text', () => {
  it('reads like "120 points · 120 edges · 1 curve · 0.4 ms"', () => {
    expect(
      formatStats({ points: 120, edges: 120, curves: 1, milliseconds: 0.42, duplicatesMerged: 0 }),
    ).toBe('120 points · 120 edges · 1 curve · 0.4 ms');
  });

  it('uses singular and plural and groups thousands', () => {
    expect(
      formatStats({ points: 1, edges: 0, curves: 0, milliseconds: 0, duplicatesMerged: 0 }),
    ).toBe('1 point · 0 edges · 0 curves · 0.0 ms');
    expect(
      formatStats({
        points: 1_000_000,
        edges: 1_000_000,
        curves: 2,
        milliseconds: 2500,
        duplicatesMerged: 0,
      }),
    ).toBe('1,000,000 points · 1,000,000 edges · 2 curves · 2500 ms');
    expect(formatMilliseconds(12_345)).toBe('12.3 s');
  });

  it('groups thousands as toLocaleString does in English', () => {
    for (const n of [0, 7, 999, 1000, 12_345, 100_000, 999_999, 1_000_000, 1_234_567_890, -4321])
      expect(formatCount(n), String(n)).toBe(n.toLocaleString('en'));
  });

  it('shows a score as exact or not, F1 and Hausdorff as a share of the diagonal', () => {
    expect(formatScore(score)).toEqual({
      exact: '✗ not exact',
      topology: '✗ 2 pieces, 0 loops (truth 1 piece, 1 loop)',
      f1: 'F1 0.818',
      hausdorff: 'Hausdorff 1.23 %',
      outliers: null,
    });
    const right = { components: 1, cycles: 1, topologyCorrect: true };
    expect(formatScore({ ...score, ...right, exact: true, f1: 1, hausdorff: 0 })).toEqual({
      exact: '✓ exact',
      topology: '✓ 1 piece, 1 loop',
      f1: 'F1 1.000',
      hausdorff: 'Hausdorff 0.00 %',
      outliers: null,
    });
    const stray = { truthOutliers: 3, outlierPrecision: 1 };
    expect(formatScore({ ...score, ...stray, outliersLeftOut: 2 }).outliers).toBe(
      '✗ 2 of 3 outliers left out',
    );
    expect(formatScore({ ...score, ...stray, outliersLeftOut: 3 }).outliers).toBe(
      '✓ 3 of 3 outliers left out',
    );
    expect(describeScore({ ...score, ...stray, outliersLeftOut: 2 })).toMatch(
      /2 of the truth's 3 outliers .* left out/,
    );
    expect(formatScore({ ...score, hausdorff: 0.5 }).hausdorff).toBe('Hausdorff 50.0 %');
  });

  it('explains a score with edge counts, precision and recall, and topology', () => {
    const text = describeScore(score);
    expect(text).toContain('9 of 12 true edges found, 1 extra edge.');
    expect(text).toContain('Precision 0.900, recall 0.750.');
    expect(text).toContain('2 curves (truth 1), 2 open ends (truth 0)');
    expect(text).toContain(
      'Topology wrong: 2 pieces, 0 loops (truth 1 piece, 1 loop); a loop is an independent cycle.',
    );
    expect(describeScore({ ...score, manifold: false })).toMatch(/more than two edges/);
  });

  it('explains the distances and the outliers in full, exactly', () => {
    const lines = describeScore({
      ...score,
      truthOutliers: 4,
      outliersLeftOut: 3,
      outlierPrecision: 0.75,
    }).split('\n');
    expect(lines).toEqual([
      '9 of 12 true edges found, 1 extra edge.',
      'Precision 0.900, recall 0.750.',
      'Hausdorff 0.0123 and RMS 0.00400 of the bounding-box diagonal.',
      'Topology wrong: 2 pieces, 0 loops (truth 1 piece, 1 loop); a loop is an independent cycle.',
      '2 curves (truth 1), 2 open ends (truth 0).',
      "3 of the truth's 4 outliers (points on no true edge) left out; exactness and topology set them aside. Of the points left out, 75% are outliers.",
    ]);
    expect(describeScore({ ...score, topologyCorrect: true }).split('\n')).toHaveLength(5);
    expect(describeScore({ ...score, topologyCorrect: true })).toContain('Topology right:');
  });

  it('shows Hausdorff with two decimals below 10% and one from 10%', () => {
    expect(formatScore({ ...score, hausdorff: 0.0999 }).hausdorff).toBe('Hausdorff 9.99 %');
    expect(formatScore({ ...score, hausdorff: 0.1 }).hausdorff).toBe('Hausdorff 10.0 %');
  });

  it('counts the edges against the truth as the errors layer colours them', () => {
    expect(
      formatEdgeCounts({ ...score, matchedEdges: 1234, truthEdges: 2000, edges: 1300 }),
    ).toEqual({
      correct: '1,234 correct',
      missing: '766 missing',
      extra: '66 extra',
      precision: 'precision 0.900',
      recall: 'recall 0.750',
    });
  });
});

describe('time and counts', () => {
  it('switches from tenths of a millisecond to whole ones at 10 ms, and to seconds at 10 s', () => {
    expect(formatMilliseconds(9.96)).toBe('10.0 ms');
    expect(formatMilliseconds(9.94)).toBe('9.9 ms');
    expect(formatMilliseconds(10)).toBe('10 ms');
    expect(formatMilliseconds(9999.4)).toBe('9999 ms');
    expect(formatMilliseconds(10_000)).toBe('10.0 s');
    expect(formatMilliseconds(12_345)).toBe('12.3 s');
  });

  it('writes negative counts with one minus sign, and minus zero as 0', () => {
    expect(formatCount(-1)).toBe('-1');
    expect(formatCount(-1_234_567)).toBe('-1,234,567');
    expect(formatCount(-0)).toBe('0');
    expect(formatCount(-0.4)).toBe('0');
    expect(formatCount(123)).toBe('123');
  });
});

describe('describeResult', () => {
  // A triangle (0 1 2) and two segments (3 4, 5 6) over points 0..6.
  const base = {
    edges: Uint32Array.of(0, 1, 0, 2, 1, 2, 3, 4, 5, 6),
    stats: { points: 7, edges: 5, curves: 3, milliseconds: 1, duplicatesMerged: 0 },
    warnings: [] as string[],
  };
  const lines = [
    { closed: true, indices: Uint32Array.of(0, 1, 2) },
    { closed: false, indices: Uint32Array.of(3, 4) },
    { closed: false, indices: Uint32Array.of(5, 6) },
  ];

  it('says how many curves are closed and open, the pieces and loops, then duplicates, outliers and warnings', () => {
    // Points 7 and 8 are outliers left out, 9 and 10 merged copies: none is a piece.
    expect(
      describeResult(
        {
          ...base,
          polylines: lines,
          stats: { ...base.stats, points: 11, duplicatesMerged: 2 },
          outliers: Uint32Array.of(7, 8),
          warnings: ['auto: a warning'],
        },
        false,
      ),
    ).toBe(
      '1 closed, 2 open · 3 pieces, 1 loop · 2 duplicates merged · 2 outliers left out · auto: a warning',
    );
    expect(
      describeResult(
        { ...base, polylines: lines, stats: { ...base.stats, points: 8, duplicatesMerged: 1 } },
        false,
      ),
    ).toBe('1 closed, 2 open · 3 pieces, 1 loop · 1 duplicate merged');
  });

  it('says which pieces are not one curve: those that branch, and lone points', () => {
    // A figure eight through point 0 (two closed curves, one piece, two loops) and a
    // lone point 5.
    const eight = {
      ...base,
      edges: Uint32Array.of(0, 1, 0, 2, 0, 3, 0, 4, 1, 2, 3, 4),
      polylines: [
        { closed: true, indices: Uint32Array.of(0, 1, 2) },
        { closed: true, indices: Uint32Array.of(0, 3, 4) },
      ],
      stats: { ...base.stats, points: 6, edges: 6, curves: 2 },
    };
    expect(describeResult(eight, false)).toBe(
      '2 closed, 0 open · 2 pieces, 2 loops · 1 piece branches · 1 lone point',
    );
  });

  it('is empty for no curves and nothing to say, and notes a global algorithm', () => {
    const none = { ...base, edges: new Uint32Array(0), polylines: [] };
    expect(describeResult(none, false)).toBe('');
    expect(describeResult(none, true)).toBe('each edit recomputes in full');
    const triangle = {
      ...base,
      edges: Uint32Array.of(0, 1, 0, 2, 1, 2),
      polylines: lines.slice(0, 1),
      stats: { ...base.stats, points: 3 },
    };
    expect(describeResult(triangle, true)).toBe(
      '1 closed, 0 open · 1 piece, 1 loop · each edit recomputes in full',
    );
  });
});

describe('the counts are defined once', () => {
  it('explains curve, closed and open, piece and loop, in the order shown', () => {
    expect(countTerms.map((t) => t.term)).toEqual(['curve', 'closed, open', 'piece', 'loop']);
    const text = describeCountTerms();
    expect(text).toMatch(/^curve: .*junction/m);
    expect(text).toMatch(/^piece: .*connected component.*branches/m);
    expect(text).toMatch(/^loop: .*independent cycle.*edges − points \+ pieces/m);
  });

  it('words curves and pieces the same wherever they are shown', () => {
    expect(formatCurves({ curves: 23, closed: 6, open: 17 })).toBe('6 closed, 17 open');
    expect(formatPieces(1, 1)).toBe('1 piece, 1 loop');
    expect(formatPieces(12, 8)).toBe('12 pieces, 8 loops');
    // The score's topology uses the same words as the status bar.
    expect(formatScore({ ...score, components: 12, cycles: 8 }).topology).toBe(
      '✗ 12 pieces, 8 loops (truth 1 piece, 1 loop)',
    );
  });
});

describe('describeForReader', () => {
  const result = (polylines: { n: number; closed: boolean }[], extra: object = {}) =>
    ({
      edges: new Uint32Array(0),
      polylines: polylines.map((p) => ({ indices: new Uint32Array(p.n), closed: p.closed })),
      stats: {
        points: 120,
        edges: 0,
        curves: polylines.length,
        milliseconds: 1,
        duplicatesMerged: 0,
      },
      warnings: [],
      ...extra,
    }) as unknown as Reconstruction;
  const shape = { curves: 2, closed: 1, open: 1, pieces: 2, loops: 1 } as ShapeCounts;

  it('says what the algorithm made of the points in the counts’ words, then each curve', () => {
    const r = result([
      { n: 80, closed: true },
      { n: 1, closed: false },
    ]);
    expect(describeForReader('Auto', r, shape)).toBe(
      'Auto: 120 points, 2 curves (1 closed, 1 open), 2 pieces, 1 loop. Curve 1: closed, 80 points. Curve 2: open, 1 point.',
    );
  });

  it('says when there is no curve, and counts the outliers left out', () => {
    const r = result([], { outliers: Uint32Array.of(3, 4) });
    expect(describeForReader('Crust', r)).toBe(
      'Crust: 120 points, no curves, 2 outliers left out.',
    );
  });

  it('lists the first curves and counts the rest', () => {
    const r = result(Array.from({ length: listedCurves + 3 }, () => ({ n: 2, closed: false })));
    const text = describeForReader('Crust', r);
    expect(text).toContain(`Curve ${listedCurves}: open, 2 points.`);
    expect(text).not.toContain(`Curve ${listedCurves + 1}:`);
    expect(text.endsWith('And 3 more curves.')).toBe(true);
  });
});
