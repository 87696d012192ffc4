// Compare mode on the page: the bar (mode, each side's algorithm, which side the toolbar
// edits), the right-hand canvas of the split view with its own renderer and tools over
// the same Viewport (so pan and zoom stay in step), the overlay layer, and a caption per
// side with its figures. Only draws while compare mode is on.
import type { AlgorithmInfo } from '../../core/types';
import type { Comparison, CompareMode, SideIndex } from '../../editor/compare';
import { formatCurves, formatMilliseconds, formatScore, plural } from '../../model/format';
import { curveCounts } from '../../model/shape';
import type { Viewport } from '../../model/viewport';
import type { ToolController } from '../../input/tools';
import { CompareLayer, sideColours } from '../../render/compareLayer';
import { takeFrameChanges, type Scene } from '../../model/scene';
import type { SceneRenderer } from '../../render/sceneRenderer';
import type { Palette } from '../../model/colours';
import { el } from '../dom';

const sideNames = ['Left', 'Right'] as const;

export interface CompareViewOptions {
  algorithms: AlgorithmInfo[];
  /** The stage: gets data-compare="split|overlay" while compare mode is on. */
  stage: HTMLElement;
  /** The main canvas (the left side in split view). */
  mainCanvas: HTMLCanvasElement;
  createRenderer(canvas: HTMLCanvasElement): SceneRenderer;
  createTools(canvas: HTMLCanvasElement): ToolController;
  requestDraw(): void;
  /** A view-only page (the embed): the sides as the link set them, with no control that
   * changes them; the captions only show their figures. */
  viewOnly?: boolean;
}

export class CompareView {
  readonly bar: HTMLElement;
  /** The right side of the split view. */
  readonly canvas: HTMLCanvasElement;
  readonly layerCanvas: HTMLCanvasElement;
  readonly captions = el('div', { class: 'compare-captions', 'data-testid': 'compare-captions' });
  readonly tools: ToolController;
  onMode: ((mode: CompareMode) => void) | null = null;
  onAlgorithm: ((side: SideIndex, id: string) => void) | null = null;
  onSelect: ((side: SideIndex) => void) | null = null;
  onClose: (() => void) | null = null;
  onStop: (() => void) | null = null;

  private readonly stage: HTMLElement;
  private readonly mainCanvas: HTMLCanvasElement;
  private readonly requestDraw: () => void;
  private readonly renderer: SceneRenderer;
  private readonly layer: CompareLayer;
  private readonly selects: HTMLSelectElement[] = [];
  private readonly editButtons: HTMLButtonElement[] = [];
  private readonly modeButtons = new Map<CompareMode, HTMLButtonElement>();
  /** One caption per side: buttons that pick the side to edit, or plain text when view-only. */
  private readonly captionButtons: HTMLElement[] = [];
  private readonly viewOnly: boolean;
  private comparison: Comparison | null = null;
  private stopTimer: ReturnType<typeof setTimeout> | null = null;
  private readonly stopButton = el('button', {
    type: 'button',
    text: 'Stop',
    'data-testid': 'compare-stop',
    title: 'Stop reconstructing the side not being edited',
    hidden: true,
  });

  constructor(options: CompareViewOptions) {
    this.stage = options.stage;
    this.viewOnly = options.viewOnly ?? false;
    this.mainCanvas = options.mainCanvas;
    this.requestDraw = () => options.requestDraw();
    this.canvas = el('canvas', {
      class: 'compare-canvas',
      'data-testid': 'canvas-right',
      'aria-label': 'Drawing, right side',
    });
    this.layerCanvas = el('canvas', {
      class: 'compare-layer',
      'data-testid': 'compare-layer',
      'aria-hidden': 'true',
    });
    this.renderer = options.createRenderer(this.canvas);
    this.canvas.dataset.renderer = this.renderer.kind;
    this.layer = new CompareLayer(this.layerCanvas);
    this.tools = options.createTools(this.canvas);

    const modes = el('div', { class: 'group', role: 'group', 'aria-label': 'Compare view' });
    for (const [mode, label] of [
      ['split', 'Side by side'],
      ['overlay', 'Overlay'],
    ] as const) {
      const b = el('button', {
        type: 'button',
        text: label,
        'data-testid': `compare-mode-${mode}`,
      });
      b.addEventListener('click', () => this.onMode?.(mode));
      this.modeButtons.set(mode, b);
      modes.append(b);
    }
    const sides = ([0, 1] as const).map((side) => {
      const select = el('select', {
        'data-testid': `compare-alg-${side}`,
        'aria-label': `${sideNames[side]} algorithm`,
      });
      for (const a of options.algorithms)
        select.append(el('option', { value: a.id, text: a.name }));
      select.addEventListener('change', () => this.onAlgorithm?.(side, select.value));
      const edit = el('button', {
        type: 'button',
        text: 'Edit',
        'data-testid': `compare-edit-${side}`,
        title: `The toolbar's algorithm and parameters set the ${sideNames[side].toLowerCase()} side`,
      });
      edit.addEventListener('click', () => this.onSelect?.(side));
      this.selects.push(select);
      this.editButtons.push(edit);
      const swatch = el('span', { class: 'swatch', 'aria-hidden': 'true' });
      swatch.style.background = sideColours[side];
      return el('div', { class: 'group compare-side' }, [
        swatch,
        el('span', { text: sideNames[side] }),
        select,
        edit,
      ]);
    });
    const close = el('button', {
      type: 'button',
      text: 'Close',
      'data-testid': 'compare-close',
      title: 'Leave compare mode',
    });
    close.addEventListener('click', () => this.onClose?.());
    this.stopButton.addEventListener('click', () => this.onStop?.());
    // A landmark of its own (a named section), between the toolbar and the drawing.
    this.bar = el(
      'section',
      {
        class: 'compare-bar',
        'data-testid': 'compare-bar',
        'aria-label': 'Compare',
        hidden: true,
      },
      [el('strong', { text: 'Compare' }), modes, ...sides, this.stopButton, close],
    );
    for (const side of [0, 1] as const) {
      const testid = `compare-side-${side}`;
      const b = this.viewOnly
        ? el('div', { class: 'caption', 'data-testid': testid })
        : el('button', { type: 'button', class: 'caption', 'data-testid': testid });
      if (!this.viewOnly) b.addEventListener('click', () => this.onSelect?.(side));
      this.captionButtons.push(b);
      this.captions.append(b);
    }
    new ResizeObserver(() => this.resize()).observe(options.mainCanvas);
  }

  /** Shows compare mode's state, or hides it all (null). */
  show(comparison: Comparison | null): void {
    this.comparison = comparison;
    this.bar.hidden = comparison === null || this.viewOnly;
    if (comparison) comparison.onChange = () => this.update();
    else {
      delete this.stage.dataset.compare;
      this.layer.clear();
    }
    this.update();
  }

  update(): void {
    const c = this.comparison;
    if (!c) return;
    this.stage.dataset.compare = c.mode;
    this.showStop(c.busy);
    for (const [mode, b] of this.modeButtons)
      b.setAttribute('aria-pressed', String(mode === c.mode));
    for (const side of [0, 1] as const) {
      const options = c.side(side);
      this.selects[side].value = options.algorithm;
      this.editButtons[side].setAttribute('aria-pressed', String(side === c.active));
      this.caption(side);
    }
    this.resize();
  }

  /** Draws both sides: `main` is the main canvas's renderer; `active` the editor's scene. */
  draw(main: SceneRenderer, active: Scene, view: Viewport, palette: Palette): void {
    const c = this.comparison;
    if (!c) return;
    const other = c.scene();
    if (c.mode === 'split') {
      const [left, right] = c.active === 0 ? [active, other] : [other, active];
      main.draw(left, takeFrameChanges(left), view, palette);
      this.renderer.draw(right, takeFrameChanges(right), view, palette);
      return;
    }
    // Overlay: the edited side in its colour on the main canvas, the other dashed above.
    const own = sideColours[c.active];
    main.draw(active, takeFrameChanges(active), view, { ...palette, closed: [own], open: [own] });
    const otherSide = c.active === 0 ? 1 : 0;
    this.layer.draw(
      other.layers.result ? other.result : null,
      other.xy,
      view,
      sideColours[otherSide],
    );
  }

  /** Stop appears once the other side's run has taken a noticeable time. */
  private showStop(busy: boolean): void {
    if (!busy) {
      if (this.stopTimer) clearTimeout(this.stopTimer);
      this.stopTimer = null;
      this.stopButton.hidden = true;
    } else if (this.stopButton.hidden && !this.stopTimer) {
      this.stopTimer = setTimeout(() => {
        this.stopTimer = null;
        this.stopButton.hidden = !this.comparison?.busy;
      }, 300);
    }
  }

  private caption(side: SideIndex): void {
    const c = this.comparison!;
    const s = c.summary(side);
    const b = this.captionButtons[side];
    const parts = [`${sideNames[side]} · ${s.algorithm?.name ?? '?'}`];
    if (s.result) {
      parts.push(
        plural(s.result.stats.edges, 'edge'),
        formatCurves(curveCounts(s.result.polylines)),
        formatMilliseconds(s.result.stats.milliseconds),
      );
    } else parts.push(s.note || 'running…');
    if (s.score) {
      const f = formatScore(s.score);
      parts.push(f.exact, f.f1);
    }
    // A stale side still shows its last figures (dimmed), which may be another
    // algorithm's or parameter set's: say so in words too.
    if (s.stale && s.result) parts.push('updating…');
    b.textContent = parts.join(' · ');
    b.classList.toggle('stale', s.stale);
    b.style.borderColor = sideColours[side];
    // A view-only caption may be cut short to one line: its title holds all of it.
    if (this.viewOnly) {
      b.title = b.textContent;
      return;
    }
    b.setAttribute('aria-pressed', String(side === c.active));
    b.title =
      side === c.active
        ? 'The toolbar edits this side'
        : 'Click to edit this side with the toolbar';
  }

  /** Sizes the right canvas and the layer like the main canvas (the same viewport). */
  private resize(): void {
    if (!this.comparison) return;
    const rect = this.mainCanvas.getBoundingClientRect();
    this.renderer.resize(rect.width, rect.height);
    this.layer.resize(rect.width, rect.height);
    // A resized backing store starts blank.
    this.requestDraw();
  }
}
