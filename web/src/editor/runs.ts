// The main reconstruction's runs: when they start (the edits of one event make one; while
// a stroke or drag goes on with the live session following, one waits for its end),
// whether they may (a run expected to take seconds is asked about first, from the cost
// model's estimate), and their cancel. A run is stale once the drawing or the options
// changed (the host's stamp); its answer is then dropped. No DOM.
import type { Outcome, ReconstructionClient, RequestOptions } from '../core/client';
import { RunQueue, type RunTicket } from '../core/runQueue';
import type { AlgorithmInfo, ReconstructOptions } from '../core/types';
import { plural } from '../model/format';
import { CostModel, formatDuration } from './costModel';

/** The main reconstruction as the status shows it: running (with Cancel), cancelled, or
 * not run because it would be slow and the person said no. */
export interface RunState {
  phase: 'idle' | 'running' | 'cancelled' | 'declined';
  /** What is on show is not the current drawing's and options' result. */
  stale: boolean;
  /** A stroke or drag is in progress (runs then are frequent and short-lived). */
  gesture: boolean;
  algorithm: string;
  name: string;
  points: number;
  /** Running: when it started, on the editor's clock. */
  startedAt: number;
  /** Cancelled: how long it ran. */
  ranMs: number;
  /** The cost model's expectation for this run. */
  estimateMs: number;
  /** The algorithm switched back to after a cancel or a "no", by name. */
  revertedTo: string | null;
}

/** Asked before a run expected to take seconds or more. */
export interface SlowRunQuestion {
  algorithm: string;
  name: string;
  points: number;
  estimateMs: number;
}

/** Runs expected to take at least this long are asked about first. */
export const slowRunMs = 4_000;

/** A run's input, taken when it starts. */
export interface RunJob {
  xy: Float64Array;
  options: ReconstructOptions;
  request: Omit<RequestOptions, 'channel'>;
}

/** What the runs need of the editor. */
export interface RunsHost {
  readonly algorithms: AlgorithmInfo[];
  /** The algorithm on show and the number of points. */
  algorithm(): string;
  points(): number;
  /** What runs are of now (the drawing's and options' versions): a change makes a run stale. */
  stamp(): string;
  /** A stroke or drag is in progress. */
  gesture(): boolean;
  /** Whether a run now waits for the end of the gesture (the live session shows the edits). */
  waitsForGesture(): boolean;
  /** Whether the result on show is the current one. */
  resultIsCurrent(): boolean;
  job(): RunJob;
  /** A run's result (the drawing and options are still the ones it ran on). */
  done(outcome: Extract<Outcome, { status: 'done' }>): void;
  failed(message: string): void;
  /** Switches back to an algorithm (after a cancel or a "no"). */
  setAlgorithm(id: string): void;
  showRun?(run: RunState): void;
  /** Asks whether to start a slow run; without it runs start unasked. */
  readonly confirmSlowRun?: (question: SlowRunQuestion) => Promise<boolean>;
  showMessage(text: string, kind: 'error' | 'note'): void;
  setStats(text: string): void;
}

export class Runs {
  /** Expected run times, from the times measured in this session. */
  readonly costs: CostModel;
  private readonly queue: RunQueue;
  /** The run in progress with its ticket, or null. */
  private running: { state: RunState; ticket: RunTicket } | null = null;
  /** A run was held back while a gesture goes on. */
  private deferred = false;
  /** The algorithm of the last completed run. */
  private lastAlgorithm: string | null = null;
  /** Per algorithm, the size up to which slow runs need not be asked about again. */
  private readonly approvals = new Map<string, number>();
  /** The slow-run question pending per algorithm, and the last in line. */
  private readonly asking = new Map<string, Promise<boolean>>();
  private dialogs: Promise<unknown> = Promise.resolve();

  constructor(
    client: ReconstructionClient,
    private readonly host: RunsHost,
    private readonly now: () => number,
  ) {
    this.costs = new CostModel(host.algorithms);
    this.queue = new RunQueue(client, 'main', () => host.stamp());
  }

  /** Asks for a run of what is on show (once per event, or once the gesture ends). */
  request(): void {
    this.deferred = this.host.waitsForGesture();
    if (this.deferred) return;
    this.queue.soon(() => void this.run());
  }

  /** A gesture ended: the run it held back starts. */
  gestureEnded(): void {
    if (this.deferred) this.request();
  }

  /** Stops the run in progress: the worker is restarted; the algorithm of the last
   * completed run comes back if it is another one. The next run of the cancelled one asks
   * first. */
  cancel(): void {
    const run = this.running;
    if (!run) return;
    this.running = null;
    this.queue.cancel(run.ticket);
    const state = run.state;
    const ranMs = this.now() - state.startedAt;
    this.costs.recordAtLeast(state.algorithm, state.points, ranMs);
    this.approvals.delete(state.algorithm);
    const back = this.revertTarget(state.algorithm);
    this.host.showRun?.({ ...state, phase: 'cancelled', ranMs, revertedTo: back?.name ?? null });
    const ran = `Cancelled ${state.name} after ${formatDuration(ranMs)}`;
    this.host.showMessage(back ? `${ran}; back to ${back.name}.` : `${ran}.`, 'note');
    if (back) this.host.setAlgorithm(back.id);
    // Nothing runs now: the counts say so, as the run status does, instead of the
    // "Reconstructing…" of the run just stopped.
    else this.host.setStats(`${plural(state.points, 'point')} · ${state.name} cancelled`);
  }

  /** Whether `algorithm` may run on `points` points without asking: it is expected to be
   * quick, or was approved (a yes, or a completed run at about this size). */
  approved(algorithm: string, points: number): boolean {
    if (!this.host.confirmSlowRun) return true;
    if (this.costs.estimate(algorithm, points) < slowRunMs) return true;
    const approved = this.approvals.get(algorithm);
    return approved !== undefined && points <= approved * 1.25;
  }

  /** Asks whether to run `algorithm` on `points` points (one question per algorithm at a
   * time, one dialog after another); a yes approves it at this size. */
  ask(algorithm: string, points: number): Promise<boolean> {
    const pending = this.asking.get(algorithm);
    if (pending) return pending;
    const question = this.dialogs
      .then(async () => {
        if (this.approved(algorithm, points)) return true;
        const run = this.state(algorithm, points);
        const yes = await this.host.confirmSlowRun!({
          algorithm,
          name: run.name,
          points,
          estimateMs: run.estimateMs,
        });
        if (yes) this.approvals.set(algorithm, points);
        return yes;
      })
      .finally(() => this.asking.delete(algorithm));
    this.asking.set(algorithm, question);
    this.dialogs = question.catch(() => false);
    return question;
  }

  /** Runs what is on show although it is expected to be slow (after a "no"). */
  runAnyway(): void {
    this.approvals.set(this.host.algorithm(), this.host.points());
    this.request();
  }

  private async run(): Promise<void> {
    const ticket = this.queue.ticket();
    if (!(await this.allow(ticket))) return;
    if (!ticket.current()) return;
    const job = this.host.job();
    const algorithm = job.options.algorithm;
    const points = job.xy.length / 2;
    const state: RunState = {
      ...this.state(algorithm, points),
      phase: 'running',
      stale: !this.host.resultIsCurrent(),
    };
    const run = { state, ticket };
    this.running = run;
    this.host.showRun?.(state);
    let outcome: Outcome;
    try {
      outcome = await this.queue.run(ticket, job.xy, job.options, job.request);
    } catch (error) {
      if (this.running === run) this.running = null;
      this.host.showRun?.({ ...state, phase: 'idle', stale: false });
      this.host.failed(error instanceof Error ? error.message : String(error));
      return;
    }
    if (outcome.status !== 'done') return;
    if (this.running === run) this.running = null;
    this.costs.record(algorithm, points, outcome.result.stats.milliseconds);
    this.approvals.set(algorithm, Math.max(points, this.approvals.get(algorithm) ?? 0));
    this.lastAlgorithm = algorithm;
    this.host.done(outcome);
    this.host.showRun?.({ ...state, phase: 'idle', stale: false });
  }

  /** Whether a run may start: at once when it is expected to be quick or was approved,
   * else once the person says yes. A "no" goes back to the last algorithm that completed,
   * if any. */
  private async allow(ticket: RunTicket): Promise<boolean> {
    const algorithm = this.host.algorithm();
    const points = this.host.points();
    if (this.approved(algorithm, points)) return true;
    // Runs that wait for the same question do not each handle its answer.
    const first = !this.asking.has(algorithm);
    const yes = await this.ask(algorithm, points);
    if (!yes && first) this.declined(algorithm, points);
    return yes && ticket.current();
  }

  private declined(algorithm: string, points: number): void {
    const run = this.state(algorithm, points);
    const back = this.revertTarget(algorithm);
    this.host.showRun?.({ ...run, phase: 'declined', stale: true, revertedTo: back?.name ?? null });
    const not = `${run.name} was not run: about ${formatDuration(run.estimateMs)} on ${plural(points, 'point')}`;
    this.host.showMessage(back ? `${not}; back to ${back.name}.` : `${not}.`, 'note');
    if (back) this.host.setAlgorithm(back.id);
    else this.host.setStats(`${plural(points, 'point')} · not run`);
  }

  /** The algorithm to go back to instead of `algorithm`: the last one that completed. */
  private revertTarget(algorithm: string): AlgorithmInfo | null {
    const back = this.lastAlgorithm;
    if (!back || back === algorithm) return null;
    return this.host.algorithms.find((a) => a.id === back) ?? null;
  }

  private state(algorithm: string, points: number): RunState {
    return {
      phase: 'idle',
      stale: false,
      gesture: this.host.gesture(),
      algorithm,
      name: this.host.algorithms.find((a) => a.id === algorithm)?.name ?? algorithm,
      points,
      startedAt: this.now(),
      ranMs: 0,
      estimateMs: this.costs.estimate(algorithm, points),
      revertedTo: null,
    };
  }
}
