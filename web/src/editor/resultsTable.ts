// The results table's logic: every algorithm of the registry run on the current drawing,
// one after another in the worker on a channel of its own, with its edges, curves, time
// and (with a truth) score. A change of the drawing or the parameters starts a new pass
// after a pause; the pass in progress stops at its next step and its request is
// superseded. Algorithms whose expected time at this size is too long are skipped with a
// note until run anyway. No DOM.
import type { Outcome, ReconstructionClient } from '../core/client';
import { RunQueue, type QueueTimers } from '../core/runQueue';
import type { AlgorithmInfo, Score } from '../core/types';
import { formatDuration, type CostModel } from './costModel';
import { formatCount } from '../model/format';
import { shapeOf, type ShapeCounts } from '../model/shape';

/** What the table reads of the editor. */
export interface TableSource {
  readonly algorithms: AlgorithmInfo[];
  readonly costs: CostModel;
  points(): Float64Array;
  truth(): Uint32Array | null;
  /** The enabled parameters of an algorithm as the editor keeps them. */
  params(algorithm: string): Record<string, number>;
}

export type TableTimers = QueueTimers;

export type RowState = 'waiting' | 'running' | 'done' | 'skipped' | 'failed';

export interface ResultRow {
  id: string;
  name: string;
  state: RowState;
  /** The figures are of an earlier drawing (a new pass has not reached this row yet). */
  stale: boolean;
  edges: number | null;
  /** Its curves (closed and open), pieces and loops, as the status bar counts them. */
  shape: ShapeCounts | null;
  /** Time in the core. */
  ms: number | null;
  score: Score | null;
  /** Why the row was skipped or failed. */
  note: string;
}

/** The table's channel on the worker client. */
export const tableChannel = 'table';

export interface TableOptions {
  /** Pause after the last change before a new pass. */
  debounceMs?: number;
  /** Algorithms expected to take longer than this at the drawing's size are skipped. */
  skipAboveMs?: number;
}

export class ResultsTableModel {
  readonly rows: ResultRow[];
  /** Called whenever a row changes. */
  onChange: (() => void) | null = null;

  private readonly source: TableSource;
  /** A pass is one generation of the queue: a newer pass supersedes it. */
  private readonly runs: RunQueue;
  private readonly debounceMs: number;
  private readonly skipAboveMs: number;
  private readonly forced = new Set<string>();
  private opened = false;

  constructor(
    client: ReconstructionClient,
    source: TableSource,
    timers: TableTimers,
    options: TableOptions = {},
  ) {
    this.runs = new RunQueue(client, tableChannel, undefined, timers);
    this.source = source;
    this.debounceMs = options.debounceMs ?? 400;
    this.skipAboveMs = options.skipAboveMs ?? 2_000;
    this.rows = source.algorithms.map((a) => ({
      id: a.id,
      name: a.name,
      state: 'waiting',
      stale: false,
      edges: null,
      shape: null,
      ms: null,
      score: null,
      note: '',
    }));
  }

  get isOpen(): boolean {
    return this.opened;
  }

  /** Starts following the drawing, with a pass at once. */
  open(): void {
    this.opened = true;
    this.runs.unschedule();
    void this.runPass();
  }

  /** Stops following the drawing; a pass in progress ends at its next step. */
  close(): void {
    this.opened = false;
    this.runs.unschedule();
    this.runs.supersede();
  }

  /** The drawing or parameters changed: the figures are stale; a pass follows shortly. */
  changed(): void {
    if (!this.opened) return;
    this.runs.supersede();
    for (const row of this.rows) row.stale = row.state === 'done' || row.stale;
    this.notify();
    this.runs.after(this.debounceMs, () => void this.runPass());
  }

  /** Runs a skipped algorithm on this and later drawings whatever its expected time. */
  runAnyway(id: string): void {
    this.forced.add(id);
    if (this.opened) {
      this.runs.unschedule();
      void this.runPass();
    }
  }

  private async runPass(): Promise<void> {
    this.runs.supersede();
    const pass = this.runs.ticket();
    const xy = this.source.points();
    const n = xy.length / 2;
    const truth = this.source.truth();
    for (const row of this.rows) {
      if (row.state !== 'done') row.state = 'waiting';
    }
    this.notify();
    for (const row of this.rows) {
      if (!pass.current()) return;
      const expected = this.source.costs.estimate(row.id, n);
      if (expected > this.skipAboveMs && !this.forced.has(row.id)) {
        this.set(row, {
          state: 'skipped',
          stale: false,
          edges: null,
          shape: null,
          ms: null,
          score: null,
          note: `skipped: about ${formatDuration(expected)} on ${formatCount(n)} points`,
        });
        continue;
      }
      this.set(row, { state: 'running' });
      let outcome: Outcome;
      try {
        outcome = await this.runs.run(
          pass,
          xy,
          { algorithm: row.id, params: this.source.params(row.id) },
          { truth },
        );
      } catch (error) {
        this.set(row, {
          state: 'failed',
          stale: false,
          note: error instanceof Error ? error.message : String(error),
        });
        continue;
      }
      if (outcome.status !== 'done') return;
      const r = outcome.result;
      this.source.costs.record(row.id, n, r.stats.milliseconds);
      this.set(row, {
        state: 'done',
        stale: false,
        edges: r.stats.edges,
        shape: shapeOf(r),
        ms: r.stats.milliseconds,
        score: await outcome.score.catch(() => null),
        note: r.warnings.join(' · '),
      });
    }
  }

  private set(row: ResultRow, values: Partial<ResultRow>): void {
    Object.assign(row, values);
    this.notify();
  }

  private notify(): void {
    this.onChange?.();
  }
}
