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
  /** Grows on every edit of the drawing. */
  drawingVersion(): number;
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

/** The columns the table sorts by. */
export type SortKey =
  'name' | 'edges' | 'curves' | 'pieces' | 'ms' | 'exact' | 'f1' | 'hausdorff' | 'topology';

export interface TableSort {
  key: SortKey;
  direction: 'ascending' | 'descending';
}

/** A row's value in a column, or null when it has none (not run, skipped, no truth). */
function sortValue(row: ResultRow, key: SortKey): string | number | null {
  const { shape, score } = row;
  switch (key) {
    case 'name':
      return row.name.toLowerCase();
    case 'edges':
      return row.edges;
    case 'curves':
      return shape ? shape.closed + shape.open : null;
    case 'pieces':
      return shape ? shape.pieces : null;
    case 'ms':
      return row.ms;
    case 'exact':
      return score ? Number(score.exact) : null;
    case 'f1':
      return score ? score.f1 : null;
    case 'hausdorff':
      return score ? score.hausdorff : null;
    case 'topology':
      return score ? Number(score.topologyCorrect) : null;
  }
}

/** The rows in the order of `sort` (the registry's without one). Rows with no value in the
 * column go last either way; ties keep the registry's order. */
export function sortRows(rows: readonly ResultRow[], sort: TableSort | null): ResultRow[] {
  if (!sort) return [...rows];
  const sign = sort.direction === 'ascending' ? 1 : -1;
  const keyed = rows.map((row, index) => ({ row, index, value: sortValue(row, sort.key) }));
  keyed.sort((a, b) => {
    if (a.value === null || b.value === null) {
      return a.value === b.value ? a.index - b.index : a.value === null ? 1 : -1;
    }
    const order =
      typeof a.value === 'string' ? a.value.localeCompare(String(b.value)) : a.value - +b.value;
    return sign * order || a.index - b.index;
  });
  return keyed.map((k) => k.row);
}

/** The next sort on pressing a column's heading: ascending first, then each way in turn. */
export function nextSort(sort: TableSort | null, key: SortKey): TableSort {
  if (sort?.key === key) {
    return { key, direction: sort.direction === 'ascending' ? 'descending' : 'ascending' };
  }
  return { key, direction: 'ascending' };
}

/** One CSV field (RFC 4180): quoted when it holds a comma, a quote or a line break. */
function csvField(value: string | number | boolean | null): string {
  const text = value === null ? '' : String(value);
  return /[",\r\n]/.test(text) ? `"${text.replaceAll('"', '""')}"` : text;
}

/** The columns of the CSV export, with the numbers in full (not as the table rounds them). */
const csvColumns: [string, (row: ResultRow) => string | number | boolean | null][] = [
  ['algorithm', (r) => r.name],
  ['id', (r) => r.id],
  ['state', (r) => r.state],
  ['edges', (r) => r.edges],
  ['closed_curves', (r) => r.shape?.closed ?? null],
  ['open_curves', (r) => r.shape?.open ?? null],
  ['pieces', (r) => r.shape?.pieces ?? null],
  ['loops', (r) => r.shape?.loops ?? null],
  ['time_ms', (r) => r.ms],
  ['exact', (r) => r.score?.exact ?? null],
  ['f1', (r) => r.score?.f1 ?? null],
  ['hausdorff', (r) => r.score?.hausdorff ?? null],
  ['topology_correct', (r) => r.score?.topologyCorrect ?? null],
  ['note', (r) => r.note],
];

/** The table as CSV, its rows in the order given; fields a row has no value for are empty. */
export function resultsCsv(rows: readonly ResultRow[]): string {
  const lines = [csvColumns.map(([name]) => name).join(',')];
  for (const row of rows) lines.push(csvColumns.map(([, value]) => csvField(value(row))).join(','));
  return `${lines.join('\r\n')}\r\n`;
}
