// The main run in the status bar: "Running OTR on 100,000 points… 12 s" with a Cancel
// button while a run takes a noticeable time, and "not run" with Run anyway after a
// slow run was declined or cancelled; marks the page stale while what is on show is.
import type { RunState } from '../../editor/editor';
import { formatDuration } from '../../editor/costModel';
import { el } from '../dom';
import { formatCount } from '../../model/format';

/** Runs shorter than this show no indicator and dim nothing. */
const showAfterMs = 300;

/** What Cancel and Run anyway ask for (the editor does it). */
export interface RunControls {
  cancel(): void;
  runAnyway(): void;
}

export class RunStatus {
  readonly element = el('span', { class: 'run-status', 'data-testid': 'run-status', hidden: true });
  controls: RunControls | null = null;
  private staleMarked: HTMLElement[] = [];

  private readonly text = el('span', { 'data-testid': 'run-text' });
  private readonly cancel = el('button', {
    type: 'button',
    text: 'Cancel',
    'data-testid': 'run-cancel',
    title: 'Stop this reconstruction',
  });
  private readonly anyway = el('button', {
    type: 'button',
    text: 'Run anyway',
    'data-testid': 'run-anyway',
  });
  private stale = false;
  private timer: ReturnType<typeof setTimeout> | null = null;
  private ticker: ReturnType<typeof setInterval> | null = null;

  constructor() {
    this.cancel.addEventListener('click', () => this.controls?.cancel());
    this.anyway.addEventListener('click', () => this.controls?.runAnyway());
    this.element.append(this.text, this.cancel, this.anyway);
  }

  /** Elements whose data-stale says whether the canvas and the figures on show are stale
   * (the page dims them then). */
  markStale(elements: HTMLElement[]): void {
    this.staleMarked = elements;
    for (const e of elements) e.dataset.stale = String(this.stale);
  }

  show(run: RunState): void {
    this.stopTimers();
    if (run.phase === 'running') {
      const startedAt = performance.now();
      const update = () => {
        const ms = performance.now() - startedAt;
        this.text.textContent = `Running ${run.name} on ${formatCount(run.points)} points… ${formatDuration(ms)}`;
      };
      this.timer = setTimeout(() => {
        update();
        this.cancel.hidden = false;
        this.anyway.hidden = true;
        this.element.hidden = false;
        this.setStale(run.stale && !run.gesture);
        this.ticker = setInterval(update, 1000);
      }, showAfterMs);
      return;
    }
    if (run.phase !== 'idle' && run.revertedTo === null) {
      this.text.textContent =
        run.phase === 'cancelled'
          ? `${run.name} cancelled after ${formatDuration(run.ranMs)}`
          : `${run.name} not run: about ${formatDuration(run.estimateMs)} on ${formatCount(run.points)} points`;
      this.cancel.hidden = true;
      this.anyway.hidden = false;
      this.element.hidden = false;
      this.setStale(true);
      return;
    }
    this.element.hidden = true;
    this.setStale(false);
  }

  /** Tells the page only of changes (a run per edit must not touch the page). */
  private setStale(stale: boolean): void {
    if (stale === this.stale) return;
    this.stale = stale;
    for (const e of this.staleMarked) e.dataset.stale = String(stale);
  }

  private stopTimers(): void {
    if (this.timer) clearTimeout(this.timer);
    if (this.ticker) clearInterval(this.ticker);
    this.timer = null;
    this.ticker = null;
  }
}
