// A parameter sweep: one algorithm run on the current drawing at evenly spaced values of
// one of its parameters, each with its counts and (with a truth) its score, for the
// results table's small plot. The range is checked against the parameter's descriptor
// (its minimum and maximum in the registry); the runs go one after another through a run
// queue on a channel of their own, so that a new sweep, or a change of the drawing,
// supersedes the one in progress. No DOM.
import type { ReconstructionClient } from '../core/client';
import { RunQueue, type QueueTimers } from '../core/runQueue';
import type { AlgorithmInfo, ParamInfo, Score } from '../core/types';
import { shapeOf, type ShapeCounts } from '../model/shape';
import type { TableSource } from './resultsTable';

/** The sweep's channel on the worker client. */
export const sweepChannel = 'sweep';

/** Fewest and most values a sweep takes. */
export const sweepLimits = { minValues: 2, maxValues: 25, defaultValues: 9 };

export interface SweepRange {
  algorithm: string;
  param: string;
  from: number;
  to: number;
  /** How many values, both ends included. */
  count: number;
}

export interface SweepPoint {
  value: number;
  state: 'waiting' | 'running' | 'done' | 'failed';
  edges: number | null;
  shape: ShapeCounts | null;
  ms: number | null;
  score: Score | null;
  note: string;
}

/** What a sweep can plot against the parameter, and how each reads from a point. */
export const sweepMeasures = {
  f1: { label: 'Edge F1', needsTruth: true, of: (p: SweepPoint) => p.score?.f1 ?? null },
  hausdorff: {
    label: 'Hausdorff (share of the diagonal)',
    needsTruth: true,
    of: (p: SweepPoint) => p.score?.hausdorff ?? null,
  },
  curves: {
    label: 'Curves',
    needsTruth: false,
    of: (p: SweepPoint) => (p.shape ? p.shape.closed + p.shape.open : null),
  },
  edges: { label: 'Edges', needsTruth: false, of: (p: SweepPoint) => p.edges },
  ms: { label: 'Time (ms)', needsTruth: false, of: (p: SweepPoint) => p.ms },
} as const;

export type SweepMeasure = keyof typeof sweepMeasures;

/** The algorithms a sweep can vary: those with a parameter. */
export function sweepable(algorithms: readonly AlgorithmInfo[]): AlgorithmInfo[] {
  return algorithms.filter((a) => a.params.length > 0);
}

/** The range a sweep of `p` starts with: the whole of its descriptor's. */
export function defaultRange(info: AlgorithmInfo, p: ParamInfo): SweepRange {
  return {
    algorithm: info.id,
    param: p.name,
    from: p.min,
    to: p.max,
    count: sweepLimits.defaultValues,
  };
}

/** What is wrong with a range, naming the field, or null when it can be swept. */
export function rangeProblem(
  algorithms: readonly AlgorithmInfo[],
  range: SweepRange,
): string | null {
  const info = algorithms.find((a) => a.id === range.algorithm);
  if (!info) return `The algorithm “${range.algorithm}” is not in the registry.`;
  const p = info.params.find((q) => q.name === range.param);
  if (!p) return `${info.name} has no parameter “${range.param}”.`;
  for (const [field, value] of [
    ['From', range.from],
    ['To', range.to],
  ] as const) {
    if (!Number.isFinite(value)) return `${field} is not a number.`;
    if (value < p.min || value > p.max) {
      return `${field} (${value}) lies outside ${p.label}’s range, ${p.min} to ${p.max}.`;
    }
  }
  if (!(range.from < range.to)) return 'From must be less than To.';
  const { minValues, maxValues } = sweepLimits;
  if (!Number.isInteger(range.count) || range.count < minValues || range.count > maxValues) {
    return `Values must be a whole number from ${minValues} to ${maxValues}.`;
  }
  return null;
}

/** The values of a range, evenly spaced with both ends included (rounded to 12 digits, so
 * that 1 to 3 in 5 reads 1, 1.5, 2, 2.5, 3). */
export function sweepValues(range: SweepRange): number[] {
  const step = (range.to - range.from) / (range.count - 1);
  return Array.from({ length: range.count }, (_, k) =>
    k === range.count - 1 ? range.to : Number((range.from + k * step).toPrecision(12)),
  );
}

export class ParameterSweep {
  /** The range of the sweep on show, or null before the first. */
  range: SweepRange | null = null;
  points: SweepPoint[] = [];
  /** The drawing changed since these points were run. */
  stale = false;
  /** Called whenever a point or the range changes. */
  onChange: (() => void) | null = null;

  private readonly runs: RunQueue;
  /** What the points on show were run on: the drawing's version and the other parameters. */
  private ranOn = '';

  constructor(
    client: ReconstructionClient,
    private readonly source: Pick<
      TableSource,
      'algorithms' | 'points' | 'truth' | 'params' | 'drawingVersion'
    >,
    timers: QueueTimers | null = null,
  ) {
    this.runs = new RunQueue(client, sweepChannel, undefined, timers);
  }

  get running(): boolean {
    return this.points.some((p) => p.state === 'running' || p.state === 'waiting');
  }

  /** Runs the range (checked first: a bad one throws, naming the field, and changes
   * nothing); the sweep in progress is superseded. */
  async run(range: SweepRange): Promise<void> {
    const problem = rangeProblem(this.source.algorithms, range);
    if (problem) throw new Error(problem);
    this.runs.supersede();
    const ticket = this.runs.ticket();
    this.range = { ...range };
    this.stale = false;
    this.points = sweepValues(range).map((value) => ({
      value,
      state: 'waiting',
      edges: null,
      shape: null,
      ms: null,
      score: null,
      note: '',
    }));
    this.notify();
    const xy = this.source.points();
    const truth = this.source.truth();
    // The other parameters as the editor keeps them for this algorithm.
    const base = this.source.params(range.algorithm);
    this.ranOn = this.inputs(range.algorithm);
    for (const point of this.points) {
      if (!ticket.current()) return;
      point.state = 'running';
      this.notify();
      try {
        const outcome = await this.runs.run(
          ticket,
          xy,
          { algorithm: range.algorithm, params: { ...base, [range.param]: point.value } },
          { truth },
        );
        if (outcome.status !== 'done') return;
        const r = outcome.result;
        Object.assign(point, {
          state: 'done',
          edges: r.stats.edges,
          shape: shapeOf(r),
          ms: r.stats.milliseconds,
          score: await outcome.score.catch(() => null),
          note: r.warnings.join(' · '),
        });
      } catch (error) {
        Object.assign(point, {
          state: 'failed',
          note: error instanceof Error ? error.message : String(error),
        });
      }
      this.notify();
    }
  }

  /** The drawing or the options changed: the sweep in progress stops, the points on show
   * are of an earlier drawing. */
  changed(): void {
    // A change of neither the drawing nor the swept algorithm's parameters (another
    // algorithm picked) leaves the sweep as it is.
    if (!this.range || this.inputs(this.range.algorithm) === this.ranOn) return;
    this.runs.supersede();
    for (const p of this.points) {
      if (p.state === 'waiting' || p.state === 'running') {
        Object.assign(p, { state: 'failed', note: 'stopped: the drawing changed' });
      }
    }
    this.stale = true;
    this.notify();
  }

  private inputs(algorithm: string): string {
    return `${this.source.drawingVersion()} ${JSON.stringify(this.source.params(algorithm))}`;
  }

  /** Stops the sweep (the table closed). */
  stop(): void {
    this.runs.supersede();
  }

  private notify(): void {
    this.onChange?.();
  }
}
