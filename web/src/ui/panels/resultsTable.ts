// The results table: every algorithm on the current drawing, with its edges, curves,
// time and, with a ground truth, its score. Rows follow the table model
// (editor/resultsTable.ts); clicking a row shows that algorithm.
import type { ResultRow, ResultsTableModel } from '../../editor/resultsTable';
import { formatCount, formatMilliseconds, formatScore } from '../../model/format';
import { el } from '../dom';

const headings = [
  'Algorithm',
  'Edges',
  'Curves',
  'Time',
  'Exact',
  'F1',
  'Hausdorff',
  'Topology',
  '',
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
      headings.map((h) => el('th', { scope: 'col', text: h })),
    );
    this.element.append(
      el('div', { class: 'results-head' }, [
        el('h2', { text: 'All algorithms on this drawing' }),
        close,
      ]),
      el('table', {}, [el('thead', {}, [head]), this.body]),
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
    const cells: (string | Node)[] = [
      r.name,
      r.edges == null ? '' : formatCount(r.edges),
      r.closed !== null ? `${r.closed} closed, ${r.open} open` : '',
      r.ms !== null ? formatMilliseconds(r.ms) : '',
      score ? (r.score!.exact ? '✓' : '✗') : dash,
      score ? r.score!.f1.toFixed(3) : dash,
      score ? score.hausdorff.replace('Hausdorff ', '') : dash,
      score ? score.topology : dash,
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
