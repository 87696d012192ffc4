// Gallery thumbnails, painted lazily: a thumbnail is computed and painted only once its
// canvas scrolls into view, one per task so that opening the gallery never waits for
// them, and kept (a theme change repaints the kept ones without recomputing).
import { thumbnail, type Thumbnail } from '../../editor/thumbnail';
import { currentPalette } from '../../render/theme';
import { el } from '../dom';

export const thumbnailSize = { width: 96, height: 64 };

interface Entry {
  canvas: HTMLCanvasElement;
  make: () => { xy: Float64Array; truth: Uint32Array | null };
  /** Called each time the canvas comes into view. */
  onVisible?: () => void;
  shape?: Thumbnail;
}

export class LazyThumbnails {
  private readonly entries = new Map<Element, Entry>();
  private readonly waiting: Entry[] = [];
  private pumping = false;
  private readonly observer: IntersectionObserver | null;

  constructor(root: HTMLElement | null) {
    this.observer =
      typeof IntersectionObserver === 'function'
        ? new IntersectionObserver((seen) => this.seen(seen), { root, rootMargin: '120px' })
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
    return canvas;
  }

  /** Repaints the thumbnails painted so far (after a theme change). */
  repaint(): void {
    for (const entry of this.entries.values()) if (entry.shape) paint(entry.canvas, entry.shape);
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
      const { xy, truth } = entry.make();
      entry.shape = thumbnail(xy, truth, thumbnailSize.width, thumbnailSize.height);
      paint(entry.canvas, entry.shape);
      entry.canvas.dataset.painted = 'true';
      if (this.waiting.length > 0) this.pump();
    }, 0);
  }
}

function paint(canvas: HTMLCanvasElement, shape: Thumbnail): void {
  const ctx = canvas.getContext('2d');
  if (!ctx) return;
  const palette = currentPalette();
  ctx.fillStyle = palette.background;
  ctx.fillRect(0, 0, shape.width, shape.height);
  if (shape.segments) {
    ctx.strokeStyle = palette.closed[0];
    ctx.lineWidth = 1.25;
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
  for (let i = 0; i < pixels.length; ++i) {
    if (pixels[i]) ctx.fillRect(i % width, Math.floor(i / width), 1, 1);
  }
}
