// Builds the page and wires it: the editor (which owns the state), the drawing area, the
// tools and shortcuts, the panels, links, files and the benchmark gallery. Everything
// that decides what happens lives in the editor and the commands; this only connects.
import type { RecurveClient } from './core/client';
import type { SessionClient } from './core/sessionClient';
import { Editor, type EditorHost } from './editor/editor';
import { examples } from './editor/examples';
import { runAction, shortcuts, type CommandHost } from './input/commands';
import { installShortcuts, type Shortcut } from './input/keyboard';
import { cursorHelp } from './input/keyboardCursor';
import { installPaste, type PasteHost } from './input/paste';
import type { ToolId } from './input/tools';
import type { FileActions } from './ui/fileActions';
import { embedModeOf } from './io/embed';
import type { Sharing } from './ui/sharing';
import { onThemeChange } from './render/theme';
import { connectGallery } from './ui/benchmarkGallery';
import { installCanvasPress } from './ui/canvasPress';
import { CursorReadout } from './ui/cursorReadout';
import { DrawingView } from './ui/drawingView';
import { fileActionsFor, sharingFor } from './ui/editorIo';
import { AboutPanel } from './ui/panels/about';
import { SlowRunDialog } from './ui/panels/confirmDialog';
import { CurveInspectorPanel } from './ui/panels/curveInspector';
import { ResultsTablePanel } from './ui/panels/resultsTable';
import { SavedDrawingsList } from './ui/panels/savedDrawings';
import { RunStatus } from './ui/panels/runStatus';
import { EmbedBar } from './ui/panels/embedBar';
import { Gallery } from './ui/panels/gallery';
import { HelpOverlay } from './ui/panels/help';
import { StageBar } from './ui/panels/stageBar';
import { StatusBar } from './ui/panels/statusbar';
import { Toolbar } from './ui/panels/toolbar';
import { TypedPointsDialog } from './ui/panels/typedPoints';
import { ResultsTableToggle } from './ui/resultsTableToggle';

/** Whether the toolbar is folded on a phone, kept from visit to visit. */
const toolbarCollapsedKey = 'recurve.toolbarCollapsed';

/** A remembered setting; false where storage is unavailable (private mode, blocked). */
function readFlag(key: string): boolean {
  try {
    return localStorage.getItem(key) === 'true';
  } catch {
    return false;
  }
}

function writeFlag(key: string, on: boolean): void {
  try {
    localStorage.setItem(key, String(on));
  } catch {
    // Not remembered: the setting still applies to this visit.
  }
}

export class App implements CommandHost {
  readonly editor: Editor;
  private readonly status = new StatusBar();
  private readonly cursor = new CursorReadout();
  private readonly view: DrawingView;
  private readonly toolbar: Toolbar;
  private readonly help: HelpOverlay;
  private readonly gallery = new Gallery(examples);
  private readonly about = new AboutPanel();
  private readonly stageBar = new StageBar();
  private readonly inspectorPanel = new CurveInspectorPanel();
  private readonly sharing: Sharing;
  private readonly files: FileActions;
  private readonly shortcutList: Shortcut[];
  private readonly runStatus = new RunStatus();
  private readonly slowRunDialog = new SlowRunDialog();
  private readonly resultsPanel: ResultsTablePanel;
  private readonly results: ResultsTableToggle;
  private readonly typed: TypedPointsDialog;

  constructor(root: HTMLElement, client: RecurveClient) {
    this.toolbar = new Toolbar(client.algorithms);
    this.resultsPanel = new ResultsTablePanel(client.algorithms);
    // The embeddable viewer (?embed=1, or ?embed=edit): no autosave, the toolbar hidden
    // (edit keeps its tools), the algorithm and an "Open in Recurve" link in the bar.
    const embed = embedModeOf(location.search);
    const embedBar = embed ? new EmbedBar() : null;
    const host: EditorHost = {
      status: this.status,
      requestDraw: () => this.view.requestDraw(),
      showAlgorithm: (info, params) => {
        this.toolbar.setAlgorithm(info.id);
        this.toolbar.params.show(info, params);
        this.resultsPanel.setCurrent(info.id);
        this.view.compare.update();
        embedBar?.setAlgorithm(info.name);
      },
      showLayers: (layers, available) => this.toolbar.setLayers(layers, available),
      showHistory: (canUndo, canRedo) => this.toolbar.setHistory(canUndo, canRedo),
      showSelection: (count) => this.toolbar.setSelection(count > 0),
      stateChanged: () => this.sharing.schedule(),
      showOwnDrawing: (available) => this.toolbar.setRestore(available),
      showRun: (run) => this.runStatus.show(run),
      confirmSlowRun: (question) => this.slowRunDialog.ask(question),
      showCompare: (comparison) => this.view.compare.show(comparison),
      showStages: (view) => {
        this.stageBar.show(view);
        this.toolbar.setStagesOn(view.on);
      },
      showInspection: (lines) => this.inspectorPanel.show(lines),
    };
    const editor = new Editor({
      client,
      algorithms: client.algorithms,
      host,
      storage: embed ? null : localStorage,
      tabStorage: embed ? null : sessionStorage,
    });
    this.editor = editor;
    this.view = new DrawingView({
      editor,
      algorithms: client.algorithms,
      renderer: new URLSearchParams(location.search).get('renderer'),
      message: this.status.message,
      emptyHint: embed !== 'view',
      viewOnly: embed === 'view',
      cursor: this.cursor.show,
      description: this.status.description,
    });
    const showMessage = (text: string, kind: 'error' | 'note') =>
      this.status.showMessage(text, kind);
    // Pasted and typed points go in as one undo step; off the canvas they would seem
    // lost, so then the view shows them all.
    const pointText: PasteHost = {
      addPoints: (xy) => {
        editor.loader.addPoints(xy);
        if (!editor.viewport.showsAll(xy)) editor.fit();
      },
      showMessage,
    };
    this.typed = new TypedPointsDialog(pointText);
    this.shortcutList = shortcuts(this);
    // Pasting is an event of its own, not a key, and the drawing's own keys are the
    // keyboard cursor's: the help lists them beside the shortcuts.
    const paste = { keys: 'Ctrl+V', action: 'Paste points (x y lines) into the drawing' };
    this.help = new HelpOverlay(
      embed === 'view' ? this.shortcutList : [...this.shortcutList, paste, ...cursorHelp],
    );
    this.sharing = sharingFor(editor, client, showMessage);
    this.files = fileActionsFor(editor, client, this.view.canvas, showMessage);
    this.results = new ResultsTableToggle(this.resultsPanel, client, editor, (open) =>
      this.view.panelShown(open),
    );
    const saved = new SavedDrawingsList(editor, client.algorithms);
    this.gallery.showSaved(saved.element, () => saved.refresh());
    saved.onPick = () => this.gallery.hide();
    this.status.element.append(this.cursor.element, this.runStatus.element);
    this.view.element.append(this.inspectorPanel.element);
    this.inspectorPanel.onClose = () => editor.inspector.close();
    root.replaceChildren(
      this.toolbar.element,
      this.view.compare.bar,
      this.view.element,
      this.stageBar.element,
      this.resultsPanel.element,
      this.status.element,
      this.slowRunDialog.element,
      this.help.element,
      this.about.element,
      this.gallery.element,
      this.typed.element,
      this.sharing.element,
      this.files.element,
    );
    if (embed && embedBar) {
      root.dataset.embed = embed;
      embedBar.attach(this.status.element);
    }

    this.toolbar.onTool = (t) => this.setTool(t);
    this.toolbar.onAction = (a) => runAction(this, a);
    this.toolbar.onAlgorithm = (id) => editor.choice.select(id);
    this.toolbar.onLayer = (layer, on) => editor.layerControl.set(layer, on);
    this.toolbar.onSpacing = (px) => (editor.pointer.spacing = px);
    this.toolbar.onPerturb = (action) => editor.robustness.apply(action);
    if (!embed) {
      this.toolbar.setCollapsed(readFlag(toolbarCollapsedKey));
      this.toolbar.onCollapse = (collapsed) => writeFlag(toolbarCollapsedKey, collapsed);
    }
    this.toolbar.params.onChange = (name, value) => editor.choice.setParam(name, value);
    this.toolbar.params.reserveFor(client.algorithms);
    this.stageBar.controls = editor.stages;
    connectGallery(this.gallery, client, editor);
    installCanvasPress(this.view.canvas, () => this.toolbar.closeMenus());
    client.onBusyChange = (busy) => this.status.setBusy(busy);
    this.runStatus.controls = editor.runs;
    this.runStatus.markStale([this.view.element, this.status.element]);

    this.toolbar.setSpacing(editor.pointer.spacing);
    this.setTool(embed === 'view' ? 'pan' : 'add');
    editor.showAll();
    if (embed !== 'view') {
      installShortcuts(
        () => this.activeShortcuts(),
        (held) => this.view.holdSpace(held),
      );
      installPaste(pointText, () => !this.dialogOpen());
    }
    window.addEventListener('hashchange', (e) => {
      // The hash as changed, not as it is now: a pending link update may have replaced it.
      void editor.loader.openHash(new URL(e.newURL).hash, true).then((opened) => {
        // A link that did not open leaves the drawing as it was: so does the address, so
        // that a reload brings back what is on show, not the bad link.
        if (!opened) void this.sharing.write();
      });
    });
    if (!embed) {
      window.addEventListener('storage', (e) => {
        if (e.storageArea === localStorage) editor.provenance.storageChanged(e.key);
      });
      // A change made just before the tab closes is saved without waiting.
      window.addEventListener('pagehide', () => editor.provenance.closing());
      document.addEventListener('visibilitychange', () => {
        if (document.visibilityState === 'hidden') void editor.provenance.flush();
      });
    }
    onThemeChange(() => {
      this.view.requestDraw();
      this.gallery.repaint();
    });
    this.view.resize();
  }

  /** Restores the state from the link, else the autosave, else the default example. */
  start(): Promise<void> {
    return this.editor.loader.start(location.hash);
  }

  /** Resolves once the first curves (or the first failure) are on the page. */
  firstShown(): Promise<void> {
    return this.editor.shown.firstShown;
  }

  /** Edits go through live sessions from now on. */
  useSessions(sessions: SessionClient): void {
    this.editor.useSessions(sessions);
  }

  // ---- CommandHost ----

  setTool(tool: ToolId): void {
    this.view.setTool(tool);
    this.toolbar.setTool(tool);
    this.editor.pointer.setHover(-1);
  }

  setSpacing(px: number): void {
    this.editor.pointer.spacing = px;
    this.toolbar.setSpacing(px);
  }

  toggleGallery(): void {
    this.gallery.toggle();
  }

  toggleHelp(): void {
    this.help.toggle();
  }

  toggleAbout(): void {
    this.about.toggle(this.editor.choice.info());
  }

  closeOverlays(): void {
    this.typed.hide();
    this.help.hide();
    this.about.hide();
    this.gallery.hide();
    this.sharing.hide();
    this.toolbar.closeMenus();
  }

  /** While a dialog is open the page behind it takes no shortcuts: Esc closes it, and `?`
   * the help. */
  private activeShortcuts(): Shortcut[] {
    if (!this.dialogOpen()) return this.shortcutList;
    return this.shortcutList.filter(
      (s) => s.keys === 'Esc' || (s.keys === '?' && this.help.visible),
    );
  }

  private dialogOpen(): boolean {
    return this.help.visible || this.about.visible || this.gallery.visible || this.typed.visible;
  }

  typePoints(): void {
    this.typed.toggle();
  }

  share(): void {
    void this.sharing.share();
  }

  fileAction(action: string): void {
    this.files.act(action);
  }

  toggleCompare(): void {
    this.view.toggleCompare();
  }

  /** The results table follows the drawing only while it is open. */
  toggleResults(): void {
    this.results.toggle();
  }
}
