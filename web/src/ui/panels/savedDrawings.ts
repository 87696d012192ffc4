// The drawings autosaved in this browser, newest first, at the top of the examples
// gallery: one button each opens it in place of what is on show (undoable). Every set of
// points the person changed is kept apart, so this is where an earlier drawing, or another
// tab's version, is found again.
import type { AlgorithmInfo } from '../../core/types';
import type { SavedDrawing } from '../../io/autosave';
import { formatCount, plural } from '../../model/format';
import { el } from '../dom';

/** What the list needs of the editor: its provenance lists them, its loader opens one. */
export interface SavedDrawingsHost {
  readonly provenance: {
    /** Newest first. */
    savedDrawings(): SavedDrawing[];
    /** The id of the one on show, or null. */
    onShow(): string | null;
  };
  readonly loader: { openSaved(id: string): Promise<boolean> };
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

export class SavedDrawingsList {
  readonly element: HTMLElement;
  /** Called after a drawing was picked (the gallery closes then). */
  onPick: (() => void) | null = null;
  private readonly list = el('ol', { class: 'saved-list', 'data-testid': 'saved-list' });

  constructor(
    private readonly host: SavedDrawingsHost,
    private readonly algorithms: AlgorithmInfo[],
  ) {
    this.element = el('section', { class: 'saved-drawings', 'data-testid': 'saved-drawings' }, [
      el('h2', { text: 'Your saved drawings' }),
      el('p', {
        class: 'description',
        text: 'Every drawing you changed is autosaved in this browser, each apart from the others. Opening one replaces what is on show; undo brings that back.',
      }),
      this.list,
    ]);
  }

  /** Lists the saved drawings as they are now; the section hides when there are none. */
  refresh(): void {
    const onShow = this.host.provenance.onShow();
    const saved = this.host.provenance.savedDrawings();
    this.element.hidden = saved.length === 0;
    this.list.replaceChildren(
      ...saved.map((d) => {
        const name = this.algorithms.find((a) => a.id === d.algorithm)?.name ?? d.algorithm;
        const what = d.example !== undefined ? `example “${d.example}”` : plural(d.points, 'point');
        const open = el('button', {
          type: 'button',
          text: `${what} · ${name} · ${when(d.savedAt)}${d.id === onShow ? ' · on show' : ''}`,
          'data-testid': 'saved-open',
          title: `Open this drawing (${formatCount(d.points)} points)`,
        });
        open.addEventListener('click', () => {
          this.onPick?.();
          void this.host.loader.openSaved(d.id);
        });
        return el('li', {}, [open]);
      }),
    );
  }
}
