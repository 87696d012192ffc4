// Which renderer draws the canvas: WebGL2 on a GPU, else the 2D canvas (faster where
// WebGL runs in software); `?renderer=webgl2` or `?renderer=2d` forces one.
import { GlRenderer } from './glRender';
import { Renderer } from './render';
import type { SceneRenderer } from './sceneRenderer';

export function pickRenderer(canvas: HTMLCanvasElement, asked: string | null): SceneRenderer {
  const useGl = asked === 'webgl2' || (asked !== '2d' && GlRenderer.onHardware());
  return (useGl && GlRenderer.create(canvas)) || new Renderer(canvas);
}
