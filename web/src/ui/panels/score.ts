// The score panel beside the stats: how the current result compares with the ground
// truth of the example on show (exact or not, edge F1, Hausdorff distance), and the edges
// the errors layer colours: correct, missing and extra, with precision and recall.
import type { Score } from '../../core/types';
import { el } from '../dom';
import {
  describeCountTerms,
  describeScore,
  formatEdgeCounts,
  formatScore,
} from '../../model/format';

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
      el('span', {
        'data-testid': 'score-topology',
        text: text.topology,
        title: describeCountTerms(),
      }),
      el('span', { 'data-testid': 'score-f1', text: text.f1 }),
      el('span', { 'data-testid': 'score-hausdorff', text: text.hausdorff }),
      ...this.edgeCounts(score),
    ];
    if (text.outliers)
      parts.push(el('span', { 'data-testid': 'score-outliers', text: text.outliers }));
    if (moved) parts.push(el('span', { class: 'score-note', text: 'points moved' }));
    this.element.replaceChildren(...parts);
    this.element.title =
      describeScore(score) + (moved ? '\nMoved points keep their ground-truth connections.' : '');
    this.element.hidden = false;
  }

  /** Counts with a swatch in the errors layer's colour each, then precision and recall:
   * visible text, since touch users never see the tooltip. */
  private edgeCounts(score: Score): HTMLElement[] {
    const text = formatEdgeCounts(score);
    const count = (kind: 'correct' | 'missing' | 'extra') =>
      el('span', { class: `score-count ${kind}`, 'data-testid': `score-${kind}` }, [
        el('span', { class: 'swatch', 'aria-hidden': 'true' }),
        text[kind],
      ]);
    return [
      el('span', { class: 'score-counts', 'data-testid': 'score-edges' }, [
        count('correct'),
        count('missing'),
        count('extra'),
      ]),
      // Between 641 and 1150 px these two give way (style.css), so that the panel keeps one
      // row; the counts before them show the same, and the tooltip has them.
      el('span', { class: 'score-rate', 'data-testid': 'score-precision', text: text.precision }),
      el('span', { class: 'score-rate', 'data-testid': 'score-recall', text: text.recall }),
    ];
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
