// How long an algorithm is likely to take on n points, from the times measured in this
// session (each result reports its milliseconds in the core) and, for algorithms not run
// yet, the prior of its descriptor in the core's registry (AlgorithmInfo.cost), a
// conservative figure from the wasm benchmark. Used to ask before a slow run and to skip
// slow rows of the results table. No DOM.
import type { AlgorithmInfo, CostGrowth } from '../core/types';

/** Measured times are scaled up by this much before they are trusted for another size. */
export const safetyMargin = 1.5;
/** Measurements below this many points say more about overheads than growth. */
const minUsefulPoints = 200;
/** A quick run on a small drawing (the first call compiles the module's code, a few
 * hundred points cost nothing) is no guide to a much larger one: the prior is. A slow run
 * on a small drawing is (OTR takes seconds on a few hundred points). */
const smallSample = { points: 1_000, ms: 250, reach: 4 };

interface Sample {
  points: number;
  ms: number;
}

export class CostModel {
  /** The latest measurement per algorithm and size class (powers of two of n). */
  private readonly samples = new Map<string, Map<number, Sample>>();
  private readonly growth: Map<string, CostGrowth>;

  /** `algorithms`: the registry's list, whose descriptors give each one's growth. */
  constructor(algorithms: readonly AlgorithmInfo[]) {
    this.growth = new Map(algorithms.map((a) => [a.id, a.cost]));
  }

  /** Records a run's time in the core. */
  record(algorithm: string, points: number, ms: number): void {
    if (!(points > 0) || !(ms >= 0) || !Number.isFinite(ms)) return;
    let byClass = this.samples.get(algorithm);
    if (!byClass) this.samples.set(algorithm, (byClass = new Map<number, Sample>()));
    byClass.set(Math.round(Math.log2(points)), { points, ms });
  }

  /** Records a run cut short after `ms`: it would have taken at least that long, and at
   * least what was expected, so the estimate never drops because of it. */
  recordAtLeast(algorithm: string, points: number, ms: number): void {
    this.record(algorithm, points, Math.max(ms, this.estimate(algorithm, points)));
  }

  /** The expected time in milliseconds on `points` points: the measurement closest in
   * size scaled by the algorithm's growth (with the safety margin when it is
   * extrapolated), else the prior. Quick runs on small drawings only inform sizes up to
   * a few times theirs. */
  estimate(algorithm: string, points: number): number {
    const growth = this.growth.get(algorithm);
    // An algorithm the registry does not list costs nothing: the core refuses it at once.
    if (!growth || points <= 0) return 0;
    const scale = (n: number) => Math.pow(Math.max(n, minUsefulPoints), growth.exponent);
    const byClass = this.samples.get(algorithm);
    let best: Sample | null = null;
    let bestDistance = Infinity;
    for (const s of byClass?.values() ?? []) {
      const small = s.points < smallSample.points && s.ms < smallSample.ms;
      if (small && points > smallSample.reach * s.points) continue;
      const distance = Math.abs(Math.log(s.points / points));
      if (distance < bestDistance) {
        best = s;
        bestDistance = distance;
      }
    }
    if (!best) return growth.prior * scale(points);
    const ratio = scale(points) / scale(best.points);
    // Within a factor 1.25 of a measured size the measurement stands as it is.
    const margin = bestDistance <= Math.log(1.25) ? 1 : safetyMargin;
    return best.ms * ratio * margin;
  }
}

/** A duration for people: "0.4 s", "12 s", "3 min", "2 h". */
export function formatDuration(ms: number): string {
  const s = ms / 1000;
  if (s < 1) return `${s.toFixed(1)} s`;
  if (s < 90) return `${Math.round(s)} s`;
  if (s < 90 * 60) return `${Math.round(s / 60)} min`;
  return `${Math.round(s / 3600)} h`;
}
