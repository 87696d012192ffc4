// WebGL2 renderer: one draw call per layer however many points. The points live in a
// float texture (each coordinate split into a high and a low float32, so deep zoom into
// far-off coordinates stays exact to a pixel) and every edge layer in an integer texture
// of index pairs; the vertex shader finds its edge or point from gl_VertexID and expands
// it into an antialiased, round-capped quad. No instancing: software GL (SwiftShader, as
// in headless Chromium) runs each instance as a draw of its own. A drag re-uploads the
// one texel that moved and live edges upload only the slots that changed
// (LiveEdges.dirty), so a frame costs the GPU's time, not JavaScript's.
import type { Reconstruction } from '../core/types';
import { polylineColours, resultClasses } from './colours';
import { unknownColour, type LiveEdges } from './liveEdges';
import { fitBackingStore, type Scene, type SceneRenderer } from './scene';
import type { Palette } from './theme';
import type { Viewport } from './viewport';

/** Texels per row of every data texture. */
const rowTexels = 2048;
const rowShift = 11;

// Palette slots in the shaders' uPalette: result colours first (closed, then open), then
// the fixed layers. A result colour class (polylineColours) indexes straight into it.
const resultSlots = 2 * resultClasses;
const slot = {
  delaunay: 12,
  graph: 13,
  truth: 14,
  point: 15,
  selected: 16,
  openEnd: 17,
  unknown: 18,
} as const;
const paletteSize = 19;

const common = /* glsl */ `#version 300 es
precision highp float;
precision highp int;
uniform highp sampler2D uPos;
uniform vec4 uCentre;   // view centre: high x, high y, low x, low y
uniform float uScale;   // device pixels per world unit
uniform vec2 uHalfSize; // half the canvas in device pixels
ivec2 texel(int i) { return ivec2(i & ${rowTexels - 1}, i >> ${rowShift}); }
vec2 devicePosition(uint i) {
  vec4 t = texelFetch(uPos, texel(int(i)), 0);
  return ((t.xy - uCentre.xy) + (t.zw - uCentre.zw)) * uScale;
}
// Two triangles per quad: vertex k of 6 -> corner 0..3 (bit 0: x side, bit 1: y side).
int corner(int k) { return k < 3 ? k : k == 3 ? 2 : k == 4 ? 1 : 3; }`;

const edgeVertex = /* glsl */ `${common}
uniform highp usampler2D uEdges; // a, b, colour class
uniform float uHalfWidth;
uniform vec4 uPalette[${paletteSize}];
uniform int uFixed; // a palette slot, or -1 for each edge's colour class
out vec2 vLocal;
out float vLength;
flat out vec4 vColour;
void main() {
  int e = gl_VertexID / 6;
  int c = corner(gl_VertexID - 6 * e);
  uvec4 t = texelFetch(uEdges, texel(e), 0);
  if (t.x == t.y) { gl_Position = vec4(2.0, 2.0, 2.0, 1.0); return; }
  vec2 a = devicePosition(t.x);
  vec2 b = devicePosition(t.y);
  vec2 d = b - a;
  float len = length(d);
  vec2 dir = len > 1e-6 ? d / len : vec2(1.0, 0.0);
  vec2 nrm = vec2(-dir.y, dir.x);
  float r = uHalfWidth + 1.0;
  float along = (c & 1) == 0 ? -r : len + r;
  float side = (c & 2) == 0 ? -r : r;
  vLocal = vec2(along, side);
  vLength = len;
  int k = uFixed >= 0 ? uFixed : (t.z == ${unknownColour}u ? ${slot.unknown} : int(t.z));
  vColour = uPalette[k];
  gl_Position = vec4((a + dir * along + nrm * side) / uHalfSize, 0.0, 1.0);
}`;

const edgeFragment = /* glsl */ `#version 300 es
precision highp float;
uniform float uHalfWidth;
uniform float uDash; // dash period in device pixels, 0 for a solid line
in vec2 vLocal;
in float vLength;
flat in vec4 vColour;
out vec4 outColour;
void main() {
  float x = clamp(vLocal.x, 0.0, vLength);
  float dist = length(vec2(vLocal.x - x, vLocal.y));
  float alpha = clamp(uHalfWidth + 0.5 - dist, 0.0, 1.0);
  if (uDash > 0.0 && mod(vLocal.x, uDash) > 0.5 * uDash) alpha = 0.0;
  if (alpha <= 0.0) discard;
  outColour = vec4(vColour.rgb, 1.0) * (vColour.a * alpha);
}`;

const pointVertex = /* glsl */ `${common}
uniform highp usampler2D uList; // point indices, when uMode is 1
uniform float uRadius;
uniform int uMode; // 0: point k, 1: the k-th listed point, 2: a 2x2 sprite for point k
out vec2 vLocal;
void main() {
  if (uMode == 2) {
    gl_PointSize = 2.0;
    vLocal = vec2(0.0);
    gl_Position = vec4(devicePosition(uint(gl_VertexID)) / uHalfSize, 0.0, 1.0);
    return;
  }
  int k = gl_VertexID / 6;
  int c = corner(gl_VertexID - 6 * k);
  uint i = uMode == 1 ? texelFetch(uList, texel(k), 0).x : uint(k);
  float r = uRadius + 1.0;
  vLocal = vec2((c & 1) == 0 ? -r : r, (c & 2) == 0 ? -r : r);
  gl_Position = vec4((devicePosition(i) + vLocal) / uHalfSize, 0.0, 1.0);
}`;

const pointFragment = /* glsl */ `#version 300 es
precision highp float;
uniform float uRadius;
uniform float uRing; // half the ring's thickness, or 0 for a disc
uniform vec4 uColour;
in vec2 vLocal;
out vec4 outColour;
void main() {
  float d = length(vLocal);
  float alpha = uRing > 0.0 ? clamp(uRing + 0.5 - abs(d - uRadius), 0.0, 1.0)
                            : clamp(uRadius + 0.5 - d, 0.0, 1.0);
  if (alpha <= 0.0) discard;
  outColour = vec4(uColour.rgb, 1.0) * (uColour.a * alpha);
}`;

/** Points above this many are drawn as 2x2 square sprites instead of round dots. */
const spriteThreshold = 200_000;

interface Program {
  program: WebGLProgram;
  uniforms: Map<string, WebGLUniformLocation>;
}

type Texels = Float32Array | Uint32Array;

/** Shaders read positions on unit 0 and edges or lists on unit 1; uploads bind on this
 * one so that they never disturb those. */
const uploadUnit = 2;

/** A texture of `channels` values per item, rowTexels items per row, grown by doubling. */
class DataTexture {
  private texture: WebGLTexture | null = null;
  private rows = 0;
  private staging: Texels;

  constructor(
    private readonly gl: WebGL2RenderingContext,
    private readonly internalFormat: number,
    private readonly format: number,
    private readonly type: number,
    private readonly channels: number,
  ) {
    this.staging = this.makeStaging(1024);
  }

  bind(unit: number): void {
    const gl = this.gl;
    gl.activeTexture(gl.TEXTURE0 + unit);
    gl.bindTexture(gl.TEXTURE_2D, this.texture);
  }

  /** Makes room for `count` items; true when the texture was remade (contents lost). */
  reserve(count: number): boolean {
    const rows = Math.max(1, Math.ceil(count / rowTexels));
    if (this.texture && rows <= this.rows) return false;
    const gl = this.gl;
    this.rows = Math.max(rows, 2 * this.rows);
    if (this.texture) gl.deleteTexture(this.texture);
    this.texture = gl.createTexture();
    gl.activeTexture(gl.TEXTURE0 + uploadUnit);
    gl.bindTexture(gl.TEXTURE_2D, this.texture);
    gl.texStorage2D(gl.TEXTURE_2D, 1, this.internalFormat, rowTexels, this.rows);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, gl.NEAREST);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, gl.NEAREST);
    return true;
  }

  /** Uploads items [from, to): `fill(out, start, count)` writes items start.. into out. */
  upload(
    from: number,
    to: number,
    fill: (out: Texels, start: number, count: number) => void,
  ): void {
    if (to <= from) return;
    const gl = this.gl;
    const firstRow = from >> rowShift;
    const lastRow = (to - 1) >> rowShift;
    // One partial row, or whole rows (texSubImage2D takes rectangles).
    const start = firstRow === lastRow ? from : firstRow * rowTexels;
    const width = firstRow === lastRow ? to - from : rowTexels;
    const height = lastRow - firstRow + 1;
    const texels = width * height;
    if (this.staging.length < texels * this.channels) this.staging = this.makeStaging(texels);
    const out = this.staging.subarray(0, texels * this.channels);
    fill(out, start, Math.min(texels, to - start));
    gl.activeTexture(gl.TEXTURE0 + uploadUnit);
    gl.bindTexture(gl.TEXTURE_2D, this.texture);
    const x = firstRow === lastRow ? from & (rowTexels - 1) : 0;
    gl.texSubImage2D(gl.TEXTURE_2D, 0, x, firstRow, width, height, this.format, this.type, out);
  }

  private makeStaging(texels: number): Texels {
    const n = Math.max(texels, 1024) * this.channels;
    return this.type === this.gl.FLOAT ? new Float32Array(n) : new Uint32Array(n);
  }
}

/** Edges as texels (a, b, colour class, 0). */
class EdgeLayer {
  readonly data: DataTexture;
  count = 0;
  /** What the texture holds, to skip uploads when it has not changed. */
  source: unknown = null;

  constructor(gl: WebGL2RenderingContext) {
    this.data = new DataTexture(gl, gl.RGBA32UI, gl.RGBA_INTEGER, gl.UNSIGNED_INT, 4);
    this.data.reserve(1);
  }

  /** Holds `count` pairs (and colour classes, when given). */
  set(pairs: Uint32Array, colours: Uint8Array | null, count: number, source: unknown): void {
    this.data.reserve(count);
    this.write(pairs, colours, 0, count);
    this.count = count;
    this.source = source;
  }

  /** Mirrors a LiveEdges, uploading only its dirty slots. */
  follow(live: LiveEdges): void {
    const dirty = live.dirty.take();
    if (this.source !== live || dirty === 'all' || this.data.reserve(live.count)) {
      this.set(live.pairs, live.colours, live.count, live);
      return;
    }
    this.count = live.count;
    if (dirty) this.write(live.pairs, live.colours, dirty.from, Math.min(dirty.to, live.count));
  }

  private write(pairs: Uint32Array, colours: Uint8Array | null, from: number, to: number): void {
    this.data.upload(from, to, (out, start, count) => {
      for (let k = 0; k < count; ++k) {
        const e = start + k;
        out[4 * k] = pairs[2 * e];
        out[4 * k + 1] = pairs[2 * e + 1];
        out[4 * k + 2] = colours ? colours[e] : 0;
      }
    });
  }
}

/** Point indices as texels (selection, open ends). */
class IndexLayer {
  readonly data: DataTexture;
  count = 0;
  source: unknown = null;

  constructor(gl: WebGL2RenderingContext) {
    this.data = new DataTexture(gl, gl.R32UI, gl.RED_INTEGER, gl.UNSIGNED_INT, 1);
    this.data.reserve(1);
  }

  set(indices: Uint32Array, source: unknown): void {
    this.data.reserve(indices.length);
    this.data.upload(0, indices.length, (out, start, count) =>
      out.set(indices.subarray(start, start + count)),
    );
    this.count = indices.length;
    this.source = source;
  }
}

export class GlRenderer implements SceneRenderer {
  readonly kind = 'webgl2' as const;
  lastDrawMs = 0;
  private readonly canvas: HTMLCanvasElement;
  private readonly gl: WebGL2RenderingContext;
  private readonly edges: Program;
  private readonly points: Program;
  private readonly layers: Record<
    'delaunay' | 'graph' | 'truth' | 'result' | 'live' | 'liveDelaunay',
    EdgeLayer
  >;
  private readonly lists: Record<'selection' | 'openEnds', IndexLayer>;
  private readonly vao: WebGLVertexArrayObject;
  private readonly positions: DataTexture;
  private uploadedPoints = -1;
  private dpr = 1;
  private paletteFor: Palette | null = null;
  private readonly paletteData = new Float32Array(4 * paletteSize);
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
    };
    this.lists = { selection: new IndexLayer(gl), openEnds: new IndexLayer(gl) };
    this.positions = new DataTexture(gl, gl.RGBA32F, gl.RGBA, gl.FLOAT, 4);
    // No vertex attributes: every shader input comes from textures via gl_VertexID.
    this.vao = gl.createVertexArray()!;
    gl.enable(gl.BLEND);
    gl.blendFunc(gl.ONE, gl.ONE_MINUS_SRC_ALPHA);
  }

  resize(cssWidth: number, cssHeight: number): void {
    this.dpr = fitBackingStore(this.canvas, cssWidth, cssHeight);
  }

  draw(scene: Scene, view: Viewport, palette: Palette): void {
    const started = performance.now();
    const gl = this.gl;
    this.usePalette(palette);
    this.uploadPoints(scene);
    gl.viewport(0, 0, this.canvas.width, this.canvas.height);
    const bg = parseColour(palette.background);
    gl.clearColor(bg[0], bg[1], bg[2], 1);
    gl.clear(gl.COLOR_BUFFER_BIT);
    const n = scene.xy.length / 2;
    if (n > 0) {
      gl.bindVertexArray(this.vao);
      this.positions.bind(0);
      this.drawLayers(scene, view, n);
      gl.bindVertexArray(null);
    }
    this.lastDrawMs = performance.now() - started;
  }

  private drawLayers(scene: Scene, view: Viewport, n: number): void {
    const { layers } = scene;
    this.setView(this.edges, view);
    if (layers.delaunay && scene.delaunay) {
      this.drawFixed('delaunay', scene.delaunay, slot.delaunay, 1);
    } else if (layers.delaunay && scene.liveDelaunay) {
      this.layers.liveDelaunay.follow(scene.liveDelaunay);
      this.drawEdges(this.layers.liveDelaunay, slot.delaunay, 1, 0);
    }
    if (layers.graph && scene.graph) this.drawFixed('graph', scene.graph, slot.graph, 1.5);
    if (layers.truth && scene.truth) this.drawFixed('truth', scene.truth, slot.truth, 1.5, 8);
    if (layers.result && scene.result) {
      this.syncResult(scene.result);
      this.drawEdges(this.layers.result, -1, 2.25, 0);
    } else if (layers.result && scene.live) {
      this.layers.live.follow(scene.live);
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
      this.drawList(this.lists.openEnds, slot.openEnd, 6, 1);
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
      this.drawList(list, slot.selected, 2.5, 0);
    }
  }

  private drawFixed(
    name: 'delaunay' | 'graph' | 'truth',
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
    gl.uniform1f(u.get('uRadius')!, (n > 3000 ? 1.5 : 2.75) * this.dpr);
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
  private uploadPoints(scene: Scene): void {
    const xy = scene.xy;
    const n = xy.length / 2;
    let change = scene.pointChanges.take();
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

function compile(gl: WebGL2RenderingContext, vertex: string, fragment: string): Program {
  const program = gl.createProgram()!;
  for (const [type, source] of [
    [gl.VERTEX_SHADER, vertex],
    [gl.FRAGMENT_SHADER, fragment],
  ] as const) {
    const shader = gl.createShader(type)!;
    gl.shaderSource(shader, source);
    gl.compileShader(shader);
    if (!gl.getShaderParameter(shader, gl.COMPILE_STATUS)) {
      throw new Error(`shader: ${gl.getShaderInfoLog(shader)}`);
    }
    gl.attachShader(program, shader);
  }
  gl.linkProgram(program);
  if (!gl.getProgramParameter(program, gl.LINK_STATUS)) {
    throw new Error(`program: ${gl.getProgramInfoLog(program)}`);
  }
  const uniforms = new Map<string, WebGLUniformLocation>();
  const count = gl.getProgramParameter(program, gl.ACTIVE_UNIFORMS) as number;
  for (let k = 0; k < count; ++k) {
    const info = gl.getActiveUniform(program, k)!;
    const name = info.name.replace(/\[0\]$/, '');
    uniforms.set(name, gl.getUniformLocation(program, info.name)!);
  }
  return { program, uniforms };
}
