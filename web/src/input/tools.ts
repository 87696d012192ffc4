// Pointer input on the canvas: the editing tools plus pan and zoom. Pointer events
// cover mouse, pen and touch alike; two touching fingers pinch-zoom and pan.
import type { Drawing } from '../editor/drawing';
import { layAlong, pointsInside } from './geometry';
import type { Viewport } from '../model/viewport';

export type ToolId = 'add' | 'stroke' | 'move' | 'select' | 'erase' | 'pan';

/** What the tools edit and tell; the canvas they listen on is passed on its own. */
export interface ToolHost {
  readonly viewport: Viewport;
  readonly drawing: Drawing;
  /** Distance between stroke points, in CSS pixels. */
  strokeSpacing(): number;
  setLasso(lasso: number[] | null): void;
  setHover(index: number): void;
  /** The view moved (pan or zoom). */
  viewChanged(): void;
  /** A redraw without data change (lasso, hover). */
  requestDraw(): void;
  /** A stroke or a drag began (true) or ended (false): edits come fast until it ends. */
  gesture(active: boolean): void;
  /** Selects these points; with `add`, on top of those already selected. */
  selectPoints(indices: Iterable<number>, add: boolean): void;
  clearSelection(): void;
  isSelected(index: number): boolean;
  /** Moves the selection by (dx, dy) drawing units from where the drag of `group` began. */
  dragSelection(dx: number, dy: number, group: number): void;
  /** A click with the select tool at (sx, sy), CSS pixels: inspect the curve there. */
  inspectAt(sx: number, sy: number): void;
}

/** Hit radius for picking a point, in CSS pixels. */
const pickRadius = 12;
/** A press that moves less than this is a click. */
const clickSlop = 5;

type Gesture =
  | { kind: 'none' }
  | { kind: 'click'; x: number; y: number }
  | { kind: 'pan'; x: number; y: number }
  | { kind: 'stroke'; group: number; last: [number, number]; carry: number }
  | { kind: 'move'; index: number; group: number }
  | { kind: 'erase'; x: number; y: number; lasso: number[]; target: number }
  /** A box (or with Alt a lasso) that selects what it encloses; with Shift it adds. */
  | { kind: 'select'; x: number; y: number; lasso: number[]; freeform: boolean; add: boolean }
  /** The selection dragged from the world point (x, y); `moved` once it left the slop. */
  | { kind: 'drag'; x: number; y: number; sx: number; sy: number; group: number; moved: boolean }
  | { kind: 'pinch' };

let nextGroup = 1;

export class ToolController {
  tool: ToolId = 'add';
  /** Held space bar: drag pans whatever the tool. */
  spaceHeld = false;
  /** Told when the view starts or keeps moving under a pan, pinch or wheel (true), and
   * when a pan or pinch ends (false); a wheel has no end, so the listener times one. */
  onViewMotion: ((moving: boolean) => void) | null = null;
  private gesture: Gesture = { kind: 'none' };
  private readonly pointers = new Map<number, [number, number]>();
  private pinchStart: { distance: number; mid: [number, number] } | null = null;
  private readonly canvas: HTMLCanvasElement;
  private readonly host: ToolHost;

  constructor(canvas: HTMLCanvasElement, host: ToolHost) {
    this.canvas = canvas;
    this.host = host;
    const c = canvas;
    c.addEventListener('pointerdown', (e) => this.down(e));
    c.addEventListener('pointermove', (e) => this.move(e));
    c.addEventListener('pointerup', (e) => this.up(e));
    c.addEventListener('pointercancel', (e) => this.cancel(e));
    c.addEventListener('wheel', (e) => this.wheel(e), { passive: false });
    c.addEventListener('contextmenu', (e) => e.preventDefault());
  }

  private local(e: PointerEvent | WheelEvent): [number, number] {
    const rect = this.canvas.getBoundingClientRect();
    return [e.clientX - rect.left, e.clientY - rect.top];
  }

  private down(e: PointerEvent): void {
    const p = this.local(e);
    this.pointers.set(e.pointerId, p);
    this.canvas.setPointerCapture?.(e.pointerId);
    e.preventDefault();
    if (this.pointers.size === 2) {
      // A second finger turns whatever was happening into a pinch; a stroke in progress
      // stays as drawn so far.
      this.endEdit();
      this.host.setLasso(null);
      this.gesture = { kind: 'pinch' };
      this.pinchStart = this.pinchState();
      return;
    }
    if (this.pointers.size > 2) return;
    const { viewport, drawing } = this.host;
    if (e.button === 1 || e.button === 2 || this.spaceHeld || this.tool === 'pan') {
      this.gesture = { kind: 'pan', x: p[0], y: p[1] };
      return;
    }
    if (e.button !== 0) return;
    switch (this.tool) {
      case 'add':
        this.gesture = { kind: 'click', x: p[0], y: p[1] };
        break;
      case 'stroke': {
        const group = nextGroup++;
        this.host.gesture(true);
        drawing.add(viewport.toWorld(p[0], p[1]), group);
        this.gesture = { kind: 'stroke', group, last: p, carry: 0 };
        break;
      }
      case 'move': {
        const index = drawing.nearestPoint(viewport, p[0], p[1], pickRadius);
        this.gesture =
          index >= 0
            ? { kind: 'move', index, group: nextGroup++ }
            : { kind: 'pan', x: p[0], y: p[1] };
        if (index >= 0) this.host.gesture(true);
        break;
      }
      case 'erase': {
        const target = drawing.nearestPoint(viewport, p[0], p[1], pickRadius);
        this.gesture = { kind: 'erase', x: p[0], y: p[1], lasso: [p[0], p[1]], target };
        break;
      }
      case 'select': {
        const index = drawing.nearestPoint(viewport, p[0], p[1], pickRadius);
        if (index < 0) {
          this.gesture = {
            kind: 'select',
            x: p[0],
            y: p[1],
            lasso: [p[0], p[1]],
            freeform: e.altKey,
            add: e.shiftKey,
          };
          break;
        }
        // A press on a point drags the selection; on one not selected yet, it becomes
        // the selection (or joins it, with Shift) first.
        if (!this.host.isSelected(index)) this.host.selectPoints([index], e.shiftKey);
        const [x, y] = viewport.toWorld(p[0], p[1]);
        this.gesture = { kind: 'drag', x, y, sx: p[0], sy: p[1], group: nextGroup++, moved: false };
        break;
      }
    }
  }

  private move(e: PointerEvent): void {
    const p = this.local(e);
    if (this.pointers.has(e.pointerId)) this.pointers.set(e.pointerId, p);
    const { viewport, drawing } = this.host;
    const g = this.gesture;
    switch (g.kind) {
      case 'none':
        if (this.tool === 'move' || this.tool === 'erase' || this.tool === 'select') {
          this.host.setHover(drawing.nearestPoint(viewport, p[0], p[1], pickRadius));
        }
        return;
      case 'click':
        if (Math.hypot(p[0] - g.x, p[1] - g.y) > clickSlop) {
          // Dragging with the add tool pans, which is what touch users expect.
          this.gesture = { kind: 'pan', x: p[0], y: p[1] };
          viewport.pan(p[0] - g.x, p[1] - g.y);
          this.onViewMotion?.(true);
          this.host.viewChanged();
        }
        return;
      case 'pan':
        viewport.pan(p[0] - g.x, p[1] - g.y);
        g.x = p[0];
        g.y = p[1];
        this.onViewMotion?.(true);
        this.host.viewChanged();
        return;
      case 'stroke': {
        const laid = layAlong(g.last, p, this.host.strokeSpacing(), g.carry);
        g.carry = laid.carry;
        g.last = p;
        if (laid.points.length > 0) {
          const xy: number[] = [];
          for (const [sx, sy] of laid.points) xy.push(...viewport.toWorld(sx, sy));
          drawing.add(xy, g.group);
        }
        return;
      }
      case 'move': {
        const [x, y] = viewport.toWorld(p[0], p[1]);
        drawing.move(g.index, x, y, g.group);
        return;
      }
      case 'erase':
        g.lasso.push(p[0], p[1]);
        if (Math.hypot(p[0] - g.x, p[1] - g.y) > clickSlop) this.host.setLasso(g.lasso);
        return;
      case 'select':
        if (g.freeform) g.lasso.push(p[0], p[1]);
        else g.lasso = box(g.x, g.y, p[0], p[1]);
        if (Math.hypot(p[0] - g.x, p[1] - g.y) > clickSlop) this.host.setLasso(g.lasso);
        return;
      case 'drag': {
        if (!g.moved && Math.hypot(p[0] - g.sx, p[1] - g.sy) <= clickSlop) return;
        if (!g.moved) this.host.gesture(true);
        g.moved = true;
        const [x, y] = viewport.toWorld(p[0], p[1]);
        this.host.dragSelection(x - g.x, y - g.y, g.group);
        return;
      }
      case 'pinch':
        this.pinch();
        return;
    }
  }

  private up(e: PointerEvent): void {
    const p = this.local(e);
    this.pointers.delete(e.pointerId);
    const { viewport, drawing } = this.host;
    const g = this.gesture;
    if (g.kind === 'pinch') {
      if (this.pointers.size === 0) {
        this.gesture = { kind: 'none' };
        this.onViewMotion?.(false);
      } else {
        const [rest] = this.pointers.values();
        this.gesture = { kind: 'pan', x: rest[0], y: rest[1] };
      }
      return;
    }
    this.endEdit();
    this.gesture = { kind: 'none' };
    if (g.kind === 'pan') this.onViewMotion?.(false);
    if (g.kind === 'click') {
      drawing.add(viewport.toWorld(g.x, g.y));
    } else if (g.kind === 'erase') {
      this.host.setLasso(null);
      const moved = Math.hypot(p[0] - g.x, p[1] - g.y) > clickSlop || g.lasso.length > 8;
      if (moved) drawing.remove(pointsInside(drawing.points.view(), viewport, g.lasso));
      else if (g.target >= 0) drawing.remove([g.target]);
      this.host.setHover(-1);
    } else if (g.kind === 'select') {
      this.host.setLasso(null);
      if (Math.hypot(p[0] - g.x, p[1] - g.y) > clickSlop || g.lasso.length > 8) {
        const shape = g.freeform ? g.lasso : box(g.x, g.y, p[0], p[1]);
        this.host.selectPoints(pointsInside(drawing.points.view(), viewport, shape), g.add);
      } else {
        // A click off the points: the selection goes (unless Shift), and the curve under
        // the click, if any, is inspected.
        if (!g.add) this.host.clearSelection();
        this.host.inspectAt(g.x, g.y);
      }
    } else if (g.kind === 'drag' && !g.moved) {
      this.host.inspectAt(g.sx, g.sy);
    }
  }

  private cancel(e: PointerEvent): void {
    this.pointers.delete(e.pointerId);
    this.endEdit();
    const g = this.gesture;
    if (g.kind === 'erase' || g.kind === 'select') this.host.setLasso(null);
    if (g.kind === 'pan' || g.kind === 'pinch') this.onViewMotion?.(false);
    this.gesture = { kind: 'none' };
  }

  /** Tells the host a stroke or drag in progress is over. */
  private endEdit(): void {
    const g = this.gesture;
    if (g.kind === 'stroke' || g.kind === 'move' || (g.kind === 'drag' && g.moved)) {
      this.host.gesture(false);
    }
  }

  private wheel(e: WheelEvent): void {
    e.preventDefault();
    const [sx, sy] = this.local(e);
    // Pixel-mode trackpads send small deltas, line-mode mice larger ones.
    const delta = e.deltaMode === 1 ? e.deltaY * 16 : e.deltaY;
    this.host.viewport.zoomAt(sx, sy, Math.exp(-delta * 0.0015));
    this.onViewMotion?.(true);
    this.host.viewChanged();
  }

  private pinchState(): { distance: number; mid: [number, number] } {
    const [a, b] = [...this.pointers.values()];
    return {
      distance: Math.max(1, Math.hypot(a[0] - b[0], a[1] - b[1])),
      mid: [(a[0] + b[0]) / 2, (a[1] + b[1]) / 2],
    };
  }

  private pinch(): void {
    if (this.pointers.size < 2 || !this.pinchStart) return;
    const now = this.pinchState();
    const view = this.host.viewport;
    view.pan(now.mid[0] - this.pinchStart.mid[0], now.mid[1] - this.pinchStart.mid[1]);
    view.zoomAt(now.mid[0], now.mid[1], now.distance / this.pinchStart.distance);
    this.pinchStart = now;
    this.onViewMotion?.(true);
    this.host.viewChanged();
  }
}

/** The rectangle with corners (x0, y0) and (x1, y1) as a polygon, flat x, y. */
function box(x0: number, y0: number, x1: number, y1: number): number[] {
  return [x0, y0, x1, y0, x1, y1, x0, y1];
}
