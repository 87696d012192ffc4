// Points from an SVG file: the app's and the CLI's SVG export (every point a <circle> in
// the points' own coordinates, in a group flipped by scale(1 -1)) and plain drawings.
// When the file has circles (or ellipses), its points are their centres: the dots of a
// scatter plot or of this project's export, whose polylines repeat the same points. Else
// they are the vertices of its <path>, <polyline>, <polygon> and <line> elements. Paths
// may use M, L, H, V and Z, absolute or relative; curves (C, S, Q, T, A) are refused, as
// are lengths in units other than px. Transforms (matrix, translate, scale, rotate,
// skewX, skewY) apply; y is then turned up, so the drawing shows as the SVG does. Not
// read: <use>, <rect>, <text>, images, CSS transforms, and whatever sits in <defs> and
// the like. A small scanner rather than DOMParser, which neither Node (the tests) nor a
// worker has; it refuses markup it cannot follow, naming the line.
import { FileFormatError } from './fileFormatError';

/** Receives each point with the 1-based line of the element it came from. */
export type PushPoint = (line: number, x: number, y: number) => void;

/** An affine map [a, b, c, d, e, f]: (x, y) goes to (a x + c y + e, b x + d y + f). */
type Matrix = readonly [number, number, number, number, number, number];

const identity: Matrix = [1, 0, 0, 1, 0, 0];

function multiply(m: Matrix, n: Matrix): Matrix {
  return [
    m[0] * n[0] + m[2] * n[1],
    m[1] * n[0] + m[3] * n[1],
    m[0] * n[2] + m[2] * n[3],
    m[1] * n[2] + m[3] * n[3],
    m[0] * n[4] + m[2] * n[5] + m[4],
    m[1] * n[4] + m[3] * n[5] + m[5],
  ];
}

/** Containers whose content is not drawn where it stands. */
const undrawn = new Set(['defs', 'symbol', 'clippath', 'mask', 'pattern', 'marker', 'metadata']);

/** Elements whose centre is a point, and those whose vertices are. */
const dots = new Set(['circle', 'ellipse']);
const strokes = new Set(['path', 'polyline', 'polygon', 'line']);

const numberText = /[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?/y;
const markup =
  /<!--[\s\S]*?-->|<!\[CDATA\[[\s\S]*?\]\]>|<![^>]*>|<\?[\s\S]*?\?>|<\/\s*([A-Za-z_][\w:.-]*)\s*>|<([A-Za-z_][\w:.-]*)((?:\s+[^\s=/>]+\s*=\s*(?:"[^"]*"|'[^']*'))*)\s*(\/?)>/y;
const attributePattern = /([^\s=]+)\s*=\s*(?:"([^"]*)"|'([^']*)')/g;

function decodeEntities(text: string): string {
  return text.replace(/&(#x[0-9a-f]+|#\d+|amp|lt|gt|quot|apos);/gi, (_, name: string) => {
    const lower = name.toLowerCase();
    if (lower.startsWith('#x')) return String.fromCodePoint(parseInt(lower.slice(2), 16));
    if (lower.startsWith('#')) return String.fromCodePoint(parseInt(lower.slice(1), 10));
    return { amp: '&', lt: '<', gt: '>', quot: '"', apos: "'" }[lower]!;
  });
}

class Reader {
  private pos = 0;
  constructor(
    private readonly text: string,
    private readonly fail: (message: string) => never,
  ) {}

  private skipSeparators(): void {
    while (this.pos < this.text.length && /[\s,]/.test(this.text[this.pos])) ++this.pos;
  }

  get done(): boolean {
    this.skipSeparators();
    return this.pos >= this.text.length;
  }

  /** The next character if it is a letter (a path command), else null. */
  command(): string | null {
    this.skipSeparators();
    const c = this.text[this.pos];
    if (c !== undefined && /[A-Za-z]/.test(c)) {
      ++this.pos;
      return c;
    }
    return null;
  }

  /** Whether a number comes next. */
  get atNumber(): boolean {
    this.skipSeparators();
    numberText.lastIndex = this.pos;
    return numberText.test(this.text);
  }

  number(what: string): number {
    this.skipSeparators();
    numberText.lastIndex = this.pos;
    const m = numberText.exec(this.text);
    if (!m) {
      const found = this.text.slice(this.pos, this.pos + 20);
      this.fail(found ? `${what}: “${found}” is not a number` : `${what}: a number is missing`);
    }
    this.pos = numberText.lastIndex;
    const value = Number(m[0]);
    if (!Number.isFinite(value)) this.fail(`${what}: “${m[0]}” is out of range`);
    return value;
  }
}

function parseTransform(text: string, fail: (message: string) => never): Matrix {
  let m = identity;
  const pattern = /\s*,?\s*([A-Za-z]+)\s*\(([^)]*)\)/y;
  let pos = 0;
  while (text.slice(pos).trim() !== '') {
    pattern.lastIndex = pos;
    const found = pattern.exec(text);
    if (!found) fail(`transform “${text.slice(pos, pos + 30).trim()}” is not understood`);
    pos = pattern.lastIndex;
    const [, name, list] = found;
    const reader = new Reader(list, fail);
    const args: number[] = [];
    while (!reader.done) args.push(reader.number(`transform ${name}`));
    const arity = (counts: number[]) => {
      if (!counts.includes(args.length))
        fail(`transform ${name} takes ${counts.join(' or ')} numbers, not ${args.length}`);
    };
    const radians = (degrees: number) => (degrees * Math.PI) / 180;
    let local: Matrix;
    switch (name) {
      case 'matrix':
        arity([6]);
        local = args as unknown as Matrix;
        break;
      case 'translate':
        arity([1, 2]);
        local = [1, 0, 0, 1, args[0], args[1] ?? 0];
        break;
      case 'scale':
        arity([1, 2]);
        local = [args[0], 0, 0, args[1] ?? args[0], 0, 0];
        break;
      case 'rotate': {
        arity([1, 3]);
        const [cos, sin] = [Math.cos(radians(args[0])), Math.sin(radians(args[0]))];
        local = [cos, sin, -sin, cos, 0, 0];
        if (args.length === 3) {
          const [cx, cy] = [args[1], args[2]];
          local = multiply(multiply([1, 0, 0, 1, cx, cy], local), [1, 0, 0, 1, -cx, -cy]);
        }
        break;
      }
      case 'skewX':
        arity([1]);
        local = [1, 0, Math.tan(radians(args[0])), 1, 0, 0];
        break;
      case 'skewY':
        arity([1]);
        local = [1, Math.tan(radians(args[0])), 0, 1, 0, 0];
        break;
      default:
        fail(`transform ${name}() is not one of matrix, translate, scale, rotate, skewX, skewY`);
    }
    m = multiply(m, local);
  }
  return m;
}

/** A length attribute in user units (px or none); absent is 0. */
function length(
  attributes: Map<string, string>,
  name: string,
  tag: string,
  fail: (message: string) => never,
): number {
  const text = attributes.get(name)?.trim();
  if (text === undefined || text === '') return 0;
  const m = /^([-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?)(px)?$/.exec(text);
  if (!m) {
    fail(
      /^[-+]?[\d.]/.test(text)
        ? `<${tag}> ${name}="${text.slice(0, 20)}": only plain numbers or px are read, not other units`
        : `<${tag}> ${name}="${text.slice(0, 20)}" is not a number`,
    );
  }
  const value = Number(m[1]);
  if (!Number.isFinite(value)) fail(`<${tag}> ${name}="${text.slice(0, 20)}" is out of range`);
  return value;
}

/** The vertices of a path's data, in user units. */
function pathVertices(d: string, fail: (message: string) => never): number[] {
  const reader = new Reader(d, fail);
  const out: number[] = [];
  let x = 0;
  let y = 0;
  let startX = 0;
  let startY = 0;
  let command: string | null = null;
  while (!reader.done) {
    const next = reader.command();
    if (next !== null) command = next;
    else if (command === null) fail('path data must start with M or m');
    else if (command === 'Z' || command === 'z') fail('path data: a number after Z');
    const c = command;
    const relative = c === c.toLowerCase();
    switch (c.toUpperCase()) {
      case 'M':
      case 'L': {
        const nx = reader.number(`path ${c}`);
        const ny = reader.number(`path ${c}`);
        x = relative ? x + nx : nx;
        y = relative ? y + ny : ny;
        if (c.toUpperCase() === 'M' && next !== null) [startX, startY] = [x, y];
        // Pairs after a move are lines.
        if (c === 'M') command = 'L';
        if (c === 'm') command = 'l';
        break;
      }
      case 'H': {
        const v = reader.number(`path ${c}`);
        x = relative ? x + v : v;
        break;
      }
      case 'V': {
        const v = reader.number(`path ${c}`);
        y = relative ? y + v : v;
        break;
      }
      case 'Z':
        [x, y] = [startX, startY];
        continue;
      default:
        fail(
          `path command “${c}” (a curve or arc) is not read: only straight segments, M, L, H, V and Z, absolute or relative`,
        );
    }
    out.push(x, y);
  }
  return out;
}

function listVertices(text: string, tag: string, fail: (message: string) => never): number[] {
  const reader = new Reader(text, fail);
  const out: number[] = [];
  while (!reader.done) out.push(reader.number(`<${tag}> points`));
  if (out.length % 2 !== 0) fail(`<${tag}> points: an odd count of numbers (${out.length})`);
  return out;
}

interface Shape {
  tag: string;
  line: number;
  /** User-unit coordinates, flat. */
  xy: number[];
  matrix: Matrix;
}

/** Reads an SVG's points (see the top of this file) and passes each to `push`, in document
 * order. Returns a note on what was read, for the import message. */
export function readSvgPoints(file: string, text: string, push: PushPoint): string {
  let line = 1;
  let counted = 0;
  const lineAt = (offset: number) => {
    for (let k = text.indexOf('\n', counted); k !== -1 && k < offset; k = text.indexOf('\n', k + 1))
      ++line;
    counted = Math.max(counted, offset);
    return line;
  };
  let failLine: number | null = null;
  const fail: (message: string) => never = (message) => {
    throw new FileFormatError(file, failLine, message);
  };

  const open: { tag: string; matrix: Matrix; undrawn: boolean }[] = [];
  const found: Shape[] = [];
  const ignored = new Map<string, number>();
  let sawSvg = false;
  for (let at = text.indexOf('<'); at !== -1; at = text.indexOf('<', at)) {
    failLine = lineAt(at);
    markup.lastIndex = at;
    const m = markup.exec(text);
    if (!m) fail(`markup “${text.slice(at, at + 30)}” is not well formed`);
    at = markup.lastIndex;
    const [, closing, opening, attributeText, selfClosing] = m;
    if (closing !== undefined) {
      const top = open.pop();
      if (!top || top.tag !== closing.toLowerCase())
        fail(`</${closing}> closes ${top ? `<${top.tag}>` : 'nothing'}`);
      continue;
    }
    if (opening === undefined) continue; // a comment, CDATA, a declaration
    const tag = opening.toLowerCase();
    if (!sawSvg && tag !== 'svg') {
      fail(`this is <${tag}> markup, not SVG (an SVG file starts with <svg>) nor a point list`);
    }
    sawSvg = true;
    const attributes = new Map<string, string>();
    for (const a of attributeText.matchAll(attributePattern))
      attributes.set(a[1].toLowerCase(), decodeEntities(a[2] ?? a[3]));
    const parent = open[open.length - 1];
    const hidden = (parent?.undrawn ?? false) || undrawn.has(tag);
    const transform = attributes.get('transform');
    const matrix = multiply(
      parent?.matrix ?? identity,
      transform ? parseTransform(transform, fail) : identity,
    );
    if (!selfClosing) open.push({ tag, matrix, undrawn: hidden });
    if (hidden) continue;
    let xy: number[] | null = null;
    if (dots.has(tag)) {
      xy = [length(attributes, 'cx', tag, fail), length(attributes, 'cy', tag, fail)];
    } else if (tag === 'path') {
      xy = pathVertices(attributes.get('d') ?? '', fail);
    } else if (tag === 'polyline' || tag === 'polygon') {
      xy = listVertices(attributes.get('points') ?? '', tag, fail);
    } else if (tag === 'line') {
      xy = ['x1', 'y1', 'x2', 'y2'].map((name) => length(attributes, name, tag, fail));
    } else if (!['svg', 'g', 'a', 'title', 'desc', 'style'].includes(tag)) {
      ignored.set(tag, (ignored.get(tag) ?? 0) + 1);
    }
    if (xy) found.push({ tag, line: failLine, xy, matrix });
  }
  failLine = null;
  if (!sawSvg) fail('not SVG: it holds no <svg> element');
  if (open.length > 0) fail(`the file ends inside <${open[open.length - 1].tag}>`);

  const circles = found.filter((s) => dots.has(s.tag));
  const read = circles.length > 0 ? circles : found.filter((s) => strokes.has(s.tag));
  if (read.length === 0) {
    fail(
      'holds no <circle>, <ellipse>, <path>, <polyline>, <polygon> or <line> to take points from',
    );
  }
  for (const shape of read) {
    const [a, b, c, d, e, f] = shape.matrix;
    const axisAligned = b === 0 && c === 0;
    for (let k = 0; k < shape.xy.length; k += 2) {
      const [x, y] = [shape.xy[k], shape.xy[k + 1]];
      // Axis-aligned maps add no zero terms, so the export's scale(1 -1) undone by turning
      // y up gives back each coordinate bit for bit, signed zeros too.
      const tx = axisAligned ? (e === 0 ? a * x : a * x + e) : a * x + c * y + e;
      const ty = axisAligned ? (f === 0 ? d * y : d * y + f) : b * x + d * y + f;
      push(shape.line, tx, -ty);
    }
  }
  const skipped = new Map(ignored);
  if (circles.length > 0)
    for (const s of found)
      if (strokes.has(s.tag)) skipped.set(s.tag, (skipped.get(s.tag) ?? 0) + 1);
  const list = [...skipped].map(([tag, n]) => `${n} <${tag}>`).join(', ');
  const source = circles.length > 0 ? 'the centres of its circles' : 'the vertices of its lines';
  return list ? `${source}; not read: ${list}` : source;
}
