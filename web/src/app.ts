// Builds the page and wires it: the editor (which owns the state), the renderer, the
// tools and shortcuts, the panels, links, files and the benchmark gallery. Everything
// that decides what happens lives in the editor and the commands; this only connects.
import type { RecurveClient } from './core/client';
import type { SessionClient } from './core/sessionClient';
import { Editor, type EditorHost } from './editor/editor';
import { examples } from './editor/examples';
import { runAction, shortcuts, type CommandHost } from './input/commands';
import { installShortcuts, type Shortcut } from './input/keyboard';
import { ToolController, type ToolId } from './input/tools';
import { FileActions } from './io/fileActions';
import { Sharing } from './io/sharing';
import { Overlay } from './render/overlay';
import { pickRenderer } from './render/pickRenderer';
import type { SceneRenderer } from './render/scene';
import { currentPalette, onThemeChange } from './render/theme';
import { el } from './ui/dom';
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
  private readonly stageBar = new StageBar();
  private readonly sharing: Sharing;
  private readonly files: FileActions;
  private readonly shortcutList: Shortcut[];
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
    const host: EditorHost = {
      status: this.status,
      requestDraw: () => this.requestDraw(),
      showAlgorithm: (info, params) => {
        this.toolbar.setAlgorithm(info.id);
        this.toolbar.params.show(info, params);
      },
      showLayers: (layers, available) => this.toolbar.setLayers(layers, available),
      showHistory: (canUndo, canRedo) => this.toolbar.setHistory(canUndo, canRedo),
      stateChanged: () => this.sharing.schedule(),
      showOwnDrawing: (available) => this.toolbar.setRestore(available),
      showStages: (view) => {
        this.stageBar.show(view);
        this.toolbar.setStagesOn(view.on);
      },
    };
    const editor = new Editor({ client, host, sessions, storage: localStorage });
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
      showMessage,
    });
    root.replaceChildren(
      this.toolbar.element,
      el('main', { class: 'stage' }, [this.canvas, overlayCanvas, this.status.message]),
      this.stageBar.element,
      this.status.element,
      this.help.element,
      this.gallery.element,
      this.sharing.element,
      this.files.element,
    );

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
    this.gallery.onShow = () => this.loadBenchmark();
    client.onBusyChange = (busy) => this.status.setBusy(busy);

    this.toolbar.setSpacing(editor.spacing);
    this.setTool('add');
    editor.showAll();
    installShortcuts(
      () => this.shortcutList,
      (held) => (this.tools.spaceHeld = held),
    );
    new ResizeObserver(() => this.resize()).observe(this.canvas);
    window.addEventListener('hashchange', () => void editor.openHash(location.hash, true));
    onThemeChange(() => this.requestDraw());
    this.resize();
  }

  /** Restores the state from the link, else the autosave, else the default example. */
  start(): Promise<void> {
    return this.editor.start(location.hash);
  }

  // ---- CommandHost ----

  setTool(tool: ToolId): void {
    this.tools.tool = tool;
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

  closeOverlays(): void {
    this.help.hide();
    this.gallery.hide();
    this.sharing.hide();
  }

  share(): void {
    void this.sharing.share();
  }

  fileAction(action: string): void {
    this.files.act(action);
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
    this.renderer.draw(scene, this.editor.viewport, palette);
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
