// Parameter values per algorithm as the editor keeps them: each parameter has a value
// and, for optional ones, whether it is on. Only enabled values reach the core.
import type { AlgorithmInfo } from '../core/types';

export interface ParamValue {
  value: number;
  enabled: boolean;
}

/** δ for CNCUR measured on open and closed samples (tests/bench/default-delta.mjs). */
export const appDefaults: Record<string, Record<string, number>> = { cncur: { delta: 1.8 } };

/** The values an algorithm starts with: the app's presets, else the core's defaults;
 * optional parameters are off unless preset. */
export function defaultParams(info: AlgorithmInfo): Record<string, ParamValue> {
  const out: Record<string, ParamValue> = {};
  const preset = appDefaults[info.id] ?? {};
  for (const p of info.params) {
    const value = preset[p.name] ?? p.defaultValue;
    out[p.name] = { value, enabled: !p.optional || p.name in preset };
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

/** Parameter values from a link or an autosave, checked against the algorithm: the
 * values, or a sentence saying what is wrong (`source` names where they came from).
 * Parameters the state leaves out take the core's defaults. */
export function paramsFromState(
  info: AlgorithmInfo,
  given: Record<string, number>,
  source: string,
): Record<string, ParamValue> | string {
  const params: Record<string, ParamValue> = {};
  for (const p of info.params) {
    const v = given[p.name];
    if (v !== undefined && (v < p.min || v > p.max)) {
      return `${source} sets ${p.label} to ${v}, outside ${p.min}–${p.max}; nothing was changed.`;
    }
    params[p.name] =
      v !== undefined
        ? { value: v, enabled: true }
        : { value: p.defaultValue, enabled: !p.optional };
  }
  const unknown = Object.keys(given).filter((k) => !info.params.some((p) => p.name === k));
  if (unknown.length > 0) {
    return `${source} has unknown parameters (${unknown.join(', ')}); nothing was changed.`;
  }
  return params;
}
