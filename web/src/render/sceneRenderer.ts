// What the page asks of a renderer of the main canvas (WebGL2 or the 2D canvas), and the
// backing-store sizing both share.
import type { FrameChanges, Scene } from '../model/scene';
import type { Viewport } from '../model/viewport';
import type { Palette } from '../model/colours';

export interface SceneRenderer {
  readonly kind: 'webgl2' | '2d';
  resize(cssWidth: number, cssHeight: number): void;
  /** `changes`: what changed since this scene's last frame (takeFrameChanges). `viewMoving`:
   * the view is being panned or zoomed and a real frame follows once it rests, so a
   * renderer may show an approximation meanwhile. */
  draw(
    scene: Scene,
    changes: FrameChanges,
    view: Viewport,
    palette: Palette,
    viewMoving?: boolean,
  ): void;
}

/** Sizes a canvas's backing store to its CSS size at the device pixel ratio (capped at 3,
 * which is sharp enough and bounds memory); returns the ratio used. */
export function fitBackingStore(
  canvas: HTMLCanvasElement,
  cssWidth: number,
  cssHeight: number,
): number {
  const dpr = Math.max(1, Math.min(3, globalThis.devicePixelRatio || 1));
  const w = Math.max(1, Math.round(cssWidth * dpr));
  const h = Math.max(1, Math.round(cssHeight * dpr));
  if (canvas.width !== w || canvas.height !== h) {
    canvas.width = w;
    canvas.height = h;
  }
  return dpr;
}
