// The application: owns the drawing, the view and the current reconstruction, and
// wires the panels, tools, links, files and autosave to them. Reconstruction goes
// through the worker client only; the UI never touches the wasm module.
import type { Outcome, RecurveClient } from '../core/client';
import type { SessionClient } from '../core/sessionClient';
import type { AlgorithmInfo, DatasetCase, Reconstruction, Score } from '../core/types';
import { loadState, saveState, type SavedState } from './autosave';
import { el } from './dom';
import { Drawing, type DrawingChange } from './drawing';
import { defaultExampleId, examples, findExample } from './examples';
import { formatStats, plural } from './format';
import { FileActions } from './io';
import { installShortcuts, key, type Shortcut } from './keyboard';
import { Gallery } from './panels/gallery';
import { HelpOverlay } from './panels/help';
import type { ParamValue } from './panels/params';
import { StatusBar } from './panels/statusbar';
import { layerInfo, toolInfo, Toolbar } from './panels/toolbar';
import { pointColours } from './colours';
import { GlRenderer } from './glRender';
import { LiveSession } from './liveSession';
import { Overlay } from './overlay';
import { Renderer } from './render';
import { DirtyRange, type Layers, type Scene, type SceneRenderer } from './scene';
import { Sharing } from './sharing';
import { currentPalette, onThemeChange } from './theme';
import { ToolController, type ToolHost, type ToolId } from './tools';
import { boundsOf, Viewport } from './viewport';
import { decodeHash, LinkError, type ShareState } from './url';

/** δ for CNCUR measured on open and closed samples (tests/bench/default-delta.mjs). */
export const appDefaults: Record<string, Record<string, number>> = { cncur: { delta: 1.8 } };

/** The benchmark cases in the gallery: the core's default seed, as in docs/benchmark.md. */
export const benchmarkSeed = 1;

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

export class App implements ToolHost {
  readonly drawing = new Drawing();
  readonly viewport = new Viewport();
  readonly canvas: HTMLCanvasElement;
  readonly status = new StatusBar();
  readonly client: RecurveClient;
  readonly algorithms: AlgorithmInfo[];
  algorithm: string;
  layers: Layers = { points: true, delaunay: false, graph: false, result: true, truth: false };
  result: Reconstruction | null = null;
  /** Drawing version that `result` was computed for. */
  resultVersion = -1;
  example: TruthSource | null = null;

  private readonly renderer: SceneRenderer;
  private readonly overlay: Overlay;
  /** The drawing mirrored into an incremental session, or null without a session worker. */
  private readonly live: LiveSession | null;
  private readonly pointChanges = new DirtyRange();
  /** A stroke or drag is in progress. */
  private editing = false;
  /** A reconstruction was held back while editing. */
  private reconstructDeferred = false;
  private readonly toolbar: Toolbar;
  private readonly tools: ToolController;
  private readonly help: HelpOverlay;
  private readonly gallery: Gallery;
  private readonly sharing: Sharing;
  private readonly files: FileActions;
  private readonly paramState = new Map<string, Record<string, ParamValue>>();
  private delaunay: Uint32Array | null = null;
  private selection: Uint8Array | null = null;
  private lasso: number[] | null = null;
  private hover = -1;
  private spacing = 12;
  private drawQueued = false;
  private reconstructQueued = false;
  private paramsVersion = 0;
  private saveTimer: ReturnType<typeof setTimeout> | null = null;
  private autosaveWarned = false;
  private shortcutList: Shortcut[] | null = null;
  /** Whether the message on show is a reconstruction error (cleared by the next success). */
  private coreErrorShown = false;
  private benchmarkRequested = false;

  constructor(root: HTMLElement, client: RecurveClient, sessions: SessionClient | null = null) {
    this.client = client;
    this.algorithms = client.algorithms;
    this.algorithm = this.algorithms[0]?.id ?? 'cncur';
    for (const a of this.algorithms) this.paramState.set(a.id, this.defaultParams(a));

    this.canvas = el('canvas', {
      class: 'canvas',
      'data-testid': 'canvas',
      'aria-label': 'Drawing',
    });
    // WebGL2 on a GPU, else the 2D canvas; ?renderer=webgl2 or ?renderer=2d forces one.
    const asked = new URLSearchParams(location.search).get('renderer');
    const useGl = asked === 'webgl2' || (asked !== '2d' && GlRenderer.onHardware());
    this.renderer = (useGl && GlRenderer.create(this.canvas)) || new Renderer(this.canvas);
    this.canvas.dataset.renderer = this.renderer.kind;
    const overlayCanvas = el('canvas', { class: 'pointer-layer', 'aria-hidden': 'true' });
    this.overlay = new Overlay(overlayCanvas);
    this.live = sessions ? new LiveSession(sessions, this.drawing, this.options()) : null;
    if (this.live) this.live.onUpdate = () => this.liveUpdated();
    this.toolbar = new Toolbar(this.algorithms);
    this.help = new HelpOverlay(this.shortcuts());
    this.gallery = new Gallery(examples);
    this.tools = new ToolController(this);
    this.sharing = new Sharing(this);
    this.files = new FileActions(this);
    root.replaceChildren(
      this.toolbar.element,
      el('main', { class: 'stage' }, [this.canvas, overlayCanvas, this.status.message]),
      this.status.element,
      this.help.element,
      this.gallery.element,
      this.sharing.element,
      this.files.element,
    );

    this.toolbar.onTool = (t) => this.setTool(t);
    this.toolbar.onAction = (a) => this.act(a);
    this.toolbar.onAlgorithm = (id) => this.setAlgorithm(id);
    this.toolbar.onLayer = (layer, on) => this.setLayer(layer, on);
    this.toolbar.onSpacing = (px) => (this.spacing = px);
    this.toolbar.params.onChange = (name, value) => {
      this.paramsFor(this.algorithm)[name] = value;
      this.paramsChanged();
    };
    this.gallery.onPick = (id) => this.loadExample(id, true);
    this.gallery.onPickCase = (c) => this.loadCase(c);
    this.gallery.onShow = () => this.loadBenchmark();
    this.client.onBusyChange = (busy) => this.status.setBusy(busy);
    this.drawing.onChange((change) => this.drawingChanged(change));

    this.toolbar.setSpacing(this.spacing);
    this.setTool('add');
    this.showAlgorithm();
    this.refreshLayers();
    installShortcuts(
      () => this.shortcuts(),
      (held) => (this.tools.spaceHeld = held),
    );
    new ResizeObserver(() => this.resize()).observe(this.canvas);
    window.addEventListener('hashchange', () => void this.openHash(location.hash, true));
    onThemeChange(() => this.requestDraw());
    this.resize();
  }

  /** Restores the state from the link, else the autosave, else the default example. */
  async start(): Promise<void> {
    if (location.hash.length > 1 && (await this.openHash(location.hash, false))) return;
    const saved = await loadState(localStorage);
    if (saved && this.applyState(saved, false, 'the autosaved drawing')) return;
    this.loadExample(defaultExampleId, false);
  }

  // ---- ToolHost ----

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
    this.sharing.schedule();
    this.scheduleSave();
  }

  gesture(active: boolean): void {
    this.editing = active;
    if (!active && this.reconstructDeferred) this.requestReconstruct();
  }

  private liveUpdated(): void {
    const live = this.live!;
    // While a stroke or drag goes on the full result waits; count what the session has.
    if (this.editing && live.active) {
      this.status.setStats(
        `Editing · ${plural(this.drawing.points.count, 'point')} · ${plural(live.edges.count, 'edge')}`,
      );
    } else if (this.result && this.resultVersion === this.drawing.version) {
      // The session may just have found out the algorithm is global.
      this.status.setDetail(this.describeResult(this.result));
    }
    this.requestDraw();
  }

  requestDraw(): void {
    if (this.drawQueued) return;
    this.drawQueued = true;
    requestAnimationFrame(() => {
      this.drawQueued = false;
      this.draw();
    });
  }

  // ---- state ----

  paramsFor(algorithm: string): Record<string, ParamValue> {
    let p = this.paramState.get(algorithm);
    if (!p) this.paramState.set(algorithm, (p = {}));
    return p;
  }

  private options(): { algorithm: string; params: Record<string, number> } {
    return { algorithm: this.algorithm, params: this.currentParams() };
  }

  /** The parameters sent to the core: enabled ones only. */
  currentParams(): Record<string, number> {
    const out: Record<string, number> = {};
    for (const [name, v] of Object.entries(this.paramsFor(this.algorithm))) {
      if (v.enabled) out[name] = v.value;
    }
    return out;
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

  snapshotState(): SavedState {
    const example = this.unmodifiedExample;
    return {
      ...(example ? { example } : { points: this.drawing.points.snapshot() }),
      algorithm: this.algorithm,
      params: this.currentParams(),
      view: this.viewport.describe(),
    };
  }

  private defaultParams(a: AlgorithmInfo): Record<string, ParamValue> {
    const out: Record<string, ParamValue> = {};
    const preset = appDefaults[a.id] ?? {};
    for (const p of a.params) {
      const value = preset[p.name] ?? p.defaultValue;
      out[p.name] = { value, enabled: !p.optional || p.name in preset };
    }
    return out;
  }

  private setTool(tool: ToolId): void {
    this.tools.tool = tool;
    this.toolbar.setTool(tool);
    this.canvas.dataset.tool = tool;
    this.setHover(-1);
  }

  private setAlgorithm(id: string): void {
    if (!this.algorithms.some((a) => a.id === id)) return;
    this.algorithm = id;
    this.showAlgorithm();
    this.paramsChanged();
  }

  private showAlgorithm(): void {
    const info = this.algorithms.find((a) => a.id === this.algorithm);
    this.toolbar.setAlgorithm(this.algorithm);
    if (info) this.toolbar.params.show(info, this.paramsFor(this.algorithm));
  }

  private setLayer(layer: keyof Layers, on: boolean): void {
    this.layers[layer] = on;
    if (layer === 'delaunay') this.live?.setDelaunay(on);
    this.refreshLayers();
    // The Delaunay edges come with a reconstruction; fetch them when first shown.
    if (layer === 'delaunay' && on && !this.delaunay) this.requestReconstruct();
    this.requestDraw();
  }

  private refreshLayers(): void {
    this.toolbar.setLayers(this.layers, {
      delaunay: this.client.hasDelaunay,
      graph: Boolean(this.result?.graphEdges),
      truth: this.applicableTruth !== null,
    });
  }

  private paramsChanged(): void {
    ++this.paramsVersion;
    this.live?.setOptions(this.options());
    this.requestReconstruct();
  }

  private drawingChanged(change: DrawingChange): void {
    if (change.kind === 'move') this.pointChanges.mark(change.index);
    else if (change.kind === 'append') {
      this.pointChanges.mark(change.start, change.start + change.count);
    } else this.pointChanges.markAll();
    this.live?.apply(change);
    this.selection = null;
    this.hover = -1;
    this.toolbar.setHistory(this.drawing.canUndo, this.drawing.canRedo);
    this.refreshLayers();
    this.showScore(null);
    this.requestReconstruct();
    this.requestDraw();
  }

  // ---- reconstruction ----

  private requestReconstruct(): void {
    // While a stroke or drag goes on, the live session shows the curves; the full
    // reconstruction (polylines, score, Delaunay layer) runs once it ends.
    this.reconstructDeferred = this.editing && this.live?.active === true;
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
    let outcome: Outcome;
    try {
      outcome = await this.client.reconstruct(this.drawing.points.view(), this.options(), {
        delaunay: this.layers.delaunay && this.client.hasDelaunay,
        truth: this.applicableTruth,
      });
    } catch (error) {
      if (version !== this.drawing.version || paramsVersion !== this.paramsVersion) return;
      this.result = null;
      this.resultVersion = version;
      this.delaunay = null;
      const message = error instanceof Error ? error.message : String(error);
      this.status.setStats(`${plural(this.drawing.points.count, 'point')} · no result`);
      this.status.score.hide();
      this.status.showMessage(`The reconstruction failed: ${message}`, 'error');
      this.coreErrorShown = true;
      this.requestDraw();
      return;
    }
    if (outcome.status !== 'done') return;
    if (version !== this.drawing.version || paramsVersion !== this.paramsVersion) return;
    this.result = outcome.result;
    this.resultVersion = version;
    this.delaunay = outcome.delaunayEdges;
    this.live?.setColours(pointColours(outcome.result, this.drawing.points.count));
    this.refreshLayers();
    this.status.setStats(formatStats(outcome.result.stats));
    this.status.setDetail(this.describeResult(outcome.result));
    this.showScore(outcome.score);
    if (this.coreErrorShown) this.status.clearMessage();
    this.coreErrorShown = false;
    this.requestDraw();
    this.sharing.schedule();
    this.scheduleSave();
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
    parts.push(...r.warnings);
    // Say when editing cannot be incremental (a global algorithm, see liveSession.ts).
    if (this.live?.isLocal(this.algorithm) === false) parts.push('each edit recomputes in full');
    return parts.join(' · ');
  }

  private draw(): void {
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
      truth: this.applicableTruth,
      selection: this.selection,
      layers: this.layers,
    };
    const palette = currentPalette();
    this.renderer.draw(scene, this.viewport, palette);
    const h = this.hover;
    const hover: [number, number] | null =
      h >= 0 && h < count
        ? [
            this.viewport.toScreenX(this.drawing.points.x(h)),
            this.viewport.toScreenY(this.drawing.points.y(h)),
          ]
        : null;
    this.overlay.draw(this.lasso, hover, palette);
  }

  /** Updates the score panel; `score` is a fresh result's, or null to keep what is shown
   * while the truth applies. */
  private showScore(score: Score | null): void {
    const ex = this.example;
    const panel = this.status.score;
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

  private resize(): void {
    const rect = this.canvas.getBoundingClientRect();
    this.viewport.resize(rect.width, rect.height);
    this.renderer.resize(rect.width, rect.height);
    this.overlay.resize(rect.width, rect.height);
    this.draw();
  }

  fit(): void {
    this.viewport.fit(boundsOf(this.drawing.points.view()));
    this.viewChanged();
  }

  // ---- loading ----

  /** Loads a gallery example; `withParams` applies the parameters that suit it. */
  loadExample(id: string, undoable: boolean, withParams = true): boolean {
    const ex = findExample(id);
    if (!ex) return false;
    const data = ex.build();
    this.example = null;
    if (undoable) this.drawing.replace(data.xy, `example ${ex.id}`);
    else this.drawing.reset(data.xy);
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

  /** Loads one of the core's benchmark cases with its ground truth (one undo step). */
  loadCase(c: DatasetCase): void {
    this.example = null;
    this.drawing.replace(c.xy, `benchmark ${c.name}`);
    this.example = this.truthSource(c.name, c.name, false, c.truth);
    this.refreshLayers();
    this.fit();
  }

  /** Asks the worker for the benchmark cases the first time the gallery opens. */
  private loadBenchmark(): void {
    if (this.benchmarkRequested) return;
    this.benchmarkRequested = true;
    this.client.dataset(benchmarkSeed).then(
      (cases) => this.gallery.showBenchmark(cases, benchmarkSeed),
      (error: unknown) => {
        this.benchmarkRequested = false;
        this.gallery.showBenchmarkError(error instanceof Error ? error.message : String(error));
      },
    );
  }

  /** Replaces the points with imported ones (one undo step). */
  importPoints(xy: Float64Array, label: string): void {
    this.example = null;
    this.drawing.replace(xy, label);
    this.fit();
  }

  /** Opens a link's state; a bad link leaves everything as it was. Returns success. */
  async openHash(hash: string, undoable: boolean): Promise<boolean> {
    let state: ShareState | null;
    try {
      state = await decodeHash(hash);
    } catch (error) {
      const message = error instanceof LinkError ? error.message : `This link could not be read.`;
      this.status.showMessage(`${message} The drawing was left as it was.`, 'error');
      return false;
    }
    if (!state) return false;
    return this.applyState(state, undoable, 'this link');
  }

  /** Applies a link or autosave state after checking all of it. Returns success. */
  applyState(state: SavedState, undoable: boolean, source: string): boolean {
    const info = this.algorithms.find((a) => a.id === state.algorithm);
    if (!info) {
      this.status.showMessage(
        `${source} uses an unknown algorithm (“${state.algorithm}”); nothing was changed.`,
        'error',
      );
      return false;
    }
    const params: Record<string, ParamValue> = {};
    for (const p of info.params) {
      const v = state.params[p.name];
      if (v !== undefined && (v < p.min || v > p.max)) {
        this.status.showMessage(
          `${source} sets ${p.label} to ${v}, outside ${p.min}–${p.max}; nothing was changed.`,
          'error',
        );
        return false;
      }
      params[p.name] =
        v !== undefined
          ? { value: v, enabled: true }
          : { value: p.defaultValue, enabled: !p.optional };
    }
    const unknown = Object.keys(state.params).filter((k) => !info.params.some((p) => p.name === k));
    if (unknown.length > 0) {
      this.status.showMessage(
        `${source} has unknown parameters (${unknown.join(', ')}); nothing was changed.`,
        'error',
      );
      return false;
    }
    if (state.example !== undefined && !findExample(state.example)) {
      this.status.showMessage(
        `${source} names an example that does not exist; nothing was changed.`,
        'error',
      );
      return false;
    }
    this.algorithm = info.id;
    this.paramState.set(info.id, params);
    if (state.example !== undefined) this.loadExample(state.example, undoable, false);
    else {
      const xy = state.points ?? new Float64Array(0);
      this.example = null;
      if (undoable) this.drawing.replace(xy, 'link');
      else this.drawing.reset(xy);
    }
    this.showAlgorithm();
    this.paramsChanged();
    this.refreshLayers();
    if (state.view) {
      this.viewport.restore(state.view);
      this.viewChanged();
    } else this.fit();
    return true;
  }

  // ---- autosave ----

  private scheduleSave(): void {
    if (this.saveTimer) clearTimeout(this.saveTimer);
    this.saveTimer = setTimeout(() => void this.save(), 500);
  }

  private async save(): Promise<void> {
    // Only a state whose reconstruction succeeded is worth restoring.
    if (this.resultVersion !== this.drawing.version || !this.result) return;
    const outcome = await saveState(localStorage, this.snapshotState());
    if (outcome !== 'saved' && !this.autosaveWarned) {
      this.autosaveWarned = true;
      this.status.showMessage(
        outcome === 'too-large'
          ? 'This drawing is too large to autosave in the browser; export it to keep it.'
          : 'The browser refused to autosave this drawing; export it to keep it.',
        'note',
      );
    }
  }

  // ---- actions ----

  private act(action: string): void {
    switch (action) {
      case 'undo':
        this.drawing.undo();
        break;
      case 'redo':
        this.drawing.redo();
        break;
      case 'fit':
        this.fit();
        break;
      case 'clear':
        this.drawing.clear();
        break;
      case 'examples':
        this.gallery.toggle();
        break;
      case 'help':
        this.help.toggle();
        break;
      case 'share':
        void this.sharing.share();
        break;
      default:
        this.files.act(action);
    }
  }

  private selectAll(): void {
    this.selection = new Uint8Array(this.drawing.points.count).fill(1);
    this.requestDraw();
  }

  private deleteSelection(): void {
    const s = this.selection;
    if (!s) return;
    const indices: number[] = [];
    s.forEach((v, i) => v && indices.push(i));
    this.drawing.remove(indices);
  }

  private shortcuts(): Shortcut[] {
    if (this.shortcutList) return this.shortcutList;
    const centre = (factor: number) => () => {
      this.viewport.zoomAt(this.viewport.width / 2, this.viewport.height / 2, factor);
      this.viewChanged();
    };
    const spacing = (step: number) => () => {
      this.spacing = Math.min(60, Math.max(4, this.spacing + step));
      this.toolbar.setSpacing(this.spacing);
    };
    const list: Shortcut[] = toolInfo.map((t) => ({
      keys: t.key,
      action: `${t.label} tool: ${t.hint.toLowerCase()}`,
      match: key(t.key),
      run: () => this.setTool(t.id),
    }));
    list.push(
      {
        keys: 'Ctrl+Z',
        action: 'Undo',
        match: key('z', { mod: true, shift: false }),
        run: () => this.drawing.undo(),
      },
      {
        keys: 'Shift+Ctrl+Z',
        action: 'Redo',
        match: key('z', { mod: true, shift: true }),
        run: () => this.drawing.redo(),
      },
      {
        keys: 'Ctrl+Y',
        action: 'Redo',
        match: key('y', { mod: true }),
        run: () => this.drawing.redo(),
      },
      {
        keys: 'Ctrl+A',
        action: 'Select all points',
        match: key('a', { mod: true }),
        run: () => this.selectAll(),
      },
      {
        keys: 'Delete',
        action: 'Delete the selected points',
        match: (e) => e.key === 'Delete' || e.key === 'Backspace',
        run: () => this.deleteSelection(),
      },
      { keys: 'F', action: 'Fit the view to all points', match: key('f'), run: () => this.fit() },
      {
        keys: '+',
        action: 'Zoom in',
        match: (e) => !e.ctrlKey && !e.metaKey && (e.key === '+' || e.key === '='),
        run: centre(1.25),
      },
      {
        keys: '−',
        action: 'Zoom out',
        match: (e) => !e.ctrlKey && !e.metaKey && e.key === '-',
        run: centre(0.8),
      },
      {
        keys: '[',
        action: 'Stroke spacing smaller',
        match: (e) => e.key === '[',
        run: spacing(-2),
      },
      { keys: ']', action: 'Stroke spacing larger', match: (e) => e.key === ']', run: spacing(2) },
    );
    for (const l of layerInfo) {
      list.push({
        keys: l.key,
        action: `Show or hide: ${l.label}`,
        match: key(l.key),
        run: () => this.setLayer(l.id, !this.layers[l.id]),
      });
    }
    this.algorithms.slice(0, 9).forEach((a, i) => {
      list.push({
        keys: String(i + 1),
        action: `Algorithm: ${a.name}`,
        match: key(String(i + 1)),
        run: () => this.setAlgorithm(a.id),
      });
    });
    list.push(
      { keys: 'X', action: 'Open the examples', match: key('x'), run: () => this.gallery.toggle() },
      {
        keys: 'Ctrl+O',
        action: 'Import a point file',
        match: key('o', { mod: true }),
        run: () => this.files.act('import'),
      },
      {
        keys: '?',
        action: 'Show or hide this help',
        match: (e) => e.key === '?',
        run: () => this.help.toggle(),
      },
      {
        keys: 'Esc',
        action: 'Close overlays, clear the selection',
        match: (e) => e.key === 'Escape',
        run: () => {
          this.help.hide();
          this.gallery.hide();
          this.sharing.hide();
          this.selection = null;
          this.requestDraw();
        },
      },
    );
    this.shortcutList = list;
    return list;
  }
}
