// Cached frames: while the view moves (a pan, a wheel or pinch zoom) over a drawing whose
// full frame is slow, the 2D canvas shows its last real frame moved and scaled by the
// change of view instead of redrawing every point and edge. The caller draws a real frame
// again once the view rests; until then areas the old frame did not cover show the
// background, and a zoom in is blurred.
import type { FrameChanges, Scene } from '../model/scene';
import type { Palette } from '../model/colours';
import type { Viewport } from '../model/viewport';

/** Drawings of at most this many points, and full frames faster than this (ms), are
 * drawn in full every time: small drawings stay crisp while the view moves. */
export const cachedFrameMinPoints = 20_000;
export const cachedFrameMinMs = 8;

/** What a real frame showed, besides the view: compared by identity and value. */
interface FrameContent {
  buffer: ArrayBufferLike;
  byteOffset: number;
  length: number;
  result: Scene['result'];
  live: Scene['live'];
  delaunay: Scene['delaunay'];
  liveDelaunay: Scene['liveDelaunay'];
  graph: Scene['graph'];
  truth: Scene['truth'];
  errors: Scene['errors'];
  selection: Scene['selection'];
  layers: string;
  palette: Palette;
}

interface ViewState {
  scale: number;
  offsetX: number;
  offsetY: number;
  width: number;
  height: number;
  dpr: number;
  /** Backing store size in device pixels. */
  pixelWidth: number;
  pixelHeight: number;
}

/** The similarity (uniform scale `k`, then translation in CSS pixels) taking screen
 * positions under view `from` to those under view `to`. */
export function viewChange(
  from: Pick<Viewport, 'scale' | 'offsetX' | 'offsetY'>,
  to: Pick<Viewport, 'scale' | 'offsetX' | 'offsetY'>,
): { k: number; tx: number; ty: number } {
  const k = to.scale / from.scale;
  return { k, tx: to.offsetX - from.offsetX * k, ty: to.offsetY - from.offsetY * k };
}

function contentOf(scene: Scene, palette: Palette): FrameContent {
  return {
    buffer: scene.xy.buffer,
    byteOffset: scene.xy.byteOffset,
    length: scene.xy.length,
    result: scene.result,
    live: scene.live,
    delaunay: scene.delaunay,
    liveDelaunay: scene.liveDelaunay,
    graph: scene.graph,
    truth: scene.truth,
    errors: scene.errors,
    selection: scene.selection,
    layers: JSON.stringify(scene.layers),
    palette,
  };
}

function sameContent(a: FrameContent, b: FrameContent): boolean {
  return (Object.keys(a) as (keyof FrameContent)[]).every((key) => a[key] === b[key]);
}

function viewStateOf(view: Viewport, canvas: HTMLCanvasElement, dpr: number): ViewState {
  return {
    scale: view.scale,
    offsetX: view.offsetX,
    offsetY: view.offsetY,
    width: view.width,
    height: view.height,
    dpr,
    pixelWidth: canvas.width,
    pixelHeight: canvas.height,
  };
}

export class CachedFrames {
  /** Frames drawn from the cache since the renderer was made (tests read it). */
  count = 0;
  private content: FrameContent | null = null;
  private view: ViewState | null = null;
  /** How long the last full frame took, in ms. */
  private fullMs = 0;
  /** Real frames drawn so far; the cache holds a copy of frame `cachedFrame`. */
  private realFrames = 0;
  private cachedFrame = -1;
  private cachedView: ViewState | null = null;
  private cache: HTMLCanvasElement | null = null;

  /** Records a real frame (full or partial) just drawn on `canvas`; `fullMs` is the time
   * of a full one, or null for a partial one. */
  drewReal(
    scene: Scene,
    view: Viewport,
    palette: Palette,
    canvas: HTMLCanvasElement,
    dpr: number,
    fullMs: number | null,
  ): void {
    this.content = contentOf(scene, palette);
    this.view = viewStateOf(view, canvas, dpr);
    if (fullMs !== null) this.fullMs = fullMs;
    ++this.realFrames;
  }

  /** Draws the last real frame moved to `view`, if that shows the scene: same content,
   * no edit since (`changes` empty), same canvas size, and a full frame slow enough to be
   * worth it. */
  draw(
    ctx: CanvasRenderingContext2D,
    scene: Scene,
    changes: FrameChanges,
    view: Viewport,
    palette: Palette,
    dpr: number,
  ): boolean {
    const real = this.view;
    if (!real || !this.content || this.fullMs < cachedFrameMinMs) return false;
    if (scene.xy.length / 2 <= cachedFrameMinPoints) return false;
    const canvas = ctx.canvas;
    if (
      real.dpr !== dpr ||
      real.pixelWidth !== canvas.width ||
      real.pixelHeight !== canvas.height ||
      real.width !== view.width ||
      real.height !== view.height
    )
      return false;
    if (!sameContent(this.content, contentOf(scene, palette))) return false;
    if (changes.points || changes.live || changes.liveDelaunay) return false;
    if (this.cachedFrame !== this.realFrames) {
      // The canvas still shows the last real frame: keep a copy of it.
      this.cache ??= document.createElement('canvas');
      const cache = this.cache;
      if (cache.width !== canvas.width || cache.height !== canvas.height) {
        cache.width = canvas.width;
        cache.height = canvas.height;
      }
      const cctx = cache.getContext('2d')!;
      cctx.clearRect(0, 0, cache.width, cache.height);
      cctx.drawImage(canvas, 0, 0);
      this.cachedFrame = this.realFrames;
      this.cachedView = real;
    }
    const { k, tx, ty } = viewChange(this.cachedView!, view);
    ctx.save();
    ctx.setTransform(1, 0, 0, 1, 0, 0);
    ctx.fillStyle = palette.background;
    ctx.fillRect(0, 0, canvas.width, canvas.height);
    ctx.setTransform(k, 0, 0, k, tx * dpr, ty * dpr);
    ctx.drawImage(this.cache!, 0, 0);
    ctx.restore();
    ++this.count;
    return true;
  }
}
