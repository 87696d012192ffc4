// Gallery thumbnails, painted lazily: a thumbnail is computed and painted only once its
// canvas scrolls into view, one per task so that opening the gallery never waits for
// them, and kept (a theme change repaints the kept ones without recomputing). Each is
// drawn at its laid-out size times devicePixelRatio, so it is sharp on a 2x screen and on
// a card that shows it wider than its default size, and drawn again when that size
// changes (the sheet's width, a scroll bar coming or going).
import { thumbnail, thumbnailBacking, type Thumbnail } from '../../editor/thumbnail';
import { currentPalette } from '../../render/theme';
import { el } from '../dom';

export const thumbnailSize = { width: 96, height: 64 };

interface Entry {
  canvas: HTMLCanvasElement;
  make: () => { xy: Float64Array; truth: Uint32Array | null };
  /** Called each time the canvas comes into view. */
  onVisible?: () => void;
  shape?: Thumbnail;
  /** Device pixels per CSS pixel of `shape`. */
  scale?: number;
}

export class LazyThumbnails {
  private readonly entries = new Map<Element, Entry>();
  private readonly waiting: Entry[] = [];
  private pumping = false;
  private readonly observer: IntersectionObserver | null;
  private readonly resizes: ResizeObserver | null;

  constructor(root: HTMLElement | null) {
    this.observer =
      typeof IntersectionObserver === 'function'
        ? new IntersectionObserver((seen) => this.seen(seen), { root, rootMargin: '120px' })
        : null;
    this.resizes =
      typeof ResizeObserver === 'function'
        ? new ResizeObserver((records) => this.resized(records))
        : null;
  }

  /** A canvas for a thumbnail of what `make` returns, painted once it is in view. */
  canvas(make: Entry['make'], onVisible?: () => void, label = 'Thumbnail'): HTMLCanvasElement {
    const canvas = el('canvas', {
      class: 'thumb',
      width: thumbnailSize.width,
      height: thumbnailSize.height,
      'aria-hidden': 'true',
      title: label,
    });
    const entry: Entry = { canvas, make, onVisible };
    this.entries.set(canvas, entry);
    if (this.observer) this.observer.observe(canvas);
    else this.request(entry);
    this.resizes?.observe(canvas);
    return canvas;
  }

  /** Repaints the thumbnails painted so far (after a theme change); one now laid out at
   * another size or pixel ratio is computed again. */
  repaint(): void {
    for (const entry of this.entries.values()) {
      if (!entry.shape) continue;
      const backing = backingOf(entry.canvas);
      if (backing.width !== entry.shape.width || backing.height !== entry.shape.height) {
        this.compute(entry);
      } else paint(entry.canvas, entry.shape, entry.scale ?? 1);
    }
  }

  /** How many thumbnails have been painted. */
  get painted(): number {
    let n = 0;
    for (const entry of this.entries.values()) if (entry.shape) ++n;
    return n;
  }

  private seen(records: IntersectionObserverEntry[]): void {
    for (const record of records) {
      if (!record.isIntersecting) continue;
      const entry = this.entries.get(record.target);
      if (entry) this.request(entry);
    }
  }

  /** A painted thumbnail laid out at another size is drawn again at that size. */
  private resized(records: ResizeObserverEntry[]): void {
    for (const record of records) {
      const entry = this.entries.get(record.target);
      if (!entry?.shape || this.waiting.includes(entry)) continue;
      const backing = backingOf(entry.canvas);
      if (backing.width === entry.shape.width && backing.height === entry.shape.height) continue;
      this.waiting.push(entry);
      this.pump();
    }
  }

  private request(entry: Entry): void {
    entry.onVisible?.();
    if (entry.shape || this.waiting.includes(entry)) return;
    this.waiting.push(entry);
    this.pump();
  }

  /** Paints the waiting thumbnails one per task, so input is handled between them. */
  private pump(): void {
    if (this.pumping) return;
    this.pumping = true;
    setTimeout(() => {
      this.pumping = false;
      const entry = this.waiting.shift();
      if (!entry) return;
      this.compute(entry);
      entry.canvas.dataset.painted = 'true';
      if (this.waiting.length > 0) this.pump();
    }, 0);
  }

  /** Computes the entry's thumbnail at its canvas's laid-out size and paints it. */
  private compute(entry: Entry): void {
    const backing = backingOf(entry.canvas);
    const { xy, truth } = entry.make();
    entry.canvas.width = backing.width;
    entry.canvas.height = backing.height;
    entry.shape = thumbnail(xy, truth, backing.width, backing.height, {
      padding: Math.round(4 * backing.scale),
    });
    entry.scale = backing.scale;
    paint(entry.canvas, entry.shape, backing.scale);
  }
}

/** The device-pixel size to draw a thumbnail canvas at. */
function backingOf(canvas: HTMLCanvasElement) {
  const rect = canvas.getBoundingClientRect();
  return thumbnailBacking(rect, window.devicePixelRatio, thumbnailSize);
}

/** Paints a thumbnail computed `scale` device pixels per CSS pixel: lines and points keep
 * their size in CSS pixels. */
function paint(canvas: HTMLCanvasElement, shape: Thumbnail, scale: number): void {
  const ctx = canvas.getContext('2d');
  if (!ctx) return;
  const palette = currentPalette();
  ctx.fillStyle = palette.background;
  ctx.fillRect(0, 0, shape.width, shape.height);
  if (shape.segments) {
    ctx.strokeStyle = palette.closed[0];
    ctx.lineWidth = 1.25 * scale;
    ctx.beginPath();
    const s = shape.segments;
    for (let k = 0; k + 3 < s.length; k += 4) {
      ctx.moveTo(s[k], s[k + 1]);
      ctx.lineTo(s[k + 2], s[k + 3]);
    }
    ctx.stroke();
  }
  ctx.fillStyle = palette.point;
  const { pixels, width } = shape;
  // A point is a dot of about 1.5 CSS pixels (one device pixel at the least).
  const dot = Math.max(1, Math.round(1.5 * scale));
  const back = Math.floor(dot / 2);
  for (let i = 0; i < pixels.length; ++i) {
    if (pixels[i]) ctx.fillRect((i % width) - back, Math.floor(i / width) - back, dot, dot);
  }
}
