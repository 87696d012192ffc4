// GPU-side storage for the WebGL2 renderer: data textures grown by doubling and patched
// by range, the edge and index layers built on them, and shader compilation.
import type { ChangedRange } from '../model/dirtyRange';
import type { LiveEdges } from '../model/liveEdges';
import { rowShift, rowTexels } from './glShaders';

export interface Program {
  program: WebGLProgram;
  uniforms: Map<string, WebGLUniformLocation>;
}

type Texels = Float32Array | Uint32Array;

/** Shaders read positions on unit 0 and edges or lists on unit 1; uploads bind on this
 * one so that they never disturb those. */
const uploadUnit = 2;

/** A texture of `channels` values per item, rowTexels items per row, grown by doubling. */
export class DataTexture {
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
export class EdgeLayer {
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

  /** Mirrors a LiveEdges, uploading only the slots `dirty` names (all for a new one). */
  follow(live: LiveEdges, dirty: ChangedRange): void {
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
export class IndexLayer {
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

export function compile(gl: WebGL2RenderingContext, vertex: string, fragment: string): Program {
  const program = gl.createProgram();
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
