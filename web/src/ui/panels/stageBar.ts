// The stage bar under the canvas: previous / play / next, a slider over the algorithm's
// stages, the stage's place and counts, and its one-line caption. Hidden while off. It
// only shows a StageView and raises what was asked; the editor's StageStepper decides.
import type { StageView } from '../../editor/stages';
import { plural } from '../../model/format';
import { el } from '../dom';

/** What the bar's buttons and slider ask for (the editor's StageStepper does it). */
export interface StageControls {
  previous(): void;
  next(): void;
  togglePlay(): void;
  go(index: number): void;
}

export class StageBar {
  readonly element: HTMLElement;
  controls: StageControls | null = null;

  private readonly previous = el('button', {
    type: 'button',
    text: '◀',
    'data-testid': 'stage-previous',
    title: 'Previous stage (,)',
    'aria-label': 'Previous stage',
  });
  private readonly play = el('button', {
    type: 'button',
    text: 'Play',
    'data-testid': 'stage-play',
    title: 'Play through the stages',
  });
  private readonly next = el('button', {
    type: 'button',
    text: '▶',
    'data-testid': 'stage-next',
    title: 'Next stage (.)',
    'aria-label': 'Next stage',
  });
  private readonly slider = el('input', {
    type: 'range',
    min: 0,
    max: 0,
    step: 1,
    value: 0,
    'data-testid': 'stage-slider',
    'aria-label': 'Stage',
  });
  private readonly position = el('span', {
    class: 'stage-position',
    'data-testid': 'stage-position',
  });
  private readonly counts = el('span', { class: 'stage-counts', 'data-testid': 'stage-counts' });
  private readonly caption = el('span', {
    class: 'stage-caption',
    'data-testid': 'stage-caption',
    'aria-live': 'polite',
  });

  constructor() {
    this.element = el(
      'div',
      {
        class: 'stagebar',
        'data-testid': 'stage-bar',
        role: 'group',
        'aria-label': 'Algorithm stages',
        hidden: true,
      },
      [
        el('div', { class: 'stage-controls' }, [
          this.previous,
          this.play,
          this.next,
          this.slider,
          this.position,
          this.counts,
        ]),
        this.caption,
      ],
    );
    this.previous.addEventListener('click', () => this.controls?.previous());
    this.next.addEventListener('click', () => this.controls?.next());
    this.play.addEventListener('click', () => this.controls?.togglePlay());
    this.slider.addEventListener('input', () => this.controls?.go(Number(this.slider.value)));
  }

  show(view: StageView): void {
    this.element.hidden = !view.on;
    if (!view.on) return;
    const { stage, index, count } = view;
    this.slider.max = String(Math.max(0, count - 1));
    this.slider.value = String(index);
    this.slider.disabled = count < 2;
    this.previous.disabled = !stage || index === 0;
    this.next.disabled = !stage || index >= count - 1;
    this.play.disabled = count < 2;
    this.play.textContent = view.playing ? 'Pause' : 'Play';
    this.play.setAttribute('aria-pressed', String(view.playing));
    this.position.textContent = stage ? `${index + 1} / ${count}` : '';
    if (!stage) {
      this.counts.textContent = '';
      this.caption.textContent = 'Computing the stages…';
      return;
    }
    const parts = [plural(stage.edges.length / 2, 'edge')];
    if (stage.circles.length > 0) parts.push(plural(stage.circles.length / 3, 'circle'));
    if (stage.points.length > 0) parts.push(plural(stage.points.length / 2, 'marked point'));
    this.counts.textContent = parts.join(' · ');
    this.caption.textContent = stage.caption;
    this.element.dataset.stage = stage.id;
  }
}
