// The question before a slow run: a modal dialog in the page (not window.confirm, which
// blocks the page and cannot be styled or tested), answered with Run or Don't run; Esc
// means don't.
import type { SlowRunQuestion } from '../../editor/editor';
import { formatDuration } from '../../editor/costModel';
import { el } from '../dom';
import { formatCount } from '../../model/format';

export class SlowRunDialog {
  readonly element = el('dialog', {
    class: 'confirm',
    'data-testid': 'slow-run-dialog',
    'aria-labelledby': 'slow-run-title',
  });
  private readonly title = el('h2', { id: 'slow-run-title' });
  private readonly body = el('p');
  private readonly run = el('button', { type: 'button', text: 'Run', 'data-testid': 'slow-run' });
  private readonly skip = el('button', {
    type: 'button',
    text: 'Don’t run',
    'data-testid': 'slow-skip',
  });
  private answer: ((yes: boolean) => void) | null = null;

  constructor() {
    this.element.append(
      this.title,
      this.body,
      el('div', { class: 'confirm-buttons' }, [this.skip, this.run]),
    );
    this.run.addEventListener('click', () => this.finish(true));
    this.skip.addEventListener('click', () => this.finish(false));
    // Keys pressed in the dialog are its own: the page's shortcuts (which would take Esc
    // and switch algorithms under it) do not see them.
    this.element.addEventListener('keydown', (e) => {
      e.stopPropagation();
      if (e.key === 'Escape') {
        e.preventDefault();
        this.finish(false);
      }
    });
    this.element.addEventListener('cancel', (e) => {
      e.preventDefault();
      this.finish(false);
    });
  }

  ask(q: SlowRunQuestion): Promise<boolean> {
    this.finish(false);
    this.title.textContent = `Run ${q.name}?`;
    this.body.textContent = `${q.name} is expected to take about ${formatDuration(q.estimateMs)} on ${formatCount(q.points)} points (from the times measured so far, or the benchmark's when it has not run yet). It can be cancelled while it runs.`;
    this.element.showModal();
    this.skip.focus();
    return new Promise<boolean>((resolve) => (this.answer = resolve));
  }

  private finish(yes: boolean): void {
    const answer = this.answer;
    this.answer = null;
    if (this.element.open) this.element.close();
    answer?.(yes);
  }
}
