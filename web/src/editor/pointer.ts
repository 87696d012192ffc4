// What the pointer tools edit and tell besides the drawing (ToolHost in input/tools.ts):
// the stroke spacing, the lasso being dragged, the hovered point, the selection, and
// whether a stroke or drag is in progress. An edit of the drawing drops the hover and the
// selection, whose indices it may have changed. No DOM.
import type { Viewport } from '../model/viewport';
import type { Drawing } from './drawing';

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

  /** Removes the selected points (one undo step). */
  deleteSelection(): void {
    const s = this.selected;
    if (!s) return;
    const indices: number[] = [];
    s.forEach((v, i) => v && indices.push(i));
    this.drawing.remove(indices);
  }

  /** The drawing changed: the hover and the selection no longer apply. */
  drawingChanged(): void {
    if (this.selected) this.host.showSelection(0);
    this.selected = null;
    this.hover = -1;
  }

  private select(selection: Uint8Array | null): void {
    this.selected = selection;
    this.host.showSelection(selection?.length ?? 0);
    this.host.requestDraw();
  }
}
