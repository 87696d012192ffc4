// The keyboard's cursor over a real drawing and viewport: the arrows move it (Shift in
// bigger steps, the view following at its edge), Enter does the current tool's click
// where it stands, a picked-up point is nudged in one undo step per press (a held key's
// repeats merge), and the Pan tool pans. What it says is recorded.
import { beforeEach, describe, expect, it } from 'vitest';
import { Drawing } from '../../../web/src/editor/drawing';
import {
  arrowStep,
  bigStep,
  KeyboardCursor,
  type CursorKey,
} from '../../../web/src/input/keyboardCursor';
import type { ToolId } from '../../../web/src/input/tools';
import { Viewport } from '../../../web/src/model/viewport';

function setUp() {
  const drawing = new Drawing();
  const viewport = new Viewport();
  viewport.resize(400, 300);
  viewport.centerOn(0, 0);
  const state = {
    tool: 'add' as ToolId,
    hover: -1,
    viewChanges: 0,
    draws: 0,
    said: [] as string[],
    inspected: [] as [number, number][],
  };
  const cursor = new KeyboardCursor({
    viewport,
    drawing,
    tool: () => state.tool,
    setHover: (i) => (state.hover = i),
    viewChanged: () => ++state.viewChanges,
    requestDraw: () => ++state.draws,
    announce: (text) => state.said.push(text),
    inspectAt: (sx, sy) => state.inspected.push([sx, sy]),
  });
  return { drawing, viewport, state, cursor };
}

const press = (key: string, more: Partial<CursorKey> = {}): CursorKey => ({
  key,
  shiftKey: false,
  ctrlKey: false,
  metaKey: false,
  altKey: false,
  repeat: false,
  ...more,
});

/** The drawing's points as [x, y] pairs, rounded to hide floating-point noise. */
const points = (d: Drawing) =>
  Array.from({ length: d.points.count }, (_, i) => [
    Number(d.points.x(i).toFixed(9)),
    Number(d.points.y(i).toFixed(9)),
  ]);

describe('KeyboardCursor', () => {
  let t: ReturnType<typeof setUp>;
  beforeEach(() => (t = setUp()));

  it('appears in the middle of the view, says what the keys do, and ignores keys while hidden', () => {
    expect(t.cursor.key(press('Enter'))).toBe(false);
    t.cursor.show();
    expect(t.cursor.at![0]).toBeCloseTo(0);
    expect(t.cursor.at![1]).toBeCloseTo(0);
    expect(t.cursor.onScreen()).toEqual([200, 150]);
    expect(t.state.said.at(-1)).toMatch(/^Cursor at 0\.00, 0\.00\. .*Enter adds a point/);
    t.cursor.hide();
    expect(t.cursor.onScreen()).toBeNull();
    expect(t.cursor.key(press('ArrowLeft'))).toBe(false);
  });

  it('moves with the arrows in screen pixels, Shift in bigger steps; up is up', () => {
    t.cursor.show();
    expect(t.cursor.key(press('ArrowRight'))).toBe(true);
    expect(t.cursor.onScreen()).toEqual([200 + arrowStep, 150]);
    t.cursor.key(press('ArrowUp', { shiftKey: true }));
    expect(t.cursor.onScreen()).toEqual([200 + arrowStep, 150 - bigStep]);
    // 100 CSS pixels a unit: the drawing's y grows upwards.
    expect(t.cursor.at![0]).toBeCloseTo(arrowStep / 100);
    expect(t.cursor.at![1]).toBeCloseTo(bigStep / 100);
    expect(t.state.said.at(-1)).toBe('0.10, 0.50');
    // The page's own shortcuts keep their modifiers.
    expect(t.cursor.key(press('ArrowRight', { ctrlKey: true }))).toBe(false);
    expect(t.cursor.key(press('a'))).toBe(false);
  });

  it('at the edge of the view moves the view instead, so every place can be reached', () => {
    t.cursor.show();
    for (let k = 0; k < 4; ++k) t.cursor.key(press('ArrowRight', { shiftKey: true }));
    expect(t.cursor.onScreen()).toEqual([400, 150]);
    expect(t.state.viewChanges).toBe(0);
    t.cursor.key(press('ArrowRight', { shiftKey: true }));
    expect(t.cursor.onScreen()).toEqual([400, 150]);
    expect(t.state.viewChanges).toBe(1);
    expect(t.cursor.at![0]).toBeCloseTo(2.5);
  });

  it('adds a point at the cursor with Add and Stroke, each one undo step', () => {
    t.cursor.show();
    t.cursor.key(press('Enter'));
    t.cursor.key(press('ArrowRight', { shiftKey: true }));
    t.state.tool = 'stroke';
    t.cursor.key(press('Enter'));
    expect(points(t.drawing)).toEqual([
      [0, 0],
      [0.5, 0],
    ]);
    expect(t.state.said.at(-1)).toBe('Point added at 0.50, 0.00; 2 points');
    t.drawing.undo();
    expect(points(t.drawing)).toEqual([[0, 0]]);
  });

  it('with Move picks up the point under the cursor; each press nudges it one undo step, a held key one step', () => {
    t.drawing.add([0.1, 0.05, 1, 1]);
    t.state.tool = 'move';
    t.cursor.show();
    // The point within reach is ringed before Enter picks it.
    expect(t.state.hover).toBe(0);
    t.cursor.key(press('Enter'));
    expect(t.cursor.holding).toBe(0);
    expect(t.cursor.at).toEqual([0.1, 0.05]);
    t.cursor.key(press('ArrowRight'));
    t.cursor.key(press('ArrowDown', { shiftKey: true }));
    for (let k = 0; k < 3; ++k) t.cursor.key(press('ArrowDown', { repeat: true }));
    expect(points(t.drawing)).toEqual([
      [0.2, -0.75],
      [1, 1],
    ]);
    t.drawing.undo();
    expect(points(t.drawing)[0]).toEqual([0.2, 0.05]);
    t.drawing.undo();
    expect(points(t.drawing)[0]).toEqual([0.1, 0.05]);
    t.drawing.redo();
    t.drawing.redo();
    // Enter puts it down: the arrows move the cursor alone again.
    t.cursor.key(press('Enter'));
    expect(t.cursor.holding).toBe(-1);
    t.cursor.key(press('ArrowLeft'));
    expect(points(t.drawing)[0]).toEqual([0.2, -0.75]);
  });

  it('puts a held point down on Esc, on losing the focus, and when an edit renumbers the points', () => {
    t.drawing.add([0, 0, 1, 1]);
    t.state.tool = 'move';
    t.cursor.show();
    t.cursor.key(press('Enter'));
    expect(t.cursor.key(press('Escape'))).toBe(true);
    expect(t.cursor.holding).toBe(-1);
    // With nothing held, Esc is the page's.
    expect(t.cursor.key(press('Escape'))).toBe(false);
    t.cursor.key(press('Enter'));
    t.cursor.hide();
    t.cursor.show();
    expect(t.cursor.holding).toBe(-1);
    t.cursor.key(press('Enter'));
    t.drawing.remove([1]);
    expect(t.cursor.holding).toBe(-1);
  });

  it('with Erase deletes the point under the cursor, and says when there is none', () => {
    t.drawing.add([0, 0, 1, 1]);
    t.state.tool = 'erase';
    t.cursor.show();
    t.cursor.key(press('Enter'));
    expect(points(t.drawing)).toEqual([[1, 1]]);
    expect(t.state.said.at(-1)).toBe('Point deleted; 1 point');
    t.cursor.key(press('Enter'));
    expect(points(t.drawing)).toEqual([[1, 1]]);
    expect(t.state.said.at(-1)).toBe('No point under the cursor');
    t.state.tool = 'move';
    t.cursor.key(press('Enter'));
    expect(t.cursor.holding).toBe(-1);
  });

  it('with Pan moves the view under a cursor that stays in place, and edits nothing', () => {
    t.drawing.add([0, 0]);
    t.state.tool = 'pan';
    t.cursor.show();
    t.cursor.key(press('ArrowRight', { shiftKey: true }));
    expect(t.state.viewChanges).toBe(1);
    expect(t.cursor.onScreen()).toEqual([200, 150]);
    // More of the drawing to the right comes into view: the point moves left.
    expect(t.viewport.toScreenX(0)).toBe(200 - bigStep);
    expect(t.cursor.at![0]).toBeCloseTo(0.5);
    t.cursor.key(press('Enter'));
    expect(points(t.drawing)).toEqual([[0, 0]]);
    expect(t.drawing.canUndo).toBe(true);
    t.drawing.undo();
    expect(t.drawing.canUndo).toBe(false);
  });

  it('with Select inspects the curve under the cursor, where a click would, and edits nothing', () => {
    t.drawing.add([0, 0]);
    t.state.tool = 'select';
    t.cursor.show();
    t.cursor.key(press('ArrowRight'));
    t.cursor.key(press('Enter'));
    expect(t.state.inspected).toEqual([t.cursor.onScreen()]);
    expect(t.state.inspected[0]).toEqual([210, 150]);
    expect(points(t.drawing)).toEqual([[0, 0]]);
  });
});
