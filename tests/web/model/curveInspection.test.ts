// Inspecting one curve: its points, length and shape, and which rule made each end, read
// from the stages the core reports (on real results of the wasm core), and the editor's
// inspector that follows the curve through new results and asks for stages.
import { beforeAll, describe, expect, it } from 'vitest';
import type { Engine } from '../../../web/src/core/engine';
import type { Reconstruction } from '../../../web/src/core/types';
import { findExample } from '../../../web/src/editor/examples';
import {
  curveAt,
  describeInspection,
  findCurve,
  inspectCurve,
  type CurveReport,
} from '../../../web/src/model/curveInspection';
import { Viewport } from '../../../web/src/model/viewport';
import { flush, setUpEditor } from '../helpers/editorFixture';
import { loadEngine } from '../helpers/wasmModule';

let engine: Engine;
beforeAll(async () => {
  engine = await loadEngine();
});

const auto = (xy: Float64Array, stages = true, params: Record<string, number> = {}) =>
  engine.reconstruct(xy, { algorithm: 'auto', params, stages });

/** The curve of `r` through point `index`. */
function curveThrough(r: Reconstruction, xy: Float64Array, index: number): CurveReport {
  const k = r.polylines.findIndex((line) => line.indices.includes(index));
  expect(k).toBeGreaterThanOrEqual(0);
  return inspectCurve(r, xy, k);
}

/** An arc of a circle of radius 10: `n` samples over `degrees`. */
function arc(n: number, degrees: number): Float64Array {
  const xy = new Float64Array(2 * n);
  for (let k = 0; k < n; ++k) {
    const t = ((degrees * Math.PI) / 180) * (k / (n - 1));
    xy[2 * k] = 10 * Math.cos(t);
    xy[2 * k + 1] = 10 * Math.sin(t);
  }
  return xy;
}

/** A T: a bar of 21 samples along y = 0 and a stem of 10 below its middle sample (10). */
function tee(): Float64Array {
  const out: number[] = [];
  for (let i = -10; i <= 10; ++i) out.push(i, 0);
  for (let j = 1; j <= 10; ++j) out.push(0, -j);
  return Float64Array.from(out);
}

/** A circle of 40 even samples with sample 0 left out and a sample added half a spacing
 * inside each end of the gap (as the core's stage test): the gap repair closes it, with
 * the edge between points 0 and 38. */
function circleWithAGap(): Float64Array {
  const step = (2 * Math.PI) / 40;
  const out: number[] = [];
  for (let i = 1; i < 40; ++i) out.push(Math.cos(i * step), Math.sin(i * step));
  for (const t of [1.5 * step, 38.5 * step]) out.push(Math.cos(t), Math.sin(t));
  return Float64Array.from(out);
}

describe('inspectCurve', () => {
  it('gives an open arc’s points, length and two open ends the clean rule left', () => {
    const xy = arc(30, 120);
    const report = curveThrough(auto(xy), xy, 0);
    expect(report.closed).toBe(false);
    expect(report.indices.length).toBe(30);
    // 29 chords of an arc of 10 * 2π/3.
    expect(report.length).toBeCloseTo(29 * 20 * Math.sin(Math.PI / 3 / 29), 9);
    expect(report.ends.map((e) => e.point).sort((a, b) => a - b)).toEqual([0, 29]);
    for (const end of report.ends) {
      expect(end.edges).toBe(1);
      expect(['open', 'capped']).toContain(end.rule);
    }
    expect(report.staged).toBe(true);
    const text = describeInspection(report).join('\n');
    expect(text).toMatch(/^Curve 1 of 1: open, 30 points, length 20\.9/);
    expect(text).toMatch(/End at point 0: an open end/);
  });

  it('names a junction where curves meet, and the same whatever the input order', () => {
    const xy = tee();
    const r = auto(xy);
    expect(r.polylines).toHaveLength(3);
    const stem = curveThrough(r, xy, 25);
    expect(stem.ends.map((e) => [e.point, e.rule, e.edges]).sort()).toEqual([
      [10, 'junction', 3],
      [30, 'open', 1],
    ]);
    // Reversed input: point i is now n - 1 - i; the same rules at the same places.
    const n = xy.length / 2;
    const reversed = new Float64Array(xy.length);
    for (let i = 0; i < n; ++i) reversed.set(xy.subarray(2 * i, 2 * i + 2), 2 * (n - 1 - i));
    const again = curveThrough(auto(reversed), reversed, n - 1 - 25);
    expect(again.ends.map((e) => [n - 1 - e.point, e.rule]).sort()).toEqual([
      [10, 'junction'],
      [30, 'open'],
    ]);
  });

  it('tells a crossing the repair joined from one degree reduction left', () => {
    // Two lines crossing at a shared sample (point 8): at 45° degree reduction cuts the
    // crossing's edges and the crossing repair gives them back; at 90° it keeps all four.
    const crossing = (degrees: number) => {
      const out: number[] = [];
      for (let i = -8; i <= 8; ++i) out.push(i, 0);
      const [c, s] = [Math.cos((degrees * Math.PI) / 180), Math.sin((degrees * Math.PI) / 180)];
      for (let i = -8; i <= 8; ++i) if (i !== 0) out.push(i * c, i * s);
      return Float64Array.from(out);
    };
    for (const [degrees, rule] of [
      [45, 'crossing'],
      [90, 'junction'],
    ] as const) {
      const xy = crossing(degrees);
      const r = auto(xy);
      expect(r.polylines).toHaveLength(4);
      for (let k = 0; k < 4; ++k) {
        const at = inspectCurve(r, xy, k).ends.find((e) => e.point === 8)!;
        expect([at.rule, at.edges]).toEqual([rule, 4]);
      }
    }
  });

  it('says a closed curve was closed by the gap repair, and names the edge it made', () => {
    const xy = circleWithAGap();
    const r = auto(xy);
    expect(r.polylines).toHaveLength(1);
    const report = inspectCurve(r, xy, 0);
    expect(report.closed).toBe(true);
    expect(report.ends).toEqual([]);
    expect(report.closedBy).toBe('gap');
    expect(report.gaps).toEqual([[0, 38]]);
    expect(describeInspection(report)).toContain('Gap closed: the edge from point 0 to 38.');
    // A whole circle is closed by the clean rule itself.
    const whole = arc(41, 360).subarray(0, 80);
    const clean = inspectCurve(auto(whole), whole, 0);
    expect(clean.closedBy).toBe('clean');
    expect(clean.gaps).toEqual([]);
  });

  it('counts the points of a noisy stretch ordered along the proxy', () => {
    const example = findExample('noise')!.build();
    const r = auto(example.xy);
    expect(r.proxyPoints).toBeDefined();
    const longest = r.polylines.reduce(
      (best, line, k) => (line.indices.length > r.polylines[best].indices.length ? k : best),
      0,
    );
    const report = inspectCurve(r, example.xy, longest);
    expect(report.noisy).toBe(report.indices.length);
    if (report.closed) expect(report.closedBy).toBe('noisy');
    else for (const end of report.ends) expect(end.rule).toBe('noisy');
  });

  it('names the outliers left out beside an end', () => {
    // An arc, and a stray point a little past its end at (10, 0): further than the spacing
    // allows, so auto leaves it out, and it was the end's Delaunay neighbour.
    const xy = Float64Array.from([...arc(30, 120), 10.3, -6]);
    const r = auto(xy);
    expect(Array.from(r.outliers ?? [])).toEqual([30]);
    const report = curveThrough(r, xy, 0);
    const first = report.ends.find((e) => e.point === 0)!;
    expect(first.outliersBeside).toEqual([30]);
    expect(describeInspection(report).join('\n')).toMatch(
      /Beside it, point 30 was left out as an outlier/,
    );
  });

  it('says nothing of the rules without the stages that name them', () => {
    const xy = tee();
    const bare = curveThrough(auto(xy, false), xy, 25);
    expect(bare.staged).toBe(false);
    expect(bare.ends.map((e) => e.rule)).toEqual(['unknown', 'unknown']);
    expect(describeInspection(bare).at(-1)).toMatch(/do not say which rule/);
    expect(describeInspection(bare, true).at(-1)).toMatch(/Asking the algorithm for its stages/);
    // CNCUR's stages are not the clean rule's: no rule is claimed for it either.
    const cncur = engine.reconstruct(xy, { algorithm: 'cncur', stages: true });
    const k = cncur.polylines.findIndex((line) => line.indices.includes(25));
    expect(inspectCurve(cncur, xy, k).ends.every((e) => e.rule === 'unknown')).toBe(true);
  });
});

describe('curveAt and findCurve', () => {
  const view = new Viewport();
  view.resize(200, 200);
  view.scale = 10;
  view.offsetX = 100;
  view.offsetY = 100;
  const xy = Float64Array.of(0, 0, 5, 0, 5, 5, -5, -5, -5, 5);
  const polylines = [
    { indices: Uint32Array.of(0, 1, 2), closed: false },
    { indices: Uint32Array.of(3, 4), closed: false },
  ];

  it('finds the nearest edge of any curve within the radius, else nothing', () => {
    // (2.5, 0.3) in the world is 3 px from the edge 0-1.
    expect(curveAt(polylines, xy, view, 125, 97, 12)).toEqual({ curve: 0, a: 0, b: 1 });
    expect(curveAt(polylines, xy, view, 50, 100, 6)).toEqual({ curve: 1, a: 3, b: 4 });
    expect(curveAt(polylines, xy, view, 175, 175, 12)).toBeNull();
  });

  it('finds the curve again by its edge, or by its point, in a new result', () => {
    const next = [polylines[1], { indices: Uint32Array.of(2, 1, 0), closed: false }];
    expect(findCurve(next, { a: 0, b: 1 })).toBe(1);
    expect(findCurve([{ indices: Uint32Array.of(0, 2), closed: false }], { a: 0, b: 1 })).toBe(0);
    expect(findCurve(next, { a: 9, b: 8 })).toBe(-1);
  });
});

describe('the editor’s inspector', () => {
  it('inspects the curve clicked, asks for stages, and follows moves until an edit renumbers', async () => {
    const { client, host, editor } = setUpEditor(engine);
    const shown = host.inspections;
    editor.loader.importPoints(tee(), 'tee');
    await flush();
    expect(client.requests.at(-1)!.options.stages).toBeUndefined();
    const v = editor.viewport;
    // On the stem, halfway between two of its samples.
    expect(editor.inspector.inspectAt(v.toScreenX(0), v.toScreenY(-5.5))).toBe(true);
    // The result had no stages: the inspector asked for them and said it waits.
    expect(shown.at(-1)!.at(-1)).toMatch(/Asking the algorithm for its stages/);
    await flush();
    expect(client.requests.at(-1)!.options.stages).toBe(true);
    expect(shown.at(-1)!.join('\n')).toMatch(/End at point 10: a junction \(3 edges\)/);
    expect(shown.at(-1)!.join('\n')).toMatch(/End at point 30: an open end/);
    expect(editor.frames.inspected()!.ends.length).toBe(4);
    // A move keeps it, and the next result updates it.
    editor.drawing.move(30, 0, -12);
    await flush();
    expect(editor.inspector.report?.kind).toBe('curve');
    expect((editor.inspector.report as CurveReport).length).toBeCloseTo(12, 9);
    // Adding a point renumbers nothing old, but the curves may change: it ends.
    editor.drawing.add([40, 40]);
    expect(editor.inspector.report).toBeNull();
    expect(shown.at(-1)).toBeNull();
    // A click on no curve inspects nothing.
    expect(editor.inspector.inspectAt(1, 1)).toBe(false);
  });

  it('inspects an outlier left out, clicked off every curve', async () => {
    const { host, editor } = setUpEditor(engine);
    const shown = host.inspections;
    editor.loader.importPoints(Float64Array.from([...arc(30, 120), 10.3, -6]), 'arc');
    await flush();
    const v = editor.viewport;
    expect(editor.inspector.inspectAt(v.toScreenX(10.3) + 3, v.toScreenY(-6))).toBe(true);
    expect(editor.inspector.report).toEqual({ kind: 'outlier', point: 30 });
    expect(shown.at(-1)![0]).toBe('Point 30: an outlier, left out');
    expect(editor.frames.inspected()).toEqual({
      path: Float64Array.of(10.3, -6),
      closed: false,
      ends: Float64Array.of(10.3, -6),
    });
  });
});
