// PointerState on its own over a real drawing: what the tools set (lasso, hover) redraws
// only when it changes, the selection is shown and deleted as one undo step, an edit of
// the drawing drops the hover and the selection, and the end of a gesture is told.
import { describe, expect, it } from 'vitest';
import { Drawing } from '../../web/src/editor/drawing';
import { PointerState } from '../../web/src/editor/pointer';
import { Viewport } from '../../web/src/model/viewport';

function setUp() {
  const drawing = new Drawing();
  drawing.reset(Float64Array.of(0, 0, 1, 0, 1, 1, 0, 1));
  const seen = { draws: 0, views: 0, ended: 0, selections: [] as number[] };
  const pointer = new PointerState(drawing, new Viewport(), {
    requestDraw: () => ++seen.draws,
    viewChanged: () => ++seen.views,
    gestureEnded: () => ++seen.ended,
    showSelection: (count) => seen.selections.push(count),
  });
  return { drawing, pointer, seen };
}

describe('PointerState', () => {
  it('redraws for the lasso, and for the hover only when it changes', () => {
    const { pointer, seen } = setUp();
    pointer.setLasso([0, 0, 5, 5, 0, 5]);
    expect(pointer.lasso).toEqual([0, 0, 5, 5, 0, 5]);
    pointer.setHover(2);
    pointer.setHover(2);
    expect(pointer.hover).toBe(2);
    expect(seen.draws).toBe(2);
    pointer.setLasso(null);
    expect(pointer.lasso).toBeNull();
    expect(seen.draws).toBe(3);
    pointer.viewChanged();
    expect(seen.views).toBe(1);
  });

  it('keeps the stroke spacing the tools lay points at', () => {
    const { pointer } = setUp();
    expect(pointer.strokeSpacing()).toBe(12);
    pointer.spacing = 20;
    expect(pointer.strokeSpacing()).toBe(20);
  });

  it('selects all points and deletes them as one undo step', () => {
    const { drawing, pointer, seen } = setUp();
    pointer.deleteSelection();
    expect(drawing.points.count).toBe(4);
    pointer.selectAll();
    expect(pointer.selection).toEqual(new Uint8Array(4).fill(1));
    expect(seen.selections).toEqual([4]);
    pointer.deleteSelection();
    expect(drawing.points.count).toBe(0);
    drawing.undo();
    expect(drawing.points.count).toBe(4);
  });

  it('drops the hover and the selection when the drawing changes', () => {
    const { pointer, seen } = setUp();
    pointer.setHover(1);
    pointer.drawingChanged();
    expect(pointer.hover).toBe(-1);
    // Nothing was selected: the page is not told again.
    expect(seen.selections).toEqual([]);
    pointer.selectAll();
    pointer.drawingChanged();
    expect(pointer.selection).toBeNull();
    expect(seen.selections).toEqual([4, 0]);
    pointer.selectAll();
    pointer.clearSelection();
    expect(pointer.selection).toBeNull();
    expect(seen.selections).toEqual([4, 0, 4, 0]);
  });

  it('tells when a gesture ends, and is editing until then', () => {
    const { pointer, seen } = setUp();
    pointer.gesture(true);
    expect(pointer.editing).toBe(true);
    expect(seen.ended).toBe(0);
    pointer.gesture(false);
    expect(pointer.editing).toBe(false);
    expect(seen.ended).toBe(1);
  });
});
