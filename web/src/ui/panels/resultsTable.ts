// The results table: every algorithm on the current drawing, with its edges, curves,
// pieces and loops, time and, with a ground truth, its score. Rows follow the table model
// (editor/resultsTable.ts); clicking a row shows that algorithm. On a narrow screen the
// table scrolls sideways in its panel, the algorithm's name staying in view.
import type { ResultRow, ResultsTableModel } from '../../editor/resultsTable';
import {
  countTerms,
  describePieces,
  formatCount,
  formatCurves,
  formatMilliseconds,
  formatPieces,
  formatScore,
} from '../../model/format';
import { el } from '../dom';

const meaning = (term: string) => countTerms.find((t) => t.term === term)?.meaning;

/** The column headings, with what the counts mean as their tooltips. */
const headings: { text: string; title?: string }[] = [
  { text: 'Algorithm' },
  { text: 'Edges' },
  { text: 'Curves', title: `${meaning('curve')} ${meaning('closed, open')}` },
  { text: 'Pieces, loops', title: `${meaning('piece')} Loop: ${meaning('loop')}` },
  { text: 'Time' },
  { text: 'Exact', title: 'The edges are exactly the ground truth’s' },
  { text: 'F1', title: 'Edge F1 against the ground truth' },
  {
    text: 'Hausdorff',
    title: 'The largest distance between the result and the truth, as a share of the diagonal',
  },
  { text: 'Topology', title: 'As many pieces and loops as the ground truth' },
  { text: '' },
];

export class ResultsTablePanel {
  readonly element = el('aside', {
    class: 'results',
    'data-testid': 'results-table',
    'aria-label': 'Results of every algorithm',
    hidden: true,
  });
  /** A row was clicked: show that algorithm. */
  onPick: ((id: string) => void) | null = null;
  onClose: (() => void) | null = null;

  private readonly body = el('tbody');
  private model: ResultsTableModel | null = null;
  private current = '';

  constructor() {
    const close = el('button', {
      type: 'button',
      class: 'close',
      text: 'Close',
      'data-testid': 'results-close',
    });
    close.addEventListener('click', () => this.onClose?.());
    const head = el(
      'tr',
      {},
      headings.map((h) => el('th', { scope: 'col', text: h.text, title: h.title })),
    );
    this.element.append(
      el('div', { class: 'results-head' }, [
        el('h2', { text: 'All algorithms on this drawing' }),
        close,
      ]),
      el('div', { class: 'results-scroll', 'data-testid': 'results-scroll' }, [
        el('table', {}, [el('thead', {}, [head]), this.body]),
      ]),
    );
  }

  get visible(): boolean {
    return !this.element.hidden;
  }

  show(model: ResultsTableModel): void {
    this.model = model;
    model.onChange = () => this.render();
    this.element.hidden = false;
    this.render();
  }

  hide(): void {
    if (this.model) this.model.onChange = null;
    this.model = null;
    this.element.hidden = true;
  }

  /** Marks the row of the algorithm on show. */
  setCurrent(id: string): void {
    this.current = id;
    if (this.model) this.render();
  }

  private render(): void {
    const rows = this.model?.rows ?? [];
    // The rows are rebuilt as results come in: a row with the keyboard focus keeps it.
    const active = document.activeElement;
    const focused =
      active && this.body.contains(active) ? active.getAttribute('data-testid') : null;
    this.body.replaceChildren(...rows.map((r) => this.row(r)));
    if (focused) {
      for (const tr of this.body.children) {
        if (tr.getAttribute('data-testid') === focused) (tr as HTMLElement).focus();
      }
    }
  }

  private row(r: ResultRow): HTMLTableRowElement {
    const score = r.score ? formatScore(r.score) : null;
    const dash = r.state === 'done' ? '—' : '';
    const shape = r.shape;
    const s = r.score;
    const cells: (string | Node)[] = [
      r.name,
      r.edges == null ? '' : formatCount(r.edges),
      shape ? formatCurves(shape) : '',
      shape ? [formatPieces(shape.pieces, shape.loops), ...describePieces(shape)].join(' · ') : '',
      r.ms !== null ? formatMilliseconds(r.ms) : '',
      score && s ? (s.exact ? '✓' : '✗') : dash,
      score && s ? s.f1.toFixed(3) : dash,
      score ? score.hausdorff.replace('Hausdorff ', '') : dash,
      score && s
        ? s.topologyCorrect
          ? '✓'
          : `✗ truth ${formatPieces(s.truthComponents, s.truthCycles)}`
        : dash,
      this.noteCell(r),
    ];
    const tr = el(
      'tr',
      {
        'data-testid': `results-row-${r.id}`,
        'data-state': r.state,
        class: [r.stale ? 'stale' : '', r.id === this.current ? 'current' : ''].join(' ').trim(),
        tabindex: 0,
        title: `Show ${r.name}`,
        'aria-current': r.id === this.current ? 'true' : undefined,
      },
      cells.map((c) => el('td', {}, [c])),
    );
    const pick = () => this.onPick?.(r.id);
    tr.addEventListener('click', (e) => {
      if ((e.target as HTMLElement).closest('button')) return;
      pick();
    });
    tr.addEventListener('keydown', (e) => {
      // Enter or Space, as on a button; the key only when the row itself has the focus.
      if (e.target !== tr || (e.key !== 'Enter' && e.key !== ' ')) return;
      e.preventDefault();
      pick();
    });
    return tr;
  }

  private noteCell(r: ResultRow): Node {
    const cell = el('span', { class: 'note' });
    if (r.state === 'running') cell.textContent = 'running…';
    else if (r.state === 'waiting') cell.textContent = 'waiting';
    else if (r.note) cell.textContent = r.note;
    if (r.state === 'skipped') {
      const run = el('button', {
        type: 'button',
        text: 'Run anyway',
        'data-testid': `results-run-${r.id}`,
      });
      run.addEventListener('click', () => this.model?.runAnyway(r.id));
      cell.append(' ', run);
    }
    return cell;
  }
}
