// The editor: the drawing, the view and the layers, composed with the managers that do
// the rest, each public so that callers use the one they need: choice (the algorithm and
// its parameters), pointer (what the tools edit besides the points), runs (when to
// reconstruct, slow-run approval, cancel, the cost model), shown (the result on show and
// what the status says of it), scoring (the truth, score and edge errors), provenance
// (where the points came from, their autosave and what went with replaced ones), loader
// (examples, cases, imports, links and saved drawings), frames (what a frame shows),
// compare (compare mode), stages (the stage bar), layerControl (the layers), inspector
// (the curve inspected), robustness (noise, outliers, resampling) and the live session. What is left here
// is how they follow each other: an edit, a new result, a replacement of the points. It
// reports through a small host interface and never touches the DOM, so Vitest drives it
// in Node with fakes.
import type { SessionClient } from '../core/sessionClient';
import type { Reconstruction, Score } from '../core/types';
import { viewProblem, type ShareState } from '../io/url';
import { pointColours } from '../model/colours';
import { DirtyRange } from '../model/dirtyRange';
import { plural } from '../model/format';
import { layersOn } from '../model/scene';
import { boundsOf, Viewport } from '../model/viewport';
import { AlgorithmChoice } from './algorithmChoice';
import { CompareControl } from './compareControl';
import { changedRange, Drawing, type DrawingChange } from './drawing';
import type { EditorHost, EditorOptions } from './editorHost';
import { CurveInspector } from './inspector';
import { LayerControl } from './layerControl';
import { LiveSession } from './liveSession';
import { Loader } from './loader';
import { PointerState } from './pointer';
import { globalTimers, Provenance } from './provenance';
import type { TableSource } from './resultsTable';
import { Robustness } from './robustness';
import { Runs, type RunsHost } from './runs';
import { SceneBuilder } from './sceneBuilder';
import { Scoring, type TruthSource } from './scoring';
import { ShownResult } from './shownResult';
import { StageStepper } from './stages';

export type { EditorHost, EditorOptions, StatusView } from './editorHost';
export type { Perturbation } from './robustness';
export type { Timers } from './provenance';
export { slowRunMs, type RunState, type SlowRunQuestion } from './runs';
export type { ScoreView, TruthSource } from './scoring';

/** What went with a set of points besides them: restored when undo or redo brings them
 * back. */
interface Shown {
  example: TruthSource | null;
  view: { cx: number; cy: number; span: number };
}

export class Editor {
  readonly drawing = new Drawing();
  readonly viewport = new Viewport();
  /** The layers on, and those a result makes available. */
  readonly layerControl: LayerControl;
  readonly choice: AlgorithmChoice;
  readonly pointer: PointerState;
  readonly shown: ShownResult;
  readonly scoring: Scoring;
  readonly provenance: Provenance<Shown>;
  readonly runs: Runs;
  readonly loader: Loader;
  readonly frames: SceneBuilder;
  readonly compare: CompareControl;
  /** The stage bar: off by default, and then reconstructions ask for no stages. */
  readonly stages: StageStepper;
  /** The curve clicked with the select tool: what it is and which rule made its ends. */
  readonly inspector: CurveInspector;
  /** Noise, outliers and resampling of the drawing (each one undo step). */
  readonly robustness: Robustness;
  private readonly host: EditorHost;
  /** The drawing mirrored into an incremental session, or null without a session worker. */
  private live: LiveSession | null = null;
  private readonly pointChanges = new DirtyRange();
  /** Told of every edit and parameter change (the results table); empty when unused. */
  private readonly watchers = new Set<() => void>();

  constructor(options: EditorOptions) {
    const { client, host } = options;
    const status = host.status;
    const showMessage = (text: string, kind: 'error' | 'note') => status.showMessage(text, kind);
    const requestDraw = () => host.requestDraw();
    this.host = host;
    const timers = options.timers ?? globalTimers;
    this.layerControl = new LayerControl({
      result: () => this.shown.result,
      hasDelaunay: () => Boolean(this.shown.delaunay),
      pointCount: () => this.drawing.points.count,
      hasTruth: () => this.scoring.applicableTruth !== null,
      setLiveDelaunay: (on) => this.live?.setDelaunay(on),
      requestRun: () => this.runs.request(),
      showLayers: (layers, available) => host.showLayers(layers, available),
      requestDraw,
      stateChanged: () => host.stateChanged(),
    });
    this.provenance = new Provenance(options.storage ?? null, options.tabStorage ?? null, timers, {
      origin: () => this.drawing.origin,
      snapshot: () => this.snapshotState(),
      showMessage,
      showRestore: (available) => host.showOwnDrawing(available),
    });
    this.choice = new AlgorithmChoice(options.algorithms, {
      show: (info, params) => host.showAlgorithm(info, params),
      changed: () => this.optionsChanged(),
      edited: () => this.provenance.markChanged(),
    });
    this.pointer = new PointerState(this.drawing, this.viewport, {
      requestDraw,
      viewChanged: () => this.viewChanged(),
      gestureEnded: () => this.runs.gestureEnded(),
      showSelection: (count) => host.showSelection?.(count),
      inspectAt: (sx, sy) => this.inspector.inspectAt(sx, sy),
    });
    this.inspector = new CurveInspector({
      fresh: () => this.shown.fresh(),
      points: () => this.drawing.points.view(),
      viewport: this.viewport,
      requestStages: () => this.runs.request(),
      show: (lines) => host.showInspection?.(lines),
      requestDraw,
    });
    this.shown = new ShownResult({
      drawing: this.drawing,
      status,
      optionsVersion: () => this.choice.version,
      score: () => this.scoring.score,
      notIncremental: () => this.live?.isLocal(this.choice.algorithm) === false,
      algorithmName: () => this.choice.info()?.name ?? this.choice.algorithm,
      arrived: (result, score) => this.resultArrived(result, score),
      requestDraw,
    });
    this.scoring = new Scoring(this.drawing, {
      score: status.score,
      showMessage,
      result: () => this.shown.result,
      freshResult: () => this.shown.fresh(),
      scored: () => this.compare.refresh(),
    });
    this.runs = new Runs(client, this.runsHost(), options.now ?? (() => performance.now()));
    this.stages = new StageStepper(timers);
    this.stages.onChange = () => {
      requestDraw();
      host.showStages?.(this.stages.view());
      // The link names the stage on show.
      host.stateChanged();
    };
    this.frames = new SceneBuilder({
      drawing: this.drawing,
      viewport: this.viewport,
      layers: this.layerControl.layers,
      pointChanges: this.pointChanges,
      shown: this.shown,
      scoring: this.scoring,
      pointer: this.pointer,
      stages: this.stages,
      inspector: this.inspector,
      live: () =>
        this.live?.active ? { edges: this.live.edges, delaunay: this.live.delaunayEdges } : null,
    });
    this.compare = new CompareControl(this, client, host);
    this.loader = new Loader({
      drawing: this.drawing,
      provenance: this.provenance,
      scoring: this.scoring,
      choice: this.choice,
      compare: this.compare,
      refreshLayers: () => this.layerControl.refresh(),
      showLayers: (on) => this.layerControl.setOn(on),
      showStage: (stage) =>
        this.setStagesOn(stage !== null, stage === null ? undefined : stage - 1),
      showView: (view) => this.fit(view),
      showMessage,
    });
    this.robustness = new Robustness({
      drawing: this.drawing,
      fresh: () => this.shown.fresh(),
      addPoints: (xy) => this.loader.addPoints(xy),
      flush: () => void this.provenance.flush(),
      markChanged: () => this.provenance.markChanged(),
      showMessage,
    });
    if (options.sessions) this.useSessions(options.sessions);
    this.drawing.onChange((change) => this.drawingChanged(change));
  }

  private runsHost(): RunsHost {
    const { host, choice, drawing, pointer } = this;
    return {
      algorithms: choice.algorithms,
      algorithm: () => choice.algorithm,
      points: () => drawing.points.count,
      stamp: () => `${drawing.version}/${choice.version}`,
      gesture: () => pointer.editing,
      // While a stroke or drag goes on, the live session shows the curves; the full
      // reconstruction (polylines, score, Delaunay layer) runs once it ends. Stages come
      // only from a full reconstruction, so with the stage bar on it runs on every edit.
      waitsForGesture: () => pointer.editing && this.live?.active === true && !this.stages.on,
      resultIsCurrent: () => this.shown.current() !== null,
      job: () => {
        const options = choice.options();
        return {
          xy: drawing.points.view(),
          // The stages name the rules an inspected curve's ends come from.
          options:
            this.stages.on || this.inspector.wantsStages ? { ...options, stages: true } : options,
          request: {
            delaunay: this.layerControl.wantsDelaunay,
            truth: this.scoring.applicableTruth,
          },
        };
      },
      done: (outcome) => this.shown.arrived(outcome.result, outcome.delaunayEdges, outcome.score),
      failed: (message) => this.shown.failed(message),
      setAlgorithm: (id) => choice.select(id),
      showRun: host.showRun ? (run) => host.showRun!(run) : undefined,
      confirmSlowRun: host.confirmSlowRun?.bind(host),
      showMessage: (text, kind) => host.status.showMessage(text, kind),
      setStats: (text) => host.status.setStats(text),
    };
  }

  /** Shows the current algorithm, its parameters and the layers (once the page is up). */
  showAll(): void {
    this.choice.show();
    this.layerControl.refresh();
  }

  /** The view moved: redraw, and the link and the autosave follow. */
  viewChanged(): void {
    this.host.requestDraw();
    this.host.stateChanged();
    this.provenance.viewChanged();
  }

  /** Zooms about the middle of the view. */
  zoomCentre(factor: number): void {
    this.viewport.zoomAt(this.viewport.width / 2, this.viewport.height / 2, factor);
    this.viewChanged();
  }

  /** Makes `view` the view, or fits the drawing without one. */
  fit(view: ShareState['view'] | null = null): void {
    if (view) this.viewport.restore(view);
    else this.viewport.fit(boundsOf(this.drawing.points.view()));
    this.viewChanged();
  }

  /** The state a link or the autosave records (in compare mode, `algorithm` and `params`
   * are the left side's). */
  snapshotState(): ShareState {
    const example = this.scoring.unmodifiedExample;
    const view = this.viewport.describe();
    const c = this.compare.comparison;
    const left = c ? c.leftOptions() : this.choice.linkOptions();
    return {
      ...(example ? { example } : this.scoring.linkPoints()),
      algorithm: left.algorithm,
      params: left.params,
      ...(left.off ? { off: left.off } : {}),
      ...(c ? { compare: c.linkState() } : {}),
      layers: layersOn(this.layerControl.layers),
      ...(this.stages.on ? { stage: this.stages.position + 1 } : {}),
      // A view that could not be opened again is left out: the link or the autosave then
      // fits the drawing, instead of failing to open at all.
      ...(viewProblem(view) ? {} : { view }),
    };
  }

  /** Shows or hides the stage bar, at stage `at` (0 for the first) when given; on, the
   * reconstruction is asked again with stages. */
  setStagesOn(on: boolean, at?: number): void {
    if (on && at !== undefined) this.stages.openAt(at);
    else this.stages.setOn(on);
    const stages = this.shown.fresh()?.stages;
    if (on && stages) this.stages.setStages(stages);
    else if (on) this.runs.request();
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
      algorithms: this.choice.algorithms,
      costs: this.runs.costs,
      points: () => this.drawing.points.view(),
      truth: () => this.scoring.applicableTruth,
      params: (id) => this.choice.enabled(id),
      drawingVersion: () => this.drawing.version,
    };
  }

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

  /** Mirrors the drawing into live sessions from now on (edits before this reconstruct
   * in full). The page starts the session worker only after the first curves are shown,
   * so that its start does not compete with the first reconstruction. */
  useSessions(sessions: SessionClient): void {
    if (this.live) return;
    const { choice, drawing } = this;
    const live = new LiveSession(sessions, drawing, choice.options(), choice.algorithms);
    live.onUpdate = () => this.liveUpdated();
    live.setDelaunay(this.layerControl.wantsDelaunay);
    const result = this.shown.result;
    if (result) live.setColours(pointColours(result, drawing.points.count));
    this.live = live;
  }

  /** Resolves when the live session has answered every edit so far (for tests). */
  async settled(): Promise<void> {
    await this.live?.settled();
  }

  dispose(): void {
    this.compare.dispose();
    this.live?.dispose();
    this.stages.dispose();
    this.provenance.dispose();
  }

  /** The algorithm or its parameters changed (see AlgorithmChoice). */
  private optionsChanged(): void {
    this.live?.setOptions(this.choice.options());
    this.runs.request();
    for (const watcher of this.watchers) watcher();
  }

  private drawingChanged(change: DrawingChange): void {
    if (change.kind === 'replace') this.pointsReplaced();
    // An edit of the points on show, or its undo or redo: they are the person's now.
    else this.provenance.markChanged();
    const range = changedRange(change);
    if (range === 'all') this.pointChanges.markAll();
    else this.pointChanges.mark(range[0], range[1]);
    this.live?.apply(change);
    this.pointer.drawingChanged(change);
    this.inspector.drawingChanged(change);
    this.host.showHistory(this.drawing.canUndo, this.drawing.canRedo);
    this.layerControl.refresh();
    this.scoring.show(null);
    this.runs.request();
    this.host.requestDraw();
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
    if (back) this.fit(back.view);
    this.shown.replaced();
  }

  private liveUpdated(): void {
    const live = this.live!;
    // While a stroke or drag goes on the full result waits; count what the session has.
    if (this.pointer.editing && live.active) {
      const points = plural(this.drawing.points.count, 'point');
      this.host.status.setStats(`Editing · ${points} · ${plural(live.edges.count, 'edge')}`);
    }
    this.host.requestDraw();
  }

  /** What follows a new result on show (see ShownResult). */
  private resultArrived(result: Reconstruction, score: Promise<Score | null>): void {
    if (result.stages) this.stages.setStages(result.stages);
    this.inspector.resultArrived(result);
    this.live?.setColours(pointColours(result, this.drawing.points.count));
    this.layerControl.refresh();
    void this.scoring.resultShown(result, score);
    this.compare.refresh();
    this.host.stateChanged();
  }
}
