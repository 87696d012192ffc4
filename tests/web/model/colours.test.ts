// Curve colours: closed curves take the palette's cool colours in turn and open ones its
// warm colours, each point its curve's colour, so both renderers and the live layer agree.
import { describe, expect, it } from 'vitest';
import type { Palette } from '../../../web/src/model/colours';
import {
  pointColours,
  polylineColours,
  resultClasses,
  resultColour,
} from '../../../web/src/model/colours';
import type { Reconstruction } from '../../../web/src/core/types';
import { unknownColour } from '../../../web/src/model/liveEdges';

function result(polylines: { closed: boolean; indices: number[] }[]): Reconstruction {
  return {
    edges: new Uint32Array(0),
    polylines: polylines.map((p) => ({ closed: p.closed, indices: Uint32Array.from(p.indices) })),
    stats: { points: 0, edges: 0, curves: polylines.length, milliseconds: 0, duplicatesMerged: 0 },
    warnings: [],
  };
}

describe('polylineColours', () => {
  it('numbers closed curves from 0 and open ones from resultClasses, each cycling', () => {
    const kinds = [true, false, true, true, false, true, true, true, true, false];
    const r = result(kinds.map((closed, k) => ({ closed, indices: [k] })));
    expect([...polylineColours(r)]).toEqual(
      kinds.map((closed, k) => (closed ? k % resultClasses : resultClasses + (k % resultClasses))),
    );
    expect([...polylineColours(r)]).toEqual([0, 7, 2, 3, 10, 5, 0, 1, 2, 9]);
  });
});

describe('pointColours', () => {
  it("gives each point its curve's colour, unknown for points on none", () => {
    const r = result([
      { closed: true, indices: [0, 1, 2] },
      { closed: false, indices: [4, 5] },
    ]);
    expect([...pointColours(r, 7)]).toEqual([0, 0, 0, unknownColour, 7, 7, unknownColour]);
  });

  it('ignores indices past the points it is asked for', () => {
    const r = result([{ closed: false, indices: [1, 2, 3] }]);
    expect([...pointColours(r, 3)]).toEqual([unknownColour, 6, 6]);
    expect(pointColours(r, 2)).toHaveLength(2);
  });
});

describe('resultColour', () => {
  const palette = { closed: ['c0', 'c1', 'c2'], open: ['o0', 'o1'] } as unknown as Palette;
  it('reads closed classes from the cool colours and open ones from the warm, cycling', () => {
    expect(resultColour(palette, 0)).toBe('c0');
    expect(resultColour(palette, 2)).toBe('c2');
    expect(resultColour(palette, 4)).toBe('c1');
    expect(resultColour(palette, resultClasses - 1)).toBe('c2');
    expect(resultColour(palette, resultClasses)).toBe('o0');
    expect(resultColour(palette, resultClasses + 1)).toBe('o1');
    expect(resultColour(palette, resultClasses + 3)).toBe('o1');
  });

  it('draws an edge of no known curve in the first closed colour', () => {
    expect(resultColour(palette, unknownColour)).toBe('c0');
  });
});
