// The examples gallery: one button per example, one click to load it, and below them the
// core's ground-truth benchmark cases, grouped by feature class (fetched on first open).
import type { DatasetCase } from '../../core/types';
import { el } from '../dom';
import type { Example } from '../../editor/examples';
import { plural } from '../../editor/format';

/** Headings for the core's feature classes (datasetClasses()); unknown ones show as is. */
const classTitles: Record<string, string> = {
  smooth: 'Smooth closed curves',
  open: 'Open curves',
  components: 'Several components',
  corners: 'Sharp corners',
  crossings: 'Crossings and junctions',
  density: 'Variable density',
  noise: 'Noise',
};

export class Gallery {
  readonly element: HTMLElement;
  onPick: ((id: string) => void) | null = null;
  onPickCase: ((c: DatasetCase) => void) | null = null;
  /** Called each time the gallery opens (the app fetches the benchmark cases then). */
  onShow: (() => void) | null = null;

  private readonly benchmark = el('div', { class: 'benchmark', 'data-testid': 'benchmark' }, [
    el('p', { class: 'description', text: 'Generating the benchmark cases…' }),
  ]);
  private hasBenchmark = false;

  constructor(examples: Example[]) {
    const cards = examples.map((ex) => {
      const card = el(
        'button',
        { class: 'card', 'data-testid': `example-${ex.id}`, title: ex.description },
        [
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
    const close = el('button', { class: 'close', text: 'Close' });
    close.addEventListener('click', () => this.hide());
    this.element = el(
      'div',
      {
        class: 'overlay',
        'data-testid': 'gallery',
        hidden: true,
        role: 'dialog',
        'aria-label': 'Examples',
      },
      [
        el('div', { class: 'sheet wide' }, [
          el('h2', { text: 'Examples' }),
          el('div', { class: 'cards' }, cards),
          el('h2', { text: 'Benchmark cases' }),
          this.benchmark,
          close,
        ]),
      ],
    );
    this.element.addEventListener('click', (e) => {
      if (e.target === this.element) this.hide();
    });
  }

  get benchmarkShown(): boolean {
    return this.hasBenchmark;
  }

  toggle(): void {
    this.element.hidden = !this.element.hidden;
    if (!this.element.hidden) this.onShow?.();
  }

  hide(): void {
    this.element.hidden = true;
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
        text: `The core's ground-truth dataset (seed ${seed}, as written by \`recurve dataset\`): ${plural(cases.length, 'case')} in ${plural(byClass.size, 'feature class', 'feature classes')}, in shuffled point order. Each is scored against its truth as you edit or switch algorithm.`,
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

  private caseButton(c: DatasetCase): HTMLButtonElement {
    const parts = [c.shape, c.sampling];
    if (c.noise > 0) parts.push(`σ ${c.noise}`);
    const b = el('button', {
      type: 'button',
      class: 'chip',
      'data-testid': `bench-${c.name}`,
      title: `${c.name}: ${plural(c.xy.length / 2, 'point')}`,
      text: parts.join(' · '),
    });
    b.addEventListener('click', () => {
      this.hide();
      this.onPickCase?.(c);
    });
    return b;
  }
}
