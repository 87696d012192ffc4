// Stepping through an algorithm's stages: whether the stage bar is on, the stages of the
// latest reconstruction, which one is on show, and playing through them. DOM-free, so
// the tests drive it with fake timers; the stage bar panel shows it and the editor draws
// the stage on show in place of the result.
import type { Stage } from '../core/types';

/** Timers for playing (the editor's Timers fit). */
export interface StepTimers {
  setTimeout(run: () => void, ms: number): unknown;
  clearTimeout(handle: unknown): void;
}

/** What the stage bar shows. */
export interface StageView {
  on: boolean;
  /** The stage on show, or null while none has arrived. */
  stage: Stage | null;
  /** 0-based position of `stage`, and how many there are. */
  index: number;
  count: number;
  playing: boolean;
}

/** How long each stage stays on show while playing. */
export const playIntervalMs = 1500;

export class StageStepper {
  /** Called whenever what the bar or the canvas shows changes. */
  onChange: (() => void) | null = null;
  private enabled = false;
  private stages: Stage[] = [];
  private index = 0;
  /** The position to show once the stages arrive (a link names it), or null. */
  private wanted: number | null = null;
  private timer: unknown = null;
  private readonly timers: StepTimers;

  constructor(timers: StepTimers) {
    this.timers = timers;
  }

  get on(): boolean {
    return this.enabled;
  }

  /** The stage on show while the bar is on, else null. */
  get current(): Stage | null {
    return this.enabled ? (this.stages[this.index] ?? null) : null;
  }

  /** The position on show (0-based), or the one waiting for the stages to arrive. */
  get position(): number {
    return this.wanted ?? this.index;
  }

  view(): StageView {
    return {
      on: this.enabled,
      stage: this.current,
      index: this.index,
      count: this.enabled ? this.stages.length : 0,
      playing: this.timer !== null,
    };
  }

  /** Turns the bar on or off; off forgets the stages, so nothing is kept or drawn. */
  setOn(on: boolean): void {
    if (on === this.enabled) return;
    this.enabled = on;
    this.stopTimer();
    if (!on) {
      this.stages = [];
      this.index = 0;
      this.wanted = null;
    }
    this.changed();
  }

  /** Turns the bar on at stage `index` (0-based): shown as soon as the stages arrive,
   * or the last one when there are fewer. */
  openAt(index: number): void {
    this.setOn(true);
    this.stopTimer();
    this.wanted = Math.max(0, Math.round(index));
    if (this.stages.length > 0) this.setStages(this.stages);
    else this.changed();
  }

  /** The stages of a new reconstruction. The step on show stays where it was: the same
   * stage by id when the new list has it, the last when the last was on show. */
  setStages(stages: readonly Stage[]): void {
    if (!this.enabled) return;
    const was = this.stages[this.index]?.id;
    const atLast = this.stages.length > 0 && this.index === this.stages.length - 1;
    this.stages = [...stages];
    if (this.wanted !== null) {
      this.index = Math.max(0, Math.min(this.wanted, this.stages.length - 1));
      if (this.stages.length > 0) this.wanted = null;
      this.changed();
      return;
    }
    const same = was === undefined ? -1 : this.stages.findIndex((s) => s.id === was);
    if (atLast || this.stages.length === 0) this.index = Math.max(0, this.stages.length - 1);
    else if (same >= 0) this.index = same;
    else this.index = Math.min(this.index, this.stages.length - 1);
    if (this.timer !== null && this.index === this.stages.length - 1) this.stopTimer();
    this.changed();
  }

  go(index: number): void {
    if (!this.enabled || this.stages.length === 0) return;
    this.wanted = null;
    const clamped = Math.max(0, Math.min(this.stages.length - 1, Math.round(index)));
    if (clamped === this.index) return;
    this.index = clamped;
    this.changed();
  }

  next(): void {
    this.go(this.index + 1);
  }

  previous(): void {
    this.go(this.index - 1);
  }

  /** Plays from the stage on show (from the first when the last is on show) to the last. */
  play(): void {
    if (!this.enabled || this.stages.length < 2 || this.timer !== null) return;
    if (this.index === this.stages.length - 1) this.index = 0;
    this.schedule();
    this.changed();
  }

  pause(): void {
    if (this.timer === null) return;
    this.stopTimer();
    this.changed();
  }

  togglePlay(): void {
    if (this.timer !== null) this.pause();
    else this.play();
  }

  dispose(): void {
    this.stopTimer();
  }

  private schedule(): void {
    this.timer = this.timers.setTimeout(() => {
      this.timer = null;
      if (this.index < this.stages.length - 1) {
        ++this.index;
        if (this.index < this.stages.length - 1) this.schedule();
      }
      this.changed();
    }, playIntervalMs);
  }

  private stopTimer(): void {
    if (this.timer !== null) this.timers.clearTimeout(this.timer);
    this.timer = null;
  }

  private changed(): void {
    this.onChange?.();
  }
}
