// The editor: the drawing, the view, the algorithm and its parameters, the current
// reconstruction and its score, the ground truth on show, and the autosave. It decides
// when to reconstruct and what a frame shows, and reports through a small host
// interface; it never touches the DOM, so Vitest drives it in Node with fakes.
// Reconstruction goes through the worker client only.
import type { Outcome, RequestOptions } from '../core/client';
import type { SessionClient } from '../core/sessionClient';
import type {
  AlgorithmInfo,
  DatasetCase,
  Reconstruction,
  ReconstructOptions,
  Score,
  Stage,
} from '../core/types';
import type { SavedDrawing, SavedState, StateStorage } from '../io/autosave';
import { firstOutOfRange } from '../core/limits';
import { decodeHash, LinkError, viewProblem, type CompareLink, type ShareState } from '../io/url';
import { pointColours } from '../model/colours';
import { DirtyRange } from '../model/dirtyRange';
import type { Layers, Scene } from '../model/scene';
import { Comparison, copyParams, type CompareMode, type SideOptions } from './compare';
import { CostModel, formatDuration } from './costModel';
import { Drawing, type DrawingChange } from './drawing';
import { classifyEdges, type EdgeErrors } from '../model/edgeErrors';
import { defaultExampleId, findExample } from './examples';
import { formatStats, plural } from '../model/format';
import { LiveSession } from './liveSession';
import { Provenance, type TabStorage, type Timers } from './provenance';
import { defaultParams, enabledParams, paramsFromState, type ParamValue } from './parameters';
import type { TableSource } from './resultsTable';
import { StageStepper, type StageView } from './stages';
import { boundsOf, Viewport } from '../model/viewport';

/** What the editor needs of the reconstruction client (RecurveClient has it). */
export interface ReconstructionService {
  readonly algorithms: AlgorithmInfo[];
  reconstruct(
    xy: Float64Array,
    options: ReconstructOptions,
    request?: RequestOptions,
  ): Promise<Outcome>;
  /** Stops a channel's work (RecurveClient.cancel). */
  cancel?(channel?: string): void;
}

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

/** The score panel (ScorePanel has it). */
export interface ScoreView {
  hide(): void;
  show(score: Score, moved: boolean): void;
  unavailable(reason: string, detail: string): void;
}

/** The status bar (StatusBar has it). */
export interface StatusView {
  readonly score: ScoreView;
  setStats(text: string): void;
  setDetail(text: string): void;
  showMessage(text: string, kind: 'error' | 'note'): void;
  clearMessage(): void;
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
}

export type { Timers } from './provenance';

export interface EditorOptions {
  client: ReconstructionService;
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

/** Points with ground truth on show: a gallery example or a benchmark case. */
export interface TruthSource {
  id: string;
  title: string;
  /** A gallery example (links and the autosave can name it). */
  gallery: boolean;
  /** The drawing's ids right after it loaded. */
  content: number;
  indexing: number;
  origin: number;
  /** Ground-truth edges as flat pairs of point indices. */
  truth: Uint32Array;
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
  example: TruthSource | null = null;
  /** Distance between stroke points, in CSS pixels. */
  spacing = 12;
  /** The lasso being dragged, as flat screen coordinates, or null. */
  lasso: number[] | null = null;
  /** The point under the pointer, or -1. */
  hover = -1;
  /** Expected run times, from the times measured in this session. */
  readonly costs = new CostModel();
  /** Compare mode, or null when it is off. */
  comparison: Comparison | null = null;
  /** The stage bar: off by default, and then reconstructions ask for no stages. */
  readonly stages: StageStepper;

  private readonly client: ReconstructionService;
  private readonly host: EditorHost;
  private readonly timers: Timers;
  /** The drawing mirrored into an incremental session, or null without a session worker. */
  private live: LiveSession | null = null;
  private readonly pointChanges = new DirtyRange();
  private readonly paramState = new Map<string, Record<string, ParamValue>>();
  /** A stroke or drag is in progress. */
  private editing = false;
  /** A reconstruction was held back while editing. */
  private reconstructDeferred = false;
  private delaunay: Uint32Array | null = null;
  private selection: Uint8Array | null = null;
  private reconstructQueued = false;
  private paramsVersion = 0;
  /** Whether the message on show is a reconstruction error (cleared by the next success). */
  private coreErrorShown = false;
  /** Where the points on show came from, and their autosave. */
  private readonly provenance: Provenance;
  /** What went with each set of points the drawing replaced (by its origin id), so that
   * undoing or redoing a replacement brings back its truth and view, not only its points. */
  private readonly replaced = new Map<
    number,
    { example: TruthSource | null; view: { cx: number; cy: number; span: number } }
  >();
  /** The origin id of the points on show. */
  private shownOrigin = 0;
  /** The errors of `result` against the truth, and what they were computed from. */
  private errorsCache: {
    result: Reconstruction;
    truth: Uint32Array;
    content: number;
    errors: EdgeErrors;
  } | null = null;
  /** Told of every edit and parameter change (the results table); empty when unused. */
  private readonly watchers = new Set<() => void>();
  private readonly now: () => number;
  /** Parameter version that `result` was computed for, and its score. */
  private resultParamsVersion = -1;
  private resultScore: Score | null = null;
  /** The main run in progress, or null. */
  private running: RunState | null = null;
  /** The algorithm of the last completed main run. */
  private lastRunAlgorithm: string | null = null;
  /** Per algorithm, the size up to which slow runs need not be asked about again. */
  private readonly approvals = new Map<string, number>();
  /** The slow-run question pending per algorithm, and the last in line. */
  private readonly asking = new Map<string, Promise<boolean>>();
  private dialogs: Promise<unknown> = Promise.resolve();
  /** Runs cancelled without a client that can stop them: their results are dropped. */
  private readonly cancelled = new WeakSet<RunState>();

  private markShown: () => void = () => {};
  private readonly shown = new Promise<void>((resolve) => (this.markShown = resolve));

  constructor(options: EditorOptions) {
    this.client = options.client;
    this.host = options.host;
    this.timers = options.timers ?? globalTimers;
    this.provenance = new Provenance(
      options.storage ?? null,
      options.tabStorage ?? null,
      this.timers,
      {
        origin: () => this.drawing.origin,
        snapshot: () => this.snapshotState(),
        showMessage: (text, kind) => this.host.status.showMessage(text, kind),
        showRestore: (available) => this.host.showOwnDrawing(available),
      },
    );
    this.now = options.now ?? (() => performance.now());
    this.algorithms = this.client.algorithms;
    this.algorithm = this.algorithms[0]?.id ?? 'cncur';
    for (const a of this.algorithms) this.paramState.set(a.id, defaultParams(a));
    if (options.sessions) this.useSessions(options.sessions);
    this.drawing.onChange((change) => this.drawingChanged(change));
    this.stages = new StageStepper(this.timers);
    this.stages.onChange = () => {
      this.requestDraw();
      this.host.showStages?.(this.stages.view());
    };
  }

  /** Restores the state from the link (a location hash), else the autosave, else the
   * default example. */
  async start(hash: string): Promise<void> {
    const candidates = this.provenance.candidates();
    if (hash.length > 1) {
      const state = await this.decodeLink(hash);
      // The page keeps its hash in step with the drawing, so a reload brings back the
      // user's own drawing as a link: restore it exactly from the autosave, as their own.
      const count = (state?.points?.length ?? 0) / 2;
      for (const c of state ? candidates : []) {
        if (c.example !== state!.example || c.points !== count) continue;
        const saved = await this.provenance.store!.load(c.id);
        if (!saved || !sameDrawing(state!, saved.state)) continue;
        const s = saved.state;
        if (this.applySaved(state!.compare ? { ...s, compare: state!.compare } : s, saved.drawing))
          return;
      }
      if (state && this.applyLink(state, false)) return;
    }
    for (const c of candidates) {
      const saved = await this.provenance.store!.load(c.id);
      if (saved && this.applySaved(saved.state, saved.drawing)) return;
    }
    this.loadExample(defaultExampleId, false);
  }

  /** Opens a saved drawing as the points on show (replacing the history). */
  private applySaved(state: ShareState, drawing: SavedDrawing, undoable = false): boolean {
    if (!this.applyState(state, undoable, 'the autosaved drawing')) return false;
    this.provenance.bind(drawing);
    return true;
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
    if (!active && this.reconstructDeferred) this.requestReconstruct();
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

  /** The parameters sent to the core: enabled ones only. */
  currentParams(): Record<string, number> {
    return enabledParams(this.paramsFor(this.algorithm));
  }

  /** The result, when it is the current drawing's. */
  freshResult(): Reconstruction | null {
    return this.resultVersion === this.drawing.version ? this.result : null;
  }

  /** Whether the points are an unedited gallery example. */
  get unmodifiedExample(): string | null {
    const ex = this.example;
    return ex && ex.gallery && ex.content === this.drawing.content ? ex.id : null;
  }

  /** The ground truth, while it still fits the points: edges join points by index, so
   * moving points keeps it, and adding or removing points (until undone) drops it. */
  get applicableTruth(): Uint32Array | null {
    const ex = this.example;
    return ex && ex.indexing === this.drawing.indexing ? ex.truth : null;
  }

  /** The state a link or the autosave records (in compare mode, `algorithm` and `params`
   * are the left side's). */
  snapshotState(): ShareState {
    const example = this.unmodifiedExample;
    const view = this.viewport.describe();
    const c = this.comparison;
    const left = c ? c.leftOptions() : this.options();
    return {
      ...(example ? { example } : { points: this.drawing.points.snapshot() }),
      algorithm: left.algorithm,
      params: left.params,
      ...(c ? { compare: c.linkState() } : {}),
      // A view that could not be opened again is left out: the link or the autosave then
      // fits the drawing, instead of failing to open at all.
      ...(viewProblem(view) ? {} : { view }),
    };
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

  /** The result and its score while they are the current drawing's and options'. */
  currentResult(): { result: Reconstruction; score: Score | null } | null {
    if (this.resultVersion !== this.drawing.version) return null;
    if (this.resultParamsVersion !== this.paramsVersion || !this.result) return null;
    return { result: this.result, score: this.resultScore };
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

  /** Stops the main run: the worker is restarted; the algorithm whose result is on show
   * comes back if it is another one. The next run of the cancelled one asks first. */
  cancelRun(): void {
    const run = this.running;
    if (!run) return;
    this.running = null;
    this.client.cancel?.('main');
    const ranMs = this.now() - run.startedAt;
    this.costs.recordAtLeast(run.algorithm, run.points, ranMs);
    this.approvals.delete(run.algorithm);
    this.cancelled.add(run);
    const back = this.revertTarget(run.algorithm);
    this.reportRun({ ...run, phase: 'cancelled', ranMs, revertedTo: back?.name ?? null });
    const ran = `Cancelled ${run.name} after ${formatDuration(ranMs)}`;
    this.host.status.showMessage(back ? `${ran}; back to ${back.name}.` : `${ran}.`, 'note');
    if (back) this.setAlgorithm(back.id);
  }

  /** Whether `algorithm` may run on `points` points without asking: it is expected to be
   * quick, or was approved (a yes, or a completed run at about this size). */
  runApproved(algorithm: string, points = this.drawing.points.count): boolean {
    if (!this.host.confirmSlowRun) return true;
    if (this.costs.estimate(algorithm, points) < slowRunMs) return true;
    const approved = this.approvals.get(algorithm);
    return approved !== undefined && points <= approved * 1.25;
  }

  /** Asks whether to run `algorithm` on `points` points (one question per algorithm at a
   * time, one dialog after another); a yes approves it at this size. */
  askToRun(algorithm: string, points = this.drawing.points.count): Promise<boolean> {
    const pending = this.asking.get(algorithm);
    if (pending) return pending;
    const host = this.host;
    const question = this.dialogs
      .then(async () => {
        if (this.runApproved(algorithm, points)) return true;
        const run = this.runState(algorithm, points);
        const yes = await host.confirmSlowRun!({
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

  /** Runs the current algorithm although it is expected to be slow (after a "no"). */
  runAnyway(): void {
    this.approvals.set(this.algorithm, this.drawing.points.count);
    this.requestReconstruct();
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
    if (layer === 'delaunay' && on && !this.delaunay) this.requestReconstruct();
    this.requestDraw();
  }

  /** Shows or hides the stage bar; on, the reconstruction is asked again with stages. */
  setStagesOn(on: boolean): void {
    this.stages.setOn(on);
    const stages = this.freshResult()?.stages;
    if (on && stages) this.stages.setStages(stages);
    else if (on) this.requestReconstruct();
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
    this.selection = new Uint8Array(this.drawing.points.count).fill(1);
    this.host.showSelection?.(this.drawing.points.count);
    this.requestDraw();
  }

  clearSelection(): void {
    this.selection = null;
    this.host.showSelection?.(0);
    this.requestDraw();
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

  // ---- what a frame shows ----

  scene(): Scene {
    const count = this.drawing.points.count;
    const fresh = this.resultVersion === this.drawing.version;
    const live = this.live?.active ? this.live.edges : null;
    // A stale result may index points that no longer exist; draw it only when safe, and
    // not at all when the live session's edges follow the edits.
    const result = this.result && (fresh || (!live && this.resultFits(count))) ? this.result : null;
    const scene: Scene = {
      xy: this.drawing.points.view(),
      pointChanges: this.pointChanges,
      result,
      live,
      delaunay: fresh ? this.delaunay : null,
      liveDelaunay: fresh ? null : (this.live?.delaunayEdges ?? null),
      graph: result?.graphEdges ?? null,
      proxy:
        result?.proxyPoints && result.proxyEdges
          ? { points: result.proxyPoints, edges: result.proxyEdges }
          : null,
      truth: this.applicableTruth,
      errors: fresh && this.layers.errors && this.layers.result ? this.edgeErrors() : null,
      selection: this.selection,
      layers: this.layers,
    };
    return this.withStage(scene);
  }

  /** The circles and points of the stage on show (for the overlay), or null. */
  stageMarks(): { circles: Float64Array; points: Float64Array } | null {
    const stage = this.stageOnShow();
    return stage ? { circles: stage.circles, points: stage.points } : null;
  }

  /** With a stage on show, its edges in place of the result (drawn as the intermediate
   * graph is), and no proxy: the stages show auto's. */
  private withStage(scene: Scene): Scene {
    const stage = this.stageOnShow();
    if (!stage) return scene;
    return {
      ...scene,
      result: null,
      live: null,
      graph: stage.edges,
      proxy: null,
      layers: { ...scene.layers, graph: true, result: false },
    };
  }

  private stageOnShow(): Stage | null {
    const stage = this.stages.current;
    // Like a stale result, stale stages are drawn only while their indices still exist.
    return stage && this.resultFits(this.drawing.points.count) ? stage : null;
  }

  /** The hovered point in screen coordinates, or null. */
  hoverOnScreen(): [number, number] | null {
    const h = this.hover;
    if (h < 0 || h >= this.drawing.points.count) return null;
    return [
      this.viewport.toScreenX(this.drawing.points.x(h)),
      this.viewport.toScreenY(this.drawing.points.y(h)),
    ];
  }

  // ---- loading ----

  /** Loads a gallery example; `withParams` applies the parameters that suit it. */
  loadExample(id: string, undoable: boolean, withParams = true): boolean {
    const ex = findExample(id);
    if (!ex) return false;
    void this.provenance.flush();
    const data = ex.build();
    if (undoable) this.drawing.replace(data.xy, `example ${ex.id}`);
    // A fresh build, which nothing else holds.
    else this.drawing.reset(data.xy, true);
    this.example = this.truthSource(ex.id, ex.title, true, data.truth);
    const info = this.algorithms.find((a) => a.id === this.algorithm);
    for (const [name, value] of Object.entries(withParams ? ex.params : {})) {
      if (info?.params.some((p) => p.name === name)) {
        this.paramsFor(this.algorithm)[name] = { value, enabled: true };
      }
    }
    this.showAlgorithm();
    this.paramsChanged();
    this.refreshLayers();
    this.fit();
    return true;
  }

  /** Loads one of the core's benchmark cases with its ground truth (one undo step). */
  loadCase(c: DatasetCase): void {
    void this.provenance.flush();
    this.drawing.replace(c.xy, `benchmark ${c.name}`);
    this.example = this.truthSource(c.name, c.name, false, c.truth);
    this.refreshLayers();
    this.fit();
  }

  /** Replaces the points with an imported case and shows its ground truth and score (one
   * undo step). */
  importCase(xy: Float64Array, truth: Uint32Array, title: string): void {
    void this.provenance.flush();
    this.example = null;
    this.drawing.replace(xy, `import ${title}`);
    this.example = this.truthSource(title, title, false, truth);
    this.refreshLayers();
    this.fit();
    this.provenance.markChanged();
  }

  /** Replaces the points with imported ones (one undo step). */
  importPoints(xy: Float64Array, label: string): void {
    void this.provenance.flush();
    this.drawing.replace(xy, label);
    this.fit();
    this.provenance.markChanged();
  }

  /** Opens a link's state; a bad link leaves everything as it was. Returns success. The
   * user's own drawing stays in the autosave (see restoreOwnDrawing). */
  async openHash(hash: string, undoable: boolean): Promise<boolean> {
    const state = await this.decodeLink(hash);
    if (!state) return false;
    // Keep the latest of what is on show before the link replaces it.
    await this.provenance.flush();
    return this.applyLink(state, undoable);
  }

  /** Brings back the newest autosaved drawing (one undo step). */
  async restoreOwnDrawing(): Promise<boolean> {
    for (const c of this.provenance.candidates()) {
      if (await this.openSaved(c.id, 'Your drawing is back (undo returns to the link).')) {
        return true;
      }
    }
    this.host.status.showMessage('There is no drawing of your own to restore.', 'note');
    return false;
  }

  /** The drawings autosaved in this browser, newest first. */
  savedDrawings(): SavedDrawing[] {
    return this.provenance.candidates().sort((a, b) => b.savedAt - a.savedAt);
  }

  /** The id of the saved drawing on show, or null when it is not one (yet). */
  savedDrawingOnShow(): string | null {
    return this.provenance.onShow();
  }

  /** Opens an autosaved drawing in place of what is on show (one undo step). */
  async openSaved(
    id: string,
    note = 'Opened the saved drawing (undo returns to the one before).',
  ): Promise<boolean> {
    const saved = await this.provenance.store?.load(id);
    if (!saved) {
      this.host.status.showMessage(
        'That saved drawing is gone or damaged; nothing was changed.',
        'error',
      );
      return false;
    }
    await this.provenance.flush();
    if (!this.applySaved(saved.state, saved.drawing, true)) return false;
    this.host.status.showMessage(note, 'note');
    return true;
  }

  /** Applies a link or autosave state after checking all of it. Returns success. */
  applyState(state: ShareState, undoable: boolean, source: string): boolean {
    const status = this.host.status;
    // A link that names no algorithm gets the default, the first in the registry.
    const id = state.algorithm || this.algorithms[0]?.id;
    const info = this.algorithms.find((a) => a.id === id);
    if (!info) {
      status.showMessage(
        `${source} uses an unknown algorithm (“${state.algorithm}”); nothing was changed.`,
        'error',
      );
      return false;
    }
    const params = paramsFromState(info, state.params, source);
    if (typeof params === 'string') {
      status.showMessage(params, 'error');
      return false;
    }
    const bad = state.points ? firstOutOfRange(state.points) : -1;
    if (bad >= 0) {
      status.showMessage(
        `${source} has point ${bad} beyond the coordinates the core accepts; nothing was changed.`,
        'error',
      );
      return false;
    }
    if (state.example !== undefined && !findExample(state.example)) {
      status.showMessage(
        `${source} names an example that does not exist; nothing was changed.`,
        'error',
      );
      return false;
    }
    const compared = state.compare ? this.comparedSide(state.compare, source) : null;
    if (typeof compared === 'string') {
      status.showMessage(compared, 'error');
      return false;
    }
    this.algorithm = info.id;
    this.paramState.set(info.id, params);
    let other: SideOptions | null = null;
    if (compared && state.compare?.active === 1) {
      // The right side is the one being edited: it is the editor's; the left one waits.
      other = { algorithm: info.id, params: copyParams(params) };
      this.algorithm = compared.algorithm;
      this.paramState.set(compared.algorithm, copyParams(compared.params));
    } else if (compared) other = compared;
    if (state.example !== undefined) this.loadExample(state.example, undoable, false);
    else {
      const xy = state.points ?? new Float64Array(0);
      if (undoable) this.drawing.replace(xy, 'link');
      else this.drawing.reset(xy);
    }
    this.showAlgorithm();
    this.paramsChanged();
    this.refreshLayers();
    if (state.view && !viewProblem(state.view)) {
      this.viewport.restore(state.view);
      this.viewChanged();
    } else this.fit();
    if (state.compare && other) {
      this.openCompare(state.compare.mode, other).active = state.compare.active;
    } else this.closeCompare();
    return true;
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

  /** The state a link holds, or null (with a message when it is malformed). */
  private async decodeLink(hash: string): Promise<ShareState | null> {
    try {
      return await decodeHash(hash);
    } catch (error) {
      const message = error instanceof LinkError ? error.message : `This link could not be read.`;
      this.host.status.showMessage(`${message} The drawing was left as it was.`, 'error');
      return null;
    }
  }

  /** A link's compared side, checked: its options, or a sentence saying what is wrong. */
  private comparedSide(link: CompareLink, source: string): SideOptions | string {
    const info = this.algorithms.find((a) => a.id === link.algorithm);
    if (!info) {
      return `${source} compares with an unknown algorithm (“${link.algorithm}”); nothing was changed.`;
    }
    const params = paramsFromState(info, link.params, source);
    return typeof params === 'string' ? params : { algorithm: info.id, params };
  }

  /** The algorithm to go back to instead of `algorithm`: the last one that completed. */
  private revertTarget(algorithm: string): AlgorithmInfo | null {
    const back = this.lastRunAlgorithm;
    if (!back || back === algorithm) return null;
    return this.algorithms.find((a) => a.id === back) ?? null;
  }

  private reportRun(run: RunState): void {
    this.host.showRun?.(run);
  }

  private runState(algorithm: string, points: number): RunState {
    return {
      phase: 'idle',
      stale: false,
      gesture: this.editing,
      algorithm,
      name: this.algorithms.find((a) => a.id === algorithm)?.name ?? algorithm,
      points,
      startedAt: this.now(),
      ranMs: 0,
      estimateMs: this.costs.estimate(algorithm, points),
      revertedTo: null,
    };
  }

  /** Whether a run of the current options may start: at once when it is expected to be
   * quick or was approved, else once the person says yes. A "no" goes back to the last
   * algorithm that completed, if any. */
  private async allowRun(version: number, paramsVersion: number): Promise<boolean> {
    const algorithm = this.algorithm;
    const points = this.drawing.points.count;
    if (this.runApproved(algorithm, points)) return true;
    // Runs that wait for the same question do not each handle its answer.
    const first = !this.asking.has(algorithm);
    const yes = await this.askToRun(algorithm, points);
    if (!yes && first) this.declined(algorithm, points);
    return yes && version === this.drawing.version && paramsVersion === this.paramsVersion;
  }

  private declined(algorithm: string, points: number): void {
    const run = this.runState(algorithm, points);
    const back = this.revertTarget(algorithm);
    this.reportRun({ ...run, phase: 'declined', stale: true, revertedTo: back?.name ?? null });
    const not = `${run.name} was not run: about ${formatDuration(run.estimateMs)} on ${plural(points, 'point')}`;
    this.host.status.showMessage(back ? `${not}; back to ${back.name}.` : `${not}.`, 'note');
    if (back) this.setAlgorithm(back.id);
    else this.host.status.setStats(`${plural(points, 'point')} · not run`);
  }

  private applyLink(state: ShareState, undoable: boolean): boolean {
    if (!this.applyState(state, undoable, 'this link')) return false;
    this.provenance.markLink();
    return true;
  }

  private truthSource(
    id: string,
    title: string,
    gallery: boolean,
    truth: Uint32Array,
  ): TruthSource {
    const d = this.drawing;
    return {
      id,
      title,
      gallery,
      content: d.content,
      indexing: d.indexing,
      origin: d.origin,
      truth,
    };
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

  /** What the results table runs every algorithm on: the drawing, its applicable truth
   * and each algorithm's parameters as the editor keeps them. */
  tableSource(): TableSource {
    return {
      algorithms: this.algorithms,
      costs: this.costs,
      points: () => this.drawing.points.view(),
      truth: () => this.applicableTruth,
      params: (id) => enabledParams(this.paramsFor(id)),
    };
  }

  /** The fresh result's edges against the applicable truth, or null; computed once per
   * result. */
  edgeErrors(): EdgeErrors | null {
    const truth = this.applicableTruth;
    const result = this.freshResult();
    if (!truth || !result) return null;
    const cached = this.errorsCache;
    const content = this.drawing.content;
    if (cached?.result === result && cached.truth === truth && cached.content === content) {
      return cached.errors;
    }
    const errors = classifyEdges(
      this.drawing.points.view(),
      result.edges,
      truth,
      result.stats.duplicatesMerged > 0,
    );
    this.errorsCache = { result, truth, content, errors };
    return errors;
  }

  private paramsChanged(): void {
    ++this.paramsVersion;
    this.live?.setOptions(this.options());
    this.requestReconstruct();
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
    this.showScore(null);
    this.requestReconstruct();
    this.requestDraw();
    for (const watcher of this.watchers) watcher();
  }

  /** All points were replaced (a load, an import, a clear, or the undo or redo of one):
   * bring back the truth and view that went with the points now on show, and stop
   * showing the old points' result and counts while the new one is computed. */
  private pointsReplaced(): void {
    const d = this.drawing;
    if (!d.canUndo && !d.canRedo) this.replaced.clear();
    else
      this.replaced.set(this.shownOrigin, {
        example: this.example,
        view: this.viewport.describe(),
      });
    this.shownOrigin = d.origin;
    this.provenance.originChanged(!d.canUndo && !d.canRedo);
    const back = this.replaced.get(d.origin);
    // A new replacement has none until its loader sets its own (then fits the view).
    this.example = back?.example ?? null;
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

  private requestReconstruct(): void {
    // While a stroke or drag goes on, the live session shows the curves; the full
    // reconstruction (polylines, score, Delaunay layer) runs once it ends. Stages come
    // only from a full reconstruction, so with the stage bar on it runs on every edit.
    this.reconstructDeferred = this.editing && this.live?.active === true && !this.stages.on;
    if (this.reconstructDeferred) return;
    if (this.reconstructQueued) return;
    this.reconstructQueued = true;
    // Coalesce the edits of one event (e.g. a stroke segment) into one request.
    queueMicrotask(() => {
      this.reconstructQueued = false;
      void this.reconstruct();
    });
  }

  private async reconstruct(): Promise<void> {
    const version = this.drawing.version;
    const paramsVersion = this.paramsVersion;
    const status = this.host.status;
    if (!(await this.allowRun(version, paramsVersion))) return;
    if (version !== this.drawing.version || paramsVersion !== this.paramsVersion) return;
    const options = this.options();
    const points = this.drawing.points.count;
    const run: RunState = {
      ...this.runState(options.algorithm, points),
      phase: 'running',
      stale: !this.currentResult(),
    };
    this.running = run;
    this.reportRun(run);
    let outcome: Outcome;
    try {
      const asked = this.stages.on ? { ...options, stages: true } : options;
      outcome = await this.client.reconstruct(this.drawing.points.view(), asked, {
        delaunay: this.layers.delaunay,
        truth: this.applicableTruth,
      });
    } catch (error) {
      if (version !== this.drawing.version || paramsVersion !== this.paramsVersion) return;
      if (this.cancelled.has(run)) return;
      if (this.running === run) this.running = null;
      this.reportRun({ ...run, phase: 'idle', stale: false });
      this.result = null;
      this.resultVersion = version;
      this.delaunay = null;
      const message = error instanceof Error ? error.message : String(error);
      status.setStats(`${plural(this.drawing.points.count, 'point')} · no result`);
      status.score.hide();
      status.showMessage(`The reconstruction failed: ${message}`, 'error');
      this.coreErrorShown = true;
      this.requestDraw();
      this.markShown();
      return;
    }
    if (outcome.status !== 'done' || this.cancelled.has(run)) return;
    if (version !== this.drawing.version || paramsVersion !== this.paramsVersion) return;
    if (this.running === run) this.running = null;
    this.costs.record(options.algorithm, points, outcome.result.stats.milliseconds);
    this.approvals.set(
      options.algorithm,
      Math.max(points, this.approvals.get(options.algorithm) ?? 0),
    );
    this.lastRunAlgorithm = options.algorithm;
    this.result = outcome.result;
    this.resultScore = null;
    this.resultParamsVersion = paramsVersion;
    this.resultVersion = version;
    this.delaunay = outcome.delaunayEdges;
    if (outcome.result.stages) this.stages.setStages(outcome.result.stages);
    this.live?.setColours(pointColours(outcome.result, this.drawing.points.count));
    this.refreshLayers();
    status.setStats(formatStats(outcome.result.stats));
    status.setDetail(this.describeResult(outcome.result));
    this.showScore(null);
    void this.showScoreOnceReady(outcome.result, outcome.score);
    if (this.coreErrorShown) status.clearMessage();
    this.coreErrorShown = false;
    this.reportRun({ ...run, phase: 'idle', stale: false });
    this.comparison?.refresh();
    this.requestDraw();
    this.host.stateChanged();
    this.markShown();
  }

  private describeResult(r: Reconstruction): string {
    const parts: string[] = [];
    const open = r.polylines.filter((p) => !p.closed).length;
    if (r.polylines.length > 0) {
      parts.push(`${r.polylines.length - open} closed, ${open} open`);
    }
    if (r.stats.duplicatesMerged > 0) {
      parts.push(`${plural(r.stats.duplicatesMerged, 'duplicate')} merged`);
    }
    if (r.outliers?.length) parts.push(`${plural(r.outliers.length, 'outlier')} left out`);
    parts.push(...r.warnings);
    // Say when editing cannot be incremental (a global algorithm, see liveSession.ts).
    if (this.live && !this.live.isLocal(this.algorithm)) parts.push('each edit recomputes in full');
    return parts.join(' · ');
  }

  /** Shows the score that follows a result, while that result is still the one shown. */
  private async showScoreOnceReady(
    result: Reconstruction,
    pending: Promise<Score | null>,
  ): Promise<void> {
    let score: Score | null;
    try {
      score = await pending;
    } catch (error) {
      if (this.result !== result) return;
      const message = error instanceof Error ? error.message : String(error);
      this.host.status.showMessage(`Not scored against the ground truth: ${message}`, 'note');
      return;
    }
    if (this.result !== result || !score) return;
    this.resultScore = score;
    this.showScore(score);
    this.comparison?.refresh();
  }

  /** Updates the score panel; `score` is a fresh result's, or null to keep what is shown
   * while the truth applies. */
  private showScore(score: Score | null): void {
    const ex = this.example;
    const panel = this.host.status.score;
    // Once all points are replaced (clear, import) the example is out of the picture,
    // though undo can bring it back.
    if (!ex || (!this.applicableTruth && ex.origin !== this.drawing.origin)) panel.hide();
    else if (!this.applicableTruth) {
      panel.unavailable(
        'not scored: points were added or removed',
        `The ground truth of “${ex.title}” joins its points by index, so it no longer applies once points are added or removed (moving points keeps it). Undo back to its points to score again.`,
      );
    } else if (score) panel.show(score, this.drawing.content !== ex.content);
  }

  private resultFits(count: number): boolean {
    return this.result !== null && this.result.stats.points <= count;
  }
}

/** Whether a link holds the same drawing as a saved state: the same example, or the same
 * points up to the link's quantisation (at least 12 bits over the bounding box), with
 * the same algorithm and parameters. */
function sameDrawing(link: ShareState, saved: SavedState): boolean {
  if (link.algorithm !== saved.algorithm || link.example !== saved.example) return false;
  const names = Object.keys(link.params);
  if (names.length !== Object.keys(saved.params).length) return false;
  const close = (a: number, b: number, tolerance: number) => Math.abs(a - b) <= tolerance;
  for (const name of names) {
    const b = saved.params[name];
    if (b === undefined || !close(link.params[name], b, 1e-11 * Math.max(1, Math.abs(b)))) {
      return false;
    }
  }
  if (link.example !== undefined) return true;
  const a = link.points ?? new Float64Array(0);
  const b = saved.points ?? new Float64Array(0);
  if (a.length !== b.length) return false;
  const box = boundsOf(b);
  if (!box) return a.length === 0;
  const step = Math.max(box.maxX - box.minX, box.maxY - box.minY) / (2 ** 12 - 1);
  for (let i = 0; i < a.length; ++i) if (!close(a[i], b[i], step)) return false;
  return true;
}
