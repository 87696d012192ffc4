// The bottom bar: reconstruction stats, the ground-truth score, a busy indicator, and
// messages (errors, notes).
import { describeCountTerms } from '../../model/format';
import { el } from '../dom';
import { ScorePanel } from './score';

export class StatusBar {
  readonly stats = el('span', { class: 'stats', 'data-testid': 'stats', 'aria-live': 'polite' });
  readonly detail = el('span', { class: 'detail', 'data-testid': 'detail' });
  readonly busy = el('span', { class: 'busy', 'data-testid': 'busy', hidden: true }, [
    el('span', { class: 'spinner', 'aria-hidden': 'true' }),
    'Reconstructing…',
  ]);
  readonly message = el('div', {
    class: 'message',
    'data-testid': 'message',
    role: 'alert',
    hidden: true,
  });
  readonly score = new ScorePanel();
  /** The drawing's text alternative: the canvas names it as its description, and it is
   * read out as it changes. Not painted: the stats and detail show the same. */
  readonly description = el('p', {
    class: 'visually-hidden',
    'data-testid': 'drawing-description',
    'aria-live': 'polite',
  });
  readonly element = el('footer', { class: 'statusbar' }, [
    this.stats,
    this.score.element,
    this.busy,
    this.detail,
  ]);
  private busyTimer: ReturnType<typeof setTimeout> | null = null;
  private messageTimer: ReturnType<typeof setTimeout> | null = null;

  constructor() {
    this.message.addEventListener('click', () => this.clearMessage());
  }

  setStats(text: string): void {
    this.stats.textContent = text;
    this.stats.title = describeCountTerms();
  }

  describe(text: string): void {
    this.description.textContent = text;
  }

  setDetail(text: string): void {
    this.detail.textContent = text;
    // Wide screens cut a long detail line short; the whole of it stays at hand, with what
    // the counts mean.
    this.detail.title = text ? `${text}\n\n${describeCountTerms()}` : '';
  }

  /** Shows the indicator only for work that takes a noticeable time. */
  setBusy(busy: boolean): void {
    if (this.busyTimer) clearTimeout(this.busyTimer);
    this.busyTimer = null;
    if (busy) this.busyTimer = setTimeout(() => (this.busy.hidden = false), 120);
    else this.busy.hidden = true;
  }

  /** kind 'error' stays until dismissed or replaced; 'note' fades after a while. */
  showMessage(text: string, kind: 'error' | 'note' = 'error', action?: HTMLElement): void {
    if (this.messageTimer) clearTimeout(this.messageTimer);
    this.message.className = `message ${kind}`;
    this.message.replaceChildren(el('span', { text }), ...(action ? [action] : []));
    this.message.hidden = false;
    if (kind === 'note') this.messageTimer = setTimeout(() => this.clearMessage(), 4000);
  }

  clearMessage(): void {
    this.message.hidden = true;
    this.message.replaceChildren();
  }
}
