// Parameter values as the editor keeps them, on made-up algorithms so that each rule shows
// alone: the starting values (app presets over core defaults, optional ones off unless
// preset), what reaches the core, the checks of a link's values and their messages, and
// the slider step.
import { describe, expect, it } from 'vitest';
import type { AlgorithmInfo, ParamInfo } from '../../../web/src/core/types';
import {
  defaultParams,
  disabledParams,
  enabledParams,
  linkParams,
  paramsFromState,
  sliderStep,
} from '../../../web/src/editor/parameters';
import { madeUpAlgorithm } from '../helpers/registry';

const param = (fields: Partial<ParamInfo>): ParamInfo => ({
  name: 'p',
  label: 'P',
  description: '',
  defaultValue: 1,
  min: 0,
  max: 10,
  optional: false,
  ...fields,
});

const algorithm = (id: string, params: ParamInfo[]): AlgorithmInfo =>
  madeUpAlgorithm({ id, params });

const made = algorithm('made-up', [
  param({ name: 'size', label: 'Size', defaultValue: 2, min: 1, max: 5 }),
  param({ name: 'limit', label: 'Limit', defaultValue: 7, optional: true }),
]);

describe('parameter values', () => {
  it('start at the core’s defaults, an optional one off', () => {
    expect(defaultParams(made)).toEqual({
      size: { value: 2, enabled: true },
      limit: { value: 7, enabled: false },
    });
  });

  it('start at the app’s preset where there is one, which turns an optional one on', () => {
    // CNCUR's δ is optional in the core and preset to 1.8 by the app.
    const cncur = algorithm('cncur', [
      param({ name: 'delta', defaultValue: 1, min: 0.5, max: 3, optional: true, preset: 1.8 }),
      param({ name: 'other', defaultValue: 4, optional: true }),
    ]);
    expect(defaultParams(cncur)).toEqual({
      delta: { value: 1.8, enabled: true },
      other: { value: 4, enabled: false },
    });
  });

  it('reach the core only when enabled', () => {
    expect(
      enabledParams({ a: { value: 1, enabled: true }, b: { value: 2, enabled: false } }),
    ).toEqual({ a: 1 });
    expect(enabledParams({})).toEqual({});
  });
});

describe('parameter values from a link', () => {
  it('take the values given, at either bound, and defaults for the rest', () => {
    expect(paramsFromState(made, { size: 5 }, 'The link')).toEqual({
      size: { value: 5, enabled: true },
      limit: { value: 7, enabled: false },
    });
    expect(paramsFromState(made, { size: 1, limit: 0 }, 'The link')).toEqual({
      size: { value: 1, enabled: true },
      limit: { value: 0, enabled: true },
    });
  });

  it('refuse a value outside its range, saying which and where from', () => {
    expect(paramsFromState(made, { size: 5.5 }, 'The link')).toBe(
      'The link sets Size to 5.5, outside 1–5; nothing was changed.',
    );
    expect(paramsFromState(made, { size: 0.5 }, 'The autosave')).toBe(
      'The autosave sets Size to 0.5, outside 1–5; nothing was changed.',
    );
  });

  it('take the app’s presets for what a link leaves out, and turn off what it says', () => {
    // A made-up CNCUR: the app presets its optional δ to 1.8 (on).
    const cncur = algorithm('cncur', [
      param({ name: 'delta', label: 'δ', defaultValue: 1.5, min: 1, optional: true, preset: 1.8 }),
    ]);
    expect(paramsFromState(cncur, {}, 'The link', { presets: true })).toEqual({
      delta: { value: 1.8, enabled: true },
    });
    // An autosave lists every parameter that was on: left out is off.
    expect(paramsFromState(cncur, {}, 'The autosave')).toEqual({
      delta: { value: 1.5, enabled: false },
    });
    expect(paramsFromState(cncur, {}, 'The link', { presets: true, off: ['delta'] })).toEqual({
      delta: { value: 1.8, enabled: false },
    });
    expect(paramsFromState(cncur, { delta: 3 }, 'The link', { presets: true })).toEqual({
      delta: { value: 3, enabled: true },
    });
    expect(paramsFromState(made, {}, 'The link', { presets: true })).toEqual(defaultParams(made));
  });

  it('refuse turning off a parameter that is always on, or one the link also sets', () => {
    expect(paramsFromState(made, {}, 'The link', { off: ['size'] })).toBe(
      'The link turns Size off, which is always on; nothing was changed.',
    );
    expect(paramsFromState(made, { limit: 3 }, 'The link', { off: ['limit'] })).toBe(
      'The link turns Limit off, and sets it; nothing was changed.',
    );
    expect(paramsFromState(made, {}, 'The link', { off: ['speed'] })).toBe(
      'The link has unknown parameters (speed); nothing was changed.',
    );
  });

  it('are written to a link as the values on and the names off', () => {
    const values = { size: { value: 2, enabled: true }, limit: { value: 7, enabled: false } };
    expect(disabledParams(values)).toEqual(['limit']);
    expect(linkParams(values)).toEqual({ params: { size: 2 }, off: ['limit'] });
    expect(linkParams({ size: { value: 2, enabled: true } })).toEqual({ params: { size: 2 } });
  });

  it('refuse parameters the algorithm does not have, naming them all', () => {
    expect(paramsFromState(made, { size: 2, speed: 1, colour: 3 }, 'The link')).toBe(
      'The link has unknown parameters (speed, colour); nothing was changed.',
    );
  });
});

describe('slider steps', () => {
  it('are 1 over an integer range of 20 or more', () => {
    expect(sliderStep(param({ min: 0, max: 20, defaultValue: 3 }))).toBe(1);
    expect(sliderStep(param({ min: 2, max: 100, defaultValue: 50 }))).toBe(1);
  });

  it('are about a 900th of a shorter or fractional range, as a round decimal', () => {
    // 19 / 900 = 0.0211...: one significant digit.
    expect(sliderStep(param({ min: 0, max: 19, defaultValue: 0 }))).toBe(0.02);
    expect(sliderStep(param({ min: 0, max: 90.5, defaultValue: 0 }))).toBe(0.1);
    expect(sliderStep(param({ min: 3, max: 3, defaultValue: 3 }))).toBe(0.01);
  });

  it('divide the distance from the minimum to the starting values', () => {
    // A step of 0.01 from 0.005 would miss 1 (the default): ten times finer does not.
    expect(sliderStep(param({ min: 0.005, max: 9, defaultValue: 1 }))).toBe(0.001);
    // The app's preset counts as a starting value too: CNCUR's 1.8 is off a grid of 1.
    const delta = param({ name: 'delta', min: 0, max: 450, defaultValue: 1 });
    expect(sliderStep(delta)).toBe(1);
    expect(sliderStep({ ...delta, preset: 1.8 })).toBe(0.1);
  });
});
