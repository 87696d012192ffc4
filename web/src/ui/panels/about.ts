// "About this algorithm": what the algorithm on show does, what each of its parameters
// means and when to change it, the paper it comes from, and what the counts the status
// bar, score and results table show mean. Opened from the toolbar beside the algorithm
// selector; a modal dialog (Esc or Close closes it).
import { aboutOf } from '../../core/builtAlgorithms';
import type { AlgorithmInfo } from '../../core/types';
import { countTerms } from '../../model/format';
import { el } from '../dom';
import { Modal } from '../modal';

export class AboutPanel {
  readonly element: HTMLElement;
  private readonly modal: Modal;
  private readonly title = el('h2', { id: 'about-title' });
  private readonly body = el('div', { class: 'about-body', 'data-testid': 'about-body' });

  constructor() {
    const close = el('button', {
      type: 'button',
      class: 'close',
      text: 'Close',
      'data-testid': 'about-close',
    });
    close.addEventListener('click', () => this.hide());
    this.element = el(
      'div',
      {
        class: 'overlay',
        'data-testid': 'about-dialog',
        hidden: true,
        role: 'dialog',
        'aria-labelledby': 'about-title',
      },
      [el('div', { class: 'sheet' }, [this.title, this.body, close])],
    );
    this.element.addEventListener('click', (e) => {
      if (e.target === this.element) this.hide();
    });
    this.modal = new Modal(this.element, () => close);
  }

  get visible(): boolean {
    return this.modal.open;
  }

  /** Opens the panel on `info`, or closes it when open. */
  toggle(info: AlgorithmInfo | undefined): void {
    if (this.modal.open) this.hide();
    else if (info) this.show(info);
  }

  show(info: AlgorithmInfo): void {
    const about = aboutOf(info.id);
    this.title.textContent = `About ${info.name}`;
    const params = info.params.map((p) =>
      el('li', {}, [el('strong', { text: p.label }), ` — ${about.params[p.name]}`]),
    );
    const parts: HTMLElement[] = [
      el('p', { text: about.summary }),
      params.length > 0
        ? el('ul', { class: 'about-params', 'data-testid': 'about-params' }, params)
        : el('p', { class: 'description', text: 'It has no parameters.' }),
      el('p', { class: 'about-source', 'data-testid': 'about-source' }, [
        el('span', { class: 'score-label', text: 'From: ' }),
        about.source,
      ]),
    ];
    parts.push(
      el('h3', { text: 'What the counts mean' }),
      el(
        'dl',
        { class: 'about-counts', 'data-testid': 'about-counts' },
        countTerms.flatMap((t) => [el('dt', { text: t.term }), el('dd', { text: t.meaning })]),
      ),
    );
    this.body.replaceChildren(...parts);
    this.modal.show();
  }

  hide(): void {
    this.modal.hide();
  }
}
