// The gallery: every feature class is covered, ground truth is well formed, and the
// examples of curves CNCUR handles are reconstructed to their ground truth.
import { beforeAll, describe, expect, it } from 'vitest';
import type { Engine } from '../../web/src/core/engine';
import { defaultExampleId, examples, findExample } from '../../web/src/editor/examples';
import { edgeKeys } from './shapes';
import { loadEngine } from './wasmModule';

let engine: Engine;
beforeAll(async () => {
  engine = await loadEngine();
});

const small = examples.filter((e) => e.feature !== 'large');

describe('examples gallery', () => {
  it('covers every feature class, and the default is one of them', () => {
    const features = new Set(examples.map((e) => e.feature));
    for (const f of [
      'closed',
      'open',
      'components',
      'corners',
      'self-intersection',
      'density',
      'noise',
    ]) {
      expect(features).toContain(f);
    }
    expect(findExample(defaultExampleId)).toBeDefined();
    expect(new Set(examples.map((e) => e.id)).size).toBe(examples.length);
  });

  for (const ex of small) {
    it(`${ex.id}: ground truth refers to its points, each of degree at most 2`, () => {
      const { xy, truth } = ex.build();
      const n = xy.length / 2;
      expect(xy.every(Number.isFinite)).toBe(true);
      const degree = new Uint32Array(n);
      for (const i of truth) {
        expect(i).toBeLessThan(n);
        ++degree[i];
      }
      expect(Math.max(...degree)).toBeLessThanOrEqual(2);
    });
  }

  for (const id of ['closed-and-open', 'blob', 'spiral', 'components', 'density']) {
    it(`${id}: CNCUR with the example's δ finds exactly the ground truth`, () => {
      const ex = findExample(id)!;
      const { xy, truth } = ex.build();
      const r = engine.reconstruct(xy, { algorithm: 'cncur', params: ex.params });
      expect(edgeKeys(r.edges)).toEqual(edgeKeys(truth));
    });
  }

  it('hundred-thousand: CNCUR finds its hundred closed curves exactly', () => {
    const ex = findExample('hundred-thousand')!;
    const { xy, truth } = ex.build();
    expect(xy.length).toBe(200_000);
    const r = engine.reconstruct(xy, { algorithm: 'cncur', params: ex.params });
    expect(r.polylines.filter((p) => p.closed).length).toBe(100);
    expect(edgeKeys(r.edges)).toEqual(edgeKeys(truth));
  });
});
