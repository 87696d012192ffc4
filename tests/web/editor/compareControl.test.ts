// CompareControl on its own: compare mode turned on and off over a client that never
// answers, the page told of each, the mode changed in place, a new other side replacing
// the comparison (the old one stops following the drawing), and the editor's side read
// from the editor's choice and result.
import { describe, expect, it } from 'vitest';
import type { Outcome, ReconstructionClient } from '../../../web/src/core/client';
import { builtAlgorithms } from '../../../web/src/core/builtAlgorithms';
import type { Reconstruction } from '../../../web/src/core/types';
import { AlgorithmChoice } from '../../../web/src/editor/algorithmChoice';
import type { Comparison } from '../../../web/src/editor/compare';
import { CompareControl } from '../../../web/src/editor/compareControl';
import { CostModel } from '../../../web/src/editor/costModel';
import { Drawing } from '../../../web/src/editor/drawing';
import type { Scene } from '../../../web/src/model/scene';
import { flush } from '../helpers/editorFixture';

function setUp() {
  const drawing = new Drawing();
  drawing.reset(Float64Array.of(0, 0, 1, 0, 1, 1));
  const requests: string[] = [];
  const client: ReconstructionClient = {
    reconstruct: (_xy, options) => {
      requests.push(options.algorithm);
      return new Promise<Outcome>(() => {});
    },
  };
  const choice = new AlgorithmChoice(builtAlgorithms, {
    show: () => {},
    changed: () => {},
    edited: () => {},
  });
  const result = { stats: { points: 3 } } as Reconstruction;
  const seen = { shown: [] as (Comparison | null)[], draws: 0, states: 0 };
  const control = new CompareControl(
    {
      drawing,
      choice,
      runs: {
        costs: new CostModel(builtAlgorithms),
        approved: () => true,
        ask: () => Promise.resolve(true),
      },
      shown: { current: () => ({ result, score: null }) },
      scoring: { applicableTruth: null },
      frames: { scene: () => ({ layers: {} }) as Scene },
    },
    client,
    {
      showCompare: (c) => seen.shown.push(c),
      requestDraw: () => ++seen.draws,
      stateChanged: () => ++seen.states,
    },
  );
  return { drawing, requests, choice, result, seen, control };
}

describe('CompareControl', () => {
  it('turns compare mode on, with the editor’s algorithm and result as the edited side', async () => {
    const { requests, result, seen, control } = setUp();
    expect(control.comparison).toBeNull();
    const c = control.open('split');
    expect(control.comparison).toBe(c);
    expect(seen).toMatchObject({ shown: [c], draws: 1, states: 1 });
    expect(c.side(0).algorithm).toBe(builtAlgorithms[0].id);
    expect(c.summary(0).result).toBe(result);
    // The other side is the registry's next algorithm, reconstructed on its own.
    await flush();
    expect(requests).toEqual([builtAlgorithms[1].id]);
  });

  it('changes the mode in place, and replaces the comparison for another side', async () => {
    const { drawing, requests, seen, control } = setUp();
    const c = control.open('split');
    expect(control.open('overlay')).toBe(c);
    expect(c.mode).toBe('overlay');
    expect(seen.shown).toEqual([c]);
    const other = control.open('split', { algorithm: 'crust', params: {} });
    expect(other).not.toBe(c);
    expect(seen.shown).toEqual([c, other]);
    expect(other.side(1).algorithm).toBe('crust');
    await flush();
    requests.length = 0;
    // Only the comparison on show follows the drawing: the replaced one was closed.
    drawing.add([2, 2]);
    await flush();
    expect(requests).toEqual(['crust']);
  });

  it('turns compare mode off once, telling the page', () => {
    const { seen, control } = setUp();
    control.close();
    expect(seen).toMatchObject({ shown: [], draws: 0, states: 0 });
    control.open('split');
    control.close();
    expect(control.comparison).toBeNull();
    expect(seen.shown.at(-1)).toBeNull();
    expect(seen).toMatchObject({ draws: 2, states: 2 });
  });

  it('tells the comparison on show when the editor’s result changes', () => {
    const { control } = setUp();
    control.refresh();
    const c = control.open('split');
    let told = 0;
    c.onChange = () => ++told;
    control.refresh();
    expect(told).toBe(1);
  });

  it('follows the editor’s algorithm on the edited side', () => {
    const { choice, control } = setUp();
    const c = control.open('split', { algorithm: 'crust', params: {} });
    choice.select('otr');
    expect(c.side(0).algorithm).toBe('otr');
    // Picking an algorithm for the edited side sets the editor's.
    c.setAlgorithm(0, 'alpha');
    expect(choice.algorithm).toBe('alpha');
  });
});
