// The score panel beside the stats: how the current result compares with the ground
// truth of the example on show (exact or not, edge F1, Hausdorff distance).
import type { Score } from '../../core/types';
import { el } from '../dom';
import { describeScore, formatScore } from '../../editor/format';

export class ScorePanel {
  readonly element = el('span', {
    class: 'score',
    'data-testid': 'score',
    'aria-live': 'polite',
    hidden: true,
  });

  /** No ground truth for this drawing. */
  hide(): void {
    this.element.hidden = true;
    this.element.replaceChildren();
    this.element.removeAttribute('title');
  }

  /** `moved`: points were moved since the example loaded (its truth still applies). */
  show(score: Score, moved: boolean): void {
    const text = formatScore(score);
    this.element.className = `score ${score.exact ? 'exact' : 'inexact'}`;
    const parts = [
      el('span', { class: 'score-label', text: 'Ground truth' }),
      el('span', { class: 'score-exact', 'data-testid': 'score-exact', text: text.exact }),
      el('span', { 'data-testid': 'score-topology', text: text.topology }),
      el('span', { 'data-testid': 'score-f1', text: text.f1 }),
      el('span', { 'data-testid': 'score-hausdorff', text: text.hausdorff }),
    ];
    if (moved) parts.push(el('span', { class: 'score-note', text: 'points moved' }));
    this.element.replaceChildren(...parts);
    this.element.title =
      describeScore(score) + (moved ? '\nMoved points keep their ground-truth connections.' : '');
    this.element.hidden = false;
  }

  /** The example's truth no longer fits the points. */
  unavailable(reason: string, detail: string): void {
    this.element.className = 'score off';
    this.element.replaceChildren(
      el('span', { class: 'score-label', text: 'Ground truth' }),
      el('span', { class: 'score-note', 'data-testid': 'score-off', text: reason }),
    );
    this.element.title = detail;
    this.element.hidden = false;
  }
}
