// The `?` overlay listing every keyboard shortcut.
import { cursorKeysText } from '../../input/keyboardCursor';
import type { ShortcutHelp } from '../../input/keyboard';
import { el } from '../dom';
import { Modal } from '../modal';

export class HelpOverlay {
  readonly element: HTMLElement;
  /** Modal: the page behind takes no focus or clicks while the help is open. */
  private readonly modal: Modal;

  constructor(shortcuts: ShortcutHelp[]) {
    const rows = shortcuts.map((s) =>
      el('tr', {}, [el('td', {}, [el('kbd', { text: s.keys })]), el('td', { text: s.action })]),
    );
    // Two tables side by side on wide screens (they stack on narrow ones).
    const half = Math.ceil(rows.length / 2);
    const tables = el('div', { class: 'shortcut-tables' }, [
      el('table', {}, [el('tbody', {}, rows.slice(0, half))]),
      el('table', {}, [el('tbody', {}, rows.slice(half))]),
    ]);
    const close = el('button', { class: 'close', text: 'Close', 'data-testid': 'help-close' });
    close.addEventListener('click', () => this.hide());
    this.element = el(
      'div',
      {
        class: 'overlay',
        'data-testid': 'help-overlay',
        hidden: true,
        role: 'dialog',
        'aria-label': 'Keyboard shortcuts',
      },
      [
        el('div', { class: 'sheet wide' }, [
          el('h2', { text: 'Keyboard shortcuts' }),
          el('p', {
            text: 'Click to add points, drag with the stroke tool to draw, drag a point with the move tool, and drag a lasso with the erase tool. Wheel or pinch zooms; space-drag, middle-drag or two fingers pan. Drop a point file anywhere to import it, or type points with Type in the toolbar.',
          }),
          el('p', { text: cursorKeysText }),
          el('p', {
            text: 'Examples and benchmark cases come with ground truth: the score beside the stats says whether the curves match it exactly, their edge F1 and their Hausdorff distance (as a share of the bounding-box diagonal). Moving points keeps the truth; adding or removing points turns the score off until you undo.',
          }),
          tables,
          close,
        ]),
      ],
    );
    this.element.addEventListener('click', (e) => {
      if (e.target === this.element) this.hide();
    });
    this.modal = new Modal(this.element, () => close);
  }

  get visible(): boolean {
    return this.modal.open;
  }

  toggle(): void {
    this.modal.toggle();
  }

  hide(): void {
    this.modal.hide();
  }
}
