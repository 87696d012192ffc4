// The inspected curve as text over the drawing: what it is, and which rule made each of
// its ends (the editor's CurveInspector words it). A labelled region whose text is read
// out as it changes, with a button that ends the inspection.
import { el } from '../dom';

export class CurveInspectorPanel {
  readonly element: HTMLElement;
  /** The person closed the panel. */
  onClose: (() => void) | null = null;
  private readonly body = el('div', {
    class: 'inspector-body',
    'data-testid': 'inspector-text',
    'aria-live': 'polite',
  });

  constructor() {
    const close = el('button', {
      type: 'button',
      class: 'inspector-close',
      'data-testid': 'inspector-close',
      'aria-label': 'Close the curve inspection',
      title: 'Close (Esc)',
      text: '×',
    });
    close.addEventListener('click', () => this.onClose?.());
    this.element = el(
      'section',
      {
        class: 'inspector',
        'data-testid': 'inspector',
        'aria-label': 'Inspected curve',
        hidden: true,
      },
      [el('div', { class: 'inspector-head' }, [el('h2', { text: 'Inspect' }), close]), this.body],
    );
  }

  /** Shows these lines, or hides the panel (null). */
  show(lines: string[] | null): void {
    this.element.hidden = lines === null;
    this.body.replaceChildren(...(lines ?? []).map((text) => el('p', { text })));
  }
}
