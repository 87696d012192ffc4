// Where the editor reports to (the page, or a fake in the tests) and what it is built
// with. No DOM: the page's panels implement these.
import type { ReconstructionClient } from '../core/client';
import type { SessionClient } from '../core/sessionClient';
import type { AlgorithmInfo } from '../core/types';
import type { StateStorage } from '../io/autosave';
import type { Layers } from '../model/scene';
import type { Comparison } from './compare';
import type { ParamValue } from './parameters';
import type { TabStorage, Timers } from './provenance';
import type { RunState, SlowRunQuestion } from './runs';
import type { ScoreView } from './scoring';
import type { StageView } from './stages';

/** The status bar (StatusBar has it). */
export interface StatusView {
  readonly score: ScoreView;
  setStats(text: string): void;
  setDetail(text: string): void;
  showMessage(text: string, kind: 'error' | 'note'): void;
  clearMessage(): void;
  /** Gives the drawing's text alternative (what the result is, for screen readers). */
  describe?(text: string): void;
}

/** Where the editor reports to: the page, or a fake in the tests. */
export interface EditorHost {
  readonly status: StatusView;
  /** What a frame shows changed: draw one soon (once, however often this is called). */
  requestDraw(): void;
  /** The algorithm on show, or its parameter values, changed. */
  showAlgorithm(info: AlgorithmInfo, params: Record<string, ParamValue>): void;
  showLayers(layers: Layers, available: Partial<Record<keyof Layers, boolean>>): void;
  showHistory(canUndo: boolean, canRedo: boolean): void;
  /** How many points are selected (the page enables Delete for them). */
  showSelection?(count: number): void;
  /** The state a link describes changed (the view, or a new result): update the link. */
  stateChanged(): void;
  /** Whether "Restore my drawing" can bring back the user's own autosaved drawing. */
  showOwnDrawing(available: boolean): void;
  /** The main run's state changed (running, done, cancelled, not run). */
  showRun?(run: RunState): void;
  /** Asks whether to start a slow run; without it runs start unasked. */
  confirmSlowRun?(question: SlowRunQuestion): Promise<boolean>;
  /** Compare mode was turned on (with its state) or off (null). */
  showCompare?(comparison: Comparison | null): void;
  /** The stage bar's state changed (on or off, new stages, another step on show). */
  showStages?(view: StageView): void;
  /** Shows the inspected curve as lines of text, or hides it (null). */
  showInspection?(lines: string[] | null): void;
}

export interface EditorOptions {
  /** The worker's client (RecurveClient), for every run the editor and its managers make. */
  client: ReconstructionClient;
  /** The core's registry: the algorithms offered, the first the default. */
  algorithms: AlgorithmInfo[];
  host: EditorHost;
  /** The incremental session worker, or null: every edit then reconstructs in full. */
  sessions?: SessionClient | null;
  /** Where the autosave goes, or null for none. */
  storage?: StateStorage | null;
  /** This tab's own storage (sessionStorage), so a reload continues its drawing. */
  tabStorage?: TabStorage | null;
  timers?: Timers;
  /** The clock for run times (performance.now by default). */
  now?: () => number;
}
