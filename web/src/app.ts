// Builds the page and wires it: the editor (which owns the state), the renderer, the
// tools and shortcuts, the panels, links, files and the benchmark gallery. Everything
// that decides what happens lives in the editor and the commands; this only connects.
import type { RecurveClient } from './core/client';
import type { SessionClient } from './core/sessionClient';
import { CaseScores } from './editor/caseScores';
import type { CompareMode } from './editor/compare';
import { Editor, type EditorHost } from './editor/editor';
import { enabledParams } from './editor/parameters';
import { ResultsTableModel } from './editor/resultsTable';
import { examples } from './editor/examples';
import { runAction, shortcuts, type CommandHost } from './input/commands';
import { installShortcuts, type Shortcut } from './input/keyboard';
import { ToolController, type ToolId } from './input/tools';
import { FileActions } from './io/fileActions';
import { embedModeOf } from './io/embed';
import { Sharing } from './io/sharing';
import { Overlay } from './render/overlay';
import { pickRenderer } from './render/pickRenderer';
import type { SceneRenderer } from './render/scene';
import { currentPalette, onThemeChange } from './render/theme';
import { installCanvasPress } from './ui/canvasPress';
import { el } from './ui/dom';
import { AboutPanel } from './ui/panels/about';
import { CompareView } from './ui/panels/compareView';
import { SlowRunDialog } from './ui/panels/confirmDialog';
import { ResultsTablePanel } from './ui/panels/resultsTable';
import { RunStatus } from './ui/panels/runStatus';
import { EmbedBar } from './ui/panels/embedBar';
import { Gallery } from './ui/panels/gallery';
import { HelpOverlay } from './ui/panels/help';
import { StageBar } from './ui/panels/stageBar';
import { StatusBar } from './ui/panels/statusbar';
import { Toolbar } from './ui/panels/toolbar';

/** The benchmark cases in the gallery: the core's default seed, as in docs/benchmark.md. */
export const benchmarkSeed = 1;

export class App implements CommandHost {
  readonly editor: Editor;
  private readonly canvas: HTMLCanvasElement;
  private readonly status = new StatusBar();
  private readonly client: RecurveClient;
  private readonly renderer: SceneRenderer;
  private readonly overlay: Overlay;
  private readonly toolbar: Toolbar;
  private readonly tools: ToolController;
  private readonly help: HelpOverlay;
  private readonly gallery = new Gallery(examples);
  private readonly about = new AboutPanel();
  private readonly stageBar = new StageBar();
  private readonly sharing: Sharing;
  private readonly files: FileActions;
  private readonly shortcutList: Shortcut[];
  private readonly stage: HTMLElement;
  private readonly compareView: CompareView;
  private readonly runStatus = new RunStatus();
  private readonly slowRunDialog = new SlowRunDialog();
  private readonly resultsPanel = new ResultsTablePanel();
  private results: { model: ResultsTableModel; stop: () => void } | null = null;
  /** The canvas is about to change width (split view on or off): fit once it has. */
  private fitAfterResize = false;
  private drawQueued = false;
  private benchmarkRequested = false;

  constructor(root: HTMLElement, client: RecurveClient, sessions: SessionClient | null = null) {
    this.client = client;
    this.canvas = el('canvas', {
      class: 'canvas',
      'data-testid': 'canvas',
      'aria-label': 'Drawing',
    });
    const asked = new URLSearchParams(location.search).get('renderer');
    this.renderer = pickRenderer(this.canvas, asked);
    this.canvas.dataset.renderer = this.renderer.kind;
    const overlayCanvas = el('canvas', {
      class: 'pointer-layer',
      'data-testid': 'overlay',
      'aria-hidden': 'true',
    });
    this.overlay = new Overlay(overlayCanvas);
    this.toolbar = new Toolbar(client.algorithms);
    // The embeddable viewer (?embed=1, or ?embed=edit): no autosave, the toolbar hidden
    // (edit keeps its tools), the algorithm and an "Open in Recurve" link in the bar.
    const embed = embedModeOf(location.search);
    const embedBar = embed ? new EmbedBar() : null;
    const host: EditorHost = {
      status: this.status,
      requestDraw: () => this.requestDraw(),
      showAlgorithm: (info, params) => {
        this.toolbar.setAlgorithm(info.id);
        this.toolbar.params.show(info, params);
        this.resultsPanel.setCurrent(info.id);
        this.compareView?.update();
        embedBar?.setAlgorithm(info.name);
      },
      showLayers: (layers, available) => this.toolbar.setLayers(layers, available),
      showHistory: (canUndo, canRedo) => this.toolbar.setHistory(canUndo, canRedo),
      showSelection: (count) => this.toolbar.setSelection(count > 0),
      stateChanged: () => this.sharing.schedule(),
      showOwnDrawing: (available) => this.toolbar.setRestore(available),
      showRun: (run) => this.runStatus.show(run),
      confirmSlowRun: (question) => this.slowRunDialog.ask(question),
      showCompare: (comparison) => this.compareView.show(comparison),
      showStages: (view) => {
        this.stageBar.show(view);
        this.toolbar.setStagesOn(view.on);
      },
    };
    const editor = new Editor({ client, host, sessions, storage: embed ? null : localStorage });
    this.editor = editor;
    const showMessage = (text: string, kind: 'error' | 'note') =>
      this.status.showMessage(text, kind);
    this.shortcutList = shortcuts(this);
    this.help = new HelpOverlay(this.shortcutList);
    this.tools = new ToolController(this.canvas, editor);
    this.sharing = new Sharing({
      snapshotState: () => editor.snapshotState(),
      points: () => editor.drawing.points.view(),
      drawingVersion: () => editor.drawing.version,
      freshResult: () => editor.freshResult(),
      reconstruct: (xy, options, request) => client.reconstruct(xy, options, request),
      showMessage,
    });
    this.files = new FileActions({
      points: () => editor.drawing.points.view(),
      freshResult: () => editor.freshResult(),
      options: () => editor.options(),
      canvas: this.canvas,
      importPoints: (xy, label) => editor.importPoints(xy, label),
      truth: () => editor.applicableTruth,
      caseName: () => editor.example?.title ?? null,
      importCase: (xy, truth, title) => editor.importCase(xy, truth, title),
      showMessage,
    });
    this.stage = el('main', { class: 'stage' }, [this.canvas, overlayCanvas, this.status.message]);
    this.compareView = new CompareView({
      algorithms: client.algorithms,
      stage: this.stage,
      mainCanvas: this.canvas,
      createRenderer: (canvas) => pickRenderer(canvas, asked),
      createTools: (canvas) => new ToolController(canvas, editor),
      requestDraw: () => this.requestDraw(),
    });
    this.stage.append(
      this.compareView.canvas,
      this.compareView.layerCanvas,
      this.compareView.captions,
    );
    this.status.element.append(this.runStatus.element);
    root.replaceChildren(
      this.toolbar.element,
      this.compareView.bar,
      this.stage,
      this.stageBar.element,
      this.resultsPanel.element,
      this.status.element,
      this.slowRunDialog.element,
      this.help.element,
      this.about.element,
      this.gallery.element,
      this.sharing.element,
      this.files.element,
    );
    if (embed && embedBar) {
      root.dataset.embed = embed;
      embedBar.attach(this.status.element);
    }

    this.toolbar.onTool = (t) => this.setTool(t);
    this.toolbar.onAction = (a) => runAction(this, a);
    this.toolbar.onAlgorithm = (id) => editor.setAlgorithm(id);
    this.toolbar.onLayer = (layer, on) => editor.setLayer(layer, on);
    this.toolbar.onSpacing = (px) => (editor.spacing = px);
    this.toolbar.params.onChange = (name, value) => editor.setParam(name, value);
    this.stageBar.onPrevious = () => editor.stages.previous();
    this.stageBar.onNext = () => editor.stages.next();
    this.stageBar.onTogglePlay = () => editor.stages.togglePlay();
    this.stageBar.onGo = (index) => editor.stages.go(index);
    this.gallery.onPick = (id) => editor.loadExample(id, true);
    this.gallery.onPickCase = (c) => editor.loadCase(c);
    this.gallery.onShow = () => {
      scores.setOptions(editor.options());
      this.loadBenchmark();
    };
    // Cases are scored on a channel of their own: they never supersede the drawing's run.
    const scores = new CaseScores((c, options) =>
      client
        .reconstruct(c.xy, options, { channel: 'gallery', truth: c.truth })
        .then((outcome) => (outcome.status === 'done' ? outcome.score : null)),
    );
    this.gallery.useScores(scores);
    this.toolbar.params.reserveFor(client.algorithms);
    installCanvasPress(this.canvas, () => this.toolbar.closeMenus());
    client.onBusyChange = (busy) => this.status.setBusy(busy);
    this.runStatus.onCancel = () => editor.cancelRun();
    this.runStatus.onRunAnyway = () => editor.runAnyway();
    this.stage.dataset.stale = this.status.element.dataset.stale = 'false';
    this.runStatus.onStale = (stale) => {
      this.stage.dataset.stale = String(stale);
      this.status.element.dataset.stale = String(stale);
    };
    this.compareView.onMode = (mode) => this.setCompareMode(mode);
    this.compareView.onAlgorithm = (side, id) => editor.comparison?.setAlgorithm(side, id);
    this.compareView.onSelect = (side) => editor.comparison?.select(side);
    this.compareView.onClose = () => this.setCompareMode(null);
    this.compareView.onStop = () => editor.comparison?.stop();
    this.resultsPanel.onPick = (id) => editor.setAlgorithm(id);
    this.resultsPanel.onClose = () => this.toggleResults();

    this.toolbar.setSpacing(editor.spacing);
    this.setTool(embed === 'view' ? 'pan' : 'add');
    editor.showAll();
    if (embed !== 'view') {
      installShortcuts(
        () => this.activeShortcuts(),
        (held) => (this.tools.spaceHeld = this.compareView.tools.spaceHeld = held),
      );
    }
    new ResizeObserver(() => this.resize()).observe(this.canvas);
    window.addEventListener('hashchange', () => void editor.openHash(location.hash, true));
    onThemeChange(() => {
      this.requestDraw();
      this.gallery.repaint();
    });
    this.resize();
  }

  /** Restores the state from the link, else the autosave, else the default example. */
  start(): Promise<void> {
    return this.editor.start(location.hash);
  }

  // ---- CommandHost ----

  setTool(tool: ToolId): void {
    this.tools.tool = tool;
    this.compareView.tools.tool = tool;
    this.compareView.canvas.dataset.tool = tool;
    this.toolbar.setTool(tool);
    this.canvas.dataset.tool = tool;
    this.editor.setHover(-1);
  }

  setSpacing(px: number): void {
    this.editor.spacing = px;
    this.toolbar.setSpacing(px);
  }

  toggleGallery(): void {
    this.gallery.toggle();
  }

  toggleHelp(): void {
    this.help.toggle();
  }

  toggleAbout(): void {
    this.about.toggle(this.editor.algorithms.find((a) => a.id === this.editor.algorithm));
  }

  closeOverlays(): void {
    this.help.hide();
    this.about.hide();
    this.gallery.hide();
    this.sharing.hide();
    this.toolbar.closeMenus();
  }

  /** While a dialog is open the page behind it takes no shortcuts: Esc closes it, and `?`
   * the help. */
  private activeShortcuts(): Shortcut[] {
    if (!this.help.visible && !this.about.visible && !this.gallery.visible) {
      return this.shortcutList;
    }
    return this.shortcutList.filter(
      (s) => s.keys === 'Esc' || (s.keys === '?' && this.help.visible),
    );
  }

  share(): void {
    void this.sharing.share();
  }

  fileAction(action: string): void {
    this.files.act(action);
  }

  toggleCompare(): void {
    this.setCompareMode(this.editor.comparison ? null : 'split');
  }

  /** The results table follows the drawing only while it is open. */
  toggleResults(): void {
    if (this.results) {
      this.results.stop();
      this.results.model.close();
      this.results = null;
      this.resultsPanel.hide();
      return;
    }
    const editor = this.editor;
    const model = new ResultsTableModel(
      this.client,
      {
        algorithms: editor.algorithms,
        costs: editor.costs,
        points: () => editor.drawing.points.view(),
        truth: () => editor.applicableTruth,
        params: (id) => enabledParams(editor.paramsFor(id)),
      },
      window,
    );
    this.results = { model, stop: editor.watch(() => model.changed()) };
    this.resultsPanel.show(model);
    this.resultsPanel.setCurrent(editor.algorithm);
    model.open();
  }

  private setCompareMode(mode: CompareMode | null): void {
    const before = this.editor.comparison?.mode ?? null;
    if (mode) this.editor.openCompare(mode);
    else this.editor.closeCompare();
    if ((before === 'split') !== (mode === 'split')) this.fitAfterResize = true;
  }

  // ---- drawing ----

  private requestDraw(): void {
    if (this.drawQueued) return;
    this.drawQueued = true;
    requestAnimationFrame(() => {
      this.drawQueued = false;
      this.draw();
    });
  }

  private draw(): void {
    const palette = currentPalette();
    const scene = this.editor.scene();
    if (this.editor.comparison) {
      this.compareView.draw(this.renderer, scene, this.editor.viewport, palette);
    } else this.renderer.draw(scene, this.editor.viewport, palette);
    this.overlay.draw(
      this.editor.lasso,
      this.editor.hoverOnScreen(),
      palette,
      scene.layers.proxy ? scene.proxy : null,
      this.editor.viewport,
      this.editor.stageMarks(),
    );
  }

  private resize(): void {
    const rect = this.canvas.getBoundingClientRect();
    this.editor.viewport.resize(rect.width, rect.height);
    this.renderer.resize(rect.width, rect.height);
    this.overlay.resize(rect.width, rect.height);
    if (this.fitAfterResize) {
      this.fitAfterResize = false;
      this.editor.fit();
    }
    this.draw();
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
}
