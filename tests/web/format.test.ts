import { describe, expect, it } from 'vitest';
import { compareWithTruth, formatMilliseconds, formatStats } from '../../web/src/ui/format';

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

  it('compares a result with the ground truth', () => {
    const truth = Uint32Array.of(0, 1, 1, 2, 0, 2);
    expect(compareWithTruth(Uint32Array.of(0, 1, 0, 2, 1, 2), truth)).toBe(
      'matches the ground truth',
    );
    expect(compareWithTruth(Uint32Array.of(0, 1, 1, 3), truth)).toBe(
      '1 of 3 true edges found, 1 extra edge',
    );
  });
});
