// The examples gallery: one button per example, one click to load it.
import { el } from '../dom';
import type { Example } from '../examples';

export class Gallery {
  readonly element: HTMLElement;
  onPick: ((id: string) => void) | null = null;

  constructor(examples: Example[]) {
    const cards = examples.map((ex) => {
      const card = el(
        'button',
        { class: 'card', 'data-testid': `example-${ex.id}`, title: ex.description },
        [
          el('strong', { text: ex.title }),
          el('span', { class: 'feature', text: ex.feature }),
          el('span', { class: 'description', text: ex.description }),
        ],
      );
      card.addEventListener('click', () => {
        this.hide();
        this.onPick?.(ex.id);
      });
      return card;
    });
    const close = el('button', { class: 'close', text: 'Close' });
    close.addEventListener('click', () => this.hide());
    this.element = el(
      'div',
      {
        class: 'overlay',
        'data-testid': 'gallery',
        hidden: true,
        role: 'dialog',
        'aria-label': 'Examples',
      },
      [
        el('div', { class: 'sheet wide' }, [
          el('h2', { text: 'Examples' }),
          el('div', { class: 'cards' }, cards),
          close,
        ]),
      ],
    );
    this.element.addEventListener('click', (e) => {
      if (e.target === this.element) this.hide();
    });
  }

  toggle(): void {
    this.element.hidden = !this.element.hidden;
  }

  hide(): void {
    this.element.hidden = true;
  }
}
