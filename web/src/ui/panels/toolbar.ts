// The top toolbar: tools, history, view, algorithm and its parameters, and the menus
// for examples, layers, files, sharing and help. It only raises actions; the app acts.
// On a phone it folds down to the tools, Undo and Redo behind a "More" button, so that
// the drawing gets the screen; the app remembers whether it was folded.
import type { AlgorithmInfo } from '../../core/types';
import type { Perturbation } from '../../editor/robustness';
import { el } from '../dom';
import { layerInfo, toolInfo, type Action } from '../../input/commandTables';
import type { Layers } from '../../model/scene';
import type { ToolId } from '../../input/tools';
import { ParamControls } from './params';

function button(label: string, testid: string, title: string): HTMLButtonElement {
  return el('button', { type: 'button', text: label, 'data-testid': testid, title });
}

export class Toolbar {
  readonly element: HTMLElement;
  readonly params = new ParamControls();
  onAction: ((action: Action) => void) | null = null;
  onTool: ((tool: ToolId) => void) | null = null;
  onAlgorithm: ((id: string) => void) | null = null;
  onLayer: ((layer: keyof Layers, on: boolean) => void) | null = null;
  onSpacing: ((px: number) => void) | null = null;
  /** A robustness action with the settings in its menu (percentages as fractions). */
  onPerturb: ((action: Perturbation) => void) | null = null;
  /** The toolbar was folded (true) or unfolded (false) on a phone. */
  onCollapse: ((collapsed: boolean) => void) | null = null;

  private readonly toolButtons = new Map<ToolId, HTMLButtonElement>();
  private readonly actionButtons = new Map<Action, HTMLButtonElement>();
  private readonly layerBoxes = new Map<keyof Layers, HTMLInputElement>();
  private readonly algorithm = el('select', {
    'data-testid': 'algorithm',
    'aria-label': 'Algorithm',
  });
  private readonly spacing = el('input', {
    type: 'range',
    min: 4,
    max: 60,
    step: 1,
    'data-testid': 'spacing',
    'aria-label': 'Stroke spacing',
  });
  private readonly spacingValue = el('output', {
    class: 'param-value',
    'data-testid': 'spacing-value',
  });
  private readonly spacingControl: HTMLElement;
  /** Folds the toolbar on a phone (hidden on wider screens, which show everything). */
  private readonly collapse = el('button', {
    type: 'button',
    class: 'toolbar-toggle',
    'data-testid': 'toolbar-toggle',
    'aria-controls': 'toolbar',
  });

  constructor(algorithms: AlgorithmInfo[]) {
    const tools = el('div', { class: 'group tools', role: 'toolbar', 'aria-label': 'Tools' });
    for (const t of toolInfo) {
      const b = button(t.label, `tool-${t.id}`, `${t.hint} (${t.key})`);
      b.addEventListener('click', () => this.onTool?.(t.id));
      this.toolButtons.set(t.id, b);
      tools.append(b);
    }
    const action = (a: Action, label: string, title: string) => {
      const b = button(label, a, title);
      b.addEventListener('click', () => this.onAction?.(a));
      this.actionButtons.set(a, b);
      return b;
    };
    const history = el('div', { class: 'group history' }, [
      action('undo', 'Undo', 'Undo (Ctrl+Z)'),
      action('redo', 'Redo', 'Redo (Shift+Ctrl+Z)'),
      action('fit', 'Fit', 'Show all points (F)'),
      action('select-all', 'Select all', 'Select every point (Ctrl+A)'),
      action('delete-selection', 'Delete', 'Delete the selected points (Delete)'),
      action('clear', 'Clear', 'Delete all points (undoable)'),
      action(
        'restore',
        'Restore my drawing',
        'Bring back your newest autosaved drawing in place of the link (undoable); the examples list every saved drawing',
      ),
    ]);
    this.actionButtons.get('restore')!.hidden = true;
    this.setSelection(false);
    for (const a of algorithms) {
      this.algorithm.append(el('option', { value: a.id, text: a.name, title: a.description }));
    }
    // A choice made with the pointer gives the focus back to the page, so that the
    // shortcuts (which a focused select keeps for its own letters) work at once; one
    // made with the keyboard keeps it, to go on choosing.
    let pointerChoice = false;
    this.algorithm.addEventListener('pointerdown', () => (pointerChoice = true));
    this.algorithm.addEventListener('keydown', () => (pointerChoice = false));
    this.algorithm.addEventListener('change', () => {
      this.onAlgorithm?.(this.algorithm.value);
      if (pointerChoice) this.algorithm.blur();
      pointerChoice = false;
    });
    this.spacing.addEventListener('input', () => {
      this.spacingValue.textContent = `${this.spacing.value} px`;
      this.onSpacing?.(Number(this.spacing.value));
    });
    this.spacingControl = el(
      'label',
      { class: 'param', title: 'Distance between the points of a stroke' },
      [el('span', { class: 'param-label', text: 'Spacing' }), this.spacing, this.spacingValue],
    );
    const layerList = el('div', { class: 'menu-body' });
    for (const l of layerInfo) {
      const box = el('input', { type: 'checkbox', 'data-testid': `layer-${l.id}` });
      box.addEventListener('change', () => this.onLayer?.(l.id, box.checked));
      this.layerBoxes.set(l.id, box);
      layerList.append(el('label', { class: 'check' }, [box, `${l.label} (${l.key})`]));
    }
    const exportList = el('div', { class: 'menu-body' }, [
      action('export-xy', 'Points (.xy)', 'Download the points as text'),
      action(
        'export-svg',
        'Curves (SVG)',
        'Download the curves as SVG, in the points’ coordinates',
      ),
      action(
        'export-svg-legend',
        'Curves with legend (SVG)',
        'Download the curves as SVG with the algorithm, its parameters and the score below them',
      ),
      action('export-json', 'Curves (JSON)', 'Download the polylines with indices and coordinates'),
      action('export-png', 'Picture (PNG)', 'Download the canvas as PNG'),
      action(
        'export-case-json',
        'Case with truth (JSON)',
        'Download the points with their ground truth (or the curves on show as the truth) in one file',
      ),
      action(
        'export-case-xy',
        'Case with truth (.xy + .gt)',
        'Download the points and the ground-truth edges as the pair `recurve eval --truth` reads',
      ),
    ]);
    const menus = el('div', { class: 'group' }, [
      action('examples', 'Examples', 'Open the examples gallery'),
      this.robustnessMenu(),
      el('details', { class: 'menu', 'data-testid': 'layers-menu' }, [
        el('summary', { text: 'Layers' }),
        layerList,
      ]),
      action(
        'import',
        'Import',
        'Import a point file, a case with truth (.json, or .xy with its .gt), or drop them on the page',
      ),
      action('type-points', 'Type', 'Type points as x y lines'),
      el('details', { class: 'menu', 'data-testid': 'export-menu' }, [
        el('summary', { text: 'Export' }),
        exportList,
      ]),
      action('compare', 'Compare', 'Compare two algorithms side by side or overlaid'),
      action('results', 'Table', 'Every algorithm on this drawing: edges, curves, time, score'),
      action('stages', 'Stages', 'Step through the algorithm’s stages (B)'),
      action('share', 'Share', 'Copy a link to this drawing'),
      action('help', '?', 'Keyboard shortcuts (?)'),
    ]);
    this.collapse.addEventListener('click', () => {
      const collapsed = this.element.dataset.collapsed !== 'true';
      this.setCollapsed(collapsed);
      this.onCollapse?.(collapsed);
    });
    this.element = el('header', { class: 'toolbar', id: 'toolbar' }, [
      el('h1', { class: 'brand', text: 'Recurve' }),
      tools,
      history,
      // After Undo and Redo: folded, the tools take one row and these three the next.
      this.collapse,
      el('div', { class: 'group algorithm' }, [
        this.algorithm,
        action('about', 'About', 'What this algorithm does, its parameters and its paper'),
        this.params.element,
      ]),
      this.spacingControl,
      menus,
    ]);
    this.setCollapsed(false);
    // Close an open menu when another one opens or a choice is made.
    for (const menu of this.element.querySelectorAll('details')) {
      menu.addEventListener('toggle', () => {
        if (!menu.open) return;
        for (const other of this.element.querySelectorAll('details'))
          if (other !== menu) other.open = false;
      });
      menu
        .querySelectorAll('button')
        .forEach((b) => b.addEventListener('click', () => (menu.open = false)));
    }
  }

  /** The robustness menu: noise σ, outliers and resampling, each with its setting, and
   * the seed noise and outliers are drawn from (it moves on after each use, and the
   * message names the one used, so that typing it again repeats the action). */
  private robustnessMenu(): HTMLElement {
    const number = (testid: string, value: number, step: number, min: number, max: number) =>
      el('input', { type: 'number', 'data-testid': testid, value, step, min, max });
    const sigma = number('noise-sigma', 0.5, 0.1, 0, 10);
    const share = number('outlier-share', 5, 1, 0, 100);
    const spacing = number('resample-spacing', 2, 0.5, 0, 100);
    const seed = number('perturb-seed', 1, 1, 0, 4294967295);
    const field = (label: string, input: HTMLInputElement, unit: string) =>
      el('label', { class: 'field' }, [
        el('span', { text: label }),
        input,
        el('span', { text: unit }),
      ]);
    const go = (testid: string, label: string, title: string, make: () => Perturbation) => {
      const b = button(label, testid, title);
      b.addEventListener('click', () => {
        const action = make();
        this.onPerturb?.(action);
        if (action.kind !== 'resample') seed.value = String((Number(seed.value) + 1) >>> 0);
      });
      return b;
    };
    const seedValue = () => Number(seed.value === '' ? NaN : seed.value);
    const percent = (input: HTMLInputElement) =>
      input.value === '' ? NaN : Number(input.value) / 100;
    return el('details', { class: 'menu', 'data-testid': 'robustness-menu' }, [
      el('summary', { text: 'Robustness', title: 'Add noise or outliers, or resample the curves' }),
      el('div', { class: 'menu-body robustness' }, [
        field('Noise σ', sigma, '% of the diagonal'),
        go(
          'add-noise',
          'Add noise',
          'Move every point by gaussian noise of this σ (undoable)',
          () => ({
            kind: 'noise',
            sigma: percent(sigma),
            seed: seedValue(),
          }),
        ),
        field('Outliers', share, '% of the points'),
        go(
          'add-outliers',
          'Add outliers',
          'Add stray points anywhere in the bounding box, padded by 5 % (undoable)',
          () => ({ kind: 'outliers', share: percent(share), seed: seedValue() }),
        ),
        field('Seed', seed, 'noise and outliers'),
        field('Spacing', spacing, '% of the diagonal'),
        go(
          'resample',
          'Resample',
          'Put points at this even spacing along each curve on show, in place of its own (undoable)',
          () => ({ kind: 'resample', spacing: percent(spacing) }),
        ),
      ]),
    ]);
  }

  /** Folds the toolbar down to the tools, Undo and Redo (on a phone), or unfolds it. */
  setCollapsed(collapsed: boolean): void {
    this.element.dataset.collapsed = String(collapsed);
    this.collapse.setAttribute('aria-expanded', String(!collapsed));
    this.collapse.textContent = collapsed ? 'More ▾' : 'Less ▴';
    this.collapse.title = collapsed ? 'Show every control' : 'Show only the tools, Undo and Redo';
    if (collapsed) this.closeMenus();
  }

  /** Closes the layers and export menus. Returns whether one was open. */
  closeMenus(): boolean {
    let closed = false;
    for (const menu of this.element.querySelectorAll('details')) {
      closed ||= menu.open;
      menu.open = false;
    }
    return closed;
  }

  setTool(tool: ToolId): void {
    for (const [id, b] of this.toolButtons) b.setAttribute('aria-pressed', String(id === tool));
    this.spacingControl.hidden = tool !== 'stroke';
  }

  setAlgorithm(id: string): void {
    this.algorithm.value = id;
  }

  setHistory(canUndo: boolean, canRedo: boolean): void {
    this.actionButtons.get('undo')!.disabled = !canUndo;
    this.actionButtons.get('redo')!.disabled = !canRedo;
  }

  /** Whether Delete has a selection to delete. */
  setSelection(any: boolean): void {
    this.actionButtons.get('delete-selection')!.disabled = !any;
  }

  /** Shows "Restore my drawing" while a link replaces an autosaved drawing of the user's. */
  setRestore(available: boolean): void {
    this.actionButtons.get('restore')!.hidden = !available;
  }

  setLayers(layers: Layers, available: Partial<Record<keyof Layers, boolean>>): void {
    for (const [id, box] of this.layerBoxes) {
      box.checked = layers[id];
      box.disabled = available[id] === false;
      box.parentElement!.title = box.disabled ? 'Not available for this drawing or algorithm' : '';
    }
  }

  /** Shows whether the stage bar is on. */
  setStagesOn(on: boolean): void {
    this.actionButtons.get('stages')!.setAttribute('aria-pressed', String(on));
  }

  setSpacing(px: number): void {
    this.spacing.value = String(px);
    this.spacingValue.textContent = `${px} px`;
  }
}
