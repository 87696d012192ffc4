// Editing without a pointer: while the drawing area has the keyboard focus, a cursor
// (a crosshair) stands in for the pointer. The arrows move it, Shift+arrows in bigger
// steps, and Enter does what a click does with the current tool where it stands: Add and
// Stroke add a point, Erase deletes the point under it, and Move picks up the point under
// it, which the arrows then nudge until Enter or Esc puts it down. With the Pan tool the
// arrows pan the view. Steps are in screen pixels, so zooming in makes them finer. Every
// change goes through the drawing, so each is one undo step and autosaved like a click;
// the presses of a held arrow key (key repeat) make one step, as one drag does.
import type { Drawing } from '../editor/drawing';
import { formatPoint } from '../model/coordinateText';
import { plural } from '../model/format';
import type { Viewport } from '../model/viewport';
import type { ToolId } from './tools';

/** One arrow press moves this many CSS pixels; with Shift, `bigStep`. */
export const arrowStep = 10;
export const bigStep = 50;
/** How near the cursor (CSS pixels) a point must be for Enter to pick or erase it. */
export const keyboardPickRadius = 24;

/** What the cursor edits and tells. */
export interface KeyboardCursorHost {
  readonly viewport: Viewport;
  readonly drawing: Drawing;
  /** The tool Enter applies. */
  tool(): ToolId;
  /** Rings the point Enter would pick or erase (-1: none). */
  setHover(index: number): void;
  /** The view moved (pan). */
  viewChanged(): void;
  /** The cursor moved or changed: redraw the overlay. */
  requestDraw(): void;
  /** Says what happened, for screen readers. */
  announce(text: string): void;
  /** What a click of the select tool does at (sx, sy), CSS pixels: inspect the curve there. */
  inspectAt(sx: number, sy: number): void;
}

/** The keys the cursor reads of a keydown. */
export type CursorKey = Pick<
  KeyboardEvent,
  'key' | 'shiftKey' | 'ctrlKey' | 'metaKey' | 'altKey' | 'repeat'
>;

const arrows: Record<string, [number, number]> = {
  ArrowLeft: [-1, 0],
  ArrowRight: [1, 0],
  ArrowUp: [0, -1],
  ArrowDown: [0, 1],
};

let nextGroup = -1;

export class KeyboardCursor {
  /** Where the cursor stands, in drawing coordinates, or null before it was first shown. */
  at: [number, number] | null = null;
  /** Whether it is on show (the drawing area has the focus). */
  visible = false;
  /** The point being moved, or -1. */
  private held = -1;
  /** The drawing's indexing when the point was picked up: an edit that renumbers the
   * points (an undo, a delete) puts it down. */
  private heldIndexing = -1;
  private heldGroup = 0;

  constructor(private readonly host: KeyboardCursorHost) {}

  /** The point being moved, or -1. */
  get holding(): number {
    if (this.held >= 0 && this.host.drawing.indexing !== this.heldIndexing) this.held = -1;
    return this.held;
  }

  /** The cursor in CSS pixels, or null while hidden. */
  onScreen(): [number, number] | null {
    if (!this.visible || !this.at) return null;
    const view = this.host.viewport;
    return [view.toScreenX(this.at[0]), view.toScreenY(this.at[1])];
  }

  /** The drawing area got the focus: shows the cursor where it was, or in the middle of
   * the view when it was never shown or is off the view now. */
  show(): void {
    this.visible = true;
    const view = this.host.viewport;
    const screen = this.onScreen();
    if (!screen || !inside(view, screen[0], screen[1])) {
      this.at = view.toWorld(view.width / 2, view.height / 2);
    }
    this.follow();
    const tool = this.host.tool();
    this.host.announce(`Cursor at ${this.position()}. ${toolKeys[tool]}`);
  }

  /** The focus left: the cursor hides and a point held is put down where it is. */
  hide(): void {
    this.visible = false;
    this.held = -1;
    this.host.setHover(-1);
    this.host.requestDraw();
  }

  /** Handles a key; returns whether it was the cursor's (then the page ignores it). */
  key(e: CursorKey): boolean {
    if (!this.visible || e.ctrlKey || e.metaKey || e.altKey) return false;
    const direction = arrows[e.key];
    if (direction) {
      const step = e.shiftKey ? bigStep : arrowStep;
      this.arrow(direction[0] * step, direction[1] * step, e.repeat);
      return true;
    }
    if (e.key === 'Enter') {
      this.enter();
      return true;
    }
    if (e.key === 'Escape' && this.holding >= 0) {
      this.putDown();
      return true;
    }
    return false;
  }

  /** Moves the cursor, the point it holds, or (with the Pan tool) the view, by (dx, dy)
   * CSS pixels. */
  private arrow(dx: number, dy: number, repeat: boolean): void {
    const { viewport: view, drawing } = this.host;
    const [sx, sy] = this.onScreen()!;
    if (this.host.tool() === 'pan') {
      // The arrow shows more of the drawing on its side, as scrolling does; the cursor
      // stays where it is on the screen.
      view.pan(-dx, -dy);
      this.at = view.toWorld(sx, sy);
      this.host.viewChanged();
      this.follow();
      return;
    }
    const held = this.holding;
    let tx = sx + dx;
    let ty = sy + dy;
    // At the view's edge the view moves instead, so that every place can be reached.
    if (!inside(view, tx, ty)) {
      view.pan(-dx, -dy);
      tx = sx;
      ty = sy;
      this.host.viewChanged();
    }
    this.at = view.toWorld(tx, ty);
    if (held >= 0) {
      if (!repeat) this.heldGroup = nextGroup--;
      drawing.move(held, this.at[0], this.at[1], this.heldGroup);
      this.heldIndexing = drawing.indexing;
      this.host.announce(`Point moved to ${this.position()}`);
    } else {
      this.host.announce(this.position());
    }
    this.follow();
  }

  /** What a click of the current tool does at the cursor. */
  private enter(): void {
    const { drawing } = this.host;
    const at = this.at!;
    const tool = this.host.tool();
    if (tool === 'add' || tool === 'stroke') {
      drawing.add(at);
      this.host.announce(
        `Point added at ${this.position()}; ${plural(drawing.points.count, 'point')}`,
      );
      this.follow();
      return;
    }
    if (tool === 'pan') {
      this.host.announce(toolKeys.pan);
      return;
    }
    if (tool === 'select') {
      // The inspection panel reads out what it shows.
      const [sx, sy] = this.onScreen() ?? [NaN, NaN];
      this.host.inspectAt(sx, sy);
      return;
    }
    if (tool === 'move' && this.holding >= 0) {
      this.putDown();
      return;
    }
    const target = this.pointUnder();
    if (target < 0) {
      this.host.announce('No point under the cursor');
      return;
    }
    if (tool === 'erase') {
      drawing.remove([target]);
      this.host.announce(`Point deleted; ${plural(drawing.points.count, 'point')}`);
      this.follow();
      return;
    }
    this.held = target;
    this.heldIndexing = drawing.indexing;
    this.at = [drawing.points.x(target), drawing.points.y(target)];
    this.host.announce(
      `Holding the point at ${this.position()}: the arrows move it, Enter puts it down`,
    );
    this.follow();
  }

  private putDown(): void {
    this.held = -1;
    this.host.announce(`Point put down at ${this.position()}`);
    this.follow();
  }

  /** The point within reach of the cursor, or -1. */
  private pointUnder(): number {
    const screen = this.onScreen();
    if (!screen) return -1;
    const { viewport, drawing } = this.host;
    return drawing.nearestPoint(viewport, screen[0], screen[1], keyboardPickRadius);
  }

  /** Rings the point Enter acts on (the one held, or under the cursor with Move and Erase)
   * and redraws. */
  private follow(): void {
    const tool = this.host.tool();
    const held = this.holding;
    const ring = held >= 0 ? held : tool === 'move' || tool === 'erase' ? this.pointUnder() : -1;
    this.host.setHover(ring);
    this.host.requestDraw();
  }

  private position(): string {
    const at = this.at!;
    return formatPoint(at[0], at[1], 1 / this.host.viewport.scale);
  }
}

/** What the keys do on the drawing, in a sentence: the canvas's description and the
 * help's. */
export const cursorKeysText =
  'From the keyboard: Tab to the drawing, and a cursor stands in for the pointer. The arrows move it (Shift for bigger steps) and Enter does what a click does with the current tool: Add adds a point, Erase deletes the point under the cursor, Move picks it up, the arrows move it and Enter puts it down, and Select inspects the curve under the cursor. With Pan the arrows pan the view. Each change is one undo step.';

/** The cursor's keys, as the help lists them beside the shortcuts. */
export const cursorHelp: readonly { keys: string; action: string }[] = [
  { keys: 'Tab', action: 'Focus the drawing: a keyboard cursor stands in for the pointer' },
  {
    keys: 'Arrows',
    action: 'Move the cursor, or the point picked up, 10 px (Shift: 50 px); with the Pan tool, pan',
  },
  {
    keys: 'Enter',
    action:
      'At the cursor: add a point (Add, Stroke), delete the point (Erase), pick it up or put it down (Move), inspect the curve (Select)',
  },
];

/** What the keys do with each tool, as the cursor says when it appears. */
const toolKeys: Record<ToolId, string> = {
  add: 'Arrows move the cursor, Shift for bigger steps; Enter adds a point.',
  stroke: 'Arrows move the cursor, Shift for bigger steps; Enter adds a point.',
  move: 'Arrows move the cursor; Enter picks up the point under it, then the arrows move the point and Enter puts it down.',
  erase: 'Arrows move the cursor; Enter deletes the point under it.',
  select: 'Arrows move the cursor; Enter inspects the curve under it.',
  pan: 'Arrows pan the view, Shift for bigger steps.',
};

function inside(view: Viewport, sx: number, sy: number): boolean {
  return sx >= 0 && sy >= 0 && sx <= view.width && sy <= view.height;
}
