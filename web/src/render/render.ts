// The 2D canvas renderer, for browsers without WebGL2 (glRender.ts is the usual path). It
// decides what kind of frame to show; draw.ts paints it: each layer batched into one
// path per colour (a handful of fill/stroke calls however many points), polylines
// skipping vertices that land on the same pixel, and above a threshold points plotted
// straight into pixel memory.
import type { FrameChanges, Scene } from '../model/scene';
import type { Palette } from '../model/colours';
import type { Viewport } from '../model/viewport';
import { CachedFrames } from './cachedFrame';
import { Canvas2D } from './canvas2d';
import { denseThreshold, paintScene, SceneScratch } from './draw';
import { livePartialScene, PartialFrames } from './partialFrame';
import type { SceneRenderer } from './sceneRenderer';

export class Renderer extends Canvas2D implements SceneRenderer {
  readonly kind = '2d' as const;
  private readonly scratch = new SceneScratch();
  /** Repaints only what an edit changed while a gesture edits a large live drawing. */
  private readonly partial = new PartialFrames();
  /** Shows the last real frame moved while a slow drawing is panned or zoomed. */
  private readonly cached = new CachedFrames();

  draw(
    scene: Scene,
    changes: FrameChanges,
    view: Viewport,
    palette: Palette,
    viewMoving = false,
  ): void {
    if (viewMoving && this.cached.draw(this.ctx, scene, changes, view, palette, this.dpr)) {
      // The canvas no longer shows a real frame for partial frames to patch.
      this.partial.reset();
      this.canvas.dataset.cachedFrames = String(this.cached.count);
      return;
    }
    const geometry = { dpr: this.dpr, width: this.canvas.width, height: this.canvas.height };
    const followable = scene.xy.length / 2 > denseThreshold && livePartialScene(scene);
    let fullMs: number | null = null;
    if (!(followable && this.partial.draw(this.ctx, scene, changes, view, palette, geometry))) {
      const started = performance.now();
      paintScene(this.ctx, scene, view, palette, this.dpr, this.scratch);
      fullMs = performance.now() - started;
      if (followable) this.partial.baseline(scene, view, palette, geometry);
      else this.partial.reset();
    } else this.canvas.dataset.partialFrames = String(this.partial.count);
    this.cached.drewReal(scene, view, palette, this.canvas, this.dpr, fullMs);
  }
}
