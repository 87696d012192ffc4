// The examples gallery: one button per example, one click to load it, and below them the
// core's ground-truth benchmark cases, grouped by feature class (fetched on first open).
// Every card has a thumbnail of its points, painted once it scrolls into view; each case
// shows its score under the current algorithm as it arrives. The title and Close stay in
// view above the part that scrolls, which ends inside the sheet's border: no card is cut
// at the sheet's edge. A case's label gives its shape, sampling and noise level in full.
import type { DatasetCase, Score } from '../../core/types';
import type { CaseScores } from '../../editor/caseScores';
import { el } from '../dom';
import type { Example } from '../../editor/examples';
import { describeCase, plural } from '../../model/format';
import { Modal } from '../modal';
import { LazyThumbnails } from './thumbnails';

/** Headings for the core's feature classes (datasetClasses()); unknown ones show as is. */
const classTitles: Record<string, string> = {
  smooth: 'Smooth closed curves',
  open: 'Open curves',
  components: 'Several components',
  corners: 'Sharp corners',
  crossings: 'Crossings and junctions',
  'crossings-between': 'Crossings between samples',
  'crossings-uneven': 'Crossings at uneven steps',
  'junctions-short': 'Branches ending short of a curve',
  'crossings-noisy': 'Noisy crossings and junctions',
  'crossings-between-noisy': 'Noisy crossings between samples',
  density: 'Variable density',
  noise: 'Noise',
  outliers: 'Stray points (outliers)',
};

export class Gallery {
  readonly element: HTMLElement;
  onPick: ((id: string) => void) | null = null;
  onPickCase: ((c: DatasetCase) => void) | null = null;
  /** Called each time the gallery opens (the app fetches the benchmark cases then). */
  onShow: (() => void) | null = null;
  private refreshSaved: (() => void) | null = null;

  private readonly benchmark = el('div', { class: 'benchmark', 'data-testid': 'benchmark' }, [
    el('p', { class: 'description', text: 'Generating the benchmark cases…' }),
  ]);
  private hasBenchmark = false;
  private readonly sheet = el('div', { class: 'sheet wide gallery-sheet' });
  /** What scrolls under the header. */
  private readonly body = el('div', { class: 'gallery-body', 'data-testid': 'gallery-body' });
  private readonly thumbnails = new LazyThumbnails(this.body);
  private readonly modal: Modal;
  private readonly scoreLabels = new Map<string, HTMLElement>();
  private scores: CaseScores | null = null;

  constructor(examples: Example[]) {
    const cards = examples.map((ex) => {
      const thumb = this.thumbnails.canvas(
        () => {
          const data = ex.preview ? ex.preview() : ex.build();
          return { xy: data.xy, truth: data.truth };
        },
        undefined,
        ex.title,
      );
      thumb.dataset.testid = `thumb-${ex.id}`;
      const card = el(
        'button',
        { class: 'card', 'data-testid': `example-${ex.id}`, title: ex.description },
        [
          thumb,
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
    const close = el('button', { class: 'close', text: 'Close', 'data-testid': 'gallery-close' });
    close.addEventListener('click', () => this.hide());
    this.body.append(
      el('div', { class: 'cards' }, cards),
      el('h2', { text: 'Benchmark cases' }),
      this.benchmark,
    );
    this.sheet.append(
      el('div', { class: 'sheet-header' }, [el('h2', { text: 'Examples' }), close]),
      this.body,
    );
    this.element = el(
      'div',
      {
        class: 'overlay',
        'data-testid': 'gallery',
        hidden: true,
        role: 'dialog',
        'aria-label': 'Examples',
      },
      [this.sheet],
    );
    this.element.addEventListener('click', (e) => {
      if (e.target === this.element) this.hide();
    });
    this.modal = new Modal(this.element, () => close);
  }

  /** Puts a section above the examples, brought up to date each time the gallery opens
   * (the person's saved drawings). */
  showSaved(section: HTMLElement, refresh: () => void): void {
    this.body.prepend(section);
    this.refreshSaved = refresh;
  }

  /** Where the cases' scores come from (they are asked for as their cards come into view). */
  useScores(scores: CaseScores): void {
    this.scores = scores;
    scores.onScore = (name, result) => this.showScore(name, result);
  }

  /** Repaints the thumbnails (after a theme change). */
  repaint(): void {
    this.thumbnails.repaint();
  }

  get benchmarkShown(): boolean {
    return this.hasBenchmark;
  }

  get visible(): boolean {
    return this.modal.open;
  }

  toggle(): void {
    if (this.modal.open) {
      this.hide();
      return;
    }
    // The scores shown are the current options' (onShow sets them): drop older ones.
    this.onShow?.();
    this.refreshSaved?.();
    for (const [name, label] of this.scoreLabels) this.renderScore(label, this.scores?.get(name));
    this.modal.show();
  }

  hide(): void {
    this.modal.hide();
    this.scores?.clearQueue();
  }

  /** Lists the benchmark cases, one small button each, under their class. */
  showBenchmark(cases: DatasetCase[], seed: number): void {
    const byClass = new Map<string, DatasetCase[]>();
    for (const c of cases) {
      let list = byClass.get(c.featureClass);
      if (!list) byClass.set(c.featureClass, (list = []));
      list.push(c);
    }
    const groups = [...byClass].map(([featureClass, list]) =>
      el('section', { class: 'bench-class' }, [
        el('h3', { text: classTitles[featureClass] ?? featureClass }),
        el(
          'div',
          { class: 'chips' },
          list.map((c) => this.caseButton(c)),
        ),
      ]),
    );
    this.benchmark.replaceChildren(
      el('p', {
        class: 'description',
        text: `The core's ground-truth dataset (seed ${seed}, as written by \`recurve dataset\`): ${plural(cases.length, 'case')} in ${plural(byClass.size, 'feature class', 'feature classes')}, in shuffled point order. Each card shows its score under the current algorithm (✓ exact, else edge F1); open a case to see where it goes wrong.`,
      }),
      ...groups,
    );
    this.hasBenchmark = true;
  }

  showBenchmarkError(message: string): void {
    this.benchmark.replaceChildren(
      el('p', { class: 'description', text: `The benchmark cases could not be made: ${message}` }),
    );
  }

  private showScore(name: string, result: Score | string): void {
    const label = this.scoreLabels.get(name);
    if (label) this.renderScore(label, result);
  }

  private renderScore(label: HTMLElement, result: Score | string | undefined): void {
    if (result === undefined) {
      label.className = 'case-score pending';
      label.textContent = '…';
    } else if (typeof result === 'string') {
      label.className = 'case-score failed';
      label.textContent = 'failed';
      label.title = result;
    } else {
      label.className = `case-score ${result.exact ? 'exact' : 'inexact'}`;
      label.textContent = result.exact ? '✓ exact' : `F1 ${result.f1.toFixed(2)}`;
    }
  }

  private caseButton(c: DatasetCase): HTMLButtonElement {
    const label = describeCase(c);
    const score = el('span', { class: 'case-score pending', 'data-testid': `score-${c.name}` });
    this.renderScore(score, this.scores?.get(c.name));
    this.scoreLabels.set(c.name, score);
    const thumb = this.thumbnails.canvas(
      () => ({ xy: c.xy, truth: c.truth }),
      () => this.scores?.want(c),
      c.name,
    );
    const b = el(
      'button',
      {
        type: 'button',
        class: 'chip case',
        'data-testid': `bench-${c.name}`,
        title: label.title,
      },
      [
        thumb,
        el('span', { class: 'case-name', text: label.shape }),
        el('span', { class: 'case-detail', text: label.detail }),
        score,
      ],
    );
    b.addEventListener('click', () => {
      this.hide();
      this.onPickCase?.(c);
    });
    return b;
  }
}
