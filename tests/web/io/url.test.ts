import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { ByteWriter, deflateRaw, toBase64Url } from '../../../web/src/io/bytes';
import {
  decodeHash,
  decodePoints,
  defaultLayersOn,
  encodeHash,
  encodePoints,
  LinkError,
  linkLimits,
  maxLinkStage,
  viewLimits,
  viewProblem,
} from '../../../web/src/io/url';
import { defaultLayers, layerNames } from '../../../web/src/model/scene';
import { random } from '../helpers/shapes';

/** A drawing of `n` points laid along hand-drawn-like strokes, in drawing order. */
function strokes(n: number, seed = 3): Float64Array {
  const rand = random(seed);
  const xy = new Float64Array(2 * n);
  let x = 400;
  let y = 300;
  let heading = 0;
  for (let i = 0; i < n; ++i) {
    if (i % 250 === 0) {
      x = 100 + 800 * rand();
      y = 100 + 500 * rand();
    }
    heading += (rand() - 0.5) * 0.35;
    x += 9 * Math.cos(heading);
    y += 9 * Math.sin(heading);
    xy[2 * i] = x;
    xy[2 * i + 1] = y;
  }
  return xy;
}

async function payloadOf(bytes: number[]): Promise<string> {
  return toBase64Url(await deflateRaw(Uint8Array.from(bytes)));
}

describe('share links: points', () => {
  it('round-trips points within the quantisation step', async () => {
    const xy = strokes(500);
    const decoded = await decodePoints(await encodePoints(xy, 16));
    expect(decoded.length).toBe(xy.length);
    let extent = 0;
    for (let i = 0; i < xy.length; ++i) extent = Math.max(extent, Math.abs(xy[i]));
    const step = 1000 / 65535;
    for (let i = 0; i < xy.length; ++i) expect(Math.abs(decoded[i] - xy[i])).toBeLessThan(step);
  });

  it('keeps more precision with more bits', async () => {
    const xy = strokes(200);
    const err = async (bits: number) => {
      const d = await decodePoints(await encodePoints(xy, bits));
      return Math.max(...Array.from(xy, (v, i) => Math.abs(v - d[i])));
    };
    expect(await err(24)).toBeLessThan((await err(12)) / 100);
  });

  it('encodes 0, 1 and identical points', async () => {
    expect(await decodePoints(await encodePoints(new Float64Array(0)))).toEqual(
      new Float64Array(0),
    );
    const one = Float64Array.of(3.5, -2);
    expect(await decodePoints(await encodePoints(one))).toEqual(one);
    const same = Float64Array.of(1, 1, 1, 1);
    expect(await decodePoints(await encodePoints(same))).toEqual(same);
  });

  it('fits a 2,000-point drawing in a link under 8,000 characters', async () => {
    const hash = await encodeHash({
      algorithm: 'cncur',
      params: { delta: 1.8 },
      view: { cx: 500, cy: 300, span: 800 },
      points: strokes(2000),
    });
    expect(hash.length).toBeLessThan(8000);
  });
});

describe('share links: hash', () => {
  it('round-trips an example link', async () => {
    const state = { example: 'blob', algorithm: 'cncur', params: { delta: 1.8 } };
    const hash = await encodeHash(state);
    expect(hash).toBe('#ex=blob&alg=cncur&p.delta=1.8');
    expect(await decodeHash(hash)).toEqual(state);
  });

  it('round-trips algorithm, parameters, view and points', async () => {
    const points = strokes(300);
    const hash = await encodeHash({
      algorithm: 'cncur',
      params: {},
      view: { cx: 1.25, cy: -3, span: 42 },
      points,
    });
    const back = await decodeHash(hash);
    expect(back?.algorithm).toBe('cncur');
    expect(back?.params).toEqual({});
    expect(back?.view).toEqual({ cx: 1.25, cy: -3, span: 42 });
    expect(back?.points?.length).toBe(points.length);
  });

  it('reads a link that names no algorithm as asking for the default', async () => {
    const state = await decodeHash('#ex=hundred-thousand');
    expect(state?.example).toBe('hundred-thousand');
    expect(state?.algorithm).toBe('');
  });

  it('keeps a parameter named like an Object.prototype member as a parameter', async () => {
    const back = await decodeHash('#ex=blob&alg=cncur&p.__proto__=2&p.constructor=3');
    expect(Object.keys(back!.params).sort()).toEqual(['__proto__', 'constructor']);
    expect(back!.params['__proto__']).toBe(2);
    expect(back!.params['constructor']).toBe(3);
  });

  it('round-trips compare mode: the right side, its parameters and the side edited', async () => {
    const state = {
      example: 'blob',
      algorithm: 'cncur',
      params: { delta: 1.8 },
      compare: {
        mode: 'split' as const,
        algorithm: 'otr',
        params: { tolerance: 0.5 },
        active: 1 as const,
      },
    };
    const hash = await encodeHash(state);
    expect(hash).toBe(
      '#ex=blob&alg=cncur&p.delta=1.8&cmp=split&cmp.alg=otr&cmp.p.tolerance=0.5&cmp.edit=right',
    );
    expect(await decodeHash(hash)).toEqual(state);
    // One algorithm with two parameter sets, overlaid, editing the left side.
    const same = {
      algorithm: 'cncur',
      params: { delta: 1.2 },
      points: strokes(20),
      compare: {
        mode: 'overlay' as const,
        algorithm: 'cncur',
        params: { delta: 2.5 },
        active: 0 as const,
      },
    };
    const back = await decodeHash(await encodeHash(same));
    expect(back?.compare).toEqual(same.compare);
    expect(back?.params).toEqual({ delta: 1.2 });
  });

  it('round-trips a truth with the points: a case’s name and its edges', async () => {
    const points = strokes(20);
    const edges = Uint32Array.from([0, 1, 1, 2, 7, 3, 19, 0, 5, 18]);
    const state = {
      algorithm: 'auto',
      params: {},
      points,
      truth: { name: 'corners-star5-sparse', edges },
    };
    const hash = await encodeHash(state);
    expect(hash).toMatch(/&case=corners-star5-sparse&truth=[\w-]+&pts=/);
    const back = await decodeHash(hash);
    expect(back?.truth).toEqual(state.truth);
    // A title that is not a name is written as one.
    const titled = await encodeHash({ ...state, truth: { name: 'my case (2).json', edges } });
    expect((await decodeHash(titled))?.truth?.name).toBe('my-case--2-.json');
    // Links without a truth carry none, as before.
    expect(
      (await decodeHash(await encodeHash({ ...state, truth: undefined })))?.truth,
    ).toBeUndefined();
  });

  it('refuses a truth that joins points the link does not have, naming the field', async () => {
    const points = strokes(4);
    const hash = await encodeHash({
      algorithm: 'auto',
      params: {},
      points,
      truth: { name: 'c', edges: Uint32Array.from([0, 1, 2, 4]) },
    });
    await expect(decodeHash(hash)).rejects.toThrow(
      'field truth: edge 1 joins point 4, but the link has 4 points',
    );
    const self = await encodeHash({
      algorithm: 'auto',
      params: {},
      points,
      truth: { name: 'c', edges: Uint32Array.from([2, 2]) },
    });
    await expect(decodeHash(self)).rejects.toThrow('field truth: edge 0 joins point 2 to itself');
    const truth = hash.match(/truth=([^&]+)/)![1];
    for (const [bad, message] of [
      [hash.replace(/&case=[^&]+/, ''), 'case and truth go together'],
      [hash.replace(/&truth=[^&]+/, ''), 'case and truth go together'],
      [`#ex=blob&alg=auto&case=c&truth=${truth}`, 'a truth without points'],
      [hash.replace(/case=c/, 'case=a/b'), 'bad case name'],
      [hash.replace(/truth=[^&]+/, 'truth=@@'), 'field truth: not valid base64url'],
      [hash.replace(/truth=[^&]+/, 'truth=_____w'), 'field truth: does not decompress'],
    ] as const) {
      const error = await decodeHash(bad).catch((e: unknown) => e);
      expect(error).toBeInstanceOf(LinkError);
      expect((error as LinkError).message).toContain(message);
    }
  });

  it('round-trips parameters turned off, on either side', async () => {
    const state = {
      example: 'noise',
      algorithm: 'cncur',
      params: {},
      off: ['delta'],
      compare: {
        mode: 'split' as const,
        algorithm: 'alpha',
        params: {},
        off: ['alpha'],
        active: 0 as const,
      },
    };
    const hash = await encodeHash(state);
    expect(hash).toBe('#ex=noise&alg=cncur&p.delta=off&cmp=split&cmp.alg=alpha&cmp.p.alpha=off');
    expect(await decodeHash(hash)).toEqual(state);
    // Without any off, a link reads as before.
    expect((await decodeHash('#ex=noise&alg=cncur&p.delta=2'))?.off).toBeUndefined();
    await expect(decodeHash('#ex=noise&alg=cncur&p.delta=of')).rejects.toThrow(
      'parameter delta is not a number',
    );
  });

  it('opens links written before compare mode as before, without compare', async () => {
    const old = await decodeHash('#ex=blob&alg=cncur&p.delta=1.8&view=0,0,2');
    expect(old).toEqual({
      example: 'blob',
      algorithm: 'cncur',
      params: { delta: 1.8 },
      view: { cx: 0, cy: 0, span: 2 },
    });
    expect(old?.compare).toBeUndefined();
    expect(await encodeHash(old!)).toBe('#ex=blob&alg=cncur&p.delta=1.8&view=0,0,2');
  });

  it('round-trips the layers on and the stage on show', async () => {
    const state = { example: 'spiral', algorithm: 'sigdt', params: {} };
    const hash = await encodeHash({ ...state, layers: ['points', 'delaunay', 'result'], stage: 3 });
    expect(hash).toContain('&layers=points,delaunay,result');
    expect(hash).toContain('&stage=3');
    const back = await decodeHash(hash);
    expect(back!.layers).toEqual(['points', 'delaunay', 'result']);
    expect(back!.stage).toBe(3);
    // Every layer off is a state of its own, not the default.
    expect((await decodeHash(await encodeHash({ ...state, layers: [] })))!.layers).toEqual([]);
  });

  it('leaves the default layers and no stage out of a link, and reads none as such', async () => {
    const state = { example: 'spiral', algorithm: 'sigdt', params: {} };
    const defaults = layerNames.filter((name) => defaultLayers[name]);
    const hash = await encodeHash({ ...state, layers: [...defaults].reverse() });
    expect(hash).not.toMatch(/layers=|stage=/);
    const back = await decodeHash(hash);
    expect(back!.layers).toBeUndefined();
    expect(back!.stage).toBeUndefined();
    expect(defaultLayersOn(defaults)).toBe(true);
    expect(defaultLayersOn([...defaults, 'voronoi'])).toBe(false);
  });

  const badShows: [string, RegExp][] = [
    ['layers=points,sparkles', /field layers: “sparkles” is not a layer/],
    ['layers=points,points', /field layers: points appears twice/],
    ['layers=points,', /field layers: “” is not a layer/],
    ['stage=0', /field stage: “0” is not a stage number from 1 to 9999/],
    ['stage=2.5', /field stage: “2\.5” is not a stage number/],
    ['stage=10000', /field stage: “10000” is not a stage number/],
    ['stage=', /field stage/],
  ];
  for (const [field, message] of badShows) {
    it(`refuses ${field}, naming the field`, async () => {
      const decoded = decodeHash(`#ex=blob&alg=cncur&${field}`);
      await expect(decoded).rejects.toBeInstanceOf(LinkError);
      await expect(decoded).rejects.toThrow(message);
    });
  }

  it('treats an empty hash as no state', async () => {
    expect(await decodeHash('')).toBeNull();
    expect(await decodeHash('#')).toBeNull();
  });

  const malformed: [string, string][] = [
    ['garbage', '#hello'],
    ['unknown field', '#ex=blob&alg=cncur&zzz=1'],
    ['bad number', '#ex=blob&alg=cncur&p.delta=1.8x'],
    ['infinite number', '#ex=blob&alg=cncur&p.delta=1e999'],
    ['bad view', '#ex=blob&alg=cncur&view=1,2'],
    ['markup in a name', '#ex=<img src=x>&alg=cncur'],
    ['unknown version', '#v=7&alg=cncur&pts=AAAA'],
    ['not base64url', '#v=1&alg=cncur&pts=@@@@'],
    ['not deflate', '#v=1&alg=cncur&pts=AAAAAAAA'],
    ['example and points', '#ex=blob&v=1&alg=cncur&pts=AAAA'],
    ['an unknown compare mode', '#ex=blob&alg=cncur&cmp=sideways&cmp.alg=otr'],
    ['compare without its algorithm', '#ex=blob&alg=cncur&cmp=split'],
    ['compare fields without cmp', '#ex=blob&alg=cncur&cmp.alg=otr'],
    ['a bad compare parameter', '#ex=blob&alg=cncur&cmp=split&cmp.alg=otr&cmp.p.x=y'],
    ['an unknown compare field', '#ex=blob&alg=cncur&cmp=split&cmp.alg=otr&cmp.zoom=2'],
    ['a bad compared side', '#ex=blob&alg=cncur&cmp=split&cmp.alg=otr&cmp.edit=up'],
  ];
  for (const [what, hash] of malformed) {
    it(`rejects a link with ${what} with a LinkError`, async () => {
      await expect(decodeHash(hash)).rejects.toBeInstanceOf(LinkError);
    });
  }

  // Views a viewport cannot show: a zero scale, an infinite one, or a centre the core
  // could never hold a point at. Each is refused with the problem named.
  const badViews: [string, RegExp][] = [
    ['0,0,1e-320', /view's size 1e-320/],
    ['1e308,1e308,1', /view's centre \(1e\+308, 1e\+308\)/],
    ['0,0,1e200', /view's size 1e\+200/],
    ['-1e151,0,1', /view's centre/],
  ];
  for (const [view, message] of badViews) {
    it(`refuses view=${view}, naming the problem`, async () => {
      const decoded = decodeHash(`#ex=blob&alg=cncur&view=${view}`);
      await expect(decoded).rejects.toBeInstanceOf(LinkError);
      await expect(decoded).rejects.toThrow(message);
    });
  }

  it('accepts views at the ends of the range', async () => {
    for (const span of [viewLimits.minSpan, viewLimits.maxSpan]) {
      const back = await decodeHash(`#ex=blob&alg=cncur&view=-1e150,1e150,${span}`);
      expect(back!.view).toEqual({ cx: -1e150, cy: 1e150, span });
    }
  });

  /** A payload of `n` points at 16 bits over the box (minX, minY, extent), the deltas given. */
  async function boxPayload(minX: number, minY: number, extent: number, deltas: number[]) {
    const box = new Uint8Array(new Float64Array([minX, minY, extent]).buffer);
    return payloadOf([1, 16, deltas.length / 2, ...box, ...deltas]);
  }

  it("refuses points past the core's coordinate limit, naming the field and the point", async () => {
    // Deltas are zigzag varints: 0 stays, 2 is +1 level.
    const cases: [number, number, number, number[], RegExp][] = [
      [1e308, 0, 1e308, [0, 0, 2, 0, 0, 2], /point 0 of field pts/],
      [1e200, 0, 1, [0, 0, 2, 0], /point 0 of field pts lies at \(1e\+200, 0\)/],
      [0, 0, 1e308, [0, 0, 0, 2], /point 1 of field pts lies at \(0, /],
    ];
    for (const [minX, minY, extent, deltas, message] of cases) {
      const payload = await boxPayload(minX, minY, extent, deltas);
      const decoded = decodeHash(`#v=1&alg=cncur&pts=${payload}`);
      await expect(decoded).rejects.toBeInstanceOf(LinkError);
      await expect(decoded).rejects.toThrow(message);
    }
    // The same box inside the limit decodes.
    const fine = await decodeHash(`#v=1&alg=cncur&pts=${await boxPayload(1e149, 0, 1, [0, 0])}`);
    expect(Array.from(fine!.points!)).toEqual([1e149, 0]);
  });

  it('rejects a truncated link', async () => {
    const hash = await encodeHash({ algorithm: 'cncur', params: {}, points: strokes(400) });
    await expect(decodeHash(hash.slice(0, hash.length - 40))).rejects.toThrow(LinkError);
  });

  it('refuses a point count over the cap before allocating', async () => {
    // Version 1, 16 bits, count = 10,000,000 as a varint, then a tiny box.
    const count = [0x80, 0xad, 0xe2, 0x04];
    const box = new Uint8Array(new Float64Array([0, 0, 1]).buffer);
    const payload = await payloadOf([1, 16, ...count, ...box, 0, 0]);
    await expect(decodeHash(`#v=1&alg=cncur&pts=${payload}`)).rejects.toThrow(/10,000,000 points/);
  });

  it('refuses a deflate bomb without inflating it all', async () => {
    const huge = new Uint8Array(64 * 1024 * 1024);
    huge[0] = 1;
    huge[1] = 16;
    const payload = toBase64Url(await deflateRaw(huge));
    expect(payload.length).toBeLessThan(200_000);
    await expect(decodePoints(payload)).rejects.toThrow(/more data than the app accepts/);
  });

  it('rejects a hash over the length cap', async () => {
    await expect(decodeHash('#' + 'a'.repeat(linkLimits.maxHashChars + 1))).rejects.toThrow(
      LinkError,
    );
  });

  it('never throws anything but a LinkError on random payloads', async () => {
    await fc.assert(
      fc.asyncProperty(fc.uint8Array({ maxLength: 200 }), async (bytes) => {
        const payload = toBase64Url(await deflateRaw(bytes));
        try {
          await decodePoints(payload);
        } catch (error) {
          expect(error).toBeInstanceOf(LinkError);
        }
      }),
      { numRuns: 200 },
    );
  });

  it('never throws anything but a LinkError on random hash text', async () => {
    await fc.assert(
      fc.asyncProperty(fc.string({ maxLength: 120 }), async (text) => {
        try {
          await decodeHash(text);
        } catch (error) {
          expect(error).toBeInstanceOf(LinkError);
        }
      }),
      { numRuns: 300 },
    );
  });

  it('round-trips random point sets within the step', async () => {
    await fc.assert(
      fc.asyncProperty(
        fc.array(
          fc.tuple(
            fc.double({ min: -1e6, max: 1e6, noNaN: true }),
            fc.double({ min: -1e6, max: 1e6, noNaN: true }),
          ),
          { maxLength: 50 },
        ),
        async (pairs) => {
          const xy = Float64Array.from(pairs.flat());
          const back = await decodePoints(await encodePoints(xy, 20));
          expect(back.length).toBe(xy.length);
          const extent = 2e6;
          for (let i = 0; i < xy.length; ++i) {
            expect(Math.abs(back[i] - xy[i])).toBeLessThanOrEqual(extent / (2 ** 20 - 1));
          }
        },
      ),
      { numRuns: 100 },
    );
  });
});

describe('share links: properties', () => {
  const id = fc.stringMatching(/^[A-Za-z0-9_-]{1,64}$/);
  const finite = fc.double({ min: -1e9, max: 1e9, noNaN: true, noDefaultInfinity: true });
  const view = fc.record({
    cx: finite,
    cy: finite,
    span: fc.double({ min: 1e-6, max: 1e9, noNaN: true }),
  });
  const close = (a: number, b: number) => Math.abs(a - b) <= 1e-11 * Math.max(1, Math.abs(b));

  /** Only a LinkError may come out; success is fine too. */
  async function onlyLinkErrors(decode: () => Promise<unknown>): Promise<void> {
    try {
      await decode();
    } catch (error) {
      expect(error).toBeInstanceOf(LinkError);
    }
  }

  it('round-trips whole states: example or points, algorithm, parameters, view, compare', async () => {
    await fc.assert(
      fc.asyncProperty(
        fc.record(
          {
            example: id,
            algorithm: id,
            params: fc.dictionary(id, finite, { maxKeys: 4 }),
            view,
            compare: fc.record({
              mode: fc.constantFrom('split' as const, 'overlay' as const),
              algorithm: id,
              params: fc.dictionary(id, finite, { maxKeys: 4 }),
              active: fc.constantFrom(0 as const, 1 as const),
            }),
            layers: fc.subarray([...layerNames]),
            stage: fc.integer({ min: 1, max: maxLinkStage }),
          },
          { requiredKeys: ['algorithm', 'params'] },
        ),
        fc.array(fc.tuple(finite, finite), { maxLength: 40 }),
        async (state, pairs) => {
          const points = state.example === undefined ? Float64Array.from(pairs.flat()) : undefined;
          const back = await decodeHash(await encodeHash({ ...state, points }, 24));
          expect(back).not.toBeNull();
          expect(back!.algorithm).toBe(state.algorithm);
          expect(back!.example).toBe(state.example);
          expect(Object.keys(back!.params).sort()).toEqual(Object.keys(state.params).sort());
          for (const [name, value] of Object.entries(state.params)) {
            expect(close(back!.params[name], value), name).toBe(true);
          }
          if (state.view) {
            for (const k of ['cx', 'cy', 'span'] as const) {
              expect(close(back!.view![k], state.view[k]), k).toBe(true);
            }
          } else expect(back!.view).toBeUndefined();
          if (state.compare) {
            const c = back!.compare!;
            expect([c.mode, c.algorithm, c.active]).toEqual([
              state.compare.mode,
              state.compare.algorithm,
              state.compare.active,
            ]);
            expect(Object.keys(c.params).sort()).toEqual(Object.keys(state.compare.params).sort());
            for (const [name, value] of Object.entries(state.compare.params)) {
              expect(close(c.params[name], value), name).toBe(true);
            }
          } else expect(back!.compare).toBeUndefined();
          // The layers come back as the set that was on, left out when it is the default.
          const layers = state.layers && !defaultLayersOn(state.layers) ? state.layers : undefined;
          expect(back!.layers).toEqual(layers && layerNames.filter((l) => layers.includes(l)));
          expect(back!.stage).toBe(state.stage);
          expect(back!.points?.length).toBe(points?.length);
        },
      ),
      { numRuns: 150 },
    );
  });

  it('never throws anything but a LinkError on random base64url payloads', async () => {
    await fc.assert(
      fc.asyncProperty(fc.stringMatching(/^[A-Za-z0-9_-]{0,300}$/), async (payload) => {
        await onlyLinkErrors(() => decodeHash(`#v=1&alg=cncur&pts=${payload}`));
      }),
      { numRuns: 300 },
    );
  });

  it('never throws anything but a LinkError on random bytes that are not deflate', async () => {
    await fc.assert(
      fc.asyncProperty(fc.uint8Array({ maxLength: 300 }), async (bytes) => {
        await onlyLinkErrors(() => decodePoints(toBase64Url(bytes)));
      }),
      { numRuns: 300 },
    );
  });

  it('never throws anything but a LinkError past a valid header', async () => {
    await fc.assert(
      fc.asyncProperty(
        fc.integer({ min: 8, max: 30 }),
        fc.integer({ min: 0, max: 127 }),
        fc.array(fc.double(), { minLength: 3, maxLength: 3 }),
        fc.uint8Array({ maxLength: 400 }),
        async (bits, count, box, tail) => {
          const boxBytes = new Uint8Array(Float64Array.from(box).buffer);
          const payload = await payloadOf([1, bits, count, ...boxBytes, ...tail]);
          await onlyLinkErrors(() => decodePoints(payload));
        },
      ),
      { numRuns: 300 },
    );
  });

  it('never throws anything but a LinkError on random field lists', async () => {
    const name = fc.constantFrom('ex', 'v', 'alg', 'view', 'pts', 'p.delta', 'p.', 'x', '');
    const value = fc.oneof(fc.string({ maxLength: 12 }), finite.map(String), id);
    await fc.assert(
      fc.asyncProperty(fc.array(fc.tuple(name, value), { maxLength: 7 }), async (fields) => {
        await onlyLinkErrors(() => decodeHash('#' + fields.map(([n, v]) => `${n}=${v}`).join('&')));
      }),
      { numRuns: 400 },
    );
  });

  it('a damaged copy of a good link decodes or fails with a LinkError, never otherwise', async () => {
    const good = await encodeHash({
      algorithm: 'cncur',
      params: { delta: 1.8 },
      view: { cx: 1, cy: 2, span: 3 },
      points: strokes(120),
    });
    const alphabet = 'AZaz09-_=&.#%';
    await fc.assert(
      fc.asyncProperty(
        fc.nat({ max: good.length }),
        fc.nat({ max: good.length - 1 }),
        fc.constantFrom(...alphabet),
        async (cut, at, char) => {
          await onlyLinkErrors(() => decodeHash(good.slice(0, cut)));
          await onlyLinkErrors(() => decodeHash(good.slice(0, at) + char + good.slice(at + 1)));
        },
      ),
      { numRuns: 300 },
    );
  });
});

describe('share links: what a damaged or forged link cannot do', () => {
  /** A payload written field by field: precision, box, then the points as deltas of
   * quantised levels, then any extra bytes. */
  async function forged(
    bits: number,
    box: [number, number, number],
    levels: number[],
    extra: number[] = [],
  ): Promise<string> {
    const w = new ByteWriter();
    w.byte(1);
    w.byte(bits);
    w.varint(levels.length / 2);
    for (const v of box) w.float64(v);
    let px = 0;
    let py = 0;
    for (let i = 0; i < levels.length; i += 2) {
      w.signed(levels[i] - px);
      w.signed(levels[i + 1] - py);
      px = levels[i];
      py = levels[i + 1];
    }
    for (const b of extra) w.byte(b);
    return toBase64Url(await deflateRaw(w.bytes()));
  }

  it('refuses a field given twice instead of letting one value win', async () => {
    for (const hash of [
      '#ex=blob&alg=cncur&alg=otr',
      '#ex=blob&ex=spiral&alg=cncur',
      '#ex=blob&alg=cncur&p.delta=1&p.delta=2',
    ]) {
      await expect(decodeHash(hash)).rejects.toThrow(/appears twice/);
    }
  });

  it('refuses bytes after the last point', async () => {
    const good = await forged(16, [0, 0, 1], [0, 0, 65535, 65535]);
    expect(Array.from((await decodePoints(good)).values())).toEqual([0, 0, 1, 1]);
    await expect(
      decodePoints(await forged(16, [0, 0, 1], [0, 0, 65535, 65535], [0])),
    ).rejects.toThrow(/unexpected bytes after the points/);
  });

  it('refuses a point whose x or y leaves its bounding box, on either side', async () => {
    // 16 bits: levels 0 to 65535 span the box.
    const outside: [number, number][] = [
      [-1, 0],
      [65536, 0],
      [0, -1],
      [0, 65536],
    ];
    for (const [qx, qy] of outside) {
      const payload = await forged(16, [0, 0, 1], [0, 0, qx, qy]);
      await expect(decodePoints(payload)).rejects.toThrow(/point 1 lies outside its box/);
    }
    // The box's far corner itself is inside.
    const corner = await decodePoints(await forged(16, [2, 3, 1], [65535, 65535]));
    expect(Array.from(corner.values())).toEqual([3, 4]);
  });

  it('reads every precision from 8 to 30 bits and refuses the others by name', async () => {
    for (const bits of [8, 12, 24, 30]) {
      const top = 2 ** bits - 1;
      const xy = await decodePoints(await forged(bits, [0, 0, 1], [0, 0, top, 1]));
      expect(Array.from(xy.values())).toEqual([0, 0, 1, 1 / top]);
    }
    for (const bits of [7, 31]) {
      await expect(decodePoints(await forged(bits, [0, 0, 1], [0, 0]))).rejects.toThrow(
        `unsupported precision of ${bits} bits`,
      );
    }
  });
});

describe('share links: a damaged link says what is wrong with it', () => {
  /** The header of a payload: version, precision, count, then the bounding box. */
  async function header(version: number, bits: number, count: number, box: number[]) {
    const w = new ByteWriter();
    w.byte(version);
    w.byte(bits);
    w.varint(count);
    for (const v of box) w.float64(v);
    return toBase64Url(await deflateRaw(w.bytes()));
  }

  const cases: [string, string][] = [
    ['#hello', '“hello” is not a name=value field'],
    ['#=x&ex=blob', '“=x” is not a name=value field'],
    ['#ex=blob&alg=cncur&zzz=1', 'unknown field “zzz”'],
    ['#ex=blob&alg=cncur&' + 'x'.repeat(30) + '=1', `unknown field “${'x'.repeat(20)}”`],
    ['#ex=blob&alg=cncur&p.delta=1.8x', 'parameter delta is not a number'],
    ['#ex=blob&alg=cncur&p.delta=1e999', 'parameter delta is out of range'],
    ['#ex=blob&alg=cncur&p.a+b=1', 'bad parameter name'],
    ['#ex=<img>&alg=cncur', 'bad example name'],
    ['#ex=blob&alg=<b>', 'bad algorithm name'],
    ['#ex=blob&alg=cncur&view=1,2', 'the view needs three numbers'],
    ['#ex=blob&alg=cncur&view=a,2,1', 'the view is not a number'],
    ['#ex=blob&alg=cncur&view=1,2,0', 'the view has no size'],
    ['#ex=blob&alg=cncur&view=1,2,-1', 'the view has no size'],
    ['#ex=blob&alg=cncur&view=0,1e151,1', "the view's centre (0, 1e+151)"],
    ['#ex=blob&alg=cncur&view=1e151,0,1', "the view's centre (1e+151, 0)"],
    ['#v=7&alg=cncur&pts=AAAA', 'This link has version 7, which this version of the app'],
    ['#v=1&alg=cncur', 'no points and no example'],
    ['#ex=blob&v=1&alg=cncur&pts=AAAA', 'both an example and points'],
    ['#alg=cncur&pts=AAAA', 'no version'],
    ['#v=1&alg=cncur&pts=@@@@', 'the point data is not valid base64url'],
    ['#v=1&alg=cncur&pts=_____w', 'the point data does not decompress'],
    ['#ex=blob&alg=cncur&cmp=sideways&cmp.alg=otr', 'the compare mode is not split or overlay'],
    ['#ex=blob&alg=cncur&cmp=split&cmp.alg=a+b', 'bad compare algorithm name'],
    [
      '#ex=blob&alg=cncur&cmp=split&cmp.alg=otr&cmp.edit=up',
      'the compared side is not left or right',
    ],
    ['#ex=blob&alg=cncur&cmp=split&cmp.alg=otr&cmp.p.a+b=1', 'bad compare parameter name'],
    ['#ex=blob&alg=cncur&cmp=split&cmp.alg=otr&cmp.p.x=y', 'compare parameter x is not a number'],
    ['#ex=blob&alg=cncur&cmp=split&cmp.alg=otr&cmp.zoom=2', 'unknown field “cmp.zoom”'],
    ['#ex=blob&alg=cncur&cmp.alg=otr', 'compare fields without cmp'],
    ['#ex=blob&alg=cncur&cmp=split', 'compare mode without cmp.alg'],
  ];
  for (const [hash, message] of cases) {
    it(`names the problem of ${hash.slice(0, 50)}`, async () => {
      const error = await decodeHash(hash).catch((e: unknown) => e);
      expect(error).toBeInstanceOf(LinkError);
      expect((error as LinkError).name).toBe('LinkError');
      expect((error as LinkError).message).toContain(message);
    });
  }

  it('skips empty fields, so a doubled & still opens', async () => {
    const state = await decodeHash('#ex=blob&&alg=cncur&');
    expect(state).toEqual({ example: 'blob', algorithm: 'cncur', params: {} });
    expect(await decodeHash('ex=blob&alg=cncur')).toEqual(state);
  });

  it('names a damaged payload: its format, box and size', async () => {
    const fails = async (payload: string, message: string) => {
      await expect(decodePoints(payload)).rejects.toThrow(message);
    };
    await fails(await header(2, 16, 0, [0, 0, 1]), 'This link uses point format 2');
    await fails(await header(1, 16, 0, [NaN, 0, 1]), 'bad bounding box');
    await fails(await header(1, 16, 0, [0, Infinity, 1]), 'bad bounding box');
    await fails(await header(1, 16, 0, [0, 0, -1]), 'bad bounding box');
    await fails(await header(1, 16, 3, [0, 0, 1]), 'it claims 3 points but holds fewer');
    // Exactly the cap is a count links may hold (this one just lacks the points).
    await fails(
      await header(1, 16, linkLimits.maxPoints, [0, 0, 1]),
      `it claims ${linkLimits.maxPoints} points but holds fewer`,
    );
    await fails(await header(1, 16, linkLimits.maxPoints + 1, [0, 0, 1]), 'links can hold at most');
  });

  it('opens a hash of exactly the longest length and refuses one character more', async () => {
    const at = (n: number) => '#ex=blob&alg=cncur&p.x=' + '1'.repeat(n - 22);
    expect(at(linkLimits.maxHashChars).length - 1).toBe(linkLimits.maxHashChars);
    await expect(decodeHash(at(linkLimits.maxHashChars))).rejects.toThrow('out of range');
    await expect(decodeHash(at(linkLimits.maxHashChars + 1))).rejects.toThrow(
      'This link is too long for the app to open.',
    );
  });

  it('names each part of a view that is not a number', () => {
    for (const view of [
      { cx: '1', cy: 0, span: 1 },
      { cx: 0, cy: null, span: 1 },
      { cx: 0, cy: 0, span: undefined },
    ]) {
      expect(viewProblem(view)).toBe('the view is not three numbers');
    }
    expect(viewProblem({ cx: 0, cy: 0, span: 1 })).toBeNull();
  });

  it('writes parameters in name order, on both sides of a comparison', async () => {
    const hash = await encodeHash({
      example: 'blob',
      algorithm: 'otr',
      params: { tolerance: 1, relevance: 2 },
      compare: {
        mode: 'split',
        algorithm: 'otr',
        params: { tolerance: 3, relevance: 4 },
        active: 0,
      },
    });
    expect(hash).toBe(
      '#ex=blob&alg=otr&p.relevance=2&p.tolerance=1&cmp=split&cmp.alg=otr&cmp.p.relevance=4&cmp.p.tolerance=3',
    );
  });
});
