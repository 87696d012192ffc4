// The cost model that decides when to ask before a run and which rows of the results
// table to skip: priors for algorithms not run yet (from the registry's descriptors),
// measured times scaled by size.
import { describe, expect, it } from 'vitest';
import { builtAlgorithms } from '../../../web/src/core/builtAlgorithms';
import { CostModel, formatDuration, safetyMargin } from '../../../web/src/editor/costModel';

describe('CostModel', () => {
  it('expects OTR to take minutes on 100,000 points and auto well under a second', () => {
    const costs = new CostModel(builtAlgorithms);
    expect(costs.estimate('otr', 100_000)).toBeGreaterThan(60_000);
    expect(costs.estimate('auto', 100_000)).toBeLessThan(1_000);
    expect(costs.estimate('auto', 1_000_000)).toBeLessThan(4_000);
    // Super-linear: ten times the points cost OTR far more than ten times the time.
    expect(costs.estimate('otr', 10_000) / costs.estimate('otr', 1_000)).toBeGreaterThan(30);
    expect(costs.estimate('cncur', 0)).toBe(0);
  });

  it('takes a measurement at about its size as it is, and scales it with a margin', () => {
    const costs = new CostModel(builtAlgorithms);
    costs.record('crust', 10_000, 400);
    expect(costs.estimate('crust', 10_000)).toBe(400);
    expect(costs.estimate('crust', 11_000)).toBeCloseTo(400 * 1.1 ** 1.1, 6);
    expect(costs.estimate('crust', 40_000)).toBeCloseTo(400 * 4 ** 1.1 * safetyMargin, 6);
    // The nearest measurement in size wins.
    costs.record('crust', 100_000, 9_000);
    expect(costs.estimate('crust', 90_000)).toBeCloseTo(9_000 * 0.9 ** 1.1, 6);
    expect(costs.estimate('crust', 10_000)).toBe(400);
  });

  it('does not extrapolate a quick small run (the first call warms up) to a large drawing', () => {
    const costs = new CostModel(builtAlgorithms);
    const prior = costs.estimate('auto', 100_000);
    costs.record('auto', 210, 98);
    expect(costs.estimate('auto', 100_000)).toBe(prior);
    // A slow small run does count: OTR on a few hundred points.
    costs.record('otr', 210, 600);
    expect(costs.estimate('otr', 5_000)).toBeCloseTo(600 * (5_000 / 210) ** 2 * safetyMargin, 0);
  });

  it('never lowers the estimate for a run that was cut short', () => {
    const costs = new CostModel(builtAlgorithms);
    const expected = costs.estimate('otr', 100_000);
    costs.recordAtLeast('otr', 100_000, 3_000);
    expect(costs.estimate('otr', 100_000)).toBe(expected);
    costs.recordAtLeast('otr', 100_000, 2 * expected);
    expect(costs.estimate('otr', 100_000)).toBe(2 * expected);
  });

  it('ignores measurements that are not times', () => {
    const costs = new CostModel(builtAlgorithms);
    const prior = costs.estimate('sigdt', 5_000);
    costs.record('sigdt', 5_000, Number.NaN);
    costs.record('sigdt', 0, 10);
    costs.record('sigdt', 5_000, -1);
    expect(costs.estimate('sigdt', 5_000)).toBe(prior);
  });

  it('takes each prior from the registry, and no time for an id it does not list', () => {
    for (const a of builtAlgorithms) {
      const costs = new CostModel(builtAlgorithms);
      expect(costs.estimate(a.id, 10_000), a.id).toBeCloseTo(
        a.cost.prior * 10_000 ** a.cost.exponent,
        6,
      );
    }
    // The core refuses an unknown algorithm at once, so nothing is asked before its run.
    expect(new CostModel(builtAlgorithms).estimate('made-up', 1_000_000)).toBe(0);
  });

  it('formats durations for people', () => {
    expect(formatDuration(400)).toBe('0.4 s');
    expect(formatDuration(12_300)).toBe('12 s');
    expect(formatDuration(5 * 60_000)).toBe('5 min');
    expect(formatDuration(3 * 3_600_000)).toBe('3 h');
  });
});
