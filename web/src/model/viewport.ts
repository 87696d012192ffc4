// The mapping between world coordinates (y up, as in point files) and CSS pixels on the
// canvas (y down): screen = (x * scale + offsetX, -y * scale + offsetY).

export interface Bounds {
  minX: number;
  minY: number;
  maxX: number;
  maxY: number;
}

export class Viewport {
  scale = 100;
  offsetX = 0;
  offsetY = 0;
  width = 1;
  height = 1;
  /** The description last restored, until the view is moved (panned, zoomed, fitted or
   * released): the canvas may still change size after a link or saved drawing opened
   * (the split view halving it, a panel appearing), and the view opened must be the
   * described one at the size the canvas settles at. */
  private described: { cx: number; cy: number; span: number } | null = null;
  /** Likewise the bounds last fitted, until the view is moved: a fitted drawing stays
   * fitted as the canvas settles (a status bar growing once the first result is in). */
  private fitted: { bounds: Bounds; margin: number | undefined } | null = null;

  resize(width: number, height: number): void {
    // Keep the world point at the centre where it was, and the zoom, unless a
    // description is still to be shown as such.
    const [cx, cy] = this.toWorld(this.width / 2, this.height / 2);
    this.width = Math.max(1, width);
    this.height = Math.max(1, height);
    if (this.described) this.apply(this.described);
    else if (this.fitted) this.fit(this.fitted.bounds, this.fitted.margin);
    else this.centerOn(cx, cy);
  }

  /** From now on a resize keeps the zoom, even of a view just restored (the person
   * changing the layout keeps what they see at the size they see it). */
  release(): void {
    this.described = null;
    this.fitted = null;
  }

  toScreenX(x: number): number {
    return x * this.scale + this.offsetX;
  }

  toScreenY(y: number): number {
    return -y * this.scale + this.offsetY;
  }

  toWorld(sx: number, sy: number): [number, number] {
    return [(sx - this.offsetX) / this.scale, -(sy - this.offsetY) / this.scale];
  }

  centerOn(x: number, y: number): void {
    this.offsetX = this.width / 2 - x * this.scale;
    this.offsetY = this.height / 2 + y * this.scale;
  }

  /** Shows `bounds` with `margin` CSS pixels around it (by default 40, less on a small
   * canvas, which a fixed margin would mostly fill); a point or nothing keeps the zoom. */
  fit(bounds: Bounds | null, margin?: number): void {
    if (!bounds) return;
    this.described = null;
    this.fitted = { bounds: { ...bounds }, margin };
    margin ??= Math.min(40, Math.min(this.width, this.height) / 6);
    const w = bounds.maxX - bounds.minX;
    const h = bounds.maxY - bounds.minY;
    const availableW = Math.max(1, this.width - 2 * margin);
    const availableH = Math.max(1, this.height - 2 * margin);
    if (w > 0 || h > 0) {
      this.scale = Math.min(w > 0 ? availableW / w : Infinity, h > 0 ? availableH / h : Infinity);
    }
    this.centerOn((bounds.minX + bounds.maxX) / 2, (bounds.minY + bounds.maxY) / 2);
  }

  /** Whether every point of flat `xy` lies on the canvas. */
  showsAll(xy: ArrayLike<number>): boolean {
    for (let i = 0; i < xy.length; i += 2) {
      const sx = this.toScreenX(xy[i]);
      const sy = this.toScreenY(xy[i + 1]);
      if (!(sx >= 0 && sx <= this.width && sy >= 0 && sy <= this.height)) return false;
    }
    return true;
  }

  pan(dx: number, dy: number): void {
    this.release();
    this.offsetX += dx;
    this.offsetY += dy;
  }

  /** Zooms by `factor` keeping the world point under (sx, sy) in place. */
  zoomAt(sx: number, sy: number, factor: number): void {
    this.release();
    const next = Math.min(1e12, Math.max(1e-12, this.scale * factor));
    const applied = next / this.scale;
    this.offsetX = sx - (sx - this.offsetX) * applied;
    this.offsetY = sy - (sy - this.offsetY) * applied;
    this.scale = next;
  }

  /** The view as a window-size-independent description: centre and the world size of
   * the shorter canvas side. */
  describe(): { cx: number; cy: number; span: number } {
    const [cx, cy] = this.toWorld(this.width / 2, this.height / 2);
    return { cx, cy, span: Math.min(this.width, this.height) / this.scale };
  }

  restore(view: { cx: number; cy: number; span: number }): void {
    this.fitted = null;
    this.described = { ...view };
    this.apply(view);
  }

  private apply(view: { cx: number; cy: number; span: number }): void {
    this.scale = Math.min(this.width, this.height) / view.span;
    this.centerOn(view.cx, view.cy);
  }
}

/** The bounding box of flat [x0, y0, x1, y1, ...] coordinates; null if empty or not finite. */
export function boundsOf(xy: ArrayLike<number>): Bounds | null {
  if (xy.length < 2) return null;
  let minX = Infinity;
  let minY = Infinity;
  let maxX = -Infinity;
  let maxY = -Infinity;
  for (let i = 0; i < xy.length; i += 2) {
    const x = xy[i];
    const y = xy[i + 1];
    // NaN fails every comparison below, so it would go unseen.
    if (Number.isNaN(x) || Number.isNaN(y)) return null;
    if (x < minX) minX = x;
    if (x > maxX) maxX = x;
    if (y < minY) minY = y;
    if (y > maxY) maxY = y;
  }
  return Number.isFinite(minX + maxX + minY + maxY) ? { minX, minY, maxX, maxY } : null;
}

export type ViewDescription = ReturnType<Viewport['describe']>;

/**
 * Keeps the drawing fitted to the part of the canvas a panel leaves free (the results
 * table below it), and puts the view back as it was when the panel closes, unless the
 * person moved the view meanwhile (then it stays theirs). The canvas's size changes after
 * the panel opens or closes: `untouched` is asked before each resize of the viewport and
 * `resized` after it.
 */
export class FreeAreaFit {
  /** The view before the panel opened. */
  private before: ViewDescription | null = null;
  /** The view this fitted, while the panel is open. */
  private fitted: ViewDescription | null = null;
  private next: 'fit' | 'restore' | null = null;

  /** Whether a panel that takes part of the canvas is open. */
  get open(): boolean {
    return this.fitted !== null || this.next === 'fit';
  }

  /** The panel opened (true) or closed (false); the canvas resizes next. */
  panel(open: boolean, viewport: Viewport): void {
    if (open) {
      // Reopened before the canvas grew back: the view to go back to is still the first.
      if (!this.open && this.next !== 'restore') this.before = viewport.describe();
      this.next = 'fit';
      return;
    }
    const back = this.before !== null && this.untouched(viewport);
    this.next = back ? 'restore' : null;
    if (!back) this.before = null;
    this.fitted = null;
  }

  /** Whether the view is still the one fitted to the free area (ask before a resize). */
  untouched(viewport: Viewport): boolean {
    return this.fitted !== null && sameView(viewport.describe(), this.fitted);
  }

  /** After the viewport took the canvas's new size: fits the free area (on opening, and
   * again while the view is untouched), or restores the view from before (on closing). */
  resized(
    viewport: Viewport,
    wasUntouched: boolean,
    fit: () => void,
    restore: (view: ViewDescription) => void,
  ): void {
    if (this.next === 'fit' || (wasUntouched && this.fitted !== null)) {
      this.next = null;
      fit();
      this.fitted = viewport.describe();
    } else if (this.next === 'restore' && this.before) {
      const view = this.before;
      this.next = null;
      this.before = null;
      restore(view);
    }
  }
}

function sameView(a: ViewDescription, b: ViewDescription): boolean {
  const close = (x: number, y: number) =>
    Math.abs(x - y) <= 1e-9 * Math.max(1, Math.abs(x), Math.abs(y));
  return close(a.cx, b.cx) && close(a.cy, b.cy) && close(a.span, b.span);
}
