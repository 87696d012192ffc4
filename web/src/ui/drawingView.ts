// The drawing area, the page's <main>: the main canvas with its renderer and tools, the
// overlay for what follows the pointer, and compare mode's canvases and captions. It
// draws at most one frame per animation frame and follows the canvas's size; while a
// panel below it (the results table) takes part of the page, the drawing is fitted to
// what is left, and the view goes back when the panel closes. The canvas takes the
// keyboard focus: a cursor then stands in for the pointer (input/keyboardCursor.ts), and
// what it does is said in a live region for screen readers.
import type { AlgorithmInfo } from '../core/types';
import type { CompareMode, Comparison } from '../editor/compare';
import { cursorKeysText, KeyboardCursor } from '../input/keyboardCursor';
import { ToolController, type ToolHost, type ToolId } from '../input/tools';
import { Overlay, type InspectedMarks, type StageMarks } from '../render/overlay';
import { pickRenderer } from '../render/pickRenderer';
import { takeFrameChanges, type Scene } from '../model/scene';
import { FreeAreaFit, type Viewport } from '../model/viewport';
import type { SceneRenderer } from '../render/sceneRenderer';
import { currentPalette } from '../render/theme';
import { el } from './dom';
import { CompareView } from './panels/compareView';

/** With no pan, pinch or wheel for this long (ms), the view has rested: draw it in full. */
const viewRestMs = 150;

/** What the drawing area shows of the editor, and what its tools and compare bar edit. */
export interface DrawingEditor {
  readonly viewport: Viewport;
  /** What the tools edit besides the points, with the lasso they drag. */
  readonly pointer: ToolHost & { readonly lasso: number[] | null };
  /** What a frame shows. */
  readonly frames: {
    scene(): Scene;
    hoverOnScreen(): [number, number] | null;
    stageMarks(): StageMarks | null;
    inspected(): InspectedMarks | null;
  };
  readonly compare: {
    readonly comparison: Comparison | null;
    open(mode: CompareMode): unknown;
    close(): void;
  };
  fit(): void;
  /** The view moved (the link and the autosave follow). */
  viewChanged(): void;
}

export interface DrawingViewOptions {
  editor: DrawingEditor;
  algorithms: AlgorithmInfo[];
  /** The renderer asked for (`?renderer=`), or null to pick one. */
  renderer: string | null;
  /** Shown over the drawing (the status bar's message). */
  message: HTMLElement;
  /** Whether an empty drawing says how to start one (not in a view-only embed). */
  emptyHint: boolean;
  /** A view-only page (the embed): compare mode shows both sides but offers no control
   * that changes them. */
  viewOnly?: boolean;
  /** Told the world point under the pointer, or null once it leaves the canvas. */
  cursor?: CursorListener;
  /** The text alternative of what the drawing shows, kept up to date by its owner: the
   * canvas names it as its description. */
  description?: HTMLElement;
}

/** Gets the pointer's world point with the size of a pixel in world units. */
export type CursorListener = (at: { x: number; y: number; pixelSize: number } | null) => void;

/** How to start a drawing, over the empty canvas. A DOM element, so that screen readers
 * read it; it lets every press through to the canvas below. */
function emptyHint(): HTMLElement {
  return el('div', { class: 'empty-hint', 'data-testid': 'empty-hint', hidden: true }, [
    el('p', { text: 'Click to add points, drag with the Stroke tool (S) to draw a stroke' }),
    el('p', { text: 'or paste x y lines (Ctrl+V, ⌘V on a Mac) or drop a point file' }),
  ]);
}

const cursorKeys = new Set(['ArrowLeft', 'ArrowRight', 'ArrowUp', 'ArrowDown', 'Enter']);

export class DrawingView {
  readonly element: HTMLElement;
  readonly canvas: HTMLCanvasElement;
  readonly compare: CompareView;
  private readonly editor: DrawingEditor;
  private readonly renderer: SceneRenderer;
  private readonly overlay: Overlay;
  private readonly tools: ToolController;
  /** The canvas is about to change width (split view on or off): fit once it has. */
  private fitAfterResize = false;
  /** The drawing fitted to the area a panel leaves free (see FreeAreaFit). */
  private readonly freeArea = new FreeAreaFit();
  private drawQueued = false;
  /** A pan, pinch or wheel zoom is moving the view (see SceneRenderer.draw). */
  private viewMoving = false;
  private viewRestTimer: ReturnType<typeof setTimeout> | null = null;
  private readonly hint: HTMLElement | null;
  private readonly cursor: CursorListener | null;
  /** The pointer over the canvas (CSS pixels from its corner), or null. */
  private pointerAt: [number, number] | null = null;
  private readonly keyboard: KeyboardCursor;
  /** Says what the keyboard did, for screen readers. */
  private readonly announcer = el('p', {
    class: 'visually-hidden',
    'aria-live': 'polite',
    'data-testid': 'canvas-announcer',
  });

  constructor(options: DrawingViewOptions) {
    const editor = options.editor;
    this.editor = editor;
    const keys = el('p', { id: 'canvas-keys', class: 'visually-hidden', text: cursorKeysText });
    const description = options.description ?? null;
    if (description) description.id ||= 'drawing-description';
    this.canvas = el('canvas', {
      class: 'canvas',
      'data-testid': 'canvas',
      // An application: a screen reader passes the arrows and Enter on to it.
      role: 'application',
      'aria-label': 'Drawing',
      'aria-describedby': description ? `${description.id} canvas-keys` : 'canvas-keys',
      tabindex: 0,
    });
    this.renderer = pickRenderer(this.canvas, options.renderer);
    this.canvas.dataset.renderer = this.renderer.kind;
    const overlayCanvas = el('canvas', {
      class: 'pointer-layer',
      'data-testid': 'overlay',
      'aria-hidden': 'true',
    });
    this.overlay = new Overlay(overlayCanvas);
    this.tools = new ToolController(this.canvas, editor.pointer);
    this.tools.onViewMotion = (moving) => this.viewMotion(moving);
    this.hint = options.emptyHint ? emptyHint() : null;
    this.element = el('main', { class: 'stage' }, [
      this.canvas,
      overlayCanvas,
      this.hint,
      options.message,
      description,
      keys,
      this.announcer,
    ]);
    this.cursor = options.cursor ?? null;
    if (this.cursor) this.followCursor();
    this.keyboard = new KeyboardCursor({
      viewport: editor.viewport,
      drawing: editor.pointer.drawing,
      tool: () => this.tools.tool,
      setHover: (index) => editor.pointer.setHover(index),
      viewChanged: () => editor.viewChanged(),
      requestDraw: () => this.requestDraw(),
      announce: (text) => (this.announcer.textContent = text),
      inspectAt: (sx, sy) => editor.pointer.inspectAt(sx, sy),
    });
    this.followKeyboard();
    this.compare = new CompareView({
      algorithms: options.algorithms,
      stage: this.element,
      mainCanvas: this.canvas,
      createRenderer: (canvas) => pickRenderer(canvas, options.renderer),
      createTools: (canvas) => new ToolController(canvas, editor.pointer),
      requestDraw: () => this.requestDraw(),
      viewOnly: options.viewOnly ?? false,
    });
    this.element.append(this.compare.canvas, this.compare.layerCanvas, this.compare.captions);
    this.compare.onMode = (mode) => this.setCompareMode(mode);
    this.compare.onAlgorithm = (side, id) => editor.compare.comparison?.setAlgorithm(side, id);
    this.compare.onSelect = (side) => editor.compare.comparison?.select(side);
    this.compare.onClose = () => this.setCompareMode(null);
    this.compare.onStop = () => editor.compare.comparison?.stop();
    new ResizeObserver(() => this.resize()).observe(this.canvas);
  }

  /** The tool of both canvases (the split view's right one too). */
  setTool(tool: ToolId): void {
    this.tools.tool = tool;
    this.compare.tools.tool = tool;
    this.compare.canvas.dataset.tool = tool;
    this.canvas.dataset.tool = tool;
  }

  /** A held space bar: a drag pans on either canvas, whatever the tool. */
  holdSpace(held: boolean): void {
    this.tools.spaceHeld = this.compare.tools.spaceHeld = held;
  }

  toggleCompare(): void {
    this.setCompareMode(this.editor.compare.comparison ? null : 'split');
  }

  setCompareMode(mode: CompareMode | null): void {
    const compare = this.editor.compare;
    const before = compare.comparison?.mode ?? null;
    if (mode) compare.open(mode);
    else compare.close();
    // Entering or leaving the split view fits the drawing to the canvas's new width;
    // switching between split and overlay keeps the view as it is, at the new width.
    if ((before === null) !== (mode === null)) {
      if ((before === 'split') !== (mode === 'split')) this.fitAfterResize = true;
    } else this.editor.viewport.release();
  }

  /** Shows the keyboard's cursor while the canvas has the focus from the keyboard (a
   * click that focuses it leaves the pointer in charge, until an arrow or Enter). */
  private followKeyboard(): void {
    const canvas = this.canvas;
    canvas.addEventListener('focus', () => {
      if (canvas.matches(':focus-visible')) this.keyboard.show();
      this.showCursor();
    });
    canvas.addEventListener('blur', () => {
      this.keyboard.hide();
      this.showCursor();
    });
    canvas.addEventListener('pointerdown', () => {
      if (this.keyboard.visible) this.keyboard.hide();
    });
    canvas.addEventListener('keydown', (e) => {
      const modified = e.ctrlKey || e.metaKey || e.altKey;
      let handled = false;
      if (!this.keyboard.visible) {
        if (!modified && cursorKeys.has(e.key)) {
          this.keyboard.show();
          handled = true;
        }
      } else handled = this.keyboard.key(e);
      if (!handled) return;
      e.preventDefault();
      e.stopPropagation();
      this.showCursor();
    });
  }

  /** Tells the cursor listener where the pointer is, as it moves and as the view moves
   * under it (see draw). */
  private followCursor(): void {
    const at = (e: PointerEvent) => {
      this.pointerAt = [e.offsetX, e.offsetY];
      this.showCursor();
    };
    this.canvas.addEventListener('pointermove', at);
    this.canvas.addEventListener('pointerenter', at);
    this.canvas.addEventListener('pointerleave', () => {
      this.pointerAt = null;
      this.showCursor();
    });
  }

  /** The readout follows the pointer over the canvas, else the keyboard's cursor. */
  private showCursor(): void {
    if (!this.cursor) return;
    const at = this.pointerAt ?? this.keyboard.onScreen();
    if (!at) return this.cursor(null);
    const viewport = this.editor.viewport;
    const [x, y] = viewport.toWorld(at[0], at[1]);
    this.cursor({ x, y, pixelSize: 1 / viewport.scale });
  }

  /** A panel below the drawing opened or closed (the canvas resizes next): the drawing is
   * fitted to the area left, and put back as it was on closing. */
  panelShown(open: boolean): void {
    this.freeArea.panel(open, this.editor.viewport);
  }

  /** The view moves (true) or a pan or pinch ended (false); rests after a pause too. */
  private viewMotion(moving: boolean): void {
    if (this.viewRestTimer !== null) clearTimeout(this.viewRestTimer);
    this.viewRestTimer = null;
    if (moving) {
      this.viewMoving = true;
      this.viewRestTimer = setTimeout(() => this.viewMotion(false), viewRestMs);
    } else if (this.viewMoving) {
      this.viewMoving = false;
      this.requestDraw();
    }
  }

  requestDraw(): void {
    if (this.drawQueued) return;
    this.drawQueued = true;
    requestAnimationFrame(() => {
      this.drawQueued = false;
      this.draw();
    });
  }

  /** Matches the viewport and the backing stores to the canvas's size, then draws. */
  resize(): void {
    const rect = this.canvas.getBoundingClientRect();
    const viewport = this.editor.viewport;
    const untouched = this.freeArea.untouched(viewport);
    viewport.resize(rect.width, rect.height);
    this.renderer.resize(rect.width, rect.height);
    this.overlay.resize(rect.width, rect.height);
    if (this.fitAfterResize) {
      this.fitAfterResize = false;
      this.editor.fit();
    }
    this.freeArea.resized(
      viewport,
      untouched,
      () => this.editor.fit(),
      (view) => {
        viewport.restore(view);
        this.editor.viewChanged();
      },
    );
    this.draw();
  }

  private draw(): void {
    const editor = this.editor;
    const palette = currentPalette();
    const scene = editor.frames.scene();
    if (this.hint) this.hint.hidden = editor.pointer.drawing.points.count > 0;
    // A wheel zoom or a pan moves the world under a still pointer.
    if (this.pointerAt || this.keyboard.visible) this.showCursor();
    if (editor.compare.comparison) {
      this.compare.draw(this.renderer, scene, editor.viewport, palette);
    } else {
      const changes = takeFrameChanges(scene);
      this.renderer.draw(scene, changes, editor.viewport, palette, this.viewMoving);
    }
    this.overlay.draw(
      editor.pointer.lasso,
      editor.frames.hoverOnScreen(),
      palette,
      scene.layers.proxy ? scene.proxy : null,
      editor.viewport,
      editor.frames.stageMarks(),
      editor.frames.inspected(),
      {
        grid: scene.layers.grid,
        cursor: this.keyboard.onScreen(),
        voronoi: scene.layers.voronoi ? scene.voronoi : null,
      },
    );
  }
}
