// Share links: the whole state in the URL hash.
//   #ex=<id>&alg=<id>&p.<name>=<value>&view=<cx>,<cy>,<span>        a gallery example
//   #v=1&pts=<payload>&alg=...&p.<name>=...&view=...                  custom points
// A parameter the link turns off reads p.<name>=off (cmp.p.<name>=off); one it leaves
// out takes the app's preset, as picking the algorithm in the app would.
// Compare mode adds cmp=split|overlay&cmp.alg=<id>&cmp.p.<name>=<value>[&cmp.edit=right]:
// the right side's algorithm and parameters (alg and p.* are the left side's) and, when
// it is the right one, the side the toolbar edits. Links without cmp open as before.
// What is on show adds layers=<name>,<name>... (the layers on, when they are not the
// ones a drawing opens with) and stage=<n> (the stage bar on, at its n-th stage, from 1):
// a link without them opens with the default layers and no stage bar.
// Points with a ground truth other than an unchanged gallery example (a benchmark case,
// an imported case, moved points) add case=<name>&truth=<payload>: the truth's edges,
// so that the receiver is scored too.
// The payload is the points quantised on their bounding box (`bits` per coordinate),
// delta-encoded as zigzag varints, deflate-raw compressed and base64url encoded.
// Decoding checks every field and caps sizes before allocating, so a hostile link
// can only produce a LinkError.
import { coordinateLimit, firstOutOfRange } from '../core/limits';
import {
  ByteReader,
  ByteWriter,
  deflateRaw,
  fromBase64Url,
  inflateRaw,
  toBase64Url,
} from './bytes';
import { formatCount } from '../model/format';
import { defaultLayers, layerNames, type Layers } from '../model/scene';

export class LinkError extends Error {
  constructor(message: string) {
    super(message);
    this.name = 'LinkError';
  }
}

export interface ViewState {
  cx: number;
  cy: number;
  span: number;
}

/** Compare mode in a link: the right side's options and the side being edited. */
export interface CompareLink {
  mode: 'split' | 'overlay';
  algorithm: string;
  params: Record<string, number>;
  /** Optional parameters turned off, when any. */
  off?: string[];
  /** 0: the left side is edited, 1: the right. */
  active: 0 | 1;
}

export interface ShareState {
  /** A gallery example id, or absent for custom points. */
  example?: string;
  points?: Float64Array;
  /** An algorithm id; empty when a link names none, which means the app's default. */
  algorithm: string;
  params: Record<string, number>;
  /** Optional parameters turned off, when any (left out, they take the app's preset). */
  off?: string[];
  view?: ViewState;
  /** Compare mode, when on. */
  compare?: CompareLink;
  /** The ground truth that goes with the points (never with an example). */
  truth?: LinkTruth;
  /** The layers on, when not the default ones (see `defaultLayers`). */
  layers?: (keyof Layers)[];
  /** The stage on show (1 for the first), with the stage bar on; absent with it off. */
  stage?: number;
}

/** The highest stage number a link may name. */
export const maxLinkStage = 9999;

/** Whether `on` lists exactly the layers a drawing opens with. */
export function defaultLayersOn(on: readonly (keyof Layers)[]): boolean {
  return layerNames.every((name) => defaultLayers[name] === on.includes(name));
}

/** A ground truth in a link: its name (a case's) and its edges over the link's points. */
export interface LinkTruth {
  name: string;
  /** Flat pairs of point indices. */
  edges: Uint32Array;
}

/** A view's span (the world size of the canvas's shorter side) lies in this range: wide
 * enough to show the whole coordinate range, narrow enough to zoom in on it, and always
 * a finite, non-zero scale for the viewport. */
export const viewLimits = {
  minSpan: 1 / coordinateLimit,
  maxSpan: 4 * coordinateLimit,
};

/** What is wrong with a view, or null when it can be shown. */
export function viewProblem(view: { cx: unknown; cy: unknown; span: unknown }): string | null {
  const { cx, cy, span } = view;
  if (typeof cx !== 'number' || typeof cy !== 'number' || typeof span !== 'number') {
    return 'the view is not three numbers';
  }
  if (!(Math.abs(cx) <= coordinateLimit && Math.abs(cy) <= coordinateLimit)) {
    return `the view's centre (${cx}, ${cy}) lies beyond ±${coordinateLimit}`;
  }
  if (!(span >= viewLimits.minSpan && span <= viewLimits.maxSpan)) {
    return `the view's size ${span} is outside ${viewLimits.minSpan} to ${viewLimits.maxSpan}`;
  }
  return null;
}

export const linkLimits = {
  /** Longest hash the decoder looks at. */
  maxHashChars: 4_000_000,
  /** Most points a link may carry. */
  maxPoints: 1_000_000,
  /** Hashes longer than this are not written; the app offers a file instead. */
  maxShareChars: 32_000,
};

const payloadVersion = 1;
const minBits = 8;
const maxBits = 30;
/** Bytes before the deltas: version, bits, count (<= 5 bytes), three float64s. */
const maxHeaderBytes = 2 + 5 + 24;

const fail = (message: string): never => {
  throw new LinkError(`This link is damaged: ${message}.`);
};

export async function encodePoints(xy: Float64Array, bits = 16): Promise<string> {
  const n = xy.length / 2;
  let minX = 0;
  let minY = 0;
  let extent = 0;
  if (n > 0) {
    let maxX = -Infinity;
    let maxY = -Infinity;
    minX = Infinity;
    minY = Infinity;
    for (let i = 0; i < xy.length; i += 2) {
      minX = Math.min(minX, xy[i]);
      maxX = Math.max(maxX, xy[i]);
      minY = Math.min(minY, xy[i + 1]);
      maxY = Math.max(maxY, xy[i + 1]);
    }
    extent = Math.max(maxX - minX, maxY - minY);
  }
  const levels = 2 ** bits - 1;
  const step = extent > 0 ? extent / levels : 1;
  const w = new ByteWriter();
  w.byte(payloadVersion);
  w.byte(bits);
  w.varint(n);
  w.float64(minX);
  w.float64(minY);
  w.float64(extent);
  let px = 0;
  let py = 0;
  for (let i = 0; i < xy.length; i += 2) {
    const qx = Math.min(levels, Math.max(0, Math.round((xy[i] - minX) / step)));
    const qy = Math.min(levels, Math.max(0, Math.round((xy[i + 1] - minY) / step)));
    w.signed(qx - px);
    w.signed(qy - py);
    px = qx;
    py = qy;
  }
  return toBase64Url(await deflateRaw(w.bytes()));
}

export async function decodePoints(payload: string): Promise<Float64Array> {
  const compressed = fromBase64Url(payload);
  if (!compressed) fail('the point data is not valid base64url');
  // Each point costs at least two bytes and at most ten.
  const maxBytes = maxHeaderBytes + 10 * linkLimits.maxPoints;
  let raw: Uint8Array | null;
  try {
    raw = await inflateRaw(compressed!, maxBytes);
  } catch {
    return fail('the point data does not decompress (truncated or corrupt)');
  }
  if (!raw) {
    throw new LinkError(
      `This link holds more data than the app accepts (over ${formatCount(linkLimits.maxPoints)} points).`,
    );
  }
  const r = new ByteReader(raw, fail);
  const version = r.byte();
  if (version !== payloadVersion) {
    throw new LinkError(
      `This link uses point format ${version}, which this version of the app does not know.`,
    );
  }
  const bits = r.byte();
  if (bits < minBits || bits > maxBits) fail(`unsupported precision of ${bits} bits`);
  const n = r.varint();
  if (n > linkLimits.maxPoints) {
    throw new LinkError(
      `This link claims ${formatCount(n)} points; links can hold at most ${formatCount(linkLimits.maxPoints)}.`,
    );
  }
  const minX = r.float64();
  const minY = r.float64();
  const extent = r.float64();
  if (![minX, minY, extent].every(Number.isFinite) || extent < 0) fail('bad bounding box');
  if (r.remaining < 2 * n) fail(`it claims ${n} points but holds fewer`);
  const levels = 2 ** bits - 1;
  const step = extent > 0 ? extent / levels : 0;
  const xy = new Float64Array(2 * n);
  let qx = 0;
  let qy = 0;
  for (let i = 0; i < n; ++i) {
    qx += r.signed();
    qy += r.signed();
    if (qx < 0 || qx > levels || qy < 0 || qy > levels) fail(`point ${i} lies outside its box`);
    xy[2 * i] = minX + qx * step;
    xy[2 * i + 1] = minY + qy * step;
  }
  if (r.remaining !== 0) fail('unexpected bytes after the points');
  const bad = firstOutOfRange(xy);
  if (bad >= 0) {
    fail(
      `point ${bad} of field pts lies at (${xy[2 * bad]}, ${xy[2 * bad + 1]}), beyond the ±${coordinateLimit} the core accepts`,
    );
  }
  return xy;
}

const truthVersion = 1;

/** The truth's edges as a payload: each edge as the change of its first point from the
 * last edge's and the step to its second, zigzag varints, deflate-raw, base64url. */
export async function encodeTruth(edges: Uint32Array): Promise<string> {
  const w = new ByteWriter();
  w.byte(truthVersion);
  w.varint(edges.length / 2);
  let last = 0;
  for (let i = 0; i + 1 < edges.length; i += 2) {
    w.signed(edges[i] - last);
    w.signed(edges[i + 1] - edges[i]);
    last = edges[i];
  }
  return toBase64Url(await deflateRaw(w.bytes()));
}

/** The edges of a truth payload over `points` points; throws LinkError naming the field. */
export async function decodeTruth(payload: string, points: number): Promise<Uint32Array> {
  const failTruth = (message: string): never => fail(`field truth: ${message}`);
  const compressed = fromBase64Url(payload);
  if (!compressed) failTruth('not valid base64url');
  // An edge costs two to ten bytes; a truth has about one edge per point.
  const maxEdges = 2 * linkLimits.maxPoints;
  let raw: Uint8Array | null;
  try {
    raw = await inflateRaw(compressed!, 2 + 5 + 10 * maxEdges);
  } catch {
    return failTruth('does not decompress (truncated or corrupt)');
  }
  if (!raw) return failTruth('holds more edges than the app accepts');
  const r = new ByteReader(raw, failTruth);
  const version = r.byte();
  if (version !== truthVersion) failTruth(`unknown format ${version}`);
  const count = r.varint();
  if (count > maxEdges) failTruth(`claims ${count} edges`);
  if (r.remaining < 2 * count) failTruth(`claims ${count} edges but holds fewer`);
  const edges = new Uint32Array(2 * count);
  let last = 0;
  for (let k = 0; k < count; ++k) {
    const a = last + r.signed();
    const b = a + r.signed();
    for (const p of [a, b]) {
      if (!(p >= 0 && p < points)) {
        failTruth(`edge ${k} joins point ${p}, but the link has ${points} points`);
      }
    }
    if (a === b) failTruth(`edge ${k} joins point ${a} to itself`);
    edges[2 * k] = a;
    edges[2 * k + 1] = b;
    last = a;
  }
  if (r.remaining !== 0) failTruth('unexpected bytes after the edges');
  return edges;
}

const idPattern = /^[A-Za-z0-9_-]{1,64}$/;
/** A truth's name in a link: a case's name, or a file name with its dots. */
const truthNamePattern = /^[A-Za-z0-9_.-]{1,64}$/;

/** A truth's title as a link can name it (other characters become '-'). */
export function linkTruthName(title: string): string {
  const name = title.replace(/[^A-Za-z0-9_.-]/g, '-').slice(0, 64);
  return name || 'truth';
}
const numberPattern = /^-?(\d+\.?\d*|\.\d+)(e[-+]?\d+)?$/i;

function formatNumber(value: number): string {
  return String(Number(value.toPrecision(12)));
}

function parseNumber(text: string, what: string): number {
  if (!numberPattern.test(text)) fail(`${what} is not a number`);
  const value = Number(text);
  if (!Number.isFinite(value)) fail(`${what} is out of range`);
  return value;
}

/** The fields of parameters, by name: their values, and `off` for those turned off. */
function paramFields(
  prefix: string,
  params: Record<string, number>,
  off: readonly string[] = [],
): string[] {
  const names = [...new Set([...Object.keys(params), ...off])].sort();
  return names.map(
    (name) => `${prefix}${name}=${name in params ? formatNumber(params[name]) : 'off'}`,
  );
}

/** The hash (with its leading '#') for a state; `bits` sets the points' precision. */
export async function encodeHash(state: ShareState, bits = 16): Promise<string> {
  const parts: string[] = [];
  if (state.example !== undefined) parts.push(`ex=${state.example}`);
  else parts.push(`v=${payloadVersion}`);
  parts.push(`alg=${state.algorithm}`);
  parts.push(...paramFields('p.', state.params, state.off));
  if (state.view) {
    const { cx, cy, span } = state.view;
    parts.push(`view=${[cx, cy, span].map(formatNumber).join(',')}`);
  }
  if (state.compare) {
    const c = state.compare;
    parts.push(`cmp=${c.mode}`, `cmp.alg=${c.algorithm}`);
    parts.push(...paramFields('cmp.p.', c.params, c.off));
    if (c.active === 1) parts.push('cmp.edit=right');
  }
  if (state.layers && !defaultLayersOn(state.layers)) {
    const on = layerNames.filter((name) => state.layers!.includes(name));
    parts.push(`layers=${on.join(',')}`);
  }
  if (state.stage !== undefined) parts.push(`stage=${state.stage}`);
  if (state.example === undefined && state.truth) {
    parts.push(`case=${linkTruthName(state.truth.name)}`);
    parts.push(`truth=${await encodeTruth(state.truth.edges)}`);
  }
  if (state.example === undefined) {
    parts.push(`pts=${await encodePoints(state.points ?? new Float64Array(0), bits)}`);
  }
  return `#${parts.join('&')}`;
}

/** The layers a link's `layers` field turns on (all others off); throws LinkError. */
function parseLayers(value: string): (keyof Layers)[] {
  const on: (keyof Layers)[] = [];
  for (const name of value === '' ? [] : value.split(',')) {
    const layer = layerNames.find((l) => l === name);
    if (!layer) fail(`field layers: “${name.slice(0, 20)}” is not a layer`);
    if (on.includes(layer!)) fail(`field layers: ${name} appears twice`);
    on.push(layer!);
  }
  return on;
}

/** Parses a hash; null when it holds no state. Throws LinkError for anything malformed. */
export async function decodeHash(hash: string): Promise<ShareState | null> {
  const text = hash.startsWith('#') ? hash.slice(1) : hash;
  if (text.length === 0) return null;
  if (text.length > linkLimits.maxHashChars) {
    throw new LinkError('This link is too long for the app to open.');
  }
  const fields = new Map<string, string>();
  for (const part of text.split('&')) {
    if (part === '') continue;
    const eq = part.indexOf('=');
    if (eq <= 0) fail(`“${part.slice(0, 20)}” is not a name=value field`);
    const name = part.slice(0, eq);
    if (fields.has(name)) fail(`field ${name.slice(0, 20)} appears twice`);
    fields.set(name, part.slice(eq + 1));
  }
  // Parameters by name in an object without a prototype, so that a parameter named like an
  // Object.prototype member ("__proto__") is a value like any other, not a prototype change.
  const params = Object.create(null) as Record<string, number>;
  const state: ShareState = { algorithm: '', params };
  let hasPoints = false;
  const compareParams = Object.create(null) as Record<string, number>;
  const off: string[] = [];
  const compareOff: string[] = [];
  let compareFields = false;
  for (const [name, value] of fields) {
    if (name === 'cmp' || name.startsWith('cmp.')) {
      compareFields = true;
      if (name === 'cmp') {
        if (value !== 'split' && value !== 'overlay')
          fail('the compare mode is not split or overlay');
      } else if (name === 'cmp.alg') {
        if (!idPattern.test(value)) fail('bad compare algorithm name');
      } else if (name === 'cmp.edit') {
        if (value !== 'left' && value !== 'right') fail('the compared side is not left or right');
      } else if (name.startsWith('cmp.p.')) {
        const param = name.slice(6);
        if (!idPattern.test(param)) fail('bad compare parameter name');
        if (value === 'off') compareOff.push(param);
        else compareParams[param] = parseNumber(value, `compare parameter ${param}`);
      } else fail(`unknown field “${name.slice(0, 20)}”`);
    } else if (name === 'ex') {
      if (!idPattern.test(value)) fail('bad example name');
      state.example = value;
    } else if (name === 'v') {
      if (value !== String(payloadVersion)) {
        throw new LinkError(
          `This link has version ${value.slice(0, 12)}, which this version of the app does not know.`,
        );
      }
    } else if (name === 'alg') {
      if (!idPattern.test(value)) fail('bad algorithm name');
      state.algorithm = value;
    } else if (name === 'view') {
      const parts = value.split(',');
      if (parts.length !== 3) fail('the view needs three numbers');
      const [cx, cy, span] = parts.map((p) => parseNumber(p, 'the view'));
      if (!(span > 0)) fail('the view has no size');
      const problem = viewProblem({ cx, cy, span });
      if (problem) fail(problem);
      state.view = { cx, cy, span };
    } else if (name === 'layers') {
      state.layers = parseLayers(value);
    } else if (name === 'stage') {
      if (!/^[1-9]\d{0,3}$/.test(value)) {
        fail(
          `field stage: “${value.slice(0, 20)}” is not a stage number from 1 to ${maxLinkStage}`,
        );
      }
      state.stage = Number(value);
    } else if (name === 'pts') {
      hasPoints = true;
    } else if (name === 'case') {
      if (!truthNamePattern.test(value)) fail('bad case name');
    } else if (name === 'truth') {
      // Decoded with the points, which it indexes.
    } else if (name.startsWith('p.')) {
      const param = name.slice(2);
      if (!idPattern.test(param)) fail('bad parameter name');
      if (value === 'off') off.push(param);
      else state.params[param] = parseNumber(value, `parameter ${param}`);
    } else {
      fail(`unknown field “${name.slice(0, 20)}”`);
    }
  }
  if (compareFields) {
    const mode = fields.get('cmp');
    const algorithm = fields.get('cmp.alg');
    if (mode === undefined) fail('compare fields without cmp');
    if (algorithm === undefined) fail('compare mode without cmp.alg');
    state.compare = {
      mode: mode as CompareLink['mode'],
      algorithm: algorithm!,
      params: compareParams,
      ...(compareOff.length > 0 ? { off: compareOff } : {}),
      active: fields.get('cmp.edit') === 'right' ? 1 : 0,
    };
  }
  if (off.length > 0) state.off = off;
  if (state.example !== undefined && hasPoints) fail('both an example and points');
  if (state.example === undefined && !hasPoints) fail('no points and no example');
  const truthName = fields.get('case');
  const truth = fields.get('truth');
  if ((truthName === undefined) !== (truth === undefined)) fail('case and truth go together');
  if (truth !== undefined && !hasPoints) fail('a truth without points');
  if (hasPoints) {
    if (!fields.has('v')) fail('no version');
    state.points = await decodePoints(fields.get('pts')!);
    if (truth !== undefined) {
      state.truth = { name: truthName!, edges: await decodeTruth(truth, state.points.length / 2) };
    }
  }
  return state;
}
