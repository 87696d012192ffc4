// WebGL2 renderer: one draw call per layer however many points. The points live in a
// float texture (each coordinate split into a high and a low float32, so deep zoom into
// far-off coordinates stays exact to a pixel) and every edge layer in an integer texture
// of index pairs; the vertex shader finds its edge or point from gl_VertexID and expands
// it into an antialiased, round-capped quad. No instancing: software GL (SwiftShader, as
// in headless Chromium) runs each instance as a draw of its own. A drag re-uploads the
// one texel that moved and live edges upload only the slots that changed
// (LiveEdges.dirty), so a frame costs the GPU's time, not JavaScript's.
import type { Reconstruction } from '../core/types';
import { polylineColours } from '../model/colours';
import { openEndMarker, outlierMarker, pointMarker, selectionMarker } from './draw';
import { compile, DataTexture, EdgeLayer, IndexLayer, type Program } from './glResources';
import {
  edgeFragment,
  edgeVertex,
  paletteSize,
  pointFragment,
  pointVertex,
  resultSlots,
  slot,
} from './glShaders';
import { DirtyRange } from '../model/dirtyRange';
import type { FrameChanges, Scene } from '../model/scene';
import { fitBackingStore, type SceneRenderer } from './sceneRenderer';
import type { Palette } from '../model/colours';
import type { Viewport } from '../model/viewport';

/** Points above this many are drawn as 2x2 square sprites instead of round dots. */
const spriteThreshold = 200_000;

export class GlRenderer implements SceneRenderer {
  readonly kind = 'webgl2' as const;
  private readonly canvas: HTMLCanvasElement;
  private readonly gl: WebGL2RenderingContext;
  private readonly edges: Program;
  private readonly points: Program;
  private readonly layers: Record<
    | 'delaunay'
    | 'graph'
    | 'truth'
    | 'result'
    | 'live'
    | 'liveDelaunay'
    | 'errorCorrect'
    | 'errorMissing'
    | 'errorExtra',
    EdgeLayer
  >;
  private readonly lists: Record<'selection' | 'openEnds' | 'outliers', IndexLayer>;
  private readonly vao: WebGLVertexArrayObject;
  private readonly positions: DataTexture;
  private uploadedPoints = -1;
  private dpr = 1;
  private paletteFor: Palette | null = null;
  private readonly paletteData = new Float32Array(4 * paletteSize);
  /** palette.background as RGBA in 0..1 (parsed once per palette, not per frame). */
  private background: [number, number, number, number] = [1, 1, 1, 1];
  /** Live slots changed since they were last uploaded: a hidden layer uploads nothing,
   * so its changes wait here until it shows again. */
  private readonly liveChanges = new DirtyRange();
  private readonly liveDelaunayChanges = new DirtyRange();
  private lastResult: Reconstruction | null = null;
  private resultEnds = new Uint32Array(0);

  /** Whether WebGL2 runs on a GPU. Software GL (SwiftShader, llvmpipe: headless browsers,
   * blocklisted drivers) draws 1e5 points several times slower than the 2D canvas, whose
   * CPU rasteriser is better tuned, so the app prefers the 2D canvas there. */
  static onHardware(): boolean {
    const probe = document.createElement('canvas').getContext('webgl2');
    if (!probe) return false;
    const info = probe.getExtension('WEBGL_debug_renderer_info');
    const name = String(probe.getParameter(info ? info.UNMASKED_RENDERER_WEBGL : probe.RENDERER));
    probe.getExtension('WEBGL_lose_context')?.loseContext();
    return !/swiftshader|llvmpipe|softpipe|software/i.test(name);
  }

  /** A renderer on the canvas, or null when the browser has no WebGL2. */
  static create(canvas: HTMLCanvasElement): GlRenderer | null {
    const gl = canvas.getContext('webgl2', {
      alpha: false,
      antialias: false,
      depth: false,
      stencil: false,
      premultipliedAlpha: true,
      // Keeps the last frame readable for PNG export and tests.
      preserveDrawingBuffer: true,
    });
    if (!gl) return null;
    try {
      return new GlRenderer(canvas, gl);
    } catch (error) {
      console.warn(`WebGL2 renderer unavailable: ${String(error)}`);
      return null;
    }
  }

  private constructor(canvas: HTMLCanvasElement, gl: WebGL2RenderingContext) {
    this.canvas = canvas;
    this.gl = gl;
    this.edges = compile(gl, edgeVertex, edgeFragment);
    this.points = compile(gl, pointVertex, pointFragment);
    this.layers = {
      delaunay: new EdgeLayer(gl),
      graph: new EdgeLayer(gl),
      truth: new EdgeLayer(gl),
      result: new EdgeLayer(gl),
      live: new EdgeLayer(gl),
      liveDelaunay: new EdgeLayer(gl),
      errorCorrect: new EdgeLayer(gl),
      errorMissing: new EdgeLayer(gl),
      errorExtra: new EdgeLayer(gl),
    };
    this.lists = {
      selection: new IndexLayer(gl),
      openEnds: new IndexLayer(gl),
      outliers: new IndexLayer(gl),
    };
    this.positions = new DataTexture(gl, gl.RGBA32F, gl.RGBA, gl.FLOAT, 4);
    // No vertex attributes: every shader input comes from textures via gl_VertexID.
    this.vao = gl.createVertexArray()!;
    gl.enable(gl.BLEND);
    gl.blendFunc(gl.ONE, gl.ONE_MINUS_SRC_ALPHA);
  }

  resize(cssWidth: number, cssHeight: number): void {
    this.dpr = fitBackingStore(this.canvas, cssWidth, cssHeight);
  }

  draw(scene: Scene, changes: FrameChanges, view: Viewport, palette: Palette): void {
    const gl = this.gl;
    this.usePalette(palette);
    this.uploadPoints(scene, changes);
    this.liveChanges.add(changes.live);
    this.liveDelaunayChanges.add(changes.liveDelaunay);
    gl.viewport(0, 0, this.canvas.width, this.canvas.height);
    const bg = this.background;
    gl.clearColor(bg[0], bg[1], bg[2], 1);
    gl.clear(gl.COLOR_BUFFER_BIT);
    const n = scene.xy.length / 2;
    if (n > 0) {
      gl.bindVertexArray(this.vao);
      this.positions.bind(0);
      this.drawLayers(scene, view, n);
      gl.bindVertexArray(null);
    }
  }

  private drawLayers(scene: Scene, view: Viewport, n: number): void {
    const { layers } = scene;
    this.setView(this.edges, view);
    if (layers.delaunay && scene.delaunay) {
      this.drawFixed('delaunay', scene.delaunay, slot.delaunay, 1);
    } else if (layers.delaunay && scene.liveDelaunay) {
      this.layers.liveDelaunay.follow(scene.liveDelaunay, this.liveDelaunayChanges.take());
      this.drawEdges(this.layers.liveDelaunay, slot.delaunay, 1, 0);
    }
    if (layers.graph && scene.graph) this.drawFixed('graph', scene.graph, slot.graph, 1.5);
    if (layers.truth && scene.truth) this.drawFixed('truth', scene.truth, slot.truth, 1.5, 8);
    // The errors layer colours the result's edges by the truth (correct and extra ones)
    // and adds the missing ones; hiding the result hides them too.
    const errors = layers.errors && layers.result && scene.result ? scene.errors : null;
    if (errors) {
      this.drawFixed('errorCorrect', errors.correct, slot.errorCorrect, 2.25);
      this.drawFixed('errorMissing', errors.missing, slot.errorMissing, 3, 7);
      this.drawFixed('errorExtra', errors.extra, slot.errorExtra, 3);
    }
    if (layers.result && scene.result) {
      this.syncResult(scene.result);
      if (!errors) this.drawEdges(this.layers.result, -1, 2.25, 0);
    } else if (layers.result && scene.live) {
      this.layers.live.follow(scene.live, this.liveChanges.take());
      this.drawEdges(this.layers.live, -1, 2.25, 0);
    }
    this.setView(this.points, view);
    // Rings at open ends: the result's, or those of the live edges while editing.
    const ends = !layers.result
      ? null
      : scene.result
        ? this.resultEnds
        : scene.live
          ? scene.live.openEnds(n)
          : null;
    if (ends && ends.length > 0) {
      if (this.lists.openEnds.source !== ends) this.lists.openEnds.set(ends, ends);
      const ring = openEndMarker;
      this.drawList(this.lists.openEnds, slot.openEnd, ring.radius, ring.width / 2);
    }
    const outliers = layers.outliers ? scene.result?.outliers : undefined;
    if (outliers && outliers.length > 0) {
      const list = this.lists.outliers;
      if (list.source !== outliers) list.set(outliers, outliers);
      this.drawList(list, slot.outlier, outlierMarker.radius, outlierMarker.width / 2);
    }
    // Unit 1 must hold an integer texture even when no list is drawn.
    this.lists.selection.data.bind(1);
    if (layers.points) this.drawAllPoints(n);
    if (scene.selection) {
      const list = this.lists.selection;
      if (list.source !== scene.selection) {
        const chosen: number[] = [];
        const s = scene.selection;
        for (let i = 0; i < Math.min(s.length, n); ++i) if (s[i]) chosen.push(i);
        list.set(Uint32Array.from(chosen), s);
      }
      this.drawList(list, slot.selected, selectionMarker.radius, 0);
    }
  }

  private drawFixed(
    name: 'delaunay' | 'graph' | 'truth' | 'errorCorrect' | 'errorMissing' | 'errorExtra',
    edges: Uint32Array,
    colour: number,
    width: number,
    dash = 0,
  ): void {
    const layer = this.layers[name];
    if (layer.source !== edges) layer.set(edges, null, edges.length / 2, edges);
    this.drawEdges(layer, colour, width, dash);
  }

  private drawEdges(layer: EdgeLayer, fixed: number, width: number, dash: number): void {
    if (layer.count === 0) return;
    const gl = this.gl;
    const u = this.edges.uniforms;
    layer.data.bind(1);
    gl.uniform1f(u.get('uHalfWidth')!, (width * this.dpr) / 2);
    gl.uniform1f(u.get('uDash')!, dash * this.dpr);
    gl.uniform1i(u.get('uFixed')!, fixed);
    gl.drawArrays(gl.TRIANGLES, 0, 6 * layer.count);
  }

  private drawAllPoints(n: number): void {
    const gl = this.gl;
    const u = this.points.uniforms;
    const sprite = n > spriteThreshold;
    gl.uniform1f(u.get('uRadius')!, pointMarker(n).radius * this.dpr);
    gl.uniform1f(u.get('uRing')!, 0);
    gl.uniform1i(u.get('uMode')!, sprite ? 2 : 0);
    gl.uniform4fv(u.get('uColour')!, this.slotColour(slot.point));
    if (sprite) gl.drawArrays(gl.POINTS, 0, n);
    else gl.drawArrays(gl.TRIANGLES, 0, 6 * n);
  }

  private drawList(list: IndexLayer, colour: number, radius: number, ring: number): void {
    if (list.count === 0) return;
    const gl = this.gl;
    const u = this.points.uniforms;
    list.data.bind(1);
    gl.uniform1f(u.get('uRadius')!, radius * this.dpr);
    gl.uniform1f(u.get('uRing')!, ring * this.dpr);
    gl.uniform1i(u.get('uMode')!, 1);
    gl.uniform4fv(u.get('uColour')!, this.slotColour(colour));
    gl.drawArrays(gl.TRIANGLES, 0, 6 * list.count);
  }

  /** Builds the result's segment layer and open-end list once per result. */
  private syncResult(r: Reconstruction): void {
    if (this.lastResult === r) return;
    this.lastResult = r;
    const colours = polylineColours(r);
    let segments = 0;
    for (const line of r.polylines) {
      const n = line.indices.length;
      segments += Math.max(0, n - 1) + (line.closed && n > 2 ? 1 : 0);
    }
    const pairs = new Uint32Array(2 * segments);
    const segmentColours = new Uint8Array(segments);
    const ends: number[] = [];
    let s = 0;
    r.polylines.forEach((line, k) => {
      const ix = line.indices;
      for (let j = 0; j + 1 < ix.length; ++j, ++s) {
        pairs[2 * s] = ix[j];
        pairs[2 * s + 1] = ix[j + 1];
        segmentColours[s] = colours[k];
      }
      if (line.closed && ix.length > 2) {
        pairs[2 * s] = ix[ix.length - 1];
        pairs[2 * s + 1] = ix[0];
        segmentColours[s++] = colours[k];
      }
      if (!line.closed && ix.length > 0) ends.push(ix[0], ix[ix.length - 1]);
    });
    this.layers.result.set(pairs, segmentColours, segments, r);
    this.resultEnds = Uint32Array.from(ends);
  }

  /** Keeps the position texture equal to the drawing's points, patching what changed. */
  private uploadPoints(scene: Scene, changes: FrameChanges): void {
    const xy = scene.xy;
    const n = xy.length / 2;
    let change = changes.points;
    if (n !== this.uploadedPoints) change = 'all';
    this.uploadedPoints = n;
    if (this.positions.reserve(n)) change = 'all';
    if (!change || n === 0) return;
    const from = change === 'all' ? 0 : Math.min(change.from, n);
    const to = change === 'all' ? n : Math.min(change.to, n);
    this.positions.upload(from, to, (out, start, count) => {
      for (let k = 0; k < count; ++k) {
        const x = xy[2 * (start + k)];
        const y = xy[2 * (start + k) + 1];
        const hx = Math.fround(x);
        const hy = Math.fround(y);
        out[4 * k] = hx;
        out[4 * k + 1] = hy;
        out[4 * k + 2] = x - hx;
        out[4 * k + 3] = y - hy;
      }
    });
  }

  private setView(p: Program, view: Viewport): void {
    const gl = this.gl;
    gl.useProgram(p.program);
    const [cx, cy] = view.toWorld(view.width / 2, view.height / 2);
    const hx = Math.fround(cx);
    const hy = Math.fround(cy);
    const u = p.uniforms;
    gl.uniform1i(u.get('uPos')!, 0);
    // Integer samplers read unit 1 (never the float positions on unit 0).
    for (const name of ['uEdges', 'uList']) {
      const loc = u.get(name);
      if (loc) gl.uniform1i(loc, 1);
    }
    gl.uniform4f(u.get('uCentre')!, hx, hy, cx - hx, cy - hy);
    gl.uniform1f(u.get('uScale')!, view.scale * this.dpr);
    gl.uniform2f(u.get('uHalfSize')!, this.canvas.width / 2, this.canvas.height / 2);
    const palette = u.get('uPalette');
    if (palette) gl.uniform4fv(palette, this.paletteData);
  }

  private usePalette(palette: Palette): void {
    if (this.paletteFor === palette) return;
    this.paletteFor = palette;
    this.background = parseColour(palette.background);
    const put = (k: number, colour: string) => this.paletteData.set(parseColour(colour), 4 * k);
    for (let k = 0; k < resultSlots / 2; ++k) {
      put(k, palette.closed[k % palette.closed.length]);
      put(resultSlots / 2 + k, palette.open[k % palette.open.length]);
    }
    put(slot.delaunay, palette.delaunay);
    put(slot.graph, palette.graph);
    put(slot.truth, palette.truth);
    put(slot.point, palette.point);
    put(slot.selected, palette.pointSelected);
    put(slot.openEnd, palette.openEnd);
    put(slot.unknown, palette.closed[0]);
    put(slot.errorCorrect, palette.errorCorrect);
    put(slot.errorMissing, palette.errorMissing);
    put(slot.errorExtra, palette.errorExtra);
    put(slot.outlier, palette.outlier);
  }

  private slotColour(k: number): Float32Array {
    return this.paletteData.subarray(4 * k, 4 * k + 4);
  }
}

let colourContext: CanvasRenderingContext2D | null = null;

/** A CSS colour as RGBA in 0..1, via a 1x1 canvas (the browser parses every syntax). */
function parseColour(colour: string): [number, number, number, number] {
  colourContext ??= document.createElement('canvas').getContext('2d', { willReadFrequently: true });
  const ctx = colourContext!;
  ctx.clearRect(0, 0, 1, 1);
  ctx.fillStyle = colour;
  ctx.fillRect(0, 0, 1, 1);
  const [r, g, b, a] = ctx.getImageData(0, 0, 1, 1).data;
  // getImageData un-premultiplies; alpha 0 would lose the colour, which none of ours has.
  return [r / 255, g / 255, b / 255, a / 255];
}
