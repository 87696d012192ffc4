// PointerState on its own over a real drawing: what the tools set (lasso, hover) redraws
// only when it changes, the selection is shown and deleted as one undo step, an edit of
// the drawing drops the hover and the selection, and the end of a gesture is told.
import { describe, expect, it } from 'vitest';
import { Drawing } from '../../../web/src/editor/drawing';
import { PointerState } from '../../../web/src/editor/pointer';
import { Viewport } from '../../../web/src/model/viewport';

function setUp() {
  const drawing = new Drawing();
  drawing.reset(Float64Array.of(0, 0, 1, 0, 1, 1, 0, 1));
  const seen = {
    draws: 0,
    views: 0,
    ended: 0,
    selections: [] as number[],
    inspected: [] as [number, number][],
  };
  const pointer = new PointerState(drawing, new Viewport(), {
    requestDraw: () => ++seen.draws,
    viewChanged: () => ++seen.views,
    gestureEnded: () => ++seen.ended,
    showSelection: (count) => seen.selections.push(count),
    inspectAt: (sx, sy) => seen.inspected.push([sx, sy]),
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

  it('selects given points, adds to them with add, and counts only the selected', () => {
    const { pointer, seen } = setUp();
    pointer.selectPoints([1, 3]);
    expect(pointer.selectedIndices()).toEqual(Uint32Array.of(1, 3));
    expect(pointer.isSelected(1)).toBe(true);
    expect(pointer.isSelected(0)).toBe(false);
    pointer.selectPoints([0], true);
    expect(pointer.selectedIndices()).toEqual(Uint32Array.of(0, 1, 3));
    pointer.selectPoints([2]);
    expect(pointer.selectedIndices()).toEqual(Uint32Array.of(2));
    // Indices past the points are no selection; an empty one is none.
    pointer.selectPoints([9]);
    expect(pointer.selection).toBeNull();
    expect(seen.selections).toEqual([2, 3, 1, 0]);
  });

  it('drags the selection as one undo step and keeps it selected', () => {
    const { drawing, pointer } = setUp();
    pointer.selectPoints([1, 2]);
    pointer.dragSelection(0.5, 0, 7);
    pointer.dragSelection(2, -1, 7);
    expect(Array.from(drawing.points.view())).toEqual([0, 0, 3, -1, 3, 0, 0, 1]);
    expect(pointer.selectedIndices()).toEqual(Uint32Array.of(1, 2));
    drawing.undo();
    expect(Array.from(drawing.points.view())).toEqual([0, 0, 1, 0, 1, 1, 0, 1]);
    expect(drawing.canUndo).toBe(false);
    // The undo moved the same points back: still selected. A new drag starts from there.
    expect(pointer.selectedIndices()).toEqual(Uint32Array.of(1, 2));
    pointer.dragSelection(0, 1, 8);
    expect(Array.from(drawing.points.view())).toEqual([0, 0, 1, 1, 1, 2, 0, 1]);
  });

  it('drops the selection after an edit that renumbers the points, not after a move', () => {
    const { drawing, pointer } = setUp();
    pointer.selectPoints([0]);
    drawing.move(3, 5, 5);
    pointer.drawingChanged({ kind: 'move', index: 3 });
    expect(pointer.selectedIndices()).toEqual(Uint32Array.of(0));
    drawing.add([9, 9]);
    pointer.drawingChanged({ kind: 'append', start: 4, count: 1 });
    expect(pointer.selection).toBeNull();
    // Nothing is selected, so a drag moves nothing.
    pointer.dragSelection(1, 1, 3);
    expect(drawing.points.x(0)).toBe(0);
  });

  it('passes a click to inspect on to the editor', () => {
    const { pointer, seen } = setUp();
    pointer.inspectAt(10, 20);
    expect(seen.inspected).toEqual([[10, 20]]);
  });
});
