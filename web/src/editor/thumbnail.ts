// A gallery thumbnail's geometry, DOM-free: the points fitted into a small box (y up, as
// on the canvas, aspect kept, centred), as device pixels to plot, and the ground-truth
// edges as segments when there are few enough to stroke. One pass over the points: a
// million-point set costs a few milliseconds, and large sets are plotted as pixels, not
// drawn as paths.
import { boundsOf } from '../model/viewport';

export interface Thumbnail {
  width: number;
  height: number;
  /** 1 where a point falls, row by row (width × height). */
  pixels: Uint8Array;
  /** Truth edges as flat segments [x0, y0, x1, y1, ...] in pixels, or null when there are
   * more than `maxEdges` (the plotted points then show the shape). */
  segments: Float32Array | null;
}

/** The backing store of a thumbnail drawn `css` CSS pixels large on a screen of
 * `pixelRatio` device pixels per CSS pixel (devicePixelRatio), so that it is drawn at the
 * screen's own resolution, not scaled up and blurred. `fallback` when not laid out. */
export function thumbnailBacking(
  css: { width: number; height: number },
  pixelRatio: number,
  fallback: { width: number; height: number },
): { width: number; height: number; scale: number } {
  const ratio = Number.isFinite(pixelRatio) && pixelRatio > 0 ? pixelRatio : 1;
  if (!(css.width > 0 && css.height > 0)) return { ...fallback, scale: 1 };
  const width = Math.max(1, Math.round(css.width * ratio));
  const height = Math.max(1, Math.round(css.height * ratio));
  return { width, height, scale: width / css.width };
}

export function thumbnail(
  xy: Float64Array,
  truth: Uint32Array | null,
  width: number,
  height: number,
  options: { padding?: number; maxEdges?: number } = {},
): Thumbnail {
  const padding = options.padding ?? 4;
  const maxEdges = options.maxEdges ?? 4000;
  const pixels = new Uint8Array(width * height);
  const box = boundsOf(xy);
  if (!box) return { width, height, pixels, segments: null };
  const spanX = box.maxX - box.minX;
  const spanY = box.maxY - box.minY;
  const inner = [Math.max(1, width - 2 * padding - 1), Math.max(1, height - 2 * padding - 1)];
  const scale = Math.min(
    spanX > 0 ? inner[0] / spanX : Infinity,
    spanY > 0 ? inner[1] / spanY : Infinity,
  );
  const s = Number.isFinite(scale) ? scale : 0;
  // Centre the shape: the same margin on both sides of the shorter dimension.
  const ox = (width - 1) / 2 - s * ((box.minX + box.maxX) / 2);
  const oy = (height - 1) / 2 + s * ((box.minY + box.maxY) / 2);
  const px = (x: number) => s * x + ox;
  const py = (y: number) => -s * y + oy;
  for (let i = 0; i + 1 < xy.length; i += 2) {
    const cx = Math.round(px(xy[i]));
    const cy = Math.round(py(xy[i + 1]));
    if (cx >= 0 && cy >= 0 && cx < width && cy < height) pixels[cy * width + cx] = 1;
  }
  let segments: Float32Array | null = null;
  const count = xy.length / 2;
  if (truth && truth.length / 2 <= maxEdges) {
    segments = new Float32Array(2 * truth.length);
    for (let k = 0; k + 1 < truth.length; k += 2) {
      const a = truth[k];
      const b = truth[k + 1];
      if (a >= count || b >= count) continue;
      segments.set([px(xy[2 * a]), py(xy[2 * a + 1]), px(xy[2 * b]), py(xy[2 * b + 1])], 2 * k);
    }
  }
  return { width, height, pixels, segments };
}
