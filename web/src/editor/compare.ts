// Compare mode's logic: two sides, each an algorithm with its parameters, shown side by
// side (split) or over each other (overlay) on the same drawing and the same view. The
// active side is the editor's own algorithm (what the toolbar edits, reconstructed on
// the main channel, with the live session); the other side is kept here and
// reconstructed on a channel of its own after each change of the drawing. Selecting the
// other side swaps them: the editor takes its options, and its current result becomes
// this side's. Nothing here runs while compare mode is off. No DOM.
import type { Outcome, ReconstructionClient } from '../core/client';
import { RunQueue } from '../core/runQueue';
import type { AlgorithmInfo, Reconstruction, Score } from '../core/types';
import type { CompareLink } from '../io/url';
import { DirtyRange } from '../model/dirtyRange';
import { classifyEdges, type EdgeErrors } from '../model/edgeErrors';
import type { Scene } from '../model/scene';
import type { Drawing } from './drawing';
import { enabledParams, linkParams, type ParamValue } from './parameters';
import type { Runs } from './runs';

export type CompareMode = CompareLink['mode'];
/** 0: the left side (A), 1: the right side (B). */
export type SideIndex = 0 | 1;

export interface SideOptions {
  algorithm: string;
  params: Record<string, ParamValue>;
}

/** What a side shows besides its curves (the captions). */
export interface SideSummary {
  algorithm: AlgorithmInfo | undefined;
  result: Reconstruction | null;
  score: Score | null;
  /** The figures are of an earlier drawing or other options. */
  stale: boolean;
  /** Why there is no result (a slow run that was not wanted), or ''. */
  note: string;
}

/** What compare mode reads of the editor and asks it to do (Editor has it). */
export interface CompareEditor {
  readonly algorithms: AlgorithmInfo[];
  readonly drawing: Drawing;
  readonly algorithm: string;
  readonly applicableTruth: Uint32Array | null;
  paramsFor(algorithm: string): Record<string, ParamValue>;
  /** Makes these the editor's algorithm and parameters (the active side). */
  useOptions(algorithm: string, params: Record<string, ParamValue>): void;
  /** The cost model, whether a run may start unasked, and the slow-run question. */
  readonly runs: Pick<Runs, 'costs' | 'approved' | 'ask'>;
  /** The editor's result and score when they are the current drawing's and options'. */
  currentResult(): { result: Reconstruction; score: Score | null } | null;
  scene(): Scene;
  requestDraw(): void;
  /** The state a link records changed. */
  stateChanged(): void;
}

export const compareChannel = 'compare';

export function copyParams(params: Record<string, ParamValue>): Record<string, ParamValue> {
  const out: Record<string, ParamValue> = {};
  for (const [name, v] of Object.entries(params)) out[name] = { ...v };
  return out;
}

export class Comparison {
  mode: CompareMode;
  /** The side the toolbar edits. */
  active: SideIndex = 0;
  /** Called when a side's options, result or the active side change (captions, bar). */
  onChange: (() => void) | null = null;

  private other: SideOptions;
  private result: Reconstruction | null = null;
  private score: Score | null = null;
  private note = '';
  /** The other side's run in progress (for Stop), or null. */
  private running: { algorithm: string; points: number; startedAt: number } | null = null;
  /** Drawing version and options version the other side's result is for. */
  private resultVersion = -1;
  private resultOptions = -1;
  private optionsVersion = 0;
  private readonly pointChanges = new DirtyRange();
  /** The other side's errors against the truth, and the result and truth they are of. */
  private errorsCache: { result: Reconstruction; truth: Uint32Array; errors: EdgeErrors } | null =
    null;
  private readonly editor: CompareEditor;
  private readonly runs: RunQueue;
  private readonly stopListening: () => void;
  private closed = false;

  constructor(
    editor: CompareEditor,
    client: ReconstructionClient,
    mode: CompareMode,
    other: SideOptions | null = null,
  ) {
    this.editor = editor;
    // A run is stale once the drawing or this side's options changed.
    this.runs = new RunQueue(
      client,
      compareChannel,
      () => `${editor.drawing.version}/${this.optionsVersion}`,
    );
    this.mode = mode;
    this.other = other ?? this.defaultOther();
    this.pointChanges.markAll();
    this.stopListening = editor.drawing.onChange((change) => {
      if (change.kind === 'move') this.pointChanges.mark(change.index);
      else if (change.kind === 'moveMany')
        this.pointChanges.mark(change.indices[0], change.indices[change.indices.length - 1] + 1);
      else if (change.kind === 'append')
        this.pointChanges.mark(change.start, change.start + change.count);
      else this.pointChanges.markAll();
      this.request();
    });
    this.request();
  }

  /** The options of a side. */
  side(index: SideIndex): SideOptions {
    if (index !== this.active) return this.other;
    const algorithm = this.editor.algorithm;
    return { algorithm, params: this.editor.paramsFor(algorithm) };
  }

  /** The other side's options (not the active one). */
  get inactive(): SideOptions {
    return this.other;
  }

  summary(index: SideIndex): SideSummary {
    const options = this.side(index);
    const algorithm = this.editor.algorithms.find((a) => a.id === options.algorithm);
    if (index === this.active) {
      const current = this.editor.currentResult();
      return {
        algorithm,
        result: current?.result ?? null,
        score: current?.score ?? null,
        stale: current === null,
        note: '',
      };
    }
    return {
      algorithm,
      result: this.result,
      score: this.score,
      stale: !this.fresh(),
      note: this.note,
    };
  }

  setMode(mode: CompareMode): void {
    if (mode === this.mode) return;
    this.mode = mode;
    this.changed();
  }

  /** Sets a side's algorithm, with the parameters the editor keeps for it. */
  setAlgorithm(index: SideIndex, id: string): void {
    const info = this.editor.algorithms.find((a) => a.id === id);
    if (!info) return;
    const params = copyParams(this.editor.paramsFor(id));
    if (index === this.active) this.editor.useOptions(id, params);
    else this.setOther({ algorithm: id, params });
  }

  /** Makes a side the one the toolbar edits: the two swap between the editor and here. */
  select(index: SideIndex): void {
    if (index === this.active) return;
    const algorithm = this.editor.algorithm;
    const leaving: SideOptions = {
      algorithm,
      params: copyParams(this.editor.paramsFor(algorithm)),
    };
    const current = this.editor.currentResult();
    const arriving = this.other;
    this.other = leaving;
    ++this.optionsVersion;
    // The editor's result is this side's now; the editor recomputes its new options.
    if (current) {
      this.result = current.result;
      this.score = current.score;
      this.resultVersion = this.editor.drawing.version;
      this.resultOptions = this.optionsVersion;
    } else this.request();
    this.active = index;
    this.editor.useOptions(arriving.algorithm, copyParams(arriving.params));
    this.changed();
  }

  /** What the other side's canvas or layer shows: the drawing with its result. */
  scene(): Scene {
    const base = this.editor.scene();
    const count = this.editor.drawing.points.count;
    const r =
      this.result && (this.fresh() || this.result.stats.points <= count) ? this.result : null;
    // The errors layer is this side's own: the editor's scene has the edited side's.
    const truth = this.editor.applicableTruth;
    const showErrors = base.layers.errors && base.layers.result && this.fresh();
    return {
      ...base,
      pointChanges: this.pointChanges,
      result: r,
      errors: showErrors && r && truth ? this.errorsOf(r, truth) : null,
      live: null,
      liveDelaunay: null,
      graph: r?.graphEdges ?? null,
      proxy: r?.proxyPoints && r.proxyEdges ? { points: r.proxyPoints, edges: r.proxyEdges } : null,
    };
  }

  /** What a link records: the right side (the left side is the link's own algorithm). */
  linkState(): CompareLink {
    const right = this.side(1);
    return {
      mode: this.mode,
      algorithm: right.algorithm,
      ...linkParams(right.params),
      active: this.active,
    };
  }

  /** The left side's options as the link's own algorithm and parameters. */
  leftOptions(): { algorithm: string; params: Record<string, number>; off?: string[] } {
    const left = this.side(0);
    return { algorithm: left.algorithm, ...linkParams(left.params) };
  }

  /** Each side, left first, with the options sent to the core and its result while that
   * is the current drawing's and options' (else null): what a link must reproduce. */
  sideResults(): {
    options: { algorithm: string; params: Record<string, number> };
    result: Reconstruction | null;
  }[] {
    return ([0, 1] as const).map((index) => {
      const side = this.side(index);
      const summary = this.summary(index);
      return {
        options: { algorithm: side.algorithm, params: enabledParams(side.params) },
        result: summary.stale ? null : summary.result,
      };
    });
  }

  /** Whether the other side is being reconstructed. */
  get busy(): boolean {
    return this.running !== null;
  }

  /** Stops the other side's run (the worker restarts); the side stays empty until the
   * next change, and the next run of that algorithm at this size asks first. */
  stop(): void {
    const run = this.running;
    if (!run || !this.runs.canCancel) return;
    this.running = null;
    this.runs.cancel();
    this.editor.runs.costs.recordAtLeast(run.algorithm, run.points, Date.now() - run.startedAt);
    this.result = null;
    this.score = null;
    this.note = 'stopped';
    this.resultVersion = this.editor.drawing.version;
    this.resultOptions = this.optionsVersion;
    this.changed();
  }

  /** The editor's result changed: the captions follow. */
  refresh(): void {
    this.onChange?.();
  }

  close(): void {
    this.closed = true;
    this.runs.supersede();
    this.stopListening();
  }

  private errorsOf(result: Reconstruction, truth: Uint32Array): EdgeErrors {
    const cached = this.errorsCache;
    if (cached?.result === result && cached.truth === truth) return cached.errors;
    const xy = this.editor.drawing.points.view();
    const errors = classifyEdges(xy, result.edges, truth, result.stats.duplicatesMerged > 0);
    this.errorsCache = { result, truth, errors };
    return errors;
  }

  private fresh(): boolean {
    return (
      this.resultVersion === this.editor.drawing.version &&
      this.resultOptions === this.optionsVersion
    );
  }

  private setOther(options: SideOptions): void {
    this.other = options;
    ++this.optionsVersion;
    this.request();
    this.changed();
  }

  private defaultOther(): SideOptions {
    // The registry's next algorithm after the editor's: a different method to look at.
    const list = this.editor.algorithms;
    const at = list.findIndex((a) => a.id === this.editor.algorithm);
    const info = list[(at + 1) % Math.max(1, list.length)];
    const id = info?.id ?? this.editor.algorithm;
    return { algorithm: id, params: copyParams(this.editor.paramsFor(id)) };
  }

  private changed(): void {
    this.onChange?.();
    this.editor.requestDraw();
    this.editor.stateChanged();
  }

  private request(): void {
    if (this.closed) return;
    this.runs.soon(() => {
      if (!this.closed) void this.reconstruct();
    });
  }

  private async reconstruct(): Promise<void> {
    const ticket = this.runs.ticket();
    const version = this.editor.drawing.version;
    const optionsVersion = this.optionsVersion;
    const xy = this.editor.drawing.points.view();
    const options = { algorithm: this.other.algorithm, params: enabledParams(this.other.params) };
    const points = xy.length / 2;
    this.onChange?.();
    // A slow run is asked about, as the editor's own are; a "no" leaves this side empty.
    if (!this.editor.runs.approved(options.algorithm, points)) {
      const yes = await this.editor.runs.ask(options.algorithm, points);
      if (!ticket.current()) return;
      if (!yes) {
        this.result = null;
        this.score = null;
        this.note = 'not run (slow at this size)';
        this.resultVersion = version;
        this.resultOptions = optionsVersion;
        this.changed();
        return;
      }
    }
    this.note = '';
    const run = { algorithm: options.algorithm, points, startedAt: Date.now() };
    this.running = run;
    this.onChange?.();
    let outcome: Outcome;
    try {
      outcome = await this.runs.run(ticket, xy, options, { truth: this.editor.applicableTruth });
    } catch {
      if (this.running === run) this.running = null;
      this.result = null;
      this.score = null;
      this.resultVersion = version;
      this.resultOptions = optionsVersion;
      this.changed();
      return;
    }
    if (this.running === run) this.running = null;
    if (outcome.status !== 'done') {
      this.onChange?.();
      return;
    }
    this.editor.runs.costs.record(options.algorithm, points, outcome.result.stats.milliseconds);
    const result = outcome.result;
    this.result = result;
    this.score = null;
    this.resultVersion = version;
    this.resultOptions = optionsVersion;
    this.onChange?.();
    this.editor.requestDraw();
    // The link is checked against this side's result too.
    this.editor.stateChanged();
    const score = await outcome.score.catch(() => null);
    if (this.result !== result) return;
    this.score = score;
    this.onChange?.();
  }
}
