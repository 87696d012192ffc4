// The parameter sweep beside the results table: the algorithm and the parameter to vary
// (from the registry's descriptors), the range, the measure to plot, and Run; then a
// small SVG plot of the measure against the parameter, with a table of the same figures
// as its text alternative. It only shows a ParameterSweep and raises what was asked.
import type { AlgorithmInfo } from '../../core/types';
import {
  defaultRange,
  sweepable,
  sweepLimits,
  sweepMeasures,
  type ParameterSweep,
  type SweepMeasure,
  type SweepPoint,
  type SweepRange,
} from '../../editor/parameterSweep';
import { formatParamValue } from '../../editor/parameters';
import { el } from '../dom';

const svgNs = 'http://www.w3.org/2000/svg';

function svg<K extends keyof SVGElementTagNameMap>(
  tag: K,
  attributes: Record<string, string | number>,
  text?: string,
): SVGElementTagNameMap[K] {
  const node = document.createElementNS(svgNs, tag);
  for (const [name, value] of Object.entries(attributes)) node.setAttribute(name, String(value));
  if (text !== undefined) node.textContent = text;
  return node;
}

/** A figure as the plot's labels show it: a few significant digits. */
const short = (v: number) => String(Number(v.toPrecision(3)));

const plotSize = { width: 290, height: 118, left: 40, right: 10, top: 8, bottom: 30 };

/** The plot of `measure` over the sweep's points: axes with their ends labelled, the
 * parameter below and the measure beside, a line through the points that have a value. */
export function sweepPlot(
  points: readonly SweepPoint[],
  measure: SweepMeasure,
  paramLabel: string,
): SVGSVGElement {
  const { width, height, left, right, top, bottom } = plotSize;
  const m = sweepMeasures[measure];
  const plot = svg('svg', {
    viewBox: `0 0 ${width} ${height}`,
    width,
    height,
    role: 'img',
    class: 'sweep-plot',
    'data-testid': 'sweep-plot',
    'aria-label': `${m.label} against ${paramLabel}`,
  });
  const xs = points.map((p) => p.value);
  const known = points.filter((p) => m.of(p) !== null);
  const ys = known.map((p) => m.of(p)!);
  const [x0, x1] = [Math.min(...xs), Math.max(...xs)];
  // F1 lies in [0, 1]: a fixed scale, so that sweeps compare by eye.
  const y0 = measure === 'f1' ? 0 : Math.min(0, ...ys);
  const highest = measure === 'f1' ? 1 : Math.max(0, ...ys);
  // All zero (no edges at any value): a unit scale rather than none.
  const y1 = highest > y0 ? highest : y0 + 1;
  const px = (x: number) => left + ((x - x0) / (x1 - x0 || 1)) * (width - left - right);
  const py = (y: number) => height - bottom - ((y - y0) / (y1 - y0)) * (height - top - bottom);
  const axis = { stroke: 'currentColor', 'stroke-width': 1, fill: 'none' };
  plot.append(
    svg('path', { ...axis, d: `M${left},${top}V${height - bottom}H${width - right}` }),
    svg('text', { x: left, y: height - bottom + 13, 'text-anchor': 'middle' }, short(x0)),
    svg('text', { x: width - right, y: height - bottom + 13, 'text-anchor': 'end' }, short(x1)),
    svg('text', { x: left - 4, y: height - bottom, 'text-anchor': 'end' }, short(y0)),
    svg('text', { x: left - 4, y: top + 8, 'text-anchor': 'end' }, short(y1)),
    svg(
      'text',
      { x: (left + width - right) / 2, y: height - 4, 'text-anchor': 'middle' },
      paramLabel,
    ),
    svg(
      'text',
      {
        x: 12,
        y: (top + height - bottom) / 2,
        'text-anchor': 'middle',
        transform: `rotate(-90 12 ${(top + height - bottom) / 2})`,
      },
      m.label,
    ),
  );
  if (known.length > 1) {
    const d = known.map((p, k) => `${k ? 'L' : 'M'}${px(p.value)},${py(m.of(p)!)}`).join('');
    plot.append(svg('path', { d, class: 'sweep-line', fill: 'none', 'stroke-width': 1.75 }));
  }
  for (const p of known) {
    const dot = svg('circle', {
      cx: px(p.value),
      cy: py(m.of(p)!),
      r: 3,
      class: p.score?.exact ? 'sweep-dot exact' : 'sweep-dot',
      'data-testid': 'sweep-dot',
    });
    dot.append(svg('title', {}, `${paramLabel} ${formatParamValue(p.value)}: ${m.of(p)}`));
    plot.append(dot);
  }
  return plot;
}

export class SweepPanel {
  readonly element: HTMLElement;
  private sweep: ParameterSweep | null = null;
  private hasTruth = false;
  private readonly algorithm = el('select', {
    'data-testid': 'sweep-algorithm',
    'aria-label': 'Algorithm to sweep',
  });
  private readonly param = el('select', {
    'data-testid': 'sweep-param',
    'aria-label': 'Parameter to vary',
  });
  private readonly from = el('input', {
    type: 'number',
    'data-testid': 'sweep-from',
    'aria-label': 'From',
    step: 'any',
  });
  private readonly to = el('input', {
    type: 'number',
    'data-testid': 'sweep-to',
    'aria-label': 'To',
    step: 'any',
  });
  private readonly count = el('input', {
    type: 'number',
    'data-testid': 'sweep-count',
    'aria-label': 'Values',
    min: sweepLimits.minValues,
    max: sweepLimits.maxValues,
    step: 1,
  });
  private readonly measure = el('select', {
    'data-testid': 'sweep-measure',
    'aria-label': 'Measure to plot',
  });
  private readonly runButton = el('button', {
    type: 'button',
    text: 'Run sweep',
    'data-testid': 'sweep-run',
  });
  private readonly problem = el('p', {
    class: 'sweep-problem',
    'data-testid': 'sweep-problem',
    role: 'alert',
    hidden: true,
  });
  private readonly status = el('p', {
    class: 'sweep-status',
    'data-testid': 'sweep-status',
    'aria-live': 'polite',
  });
  private readonly figure = el('div', { class: 'sweep-figure' });

  constructor(private readonly algorithms: readonly AlgorithmInfo[]) {
    for (const a of sweepable(algorithms)) {
      this.algorithm.append(el('option', { value: a.id, text: a.name }));
    }
    this.algorithm.addEventListener('change', () => this.pickAlgorithm(this.algorithm.value));
    this.param.addEventListener('change', () => this.pickParam());
    this.measure.addEventListener('change', () => this.render());
    this.runButton.addEventListener('click', () => this.run());
    const field = (label: string, input: HTMLElement) =>
      el('label', { class: 'sweep-field' }, [label, input]);
    // Hidden until asked for (the table's Sweep button), so that on a phone the table
    // keeps the panel's room.
    this.element = el(
      'section',
      {
        class: 'sweep',
        id: 'sweep',
        'data-testid': 'sweep',
        'aria-label': 'Parameter sweep',
        hidden: true,
      },
      [
        el('h3', { text: 'Parameter sweep' }),
        el('div', { class: 'sweep-controls' }, [
          this.algorithm,
          this.param,
          field('from', this.from),
          field('to', this.to),
          field('values', this.count),
          this.measure,
          this.runButton,
        ]),
        this.problem,
        this.status,
        this.figure,
      ],
    );
    const first = sweepable(algorithms)[0];
    if (first) this.pickAlgorithm(first.id);
  }

  /** Follows `sweep`; `hasTruth` decides whether scores can be plotted. */
  show(sweep: ParameterSweep, hasTruth: boolean): void {
    this.sweep = sweep;
    sweep.onChange = () => this.render();
    this.setTruth(hasTruth);
    this.render();
  }

  /** Starts the sweep on the algorithm on show, when it has a parameter. */
  setAlgorithm(id: string): void {
    if (this.sweep?.range) return;
    if (sweepable(this.algorithms).some((a) => a.id === id)) this.pickAlgorithm(id);
  }

  setTruth(hasTruth: boolean): void {
    if (hasTruth === this.hasTruth && this.measure.options.length > 0) return;
    this.hasTruth = hasTruth;
    const was = this.measure.value as SweepMeasure;
    this.measure.replaceChildren(
      ...Object.entries(sweepMeasures)
        .filter(([, m]) => hasTruth || !m.needsTruth)
        .map(([id, m]) => el('option', { value: id, text: m.label })),
    );
    if ([...this.measure.options].some((o) => o.value === was)) this.measure.value = was;
    this.render();
  }

  hide(): void {
    if (this.sweep) this.sweep.onChange = null;
    this.sweep = null;
  }

  private info(): AlgorithmInfo | undefined {
    return this.algorithms.find((a) => a.id === this.algorithm.value);
  }

  private pickAlgorithm(id: string): void {
    this.algorithm.value = id;
    const info = this.info();
    this.param.replaceChildren(
      ...(info?.params ?? []).map((p) => el('option', { value: p.name, text: p.label })),
    );
    this.pickParam();
  }

  /** The range starts as the whole of the parameter's, from its descriptor. */
  private pickParam(): void {
    const info = this.info();
    const p = info?.params.find((q) => q.name === this.param.value);
    if (!info || !p) return;
    const range = defaultRange(info, p);
    for (const input of [this.from, this.to]) {
      input.min = String(p.min);
      input.max = String(p.max);
    }
    this.from.value = String(range.from);
    this.to.value = String(range.to);
    this.count.value = String(range.count);
  }

  private run(): void {
    if (!this.sweep) return;
    const range: SweepRange = {
      algorithm: this.algorithm.value,
      param: this.param.value,
      from: this.from.value === '' ? NaN : Number(this.from.value),
      to: this.to.value === '' ? NaN : Number(this.to.value),
      count: this.count.value === '' ? NaN : Number(this.count.value),
    };
    this.sweep.run(range).then(
      () => {},
      (error: unknown) => {
        this.problem.textContent = error instanceof Error ? error.message : String(error);
        this.problem.hidden = false;
      },
    );
    this.problem.hidden = true;
  }

  private render(): void {
    const sweep = this.sweep;
    if (!sweep?.range) {
      this.status.textContent = 'Runs one algorithm over a range of one parameter.';
      this.figure.replaceChildren();
      return;
    }
    const info = this.algorithms.find((a) => a.id === sweep.range!.algorithm);
    const p = info?.params.find((q) => q.name === sweep.range!.param);
    const label = p?.label ?? sweep.range.param;
    const done = sweep.points.filter((q) => q.state === 'done').length;
    const failed = sweep.points.filter((q) => q.state === 'failed');
    const parts = [`${info?.name ?? sweep.range.algorithm}: ${done} of ${sweep.points.length}`];
    if (sweep.running) parts.push('running…');
    if (failed.length > 0) parts.push(`${failed.length} failed (${failed[0].note})`);
    if (sweep.stale) parts.push('the drawing changed since: run again');
    this.status.textContent = parts.join(' · ');
    this.figure.classList.toggle('stale', sweep.stale);
    const measure = this.measure.value as SweepMeasure;
    const m = sweepMeasures[measure] ?? sweepMeasures.curves;
    const rows = sweep.points.map((q) => {
      const value = m.of(q);
      return el('tr', { 'data-testid': 'sweep-row' }, [
        el('td', { text: formatParamValue(q.value) }),
        el('td', {
          text: value === null ? (q.state === 'done' ? '—' : '') : String(short(value)),
        }),
      ]);
    });
    this.figure.replaceChildren(
      sweepPlot(sweep.points, measure in sweepMeasures ? measure : 'curves', label),
      el('table', { class: 'sweep-table', 'data-testid': 'sweep-table' }, [
        el('thead', {}, [
          el('tr', {}, [
            el('th', { scope: 'col', text: label }),
            el('th', { scope: 'col', text: m.label }),
          ]),
        ]),
        el('tbody', {}, rows),
      ]),
    );
  }
}
