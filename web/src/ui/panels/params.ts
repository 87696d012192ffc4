// One control per algorithm parameter, built from the core's description: a slider with
// its live value, and an on/off switch for optional parameters.
import type { AlgorithmInfo, ParamInfo } from '../../core/types';
import type { ParamValue } from '../../editor/parameters';
import { el } from '../dom';

function stepFor(p: ParamInfo): number {
  const span = p.max - p.min;
  if (Number.isInteger(p.min) && Number.isInteger(p.max) && span >= 20) return 1;
  return span > 0 ? Number((span / 900).toPrecision(1)) : 0.01;
}

export function formatParam(value: number): string {
  return String(Number(value.toPrecision(4)));
}

export class ParamControls {
  readonly element = el('div', { class: 'params', 'data-testid': 'params' });
  onChange: ((name: string, value: ParamValue) => void) | null = null;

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
      step: stepFor(p),
      'data-testid': id,
      'aria-label': p.label,
    });
    slider.value = String(current.value);
    const output = el('output', { for: id, class: 'param-value', 'data-testid': `${id}-value` });
    const toggle = p.optional
      ? el('input', { type: 'checkbox', 'data-testid': `${id}-on`, 'aria-label': `use ${p.label}` })
      : null;
    const refresh = () => {
      const on = toggle ? toggle.checked : true;
      slider.disabled = !on;
      output.textContent = on ? formatParam(Number(slider.value)) : 'off';
    };
    if (toggle) toggle.checked = current.enabled;
    refresh();
    const changed = () => {
      refresh();
      this.onChange?.(p.name, {
        value: Number(slider.value),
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
