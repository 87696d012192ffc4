// The results table: every algorithm on the current drawing, with its edges, curves,
// pieces and loops, time and, with a ground truth, its score. Rows follow the table model
// (editor/resultsTable.ts); clicking a row shows that algorithm. A heading's button sorts
// by its column (again, the other way), the export writes the rows as CSV, and the sweep
// beside the table varies one algorithm's parameter. On a narrow screen the table scrolls
// sideways in its panel, the algorithm's name staying in view.
import type { AlgorithmInfo } from '../../core/types';
import type { ParameterSweep } from '../../editor/parameterSweep';
import {
  nextSort,
  resultsCsv,
  sortRows,
  type ResultRow,
  type ResultsTableModel,
  type SortKey,
  type TableSort,
} from '../../editor/resultsTable';
import {
  countTerms,
  describePieces,
  formatCount,
  formatCurves,
  formatMilliseconds,
  formatPieces,
  formatScore,
} from '../../model/format';
import { download, el } from '../dom';
import { SweepPanel } from './sweepPanel';

const meaning = (term: string) => countTerms.find((t) => t.term === term)?.meaning;

/** The column headings, with what the counts mean as their tooltips. */
const headings: { text: string; title?: string; sort?: SortKey }[] = [
  { text: 'Algorithm', sort: 'name' },
  { text: 'Edges', sort: 'edges' },
  { text: 'Curves', title: `${meaning('curve')} ${meaning('closed, open')}`, sort: 'curves' },
  {
    text: 'Pieces, loops',
    title: `${meaning('piece')} Loop: ${meaning('loop')}`,
    sort: 'pieces',
  },
  { text: 'Time', sort: 'ms' },
  { text: 'Exact', title: 'The edges are exactly the ground truth’s', sort: 'exact' },
  { text: 'F1', title: 'Edge F1 against the ground truth', sort: 'f1' },
  {
    text: 'Hausdorff',
    title: 'The largest distance between the result and the truth, as a share of the diagonal',
    sort: 'hausdorff',
  },
  { text: 'Topology', title: 'As many pieces and loops as the ground truth', sort: 'topology' },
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
  private readonly headers: { th: HTMLTableCellElement; key: SortKey | undefined }[] = [];
  private model: ResultsTableModel | null = null;
  private current = '';
  private sort: TableSort | null = null;
  readonly sweep: SweepPanel;

  constructor(algorithms: readonly AlgorithmInfo[]) {
    this.sweep = new SweepPanel(algorithms);
    const close = el('button', {
      type: 'button',
      class: 'close',
      text: 'Close',
      'data-testid': 'results-close',
    });
    close.addEventListener('click', () => this.onClose?.());
    const csv = el('button', {
      type: 'button',
      text: 'CSV',
      'data-testid': 'results-csv',
      title: 'Download the table as CSV, in the order shown',
      'aria-label': 'Export the table as CSV',
    });
    csv.addEventListener('click', () => this.exportCsv());
    const sweepButton = el('button', {
      type: 'button',
      text: 'Sweep',
      'data-testid': 'sweep-open',
      title: 'Run one algorithm over a range of one of its parameters, with a plot',
      'aria-expanded': 'false',
      'aria-controls': 'sweep',
    });
    sweepButton.addEventListener('click', () => {
      this.sweep.element.hidden = !this.sweep.element.hidden;
      sweepButton.setAttribute('aria-expanded', String(!this.sweep.element.hidden));
    });
    const head = el(
      'tr',
      {},
      headings.map((h) => {
        const th = el('th', { scope: 'col', title: h.title });
        this.headers.push({ th, key: h.sort });
        if (!h.sort) return th;
        // A button in the heading: focusable, and Enter or Space sorts.
        const key = h.sort;
        const button = el('button', {
          type: 'button',
          class: 'sort',
          'data-testid': `results-sort-${key}`,
          text: h.text,
        });
        button.append(el('span', { class: 'sort-mark', 'aria-hidden': 'true' }));
        button.addEventListener('click', () => this.sortBy(key));
        th.append(button);
        return th;
      }),
    );
    this.showSort();
    this.element.append(
      el('div', { class: 'results-head' }, [
        el('h2', { text: 'All algorithms on this drawing' }),
        el('div', { class: 'results-actions' }, [csv, sweepButton, close]),
      ]),
      el('div', { class: 'results-body' }, [
        el('div', { class: 'results-scroll', 'data-testid': 'results-scroll' }, [
          el('table', {}, [el('thead', {}, [head]), this.body]),
        ]),
        this.sweep.element,
      ]),
    );
  }

  /** Sorts by `key`: ascending first, then the other way at each press. */
  sortBy(key: SortKey): void {
    this.sort = nextSort(this.sort, key);
    this.showSort();
    this.render();
  }

  private showSort(): void {
    for (const { th, key } of this.headers) {
      if (!key) continue;
      const sorted = this.sort?.key === key;
      th.setAttribute('aria-sort', sorted ? this.sort!.direction : 'none');
      const mark = th.querySelector('.sort-mark');
      if (mark)
        mark.textContent = sorted ? (this.sort!.direction === 'ascending' ? ' ▲' : ' ▼') : '';
    }
  }

  /** The rows in the order shown. */
  private shownRows(): ResultRow[] {
    return sortRows(this.model?.rows ?? [], this.sort);
  }

  private exportCsv(): void {
    download(
      'recurve-results.csv',
      new Blob([resultsCsv(this.shownRows())], { type: 'text/csv;charset=utf-8' }),
    );
  }

  get visible(): boolean {
    return !this.element.hidden;
  }

  show(model: ResultsTableModel, sweep: ParameterSweep, hasTruth: boolean): void {
    this.model = model;
    model.onChange = () => this.render();
    this.sweep.show(sweep, hasTruth);
    this.element.hidden = false;
    this.render();
  }

  hide(): void {
    if (this.model) this.model.onChange = null;
    this.model = null;
    this.sweep.hide();
    this.element.hidden = true;
  }

  /** Marks the row of the algorithm on show. */
  setCurrent(id: string): void {
    this.current = id;
    this.sweep.setAlgorithm(id);
    if (this.model) this.render();
  }

  private render(): void {
    const rows = this.shownRows();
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
