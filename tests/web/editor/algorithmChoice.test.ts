// AlgorithmChoice on its own over the core's registry: each algorithm keeps its own
// parameter values, every change moves the version on and asks for a run, the person's
// own changes are autosaved, and only enabled values reach the core.
import { describe, expect, it } from 'vitest';
import { builtAlgorithms } from '../../../web/src/core/builtAlgorithms';
import { AlgorithmChoice } from '../../../web/src/editor/algorithmChoice';
import { defaultParams } from '../../../web/src/editor/parameters';

function setUp() {
  const seen = { shown: [] as string[], changed: 0, edited: 0 };
  const choice = new AlgorithmChoice(builtAlgorithms, {
    show: (info, params) => seen.shown.push(`${info.id} ${JSON.stringify(params)}`),
    changed: () => ++seen.changed,
    edited: () => ++seen.edited,
  });
  return { choice, seen };
}

const cncur = builtAlgorithms.find((a) => a.id === 'cncur')!;

describe('AlgorithmChoice', () => {
  it('starts on the registry’s first algorithm, each at its defaults', () => {
    const { choice } = setUp();
    expect(choice.algorithm).toBe(builtAlgorithms[0].id);
    expect(choice.paramsFor('cncur')).toEqual(defaultParams(cncur));
    expect(choice.info()?.id).toBe(builtAlgorithms[0].id);
    expect(choice.info('none')).toBeUndefined();
  });

  it('picks an algorithm the person chose: shown, run and autosaved; an unknown one not', () => {
    const { choice, seen } = setUp();
    choice.select('cncur');
    expect(choice.algorithm).toBe('cncur');
    expect(choice.version).toBe(1);
    expect(seen).toMatchObject({ changed: 1, edited: 1 });
    expect(seen.shown).toEqual([`cncur ${JSON.stringify(defaultParams(cncur))}`]);
    choice.select('no-such');
    expect(choice.algorithm).toBe('cncur');
    expect(choice.version).toBe(1);
    expect(seen).toMatchObject({ changed: 1, edited: 1 });
  });

  it('sets a parameter without showing it again (its control shows it)', () => {
    const { choice, seen } = setUp();
    choice.set('otr');
    choice.setParam('tolerance', { value: 0.25, enabled: true });
    expect(choice.paramsFor('otr').tolerance).toEqual({ value: 0.25, enabled: true });
    expect(choice.version).toBe(1);
    expect(seen).toMatchObject({ shown: [], changed: 1, edited: 1 });
    // Another algorithm and back: the value was kept.
    choice.select('crust');
    choice.select('otr');
    expect(choice.options()).toMatchObject({ algorithm: 'otr', params: { tolerance: 0.25 } });
  });

  it('sends enabled parameters only', () => {
    const { choice } = setUp();
    choice.set('cncur', { delta: { value: 2.5, enabled: false } });
    expect(choice.options()).toEqual({ algorithm: 'cncur', params: {} });
    choice.paramsFor('cncur').delta.enabled = true;
    expect(choice.enabled('cncur')).toEqual({ delta: 2.5 });
  });

  it('uses a copy of options set from outside, not as an edit of the person’s', () => {
    const { choice, seen } = setUp();
    const params = { delta: { value: 3, enabled: true } };
    choice.use('cncur', params);
    params.delta.value = 9;
    expect(choice.paramsFor('cncur').delta).toEqual({ value: 3, enabled: true });
    expect(seen).toMatchObject({ changed: 1, edited: 0 });
    expect(seen.shown).toHaveLength(1);
    choice.use('no-such', params);
    expect(choice.algorithm).toBe('cncur');
    expect(seen.changed).toBe(1);
  });

  it('sets options quietly for a load, which then tells once', () => {
    const { choice, seen } = setUp();
    choice.set('otr', { tolerance: { value: 0.5, enabled: true } });
    expect(seen).toMatchObject({ shown: [], changed: 0, edited: 0 });
    expect(choice.version).toBe(0);
    choice.changed();
    expect(choice.version).toBe(1);
    expect(seen).toMatchObject({ changed: 1, edited: 0 });
    expect(seen.shown).toEqual([
      `otr ${JSON.stringify({ tolerance: { value: 0.5, enabled: true } })}`,
    ]);
  });
});
