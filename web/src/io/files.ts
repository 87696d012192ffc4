// Point files in and out. Import: .xy/.txt (x y per line, under an optional header line
// such as "x y"), .csv with or without a header, .p2d (optional count line, then x y),
// the `N 2 0 0` header format with `index x y` lines, and SVG (svgPoints.ts), recognised
// by its extension or by markup where numbers should be, and the app's PNG export by the
// points it carries (pngPoints.ts). Export: .xy (curves as JSON: curveFiles.ts; SVG: the
// core's writer). Every import error names the file and line.
import { coordinateLimit, pointLimit } from '../core/limits';
import { FileFormatError } from './fileFormatError';
import { isPng, pointsText } from './pngPoints';
import { readSvgPoints } from './svgPoints';

export { FileFormatError };

/** Files above this size are refused before they are read. */
export const maxFileBytes = 32 * 1024 * 1024;

const megabytes = (bytes: number) => `${(bytes / 1024 / 1024).toFixed(1)} MB`;

/** Throws a FileFormatError for a file over the import cap (call before reading it). */
export function checkFileSize(file: string, bytes: number): void {
  if (bytes > maxFileBytes) {
    throw new FileFormatError(
      file,
      null,
      `${megabytes(bytes)} is over the ${megabytes(maxFileBytes)} import limit`,
    );
  }
}
/** A file's bytes as text, by the rule the CLI follows too (docs/formats.md): UTF-16 when
 * the file starts with its byte order mark (FF FE little-endian, FE FF big-endian), else
 * UTF-8, a UTF-8 byte order mark dropped. Decoded here rather than by Blob.text(), which
 * sniffs UTF-16 in some browsers and not in others. */
export function decodeText(bytes: Uint8Array): string {
  const label =
    bytes[0] === 0xff && bytes[1] === 0xfe
      ? 'utf-16le'
      : bytes[0] === 0xfe && bytes[1] === 0xff
        ? 'utf-16be'
        : 'utf-8';
  return new TextDecoder(label).decode(bytes);
}

/** Parses a point file's bytes: the points a PNG export carries, else its text. */
export function parsePointBytes(file: string, bytes: Uint8Array): ParsedFile {
  if (!isPng(bytes)) return parsePointFile(file, decodeText(bytes));
  return { ...parsePointFile(file, pointsText(file, bytes)), note: 'the points the PNG carries' };
}

/** A picked or dropped file's text (see decodeText). */
export async function readFileText(file: Blob): Promise<string> {
  return decodeText(new Uint8Array(await file.arrayBuffer()));
}

export const importExtensions = ['.xy', '.txt', '.csv', '.p2d', '.node', '.pts', '.svg', '.png'];

export type PointFormat = 'xy' | 'csv' | 'p2d' | 'indexed' | 'svg';

export interface ParsedFile {
  xy: Float64Array;
  format: PointFormat;
  /** Where the points came from, when the format leaves a choice (SVG, PNG). */
  note?: string;
}

const decimal = /^[-+]?(\d+\.?\d*|\.\d+)([eE][-+]?\d+)?$/;

function extensionOf(name: string): string {
  const dot = name.lastIndexOf('.');
  return dot < 0 ? '' : name.slice(dot).toLowerCase();
}

class Lines {
  private readonly text: string;
  private pos = 0;
  number = 0;

  constructor(text: string) {
    this.text = text.charCodeAt(0) === 0xfeff ? text.slice(1) : text;
  }

  /** The next line without its terminator (LF, CRLF or CR), or null at the end. */
  next(): string | null {
    if (this.pos >= this.text.length) return null;
    let end = this.pos;
    const t = this.text;
    while (end < t.length && t.charCodeAt(end) !== 10 && t.charCodeAt(end) !== 13) ++end;
    const line = t.slice(this.pos, end);
    this.pos = end + (t.charCodeAt(end) === 13 && t.charCodeAt(end + 1) === 10 ? 2 : 1);
    ++this.number;
    return line;
  }
}

function isSkippable(line: string): boolean {
  const trimmed = line.trim();
  return trimmed === '' || trimmed.startsWith('#');
}

/** A column name such as x, Y, "x [m]" or point_id: not a number, starts with a letter. */
const columnName = /^"?[A-Za-z_][^"]*"?$/;

/** Spellings of non-finite numbers: values to refuse, never column names. */
const nonFinite = /^[-+]?(nan|inf|infinity)$/i;

/** Whether a first line names columns instead of holding values. */
function isHeader(cells: string[]): boolean {
  const named = cells.filter((c) => c !== '');
  return named.length > 0 && named.every((c) => columnName.test(c) && !nonFinite.test(c));
}

/** Checks that text looks like text (a binary file has NUL or many control bytes). */
function checkText(file: string, text: string): void {
  const sample = text.slice(0, 4096);
  let control = 0;
  for (let i = 0; i < sample.length; ++i) {
    const c = sample.charCodeAt(i);
    if (c === 0)
      throw new FileFormatError(file, null, 'this is a binary file, not a text point list');
    if (c < 32 && c !== 9 && c !== 10 && c !== 13) ++control;
    if (c === 0xfffd) ++control;
  }
  if (control > sample.length / 20) {
    throw new FileFormatError(file, null, 'this is a binary file, not a text point list');
  }
}

class Builder {
  private data = new Float64Array(1024);
  count = 0;

  /** Adds a point read from `line`; one the core would refuse stops the import here, so
   * nothing past its limits ever replaces the drawing. */
  push(file: string, line: number, x: number, y: number): void {
    if (!(Math.abs(x) <= coordinateLimit && Math.abs(y) <= coordinateLimit)) {
      throw new FileFormatError(
        file,
        line,
        `point ${this.count} (${x}, ${y}) lies beyond ±${coordinateLimit}, the largest coordinate the core accepts`,
      );
    }
    // Checked while reading, so a file over the limit is refused before it replaces the
    // drawing, not after, when the core refuses it.
    if (this.count === pointLimit) {
      throw new FileFormatError(
        file,
        line,
        `more than ${pointLimit.toLocaleString('en-US')} points, the most the core takes`,
      );
    }
    if (2 * this.count + 2 > this.data.length) {
      const grown = new Float64Array(this.data.length * 2);
      grown.set(this.data);
      this.data = grown;
    }
    this.data[2 * this.count] = x;
    this.data[2 * this.count + 1] = y;
    ++this.count;
  }

  result(): Float64Array {
    return this.data.slice(0, 2 * this.count);
  }
}

function number(file: string, line: number, token: string, what: string): number {
  if (!decimal.test(token)) {
    throw new FileFormatError(file, line, `${what} “${token.slice(0, 30)}” is not a number`);
  }
  const value = Number(token);
  if (!Number.isFinite(value)) {
    throw new FileFormatError(file, line, `${what} “${token.slice(0, 30)}” is out of range`);
  }
  return value;
}

function tokens(line: string): string[] {
  return line.trim().split(/[\s,;]+/);
}

function parseIndexed(file: string, lines: Lines, header: string[]): Float64Array {
  const headerLine = lines.number;
  const n = number(file, headerLine, header[0], 'the point count');
  const attributes = number(file, headerLine, header[2], 'the attribute count');
  const markers = number(file, headerLine, header[3], 'the marker flag');
  if (!Number.isInteger(n) || n < 0) throw new FileFormatError(file, headerLine, 'bad point count');
  const out = new Builder();
  const columns = 3 + attributes + (markers ? 1 : 0);
  for (let line = lines.next(); line !== null; line = lines.next()) {
    if (isSkippable(line)) continue;
    if (out.count === n) {
      throw new FileFormatError(
        file,
        lines.number,
        `more than the ${n} points the header announces`,
      );
    }
    const t = tokens(line);
    if (t.length !== columns) {
      throw new FileFormatError(
        file,
        lines.number,
        `expected ${columns} values (index x y…), found ${t.length}`,
      );
    }
    number(file, lines.number, t[0], 'the index');
    out.push(
      file,
      lines.number,
      number(file, lines.number, t[1], 'x'),
      number(file, lines.number, t[2], 'y'),
    );
  }
  if (out.count !== n) {
    throw new FileFormatError(
      file,
      lines.number,
      `the header announces ${n} points but the file has ${out.count}`,
    );
  }
  return out.result();
}

function parseCsv(file: string, lines: Lines): Float64Array {
  const out = new Builder();
  let xColumn = 0;
  let yColumn = 1;
  let first = true;
  for (let line = lines.next(); line !== null; line = lines.next()) {
    if (isSkippable(line)) continue;
    const cells = line.split(/[,;\t]/).map((c) => c.trim().replace(/^"(.*)"$/, '$1'));
    if (first) {
      first = false;
      if (isHeader(cells)) {
        // A header: use columns named x and y if present, else the first two.
        const names = cells.map((c) => c.toLowerCase());
        if (names.includes('x') && names.includes('y')) {
          xColumn = names.indexOf('x');
          yColumn = names.indexOf('y');
        }
        continue;
      }
    }
    if (cells.length <= Math.max(xColumn, yColumn)) {
      throw new FileFormatError(
        file,
        lines.number,
        `expected at least ${Math.max(xColumn, yColumn) + 1} columns`,
      );
    }
    out.push(
      file,
      lines.number,
      number(file, lines.number, cells[xColumn], 'x'),
      number(file, lines.number, cells[yColumn], 'y'),
    );
  }
  return out.result();
}

function parsePairs(file: string, lines: Lines, allowCount: boolean): Float64Array {
  const out = new Builder();
  let announced: number | null = null;
  // Before any value: a header line such as "x y" may come, then (.p2d) a count line.
  let mayBeHeader = true;
  let mayBeCount = allowCount;
  for (let line = lines.next(); line !== null; line = lines.next()) {
    if (isSkippable(line)) continue;
    const t = tokens(line);
    if (mayBeHeader && isHeader(t)) {
      mayBeHeader = false;
      continue;
    }
    mayBeHeader = false;
    if (mayBeCount && t.length === 1) {
      announced = number(file, lines.number, t[0], 'the point count');
      mayBeCount = false;
      continue;
    }
    mayBeCount = false;
    if (t.length !== 2) {
      throw new FileFormatError(
        file,
        lines.number,
        `expected two numbers “x y”, found ${t.length} values`,
      );
    }
    out.push(
      file,
      lines.number,
      number(file, lines.number, t[0], 'x'),
      number(file, lines.number, t[1], 'y'),
    );
  }
  if (announced !== null && announced !== out.count) {
    throw new FileFormatError(
      file,
      lines.number,
      `the first line announces ${announced} points but the file has ${out.count}`,
    );
  }
  return out.result();
}

/** Parses a point file's text; the format comes from the extension and the first line. */
export function parsePointFile(file: string, text: string): ParsedFile {
  checkText(file, text);
  const ext = extensionOf(file);
  // The first data line decides between the `N 2 0 0` header format and the others.
  const probe = new Lines(text);
  let firstLine: string | null = null;
  for (let line = probe.next(); line !== null; line = probe.next()) {
    if (!isSkippable(line)) {
      firstLine = line;
      break;
    }
  }
  if (firstLine === null) throw new FileFormatError(file, null, 'the file holds no points');
  if (ext === '.svg' || firstLine.trimStart().startsWith('<')) {
    const out = new Builder();
    const note = readSvgPoints(file, text.replace(/^\uFEFF/, ''), (line, x, y) =>
      out.push(file, line, x, y),
    );
    return { xy: out.result(), format: 'svg', note };
  }
  const head = tokens(firstLine);
  const lines = new Lines(text);
  if (head.length === 4 && head[1] === '2' && head.every((t) => /^\d+$/.test(t))) {
    while (lines.number < probe.number) lines.next();
    return { xy: parseIndexed(file, lines, head), format: 'indexed' };
  }
  let xy: Float64Array;
  let format: PointFormat;
  if (ext === '.csv') {
    xy = parseCsv(file, lines);
    format = 'csv';
  } else if (ext === '.p2d') {
    xy = parsePairs(file, lines, true);
    format = 'p2d';
  } else {
    xy = parsePairs(file, lines, false);
    format = 'xy';
  }
  if (xy.length === 0) throw new FileFormatError(file, null, 'the file holds no points');
  return { xy, format };
}

/** Shortest text that reads back as the same double. */
function num(v: number): string {
  return String(v);
}

export function exportXY(xy: Float64Array): string {
  const lines: string[] = ['# x y (Recurve)'];
  for (let i = 0; i < xy.length; i += 2) lines.push(`${num(xy[i])} ${num(xy[i + 1])}`);
  return lines.join('\n') + '\n';
}
