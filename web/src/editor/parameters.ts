// Parameter values per algorithm as the editor keeps them: each parameter has a value
// and, for optional ones, whether it is on. Only enabled values reach the core.
import type { AlgorithmInfo, ParamInfo } from '../core/types';

export interface ParamValue {
  value: number;
  enabled: boolean;
}

/** The values an algorithm starts with: the presets of its descriptor (the app's choice,
 * e.g. CNCUR's δ, measured by tests/bench/default-delta.mjs), else the core's defaults;
 * optional parameters are off unless preset. */
export function defaultParams(info: AlgorithmInfo): Record<string, ParamValue> {
  const out: Record<string, ParamValue> = {};
  for (const p of info.params) {
    out[p.name] = {
      value: p.preset ?? p.defaultValue,
      enabled: !p.optional || p.preset !== undefined,
    };
  }
  return out;
}

/** The parameters sent to the core: enabled ones only. */
export function enabledParams(values: Record<string, ParamValue>): Record<string, number> {
  const out: Record<string, number> = {};
  for (const [name, v] of Object.entries(values)) {
    if (v.enabled) out[name] = v.value;
  }
  return out;
}

/** The optional parameters that are off (a link says so, as its receiver would
 * otherwise take the app's preset). */
export function disabledParams(values: Record<string, ParamValue>): string[] {
  return Object.keys(values).filter((name) => !values[name].enabled);
}

/** Parameters as a link writes them: the values of those on, and the names of those off
 * (only when there are any). */
export function linkParams(values: Record<string, ParamValue>): {
  params: Record<string, number>;
  off?: string[];
} {
  const off = disabledParams(values);
  return { params: enabledParams(values), ...(off.length > 0 ? { off } : {}) };
}

/** How a state's parameters read. */
export interface StateParams {
  /** Optional parameters the state turns off. */
  off?: readonly string[];
  /** Parameters the state leaves out take the app's presets (a link: picking the
   * algorithm in the app would give them), instead of the core's defaults (an autosave,
   * which lists every parameter that was on). */
  presets?: boolean;
}

/** Parameter values from a link or an autosave, checked against the algorithm: the
 * values, or a sentence saying what is wrong (`source` names where they came from). */
export function paramsFromState(
  info: AlgorithmInfo,
  given: Record<string, number>,
  source: string,
  how: StateParams = {},
): Record<string, ParamValue> | string {
  const off = how.off ?? [];
  const start = how.presets ? defaultParams(info) : null;
  const params: Record<string, ParamValue> = {};
  for (const p of info.params) {
    const v = given[p.name];
    if (v !== undefined && (v < p.min || v > p.max)) {
      return `${source} sets ${p.label} to ${v}, outside ${p.min}–${p.max}; nothing was changed.`;
    }
    if (off.includes(p.name)) {
      if (!p.optional || v !== undefined) {
        return `${source} turns ${p.label} off, ${p.optional ? 'and sets it' : 'which is always on'}; nothing was changed.`;
      }
      params[p.name] = { value: start?.[p.name].value ?? p.defaultValue, enabled: false };
      continue;
    }
    params[p.name] =
      v !== undefined
        ? { value: v, enabled: true }
        : (start?.[p.name] ?? { value: p.defaultValue, enabled: !p.optional });
  }
  const unknown = [...Object.keys(given), ...off].filter(
    (k) => !info.params.some((p) => p.name === k),
  );
  if (unknown.length > 0) {
    return `${source} has unknown parameters (${unknown.join(', ')}); nothing was changed.`;
  }
  return params;
}

/** The step of a parameter's slider. A range input holds only min + k·step, so the step
 * divides the distance from the minimum to every value the app starts with (the core's
 * default, the app's preset): those show as themselves (a step of 1 from a minimum of 0.01
 * would turn 1 into 1.01). About 900 steps over the range, a nice decimal. */
export function sliderStep(p: ParamInfo): number {
  const span = p.max - p.min;
  let step =
    Number.isInteger(p.min) && Number.isInteger(p.max) && span >= 20
      ? 1
      : span > 0
        ? Number((span / 900).toPrecision(1))
        : 0.01;
  const starts = [p.defaultValue, p.preset].filter((v): v is number => v !== undefined);
  const onGrid = (v: number) => {
    const k = (v - p.min) / step;
    return Math.abs(k - Math.round(k)) < 1e-6;
  };
  while (step > 1e-9 && !starts.every(onGrid)) step = Number((step / 10).toPrecision(1));
  return step;
}

/** A parameter value as its control shows it: the value in use, without the float noise
 * of slider arithmetic (0.30000000000000004 reads 0.3). */
export function formatParamValue(value: number): string {
  return String(Number(value.toPrecision(10)));
}
