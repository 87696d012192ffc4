// The editor: the drawing, the view, the algorithm and its parameters, and the layers,
// composed with the managers that do the rest: Runs (when to reconstruct, slow-run
// approval, cancel, the cost model), Provenance (where the points came from, their
// autosave and what went with replaced ones), Loader (examples, cases, imports, links and
// saved drawings), Scoring (the truth, score and edge errors), SceneBuilder (what a frame
// shows), the stage bar, compare mode and the live session. It reports through a small
// host interface and never touches the DOM, so Vitest drives it in Node with fakes.
import type { SessionClient } from '../core/sessionClient';
import type { AlgorithmInfo, DatasetCase, Reconstruction, Score } from '../core/types';
import type { SavedDrawing } from '../io/autosave';
import { viewProblem, type ShareState } from '../io/url';
import { pointColours } from '../model/colours';
import { DirtyRange } from '../model/dirtyRange';
import { describeResult, formatStats, plural } from '../model/format';
import type { Layers, Scene } from '../model/scene';
import { boundsOf, Viewport } from '../model/viewport';
import { Comparison, copyParams, type CompareMode, type SideOptions } from './compare';
import { Drawing, type DrawingChange } from './drawing';
import type { EditorHost, EditorOptions, ReconstructionService } from './editorHost';
import { LiveSession } from './liveSession';
import { Loader } from './loader';
import { defaultParams, enabledParams, linkParams, type ParamValue } from './parameters';
import { Provenance, type Timers } from './provenance';
import type { TableSource } from './resultsTable';
import { Runs } from './runs';
import { SceneBuilder } from './sceneBuilder';
import { Scoring, type TruthSource } from './scoring';
import { StageStepper } from './stages';

export type { EditorHost, EditorOptions, ReconstructionService, StatusView } from './editorHost';
export type { Timers } from './provenance';
export { slowRunMs, type RunState, type SlowRunQuestion } from './runs';
export type { ScoreView, TruthSource } from './scoring';

/** What went with a set of points besides them: restored when undo or redo brings them
 * back. */
interface Shown {
  example: TruthSource | null;
  view: { cx: number; cy: number; span: number };
}

const globalTimers: Timers = {
  setTimeout: (run, ms) => setTimeout(run, ms),
  clearTimeout: (handle) => clearTimeout(handle as ReturnType<typeof setTimeout>),
};

export class Editor {
  readonly drawing = new Drawing();
  readonly viewport = new Viewport();
  readonly algorithms: AlgorithmInfo[];
  algorithm: string;
  readonly layers: Layers = {
    points: true,
    delaunay: false,
    graph: false,
    proxy: false,
    result: true,
    outliers: true,
    truth: false,
    // Shown whenever a truth applies: where the result goes wrong is what the truth is for.
    errors: true,
  };
  result: Reconstruction | null = null;
  /** Drawing version that `result` was computed for. */
  resultVersion = -1;
  /** Distance between stroke points, in CSS pixels. */
  spacing = 12;
  /** The lasso being dragged, as flat screen coordinates, or null. */
  lasso: number[] | null = null;
  /** The point under the pointer, or -1. */
  hover = -1;
  /** Compare mode, or null when it is off. */
  comparison: Comparison | null = null;
  /** The stage bar: off by default, and then reconstructions ask for no stages. */
  readonly stages: StageStepper;
  readonly provenance: Provenance<Shown>;
  readonly scoring: Scoring;
  /** The main run: scheduling, slow-run approval, cancel and the cost model. */
  readonly runs: Runs;
  private readonly loader: Loader;
  private readonly frames: SceneBuilder;
  private readonly client: ReconstructionService;
  private readonly host: EditorHost;
  /** The drawing mirrored into an incremental session, or null without a session worker. */
  private live: LiveSession | null = null;
  private readonly pointChanges = new DirtyRange();
  private readonly paramState = new Map<string, Record<string, ParamValue>>();
  /** A stroke or drag is in progress. */
  private editing = false;
  private delaunay: Uint32Array | null = null;
  private selection: Uint8Array | null = null;
  /** Grows on every change of the algorithm or its parameters. */
  private paramsVersion = 0;
  /** Parameter version that `result` was computed for. */
  private resultParamsVersion = -1;
  /** Whether the message on show is a reconstruction error (cleared by the next success). */
  private coreErrorShown = false;
  /** Told of every edit and parameter change (the results table); empty when unused. */
  private readonly watchers = new Set<() => void>();
  private markShown: () => void = () => {};
  private readonly shown = new Promise<void>((resolve) => (this.markShown = resolve));

  constructor(options: EditorOptions) {
    const { client, host } = options;
    const status = host.status;
    this.client = client;
    this.host = host;
    const timers = options.timers ?? globalTimers;
    this.provenance = new Provenance(options.storage ?? null, options.tabStorage ?? null, timers, {
      origin: () => this.drawing.origin,
      snapshot: () => this.snapshotState(),
      showMessage: (text, kind) => status.showMessage(text, kind),
      showRestore: (available) => host.showOwnDrawing(available),
    });
    this.algorithms = client.algorithms;
    this.algorithm = this.algorithms[0]?.id ?? 'cncur';
    for (const a of this.algorithms) this.paramState.set(a.id, defaultParams(a));
    this.scoring = new Scoring(this.drawing, {
      score: status.score,
      showMessage: (text, kind) => status.showMessage(text, kind),
      result: () => this.result,
      freshResult: () => this.freshResult(),
      scored: () => this.comparison?.refresh(),
    });
    this.runs = new Runs(client, this.runsHost(), options.now ?? (() => performance.now()));
    this.loader = new Loader({
      algorithms: this.algorithms,
      drawing: this.drawing,
      provenance: this.provenance,
      scoring: this.scoring,
      algorithm: () => this.algorithm,
      setOptions: (algorithm, params) => {
        this.algorithm = algorithm;
        if (params) this.paramState.set(algorithm, params);
      },
      paramsFor: (algorithm) => this.paramsFor(algorithm),
      optionsChanged: () => {
        this.showAlgorithm();
        this.paramsChanged();
      },
      refreshLayers: () => this.refreshLayers(),
      showView: (view) => {
        if (!view) return this.fit();
        this.viewport.restore(view);
        this.viewChanged();
      },
      openCompare: (mode, other, active) => (this.openCompare(mode, other).active = active),
      closeCompare: () => this.closeCompare(),
      showMessage: (text, kind) => status.showMessage(text, kind),
    });
    this.frames = new SceneBuilder({
      drawing: this.drawing,
      viewport: this.viewport,
      layers: this.layers,
      pointChanges: this.pointChanges,
      result: () => this.result,
      fresh: () => this.resultVersion === this.drawing.version,
      delaunay: () => this.delaunay,
      live: () =>
        this.live?.active ? { edges: this.live.edges, delaunay: this.live.delaunayEdges } : null,
      truth: () => this.applicableTruth,
      errors: () => this.scoring.edgeErrors(),
      selection: () => this.selection,
      hover: () => this.hover,
      stage: () => this.stages.current,
    });
    if (options.sessions) this.useSessions(options.sessions);
    this.drawing.onChange((change) => this.drawingChanged(change));
    this.stages = new StageStepper(timers);
    this.stages.onChange = () => {
      this.requestDraw();
      host.showStages?.(this.stages.view());
    };
  }

  private runsHost(): ConstructorParameters<typeof Runs>[1] {
    const host = this.host;
    const confirm = host.confirmSlowRun?.bind(host);
    return {
      algorithms: this.algorithms,
      algorithm: () => this.algorithm,
      points: () => this.drawing.points.count,
      stamp: () => `${this.drawing.version}/${this.paramsVersion}`,
      gesture: () => this.editing,
      // While a stroke or drag goes on, the live session shows the curves; the full
      // reconstruction (polylines, score, Delaunay layer) runs once it ends. Stages come
      // only from a full reconstruction, so with the stage bar on it runs on every edit.
      waitsForGesture: () => this.editing && this.live?.active === true && !this.stages.on,
      resultIsCurrent: () => this.currentResult() !== null,
      job: () => {
        const options = this.options();
        return {
          xy: this.drawing.points.view(),
          options: this.stages.on ? { ...options, stages: true } : options,
          request: { delaunay: this.layers.delaunay, truth: this.applicableTruth },
        };
      },
      done: (outcome) => this.resultArrived(outcome.result, outcome.delaunayEdges, outcome.score),
      failed: (message) => this.runFailed(message),
      setAlgorithm: (id) => this.setAlgorithm(id),
      showRun: host.showRun ? (run) => host.showRun!(run) : undefined,
      confirmSlowRun: confirm,
      showMessage: (text, kind) => host.status.showMessage(text, kind),
      setStats: (text) => host.status.setStats(text),
    };
  }

  /** Restores the state from the link (a location hash), else the autosave, else the
   * default example. */
  start(hash: string): Promise<void> {
    return this.loader.start(hash);
  }

  /** Another tab wrote the autosave (a storage event's key, null when all was cleared). */
  storageChanged(key: string | null): void {
    this.provenance.storageChanged(key);
  }

  /** Shows the current algorithm, its parameters and the layers (once the page is up). */
  showAll(): void {
    this.showAlgorithm();
    this.refreshLayers();
  }

  // ---- What the pointer tools call (ToolHost in input/tools.ts) ----

  strokeSpacing(): number {
    return this.spacing;
  }

  setLasso(lasso: number[] | null): void {
    this.lasso = lasso;
    this.requestDraw();
  }

  setHover(index: number): void {
    if (index === this.hover) return;
    this.hover = index;
    this.requestDraw();
  }

  viewChanged(): void {
    this.requestDraw();
    this.host.stateChanged();
    this.provenance.viewChanged();
  }

  gesture(active: boolean): void {
    this.editing = active;
    if (!active) this.runs.gestureEnded();
  }

  requestDraw(): void {
    this.host.requestDraw();
  }

  // ---- state ----

  paramsFor(algorithm: string): Record<string, ParamValue> {
    let p = this.paramState.get(algorithm);
    if (!p) this.paramState.set(algorithm, (p = {}));
    return p;
  }

  /** The algorithm and the parameters sent to the core (enabled ones only). */
  options(): { algorithm: string; params: Record<string, number> } {
    return { algorithm: this.algorithm, params: this.currentParams() };
  }

  currentParams(): Record<string, number> {
    return enabledParams(this.paramsFor(this.algorithm));
  }

  /** The result, when it is the current drawing's. */
  freshResult(): Reconstruction | null {
    return this.resultVersion === this.drawing.version ? this.result : null;
  }

  /** The result and its score while they are the current drawing's and options'. */
  currentResult(): { result: Reconstruction; score: Score | null } | null {
    if (this.resultVersion !== this.drawing.version) return null;
    if (this.resultParamsVersion !== this.paramsVersion || !this.result) return null;
    return { result: this.result, score: this.scoring.score };
  }

  /** The truth that goes with the points on show (see Scoring). */
  get example(): TruthSource | null {
    return this.scoring.example;
  }

  get unmodifiedExample(): string | null {
    return this.scoring.unmodifiedExample;
  }

  get applicableTruth(): Uint32Array | null {
    return this.scoring.applicableTruth;
  }

  /** The state a link or the autosave records (in compare mode, `algorithm` and `params`
   * are the left side's). */
  snapshotState(): ShareState {
    const example = this.unmodifiedExample;
    const view = this.viewport.describe();
    const c = this.comparison;
    const own = { algorithm: this.algorithm, ...linkParams(this.paramsFor(this.algorithm)) };
    const left = c ? c.leftOptions() : own;
    return {
      ...(example ? { example } : this.pointsState()),
      algorithm: left.algorithm,
      params: left.params,
      ...(left.off ? { off: left.off } : {}),
      ...(c ? { compare: c.linkState() } : {}),
      // A view that could not be opened again is left out: the link or the autosave then
      // fits the drawing, instead of failing to open at all.
      ...(viewProblem(view) ? {} : { view }),
    };
  }

  /** Custom points for a link, with the truth that applies to them (a case's). */
  private pointsState(): Pick<ShareState, 'points' | 'truth'> {
    const truth = this.scoring.linkTruth;
    return { points: this.drawing.points.snapshot(), ...(truth ? { truth } : {}) };
  }

  setAlgorithm(id: string): void {
    if (!this.algorithms.some((a) => a.id === id)) return;
    this.algorithm = id;
    this.showAlgorithm();
    this.paramsChanged();
    this.provenance.markChanged();
  }

  /** Makes these the algorithm and parameters (compare mode swapping sides). */
  useOptions(algorithm: string, params: Record<string, ParamValue>): void {
    if (!this.algorithms.some((a) => a.id === algorithm)) return;
    this.paramState.set(algorithm, copyParams(params));
    this.algorithm = algorithm;
    this.showAlgorithm();
    this.paramsChanged();
  }

  /** Sets one parameter of the current algorithm (from its control). */
  setParam(name: string, value: ParamValue): void {
    this.paramsFor(this.algorithm)[name] = value;
    this.paramsChanged();
    this.provenance.markChanged();
  }

  setLayer(layer: keyof Layers, on: boolean): void {
    this.layers[layer] = on;
    if (layer === 'delaunay') this.live?.setDelaunay(on);
    this.refreshLayers();
    // The Delaunay edges come with a reconstruction; fetch them when first shown.
    if (layer === 'delaunay' && on && !this.delaunay) this.runs.request();
    this.requestDraw();
  }

  /** Shows or hides the stage bar; on, the reconstruction is asked again with stages. */
  setStagesOn(on: boolean): void {
    this.stages.setOn(on);
    const stages = this.freshResult()?.stages;
    if (on && stages) this.stages.setStages(stages);
    else if (on) this.runs.request();
  }

  /** The state a link records changed outside the editor's own fields (compare mode). */
  stateChanged(): void {
    this.host.stateChanged();
  }

  /** Calls `listener` after every edit of the drawing and change of the options, until
   * the returned function is called. */
  watch(listener: () => void): () => void {
    this.watchers.add(listener);
    return () => this.watchers.delete(listener);
  }

  /** What the results table runs every algorithm on: the drawing, its applicable truth
   * and each algorithm's parameters as the editor keeps them. */
  tableSource(): TableSource {
    return {
      algorithms: this.algorithms,
      costs: this.runs.costs,
      points: () => this.drawing.points.view(),
      truth: () => this.applicableTruth,
      params: (id) => enabledParams(this.paramsFor(id)),
    };
  }

  // ---- compare mode ----

  /** Turns compare mode on (or changes its mode); `other` is the side not edited. */
  openCompare(mode: CompareMode, other: SideOptions | null = null): Comparison {
    if (this.comparison && !other) this.comparison.setMode(mode);
    else {
      this.comparison?.close();
      this.comparison = new Comparison(this, this.client, mode, other);
      this.host.showCompare?.(this.comparison);
    }
    this.requestDraw();
    this.host.stateChanged();
    return this.comparison;
  }

  closeCompare(): void {
    if (!this.comparison) return;
    this.comparison.close();
    this.comparison = null;
    this.host.showCompare?.(null);
    this.requestDraw();
    this.host.stateChanged();
  }

  // ---- edits the commands make ----

  undo(): void {
    // A step back to other points first saves the ones on show.
    if (this.drawing.undoReplaces) void this.provenance.flush();
    this.drawing.undo();
  }

  redo(): void {
    if (this.drawing.redoReplaces) void this.provenance.flush();
    this.drawing.redo();
  }

  clear(): void {
    void this.provenance.flush();
    this.drawing.clear();
  }

  selectAll(): void {
    this.select(new Uint8Array(this.drawing.points.count).fill(1));
  }

  clearSelection(): void {
    this.select(null);
  }

  deleteSelection(): void {
    const s = this.selection;
    if (!s) return;
    const indices: number[] = [];
    s.forEach((v, i) => v && indices.push(i));
    this.drawing.remove(indices);
  }

  /** Zooms about the middle of the view. */
  zoomCentre(factor: number): void {
    this.viewport.zoomAt(this.viewport.width / 2, this.viewport.height / 2, factor);
    this.viewChanged();
  }

  fit(): void {
    this.viewport.fit(boundsOf(this.drawing.points.view()));
    this.viewChanged();
  }

  // ---- what a frame shows (see SceneBuilder) ----

  scene(): Scene {
    return this.frames.scene();
  }

  stageMarks(): { circles: Float64Array; points: Float64Array } | null {
    return this.frames.stageMarks();
  }

  hoverOnScreen(): [number, number] | null {
    return this.frames.hoverOnScreen();
  }

  // ---- loading (see Loader) ----

  loadExample(id: string, undoable: boolean, withParams = true): boolean {
    return this.loader.loadExample(id, undoable, withParams);
  }

  loadCase(c: DatasetCase): void {
    this.loader.loadCase(c);
  }

  importCase(xy: Float64Array, truth: Uint32Array, title: string): void {
    this.loader.importCase(xy, truth, title);
  }

  importPoints(xy: Float64Array, label: string): void {
    this.loader.importPoints(xy, label);
  }

  /** The user's own drawing stays in the autosave (see restoreOwnDrawing). */
  openHash(hash: string, undoable: boolean): Promise<boolean> {
    return this.loader.openHash(hash, undoable);
  }

  restoreOwnDrawing(): Promise<boolean> {
    return this.loader.restoreOwnDrawing();
  }

  openSaved(id: string, note?: string): Promise<boolean> {
    return this.loader.openSaved(id, note);
  }

  applyState(state: ShareState, undoable: boolean, source: string): boolean {
    return this.loader.applyState(state, undoable, source);
  }

  /** The drawings autosaved in this browser, newest first. */
  savedDrawings(): SavedDrawing[] {
    return this.provenance.candidates().sort((a, b) => b.savedAt - a.savedAt);
  }

  /** The id of the saved drawing on show, or null when it is not one (yet). */
  savedDrawingOnShow(): string | null {
    return this.provenance.onShow();
  }

  /** Mirrors the drawing into live sessions from now on (edits before this reconstruct
   * in full). The page starts the session worker only after the first curves are shown,
   * so that its start does not compete with the first reconstruction. */
  useSessions(sessions: SessionClient): void {
    if (this.live) return;
    const live = new LiveSession(sessions, this.drawing, this.options(), this.algorithms);
    live.onUpdate = () => this.liveUpdated();
    live.setDelaunay(this.layers.delaunay);
    if (this.result) live.setColours(pointColours(this.result, this.drawing.points.count));
    this.live = live;
  }

  /** Resolves once the first reconstruction's result or failure has been shown. */
  firstShown(): Promise<void> {
    return this.shown;
  }

  /** Resolves when the live session has answered every edit so far (for tests). */
  async settled(): Promise<void> {
    await this.live?.settled();
  }

  /** Resolves when every autosave started so far has been written (for tests). */
  saved(): Promise<void> {
    return this.provenance.settled();
  }

  /** Saves a pending change now (the page is being hidden). */
  flushAutosave(): Promise<void> {
    return this.provenance.flush();
  }

  /** The page is going away: a pending change is written at once. */
  closing(): void {
    this.provenance.closing();
  }

  dispose(): void {
    this.comparison?.close();
    this.live?.dispose();
    this.stages.dispose();
    this.provenance.dispose();
  }

  // ---- internals ----

  private select(selection: Uint8Array | null): void {
    this.selection = selection;
    this.host.showSelection?.(selection?.length ?? 0);
    this.requestDraw();
  }

  private showAlgorithm(): void {
    const info = this.algorithms.find((a) => a.id === this.algorithm);
    if (info) this.host.showAlgorithm(info, this.paramsFor(this.algorithm));
  }

  private refreshLayers(): void {
    this.host.showLayers(this.layers, {
      graph: Boolean(this.result?.graphEdges),
      proxy: Boolean(this.result?.proxyPoints),
      outliers: Boolean(this.result?.outliers?.length),
      truth: this.applicableTruth !== null,
      errors: this.applicableTruth !== null,
    });
  }

  private paramsChanged(): void {
    ++this.paramsVersion;
    this.live?.setOptions(this.options());
    this.runs.request();
    for (const watcher of this.watchers) watcher();
  }

  private drawingChanged(change: DrawingChange): void {
    if (change.kind === 'replace') this.pointsReplaced();
    // An edit of the points on show, or its undo or redo: they are the person's now.
    else this.provenance.markChanged();
    if (change.kind === 'move') this.pointChanges.mark(change.index);
    else if (change.kind === 'append') {
      this.pointChanges.mark(change.start, change.start + change.count);
    } else this.pointChanges.markAll();
    this.live?.apply(change);
    if (this.selection) this.host.showSelection?.(0);
    this.selection = null;
    this.hover = -1;
    this.host.showHistory(this.drawing.canUndo, this.drawing.canRedo);
    this.refreshLayers();
    this.scoring.show(null);
    this.runs.request();
    this.requestDraw();
    for (const watcher of this.watchers) watcher();
  }

  /** All points were replaced (a load, an import, a clear, or the undo or redo of one):
   * bring back the truth and view that went with the points now on show, and stop
   * showing the old points' result and counts while the new one is computed. */
  private pointsReplaced(): void {
    const d = this.drawing;
    const leaving = { example: this.scoring.example, view: this.viewport.describe() };
    const back = this.provenance.originChanged(!d.canUndo && !d.canRedo, leaving);
    // A new replacement has none until its loader sets its own (then fits the view).
    this.scoring.example = back?.example ?? null;
    if (back) {
      this.viewport.restore(back.view);
      this.viewChanged();
    }
    this.result = null;
    this.delaunay = null;
    this.host.status.setStats(`Reconstructing ${plural(d.points.count, 'point')}…`);
    this.host.status.setDetail('');
  }

  private liveUpdated(): void {
    const live = this.live!;
    // While a stroke or drag goes on the full result waits; count what the session has.
    if (this.editing && live.active) {
      this.host.status.setStats(
        `Editing · ${plural(this.drawing.points.count, 'point')} · ${plural(live.edges.count, 'edge')}`,
      );
    }
    this.requestDraw();
  }

  /** A run's result, for the drawing and options as they are. */
  private resultArrived(
    result: Reconstruction,
    delaunay: Uint32Array | null,
    score: Promise<Score | null>,
  ): void {
    const status = this.host.status;
    this.result = result;
    this.resultParamsVersion = this.paramsVersion;
    this.resultVersion = this.drawing.version;
    this.delaunay = delaunay;
    if (result.stages) this.stages.setStages(result.stages);
    this.live?.setColours(pointColours(result, this.drawing.points.count));
    this.refreshLayers();
    status.setStats(formatStats(result.stats));
    // Say when editing cannot be incremental (a global algorithm, see liveSession.ts).
    status.setDetail(describeResult(result, this.live?.isLocal(this.algorithm) === false));
    void this.scoring.resultShown(result, score);
    if (this.coreErrorShown) status.clearMessage();
    this.coreErrorShown = false;
    this.comparison?.refresh();
    this.requestDraw();
    this.host.stateChanged();
    this.markShown();
  }

  private runFailed(message: string): void {
    const status = this.host.status;
    this.result = null;
    this.resultVersion = this.drawing.version;
    this.delaunay = null;
    status.setStats(`${plural(this.drawing.points.count, 'point')} · no result`);
    status.score.hide();
    status.showMessage(`The reconstruction failed: ${message}`, 'error');
    this.coreErrorShown = true;
    this.requestDraw();
    this.markShown();
  }
}
