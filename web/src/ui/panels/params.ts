// One control per algorithm parameter, built from the core's description: a slider with
// its live value, and an on/off switch for optional parameters.
import type { AlgorithmInfo, ParamInfo } from '../../core/types';
import {
  defaultParams,
  formatParamValue,
  sliderStep,
  type ParamValue,
} from '../../editor/parameters';
import { el } from '../dom';

export class ParamControls {
  readonly element = el('div', { class: 'params', 'data-testid': 'params' });
  onChange: ((name: string, value: ParamValue) => void) | null = null;

  /** Keeps room for the widest algorithm's controls (measured on the page, so call it once
   * they are in the document), so that switching algorithm never moves what follows them
   * in the toolbar, nor the drawing below it. Leaves the controls empty. */
  reserveFor(algorithms: AlgorithmInfo[]): void {
    let widest = 0;
    for (const a of algorithms) {
      this.show(a, defaultParams(a));
      widest = Math.max(widest, this.element.getBoundingClientRect().width);
    }
    this.element.replaceChildren();
    this.element.style.setProperty('--params-width', `${Math.ceil(widest)}px`);
  }

  /** Rebuilds the controls for an algorithm with the given current values. */
  show(info: AlgorithmInfo, values: Record<string, ParamValue>): void {
    this.element.replaceChildren(...info.params.map((p) => this.control(p, values[p.name])));
  }

  private control(p: ParamInfo, current: ParamValue): HTMLElement {
    const id = `param-${p.name}`;
    const slider = el('input', {
      type: 'range',
      id,
      min: p.min,
      max: p.max,
      step: sliderStep(p),
      'data-testid': id,
      'aria-label': p.label,
    });
    slider.value = String(current.value);
    // The value in use: the editor's until the slider moves, then the slider's.
    let value = current.value;
    const output = el('output', { for: id, class: 'param-value', 'data-testid': `${id}-value` });
    const toggle = p.optional
      ? el('input', { type: 'checkbox', 'data-testid': `${id}-on`, 'aria-label': `use ${p.label}` })
      : null;
    const refresh = () => {
      const on = toggle ? toggle.checked : true;
      slider.disabled = !on;
      output.textContent = on ? formatParamValue(value) : 'off';
    };
    if (toggle) toggle.checked = current.enabled;
    refresh();
    const changed = () => {
      value = Number(slider.value);
      refresh();
      this.onChange?.(p.name, {
        value,
        enabled: toggle ? toggle.checked : true,
      });
    };
    slider.addEventListener('input', changed);
    toggle?.addEventListener('change', changed);
    return el('label', { class: 'param', title: p.description, for: id }, [
      toggle,
      el('span', { class: 'param-label', text: p.label }),
      slider,
      output,
    ]);
  }
}
