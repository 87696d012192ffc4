// "Type points": a dialog with a text field for `x y` lines, read as a paste is (the
// point-file parser, so the same rules and line-numbered messages). Add puts them into the
// drawing as one undo step and closes; a bad line keeps the dialog open, says which line
// and why, and adds nothing.
import { pastePoints, typedText, type PasteHost } from '../../input/paste';
import { el } from '../dom';
import { Modal } from '../modal';

export class TypedPointsDialog {
  readonly element: HTMLElement;
  private readonly modal: Modal;
  private readonly text = el('textarea', {
    id: 'typed-points-text',
    rows: 8,
    spellcheck: 'false',
    'data-testid': 'typed-points-text',
    'aria-describedby': 'typed-points-help typed-points-error',
  });
  private readonly error = el('p', {
    id: 'typed-points-error',
    class: 'typed-error',
    'data-testid': 'typed-points-error',
    role: 'alert',
  });

  /** `host.addPoints` adds the points; `host.showMessage` says how many (on the page). */
  constructor(private readonly host: PasteHost) {
    const add = el('button', { type: 'button', text: 'Add', 'data-testid': 'typed-points-add' });
    const cancel = el('button', {
      type: 'button',
      class: 'close',
      text: 'Cancel',
      'data-testid': 'typed-points-cancel',
    });
    add.addEventListener('click', () => this.add());
    cancel.addEventListener('click', () => this.hide());
    this.text.addEventListener('keydown', (e) => {
      if (e.key === 'Enter' && (e.ctrlKey || e.metaKey)) {
        e.preventDefault();
        this.add();
      }
    });
    this.text.addEventListener('input', () => this.showError(''));
    this.element = el(
      'div',
      {
        class: 'overlay',
        'data-testid': 'typed-points-dialog',
        hidden: true,
        role: 'dialog',
        'aria-labelledby': 'typed-points-title',
      },
      [
        el('div', { class: 'sheet' }, [
          el('h2', { id: 'typed-points-title', text: 'Type points' }),
          el('label', { for: 'typed-points-text', class: 'typed-label', text: 'Points' }),
          el('p', {
            id: 'typed-points-help',
            class: 'description',
            text: 'One point a line: x and y, separated by spaces, a comma or a tab (as in an .xy file; # starts a comment). Ctrl+Enter adds them.',
          }),
          this.text,
          this.error,
          el('div', { class: 'confirm-buttons' }, [cancel, add]),
        ]),
      ],
    );
    this.element.addEventListener('click', (e) => {
      if (e.target === this.element) this.hide();
    });
    this.modal = new Modal(this.element, () => this.text);
  }

  get visible(): boolean {
    return this.modal.open;
  }

  toggle(): void {
    if (this.modal.open) this.hide();
    else this.show();
  }

  show(): void {
    this.showError('');
    this.modal.show();
  }

  hide(): void {
    this.modal.hide();
  }

  private add(): void {
    let error = '';
    const added = pastePoints(
      {
        addPoints: (xy) => this.host.addPoints(xy),
        showMessage: (text, kind) => {
          if (kind === 'error') error = text;
          else this.host.showMessage(text, kind);
        },
      },
      this.text.value,
      typedText,
    );
    if (!added) return this.showError(error);
    this.text.value = '';
    this.hide();
  }

  private showError(text: string): void {
    this.error.textContent = text;
    this.error.hidden = text === '';
    if (text) this.text.setAttribute('aria-invalid', 'true');
    else this.text.removeAttribute('aria-invalid');
  }
}
