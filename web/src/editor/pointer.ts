// What the pointer tools edit and tell besides the drawing (ToolHost in input/tools.ts):
// the stroke spacing, the lasso being dragged, the hovered point, the selection, and
// whether a stroke or drag is in progress. An edit that changes which point is at which
// index drops the hover and the selection; a move keeps the selection. No DOM.
import type { Viewport } from '../model/viewport';
import type { Drawing, DrawingChange } from './drawing';

/** What the pointer state tells the editor. */
export interface PointerHost {
  /** A redraw without data change (lasso, hover, selection). */
  requestDraw(): void;
  /** The view moved (pan or zoom). */
  viewChanged(): void;
  /** A stroke or drag ended: a run it held back may start. */
  gestureEnded(): void;
  /** How many points are selected (the page enables Delete for them). */
  showSelection(count: number): void;
  /** A click at (sx, sy), in CSS pixels, with the select tool: inspect the curve there. */
  inspectAt(sx: number, sy: number): void;
}

export class PointerState {
  /** Distance between stroke points, in CSS pixels. */
  spacing = 12;
  /** The lasso being dragged, as flat screen coordinates, or null. */
  lasso: number[] | null = null;
  /** The point under the pointer, or -1. */
  hover = -1;
  /** A stroke or drag is in progress. */
  editing = false;
  private selected: Uint8Array | null = null;
  /** The selection being dragged: its points and where they were when the drag began. */
  private drag: { group: number; indices: Uint32Array; from: Float64Array } | null = null;

  constructor(
    readonly drawing: Drawing,
    readonly viewport: Viewport,
    private readonly host: PointerHost,
  ) {}

  /** One flag per point, set for the selected ones, or null. */
  get selection(): Uint8Array | null {
    return this.selected;
  }

  strokeSpacing(): number {
    return this.spacing;
  }

  setLasso(lasso: number[] | null): void {
    this.lasso = lasso;
    this.host.requestDraw();
  }

  setHover(index: number): void {
    if (index === this.hover) return;
    this.hover = index;
    this.host.requestDraw();
  }

  viewChanged(): void {
    this.host.viewChanged();
  }

  requestDraw(): void {
    this.host.requestDraw();
  }

  gesture(active: boolean): void {
    this.editing = active;
    if (!active) this.host.gestureEnded();
  }

  selectAll(): void {
    this.select(new Uint8Array(this.drawing.points.count).fill(1));
  }

  clearSelection(): void {
    this.select(null);
  }

  /** Selects the given points; with `add`, on top of those already selected. */
  selectPoints(indices: Iterable<number>, add = false): void {
    const count = this.drawing.points.count;
    const next = add && this.selected ? this.selected.slice() : new Uint8Array(count);
    let any = add && this.selected !== null;
    for (const i of indices) {
      if (i >= 0 && i < count) {
        next[i] = 1;
        any = true;
      }
    }
    this.select(any ? next : null);
  }

  /** Whether point `index` is selected. */
  isSelected(index: number): boolean {
    return this.selected?.[index] === 1;
  }

  /** The selected points' indices, ascending. */
  selectedIndices(): Uint32Array {
    const s = this.selected;
    if (!s) return new Uint32Array(0);
    const out: number[] = [];
    s.forEach((v, i) => v && out.push(i));
    return Uint32Array.from(out);
  }

  /** Drags the selection by (dx, dy) in drawing units from where the drag with this
   * group began; all of one drag is one undo step. */
  dragSelection(dx: number, dy: number, group: number): void {
    if (this.drag?.group !== group) {
      const indices = this.selectedIndices();
      if (indices.length === 0) return;
      const from = new Float64Array(2 * indices.length);
      indices.forEach((i, k) => {
        from[2 * k] = this.drawing.points.x(i);
        from[2 * k + 1] = this.drawing.points.y(i);
      });
      this.drag = { group, indices, from };
    }
    const { indices, from } = this.drag;
    const to = new Float64Array(from.length);
    for (let k = 0; k < from.length; k += 2) {
      to[k] = from[k] + dx;
      to[k + 1] = from[k + 1] + dy;
    }
    this.drawing.moveMany(indices, to, group);
  }

  inspectAt(sx: number, sy: number): void {
    this.host.inspectAt(sx, sy);
  }

  /** Removes the selected points (one undo step). */
  deleteSelection(): void {
    const s = this.selected;
    if (!s) return;
    const indices: number[] = [];
    s.forEach((v, i) => v && indices.push(i));
    this.drawing.remove(indices);
  }

  /** The drawing changed. After a move the same points are at the same indices, so the
   * selection stays; after anything else the hover and the selection no longer apply. */
  drawingChanged(change?: DrawingChange): void {
    if (change?.kind === 'move' || change?.kind === 'moveMany') return;
    this.drag = null;
    if (this.selected) this.host.showSelection(0);
    this.selected = null;
    this.hover = -1;
  }

  private select(selection: Uint8Array | null): void {
    this.selected = selection;
    let count = 0;
    if (selection) for (const v of selection) count += v;
    this.host.showSelection(count);
    this.host.requestDraw();
  }
}
