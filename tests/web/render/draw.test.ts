// The 2D drawing module against a recording path context: what each layer traces, what a
// dense layer leaves out, the pixels of plotted dots, and the SVG writer's elements. The
// partial frames are driven through a recording canvas context, to see that an edit
// repaints under a clip and what makes them fall back to a full frame.
import { afterEach, beforeEach, describe, expect, it } from 'vitest';
import type { Palette } from '../../../web/src/model/colours';
import { LiveEdges } from '../../../web/src/model/liveEdges';
import { DirtyRange } from '../../../web/src/model/dirtyRange';
import type { FrameChanges, Layers, Scene } from '../../../web/src/model/scene';
import { Viewport } from '../../../web/src/model/viewport';
import {
  dotPlotter,
  EdgesByClass,
  outlierMarker,
  paintMarkers,
  paintScene,
  SceneScratch,
  pointMarker,
  traceEdges,
  traceMarkers,
  tracePolygon,
  tracePolyline,
  type PathContext,
} from '../../../web/src/render/draw';
import { PartialFrames } from '../../../web/src/render/partialFrame';

type Call = [string, ...number[]];

/** A PathContext that lists the calls made on it. */
class Recorder implements PathContext {
  readonly calls: Call[] = [];
  moveTo(x: number, y: number): void {
    this.calls.push(['moveTo', x, y]);
  }
  lineTo(x: number, y: number): void {
    this.calls.push(['lineTo', x, y]);
  }
  arc(x: number, y: number, r: number, start: number, end: number): void {
    this.calls.push(['arc', x, y, r, start, end]);
  }
  rect(x: number, y: number, w: number, h: number): void {
    this.calls.push(['rect', x, y, w, h]);
  }
  closePath(): void {
    this.calls.push(['closePath']);
  }
}

/** A scene with nothing on it but what `parts` gives. */
function sceneOf(parts: Partial<Scene> & Pick<Scene, 'xy' | 'layers'>): Scene {
  return {
    pointChanges: new DirtyRange(),
    result: null,
    live: null,
    delaunay: null,
    liveDelaunay: null,
    voronoi: null,
    graph: null,
    proxy: null,
    truth: null,
    errors: null,
    selection: null,
    ...parts,
  };
}

/** Drawing units as CSS pixels, y down: screen = (x, y). */
const identity = { toScreenX: (x: number) => x, toScreenY: (y: number) => y };

describe('traceEdges', () => {
  const xy = [0, 0, 10, 0, 10, 10, -5, -5, -8, -1, 3.1, 3.2, 3.3, 3.4];

  it('adds each edge as its own segment and leaves out edges past the points', () => {
    const path = new Recorder();
    traceEdges(path, [0, 1, 1, 2, 0, 9], xy, identity);
    expect(path.calls).toEqual([
      ['moveTo', 0, 0],
      ['lineTo', 10, 0],
      ['moveTo', 10, 0],
      ['lineTo', 10, 10],
    ]);
  });

  it('traces only the pairs from `from` up to `to`', () => {
    const path = new Recorder();
    traceEdges(path, [0, 1, 1, 2, 2, 0], xy, identity, null, 2, 4);
    expect(path.calls).toEqual([
      ['moveTo', 10, 0],
      ['lineTo', 10, 10],
    ]);
  });

  it('with a cull, leaves out edges off screen on one side, and equal ends', () => {
    const path = new Recorder();
    const cull = { width: 20, height: 20, devicePixel: null };
    // 3-4 lies left of and above the screen; 0-3 crosses into it; 2-2 is a hidden slot.
    traceEdges(path, [3, 4, 0, 3, 2, 2], xy, identity, cull);
    expect(path.calls).toEqual([
      ['moveTo', 0, 0],
      ['lineTo', -5, -5],
    ]);
  });

  it('with a device pixel size, leaves out edges whose ends share a device pixel', () => {
    const cull = (devicePixel: number | null) => ({ width: 20, height: 20, devicePixel });
    const same = new Recorder();
    traceEdges(same, [5, 6], xy, identity, cull(1));
    expect(same.calls).toEqual([]);
    // At 10 device pixels per CSS pixel the ends fall on different device pixels.
    const apart = new Recorder();
    traceEdges(apart, [5, 6], xy, identity, cull(10));
    expect(apart.calls).toHaveLength(2);
    const kept = new Recorder();
    traceEdges(kept, [5, 6], xy, identity, cull(null));
    expect(kept.calls).toHaveLength(2);
  });
});

describe('tracePolyline and tracePolygon', () => {
  const xy = [0, 0, 0.2, 0.1, 5, 0, 5.3, 0.2];

  it('skips inner vertices within half a pixel of the last one drawn, never the last', () => {
    const path = new Recorder();
    tracePolyline(path, [0, 1, 2, 3], false, xy, identity);
    expect(path.calls).toEqual([
      ['moveTo', 0, 0],
      ['lineTo', 5, 0],
      ['lineTo', 5.3, 0.2],
    ]);
  });

  it('keeps every vertex with a step of 0, and closes a closed one', () => {
    const path = new Recorder();
    tracePolyline(path, [0, 1, 2], true, xy, identity, 0);
    expect(path.calls).toEqual([
      ['moveTo', 0, 0],
      ['lineTo', 0.2, 0.1],
      ['lineTo', 5, 0],
      ['closePath'],
    ]);
    const none = new Recorder();
    tracePolyline(none, [], true, xy, identity);
    expect(none.calls).toEqual([]);
  });

  it('traces a screen polygon through its points, closed', () => {
    const path = new Recorder();
    tracePolygon(path, [1, 2, 3, 4, 5, 6]);
    expect(path.calls).toEqual([
      ['moveTo', 1, 2],
      ['lineTo', 3, 4],
      ['lineTo', 5, 6],
      ['closePath'],
    ]);
  });
});

describe('traceMarkers', () => {
  const xy = [1, 2, 3, 4, 5, 6];
  const disc = { shape: 'disc', radius: 2 } as const;

  it('adds a circle at every point, started where the circle starts', () => {
    const path = new Recorder();
    traceMarkers(path, 'all', xy, identity, disc);
    expect(path.calls).toEqual([
      ['moveTo', 3, 2],
      ['arc', 1, 2, 2, 0, 2 * Math.PI],
      ['moveTo', 5, 4],
      ['arc', 3, 4, 2, 0, 2 * Math.PI],
      ['moveTo', 7, 6],
      ['arc', 5, 6, 2, 0, 2 * Math.PI],
    ]);
  });

  it('marks the listed points, or those a mask sets, and none past the points', () => {
    const square = { shape: 'square', radius: 1.5 } as const;
    const listed = new Recorder();
    traceMarkers(listed, new Set([2, 7]), xy, identity, square);
    expect(listed.calls).toEqual([['rect', 3.5, 4.5, 3, 3]]);
    const masked = new Recorder();
    traceMarkers(masked, { mask: Uint8Array.of(1, 0, 1, 1, 1) }, xy, identity, square);
    expect(masked.calls).toEqual([
      ['rect', -0.5, 0.5, 3, 3],
      ['rect', 3.5, 4.5, 3, 3],
    ]);
  });

  it('picks dots for small drawings and squares from 3,000 points on', () => {
    expect(pointMarker(3000)).toEqual({ shape: 'disc', radius: 2.75 });
    expect(pointMarker(3001)).toEqual({ shape: 'square', radius: 1.5 });
  });
});

/** A stand-in for a 2D canvas context: records every call and every property set, as
 * [name, ...arguments], and answers the few calls that return something. */
function recordingContext(width: number, height: number) {
  const calls: unknown[][] = [];
  const target: Record<string | symbol, unknown> = {
    canvas: { width, height },
    getImageData: () => ({ data: Uint8ClampedArray.of(255, 0, 0, 255) }),
    createImageData: (w: number, h: number) => ({
      width: w,
      height: h,
      data: new Uint8ClampedArray(4 * w * h),
    }),
  };
  const ctx = new Proxy(target, {
    get: (t, key) =>
      key in t
        ? typeof t[key] === 'function'
          ? (...args: unknown[]) => {
              calls.push([String(key), ...args]);
              return (t[key] as (...a: unknown[]) => unknown)(...args);
            }
          : t[key]
        : (...args: unknown[]) => calls.push([String(key), ...args]),
    set: (_, key, value) => {
      calls.push([`${String(key)}=`, value]);
      return true;
    },
  });
  return { ctx: ctx as unknown as CanvasRenderingContext2D, calls };
}

describe('paintMarkers', () => {
  it('strokes rings (hollow markers) and fills discs, each in one path', () => {
    const xy = [1, 2, 3, 4];
    const ring = recordingContext(10, 10);
    paintMarkers(ring.ctx, 'all', xy, identity, { shape: 'ring', radius: 3, width: 1.5 }, '#999');
    const names = ring.calls.map((c) => c[0]);
    expect(names.filter((n) => n === 'beginPath' || n === 'stroke' || n === 'fill')).toEqual([
      'beginPath',
      'stroke',
    ]);
    expect(ring.calls).toContainEqual(['strokeStyle=', '#999']);
    expect(ring.calls).toContainEqual(['lineWidth=', 1.5]);
    expect(names.filter((n) => n === 'arc')).toHaveLength(2);
    const disc = recordingContext(10, 10);
    paintMarkers(disc.ctx, 'all', xy, identity, { shape: 'disc', radius: 3 }, '#000');
    expect(disc.calls.map((c) => c[0]).filter((n) => n === 'stroke' || n === 'fill')).toEqual([
      'fill',
    ]);
  });
});

describe('paintScene', () => {
  const palette = {
    background: '#fff',
    point: '#000',
    openEnd: '#f80',
    outlier: '#8b93a3',
    closed: ['#00f'],
    open: ['#f00'],
  } as Palette;
  const view = new Viewport();
  view.resize(100, 100);
  view.scale = 1;
  view.offsetX = 0;
  view.offsetY = 100;

  /** A closed triangle through points 0-2, and points 3 and 4 left out as stray. */
  function sceneWithOutliers(outliers: boolean): Scene {
    return sceneOf({
      xy: new Float64Array([10, 10, 30, 10, 20, 30, 80, 80, 90, 20]),
      result: {
        edges: new Uint32Array([0, 1, 1, 2, 0, 2]),
        polylines: [{ indices: new Uint32Array([0, 1, 2]), closed: true }],
        outliers: new Uint32Array([3, 4]),
      } as unknown as Scene['result'],
      layers: {
        points: true,
        delaunay: false,
        voronoi: false,
        graph: false,
        proxy: false,
        result: true,
        outliers,
        truth: false,
        errors: false,
        grid: false,
      },
    });
  }

  /** The rings stroked in the outlier colour: [x, y, radius] of each arc in that path. */
  function outlierRings(outliers: boolean): number[][] {
    const { ctx, calls } = recordingContext(100, 100);
    paintScene(ctx, sceneWithOutliers(outliers), view, palette, 1, new SceneScratch());
    const rings: number[][] = [];
    let path: number[][] = [];
    let colour = '';
    for (const [name, ...args] of calls) {
      if (name === 'beginPath') path = [];
      else if (name === 'arc') path.push(args.slice(0, 3) as number[]);
      else if (name === 'strokeStyle=') colour = String(args[0]);
      else if (name === 'stroke' && colour === palette.outlier) rings.push(...path);
    }
    return rings;
  }

  it('rings the points the result left out, in their own colour, when their layer is on', () => {
    expect(outlierRings(true)).toEqual([
      [80, 20, outlierMarker.radius],
      [90, 80, outlierMarker.radius],
    ]);
    expect(outlierRings(false)).toEqual([]);
  });
});

describe('EdgesByClass', () => {
  it('groups edges by colour class, keeping their order within a class', () => {
    const edges = new EdgesByClass();
    edges.sort([0, 1, 2, 3, 4, 5, 6, 7], [3, 0, 3, 255], 4);
    const of = (c: number) =>
      Array.from(edges.pairs.subarray(2 * edges.start[c], 2 * edges.start[c + 1]));
    expect(of(0)).toEqual([2, 3]);
    expect(of(3)).toEqual([0, 1, 4, 5]);
    expect(of(255)).toEqual([6, 7]);
    expect(of(1)).toEqual([]);
    // Sorting again reuses the buffers and forgets the last sort.
    edges.sort([8, 9], [1], 1);
    expect(of(1)).toEqual([8, 9]);
    expect(of(3)).toEqual([]);
  });
});

describe('dotPlotter', () => {
  const window = { x0: 2, y0: 1, x1: 6, y1: 4 };
  const image = () => new Uint32Array(4 * 3);
  const rows = (pixels: Uint32Array) =>
    [0, 1, 2].map((y) => Array.from(pixels.subarray(4 * y, 4 * y + 4)).join(''));

  it('writes a 2 x 2 device-pixel dot into the window', () => {
    const pixels = image();
    dotPlotter(pixels, window, 10, 10, 7, [3, 1], identity, 1)(0);
    expect(rows(pixels)).toEqual(['0770', '0770', '0000']);
  });

  it('scales by the device pixel ratio', () => {
    const pixels = image();
    // (1.5, 1) CSS pixels at 2 device pixels each: device pixel (3, 2), (1, 1) in the window.
    dotPlotter(pixels, window, 10, 10, 7, [1.5, 1], identity, 2)(0);
    expect(rows(pixels)).toEqual(['0000', '0770', '0770']);
  });

  it('keeps the part of a dot across the edge of the window that lies inside it', () => {
    const pixels = image();
    const plot = dotPlotter(pixels, window, 10, 10, 7, [5, 3, 1, 0], identity, 1);
    plot(0);
    plot(1);
    expect(rows(pixels)).toEqual(['7000', '0000', '0007']);
  });

  it('leaves out dots not wholly on the canvas', () => {
    const pixels = image();
    dotPlotter(pixels, { x0: 0, y0: 0, x1: 4, y1: 3 }, 4, 3, 7, [3, 0], identity, 1)(0);
    expect(rows(pixels)).toEqual(['0000', '0000', '0000']);
  });
});

describe('PartialFrames', () => {
  const palette = {
    background: '#fff',
    point: '#000',
    openEnd: '#f80',
    closed: ['#00f'],
    open: ['#f00'],
  } as Palette;
  const layers: Layers = {
    points: true,
    delaunay: false,
    voronoi: false,
    graph: false,
    proxy: false,
    result: true,
    outliers: true,
    truth: false,
    errors: false,
    grid: false,
  };
  const g = { dpr: 1, width: 200, height: 100 };
  const saved = (globalThis as { document?: unknown }).document;

  beforeEach(() => {
    // The dot layer's scratch canvas.
    (globalThis as { document?: unknown }).document = {
      createElement: () => ({ width: 0, height: 0, getContext: () => recordingContext(1, 1).ctx }),
    };
  });
  afterEach(() => {
    (globalThis as { document?: unknown }).document = saved;
  });

  /** A live scene: a chain of points along y = 50, each joined to the next. */
  function liveScene(points: number): Scene {
    const xy = new Float64Array(2 * points);
    const live = new LiveEdges();
    for (let i = 0; i < points; ++i) {
      xy[2 * i] = 10 + 2 * i;
      xy[2 * i + 1] = 50;
      if (i > 0) live.add(i - 1, i, i - 1, i, 0);
    }
    return sceneOf({ xy, live, layers });
  }

  const view = new Viewport();
  view.resize(200, 100);
  view.scale = 1;
  view.offsetX = 0;
  view.offsetY = 100;

  const noChange: FrameChanges = { points: null, live: null, liveDelaunay: null, liveEdits: [] };

  it('repaints a moved point under a clip, with its edges, ring and dots', () => {
    const scene = liveScene(20);
    const frames = new PartialFrames();
    frames.baseline(scene, view, palette, g);
    scene.xy[1] = 60;
    const { ctx, calls } = recordingContext(g.width, g.height);
    const drawn = frames.draw(
      ctx,
      scene,
      { ...noChange, points: { from: 0, to: 1 } },
      view,
      palette,
      g,
    );
    expect(drawn).toBe(true);
    const names = calls.map((c) => c[0]);
    expect(names).toContain('clip');
    // The live edges in their class colour, the open-end rings, then the dots.
    expect(calls).toContainEqual(['strokeStyle=', '#00f']);
    expect(calls).toContainEqual(['strokeStyle=', '#f80']);
    expect(names).toContain('drawImage');
    expect(names.indexOf('clip')).toBeLessThan(names.indexOf('stroke'));
    // Point 0 moved to (10, 40) on screen: its edge to point 1 is traced from there.
    expect(calls).toContainEqual(['moveTo', 10, 40]);
  });

  it('falls back to a full frame when every point may have changed or the edges are unknown', () => {
    const scene = liveScene(20);
    const frames = new PartialFrames();
    frames.baseline(scene, view, palette, g);
    const { ctx } = recordingContext(g.width, g.height);
    expect(frames.draw(ctx, scene, { ...noChange, points: 'all' }, view, palette, g)).toBe(false);
    frames.baseline(scene, view, palette, g);
    expect(frames.draw(ctx, scene, { ...noChange, liveEdits: null }, view, palette, g)).toBe(false);
    frames.baseline(scene, view, palette, g);
    const moved = new Viewport();
    Object.assign(moved, view, { offsetX: 5 });
    expect(frames.draw(ctx, scene, noChange, moved, palette, g)).toBe(false);
  });
});
