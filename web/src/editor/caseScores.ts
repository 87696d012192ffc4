// The gallery's score for each benchmark case under the current algorithm: computed on
// request, one case at a time (the worker's other work goes first), kept per algorithm
// and parameters, and superseded when they change: answers for the old options are
// dropped and the cases asked for again are scored under the new ones. The cases run on a
// channel of their own, so they never supersede the drawing's run.
import type { ReconstructionClient } from '../core/client';
import { RunQueue } from '../core/runQueue';
import type { DatasetCase, ReconstructOptions, Score } from '../core/types';

export const galleryChannel = 'gallery';

export class CaseScores {
  /** Called with each case's score (or error message) under the current options. */
  onScore: ((name: string, result: Score | string) => void) | null = null;

  private options: ReconstructOptions | null = null;
  private key = '';
  private readonly done = new Map<string, Map<string, Score | string>>();
  private readonly queue: DatasetCase[] = [];
  private readonly queued = new Set<string>();
  private running: string | null = null;
  /** The options' generations: a change of options supersedes the case running. */
  private readonly runs: RunQueue;

  constructor(client: ReconstructionClient) {
    this.runs = new RunQueue(client, galleryChannel);
  }

  /** The options cases are scored under. A change drops the work queued for the old ones. */
  setOptions(options: ReconstructOptions): void {
    const key = optionsKey(options);
    if (key === this.key) return;
    this.key = key;
    this.options = { algorithm: options.algorithm, params: { ...(options.params ?? {}) } };
    this.runs.supersede();
    this.queue.length = 0;
    this.queued.clear();
    this.running = null;
  }

  /** The case's score under the current options, if known. */
  get(name: string): Score | string | undefined {
    return this.done.get(this.key)?.get(name);
  }

  /** Asks for a case's score (it is reported through onScore, at once when known). */
  want(c: DatasetCase): void {
    const known = this.get(c.name);
    if (known !== undefined) {
      this.onScore?.(c.name, known);
      return;
    }
    if (this.queued.has(c.name) || this.running === c.name) return;
    this.queued.add(c.name);
    this.queue.push(c);
    this.pump();
  }

  /** Drops the cases asked for but not started (e.g. the gallery closed). */
  clearQueue(): void {
    this.queue.length = 0;
    this.queued.clear();
  }

  /** Whether a case is being scored or waits for it. */
  get busy(): boolean {
    return this.running !== null || this.queue.length > 0;
  }

  private pump(): void {
    if (this.running !== null || !this.options) return;
    const c = this.queue.shift();
    if (!c) return;
    this.queued.delete(c.name);
    this.running = c.name;
    const ticket = this.runs.ticket();
    const key = this.key;
    const settle = (result: Score | string | null) => {
      if (!ticket.current()) {
        // Superseded by new options: their first case may already wait.
        this.pump();
        return;
      }
      this.running = null;
      if (result !== null) {
        let scores = this.done.get(key);
        if (!scores) this.done.set(key, (scores = new Map<string, Score | string>()));
        scores.set(c.name, result);
        this.onScore?.(c.name, result);
      } else {
        // Superseded by someone else on the channel: ask again.
        this.want(c);
      }
      this.pump();
    };
    this.runs
      .run(ticket, c.xy, this.options, { truth: c.truth })
      .then((outcome) => (outcome.status === 'done' ? outcome.score : null))
      .then(settle, (error: unknown) =>
        settle(error instanceof Error ? error.message : String(error)),
      );
  }
}

function optionsKey(options: ReconstructOptions): string {
  const params = Object.entries(options.params ?? {}).sort(([a], [b]) => (a < b ? -1 : 1));
  return JSON.stringify([options.algorithm, params]);
}
