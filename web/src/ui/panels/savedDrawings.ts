// The drawings autosaved in this browser, newest first: one button each opens it in place
// of what is on show (undoable). Every set of points the person changed is kept apart, so
// this is where an earlier drawing, or another tab's version, is found again.
import type { AlgorithmInfo } from '../../core/types';
import type { SavedDrawing } from '../../io/autosave';
import { formatCount, plural } from '../../editor/format';
import { el } from '../dom';
import { Modal } from '../modal';

/** What the list needs of the editor. */
export interface SavedDrawingsHost {
  savedDrawings(): SavedDrawing[];
  savedDrawingOnShow(): string | null;
  openSaved(id: string): Promise<boolean>;
}

/** "today 14:05", "yesterday 09:12" or the date, in the reader's time zone. */
function when(savedAt: number, now = new Date()): string {
  const t = new Date(savedAt);
  const time = t.toLocaleTimeString('en-GB', { hour: '2-digit', minute: '2-digit' });
  const day = (d: Date) => new Date(d.getFullYear(), d.getMonth(), d.getDate()).getTime();
  const days = Math.round((day(now) - day(t)) / 86_400_000);
  if (days === 0) return `today ${time}`;
  if (days === 1) return `yesterday ${time}`;
  return `${t.toLocaleDateString('en-GB', { day: 'numeric', month: 'short', year: 'numeric' })} ${time}`;
}

export class SavedDrawingsPanel {
  readonly element: HTMLElement;
  private readonly list = el('ol', { class: 'saved-list', 'data-testid': 'saved-list' });
  private readonly modal: Modal;

  constructor(
    private readonly host: SavedDrawingsHost,
    private readonly algorithms: AlgorithmInfo[],
  ) {
    const close = el('button', { type: 'button', class: 'close', text: 'Close' });
    close.addEventListener('click', () => this.hide());
    this.element = el(
      'div',
      {
        class: 'overlay',
        'data-testid': 'saved-dialog',
        hidden: true,
        role: 'dialog',
        'aria-label': 'Saved drawings',
      },
      [
        el('div', { class: 'sheet' }, [
          el('div', { class: 'sheet-header' }, [el('h2', { text: 'Saved drawings' }), close]),
          el('p', {
            class: 'description',
            text: 'Every drawing you changed is autosaved in this browser, each apart from the others. Opening one replaces what is on show; undo brings that back.',
          }),
          this.list,
        ]),
      ],
    );
    this.element.addEventListener('click', (e) => {
      if (e.target === this.element) this.hide();
    });
    this.modal = new Modal(this.element, () => this.list.querySelector('button') ?? close);
  }

  get visible(): boolean {
    return this.modal.open;
  }

  toggle(): void {
    if (this.modal.open) this.hide();
    else this.show();
  }

  show(): void {
    const onShow = this.host.savedDrawingOnShow();
    const rows = this.host.savedDrawings().map((d) => {
      const name = this.algorithms.find((a) => a.id === d.algorithm)?.name ?? d.algorithm;
      const what = d.example !== undefined ? `example “${d.example}”` : plural(d.points, 'point');
      const label = `${what} · ${name} · ${when(d.savedAt)}${d.id === onShow ? ' · on show' : ''}`;
      const open = el('button', {
        type: 'button',
        text: label,
        'data-testid': 'saved-open',
        title: `Open this drawing (${formatCount(d.points)} points)`,
      });
      open.addEventListener('click', () => {
        this.hide();
        void this.host.openSaved(d.id);
      });
      return el('li', {}, [open]);
    });
    this.list.replaceChildren(
      ...(rows.length > 0
        ? rows
        : [el('li', { class: 'description', text: 'Nothing is saved yet: draw something.' })]),
    );
    this.modal.show();
  }

  hide(): void {
    this.modal.hide();
  }
}
