// Files that hold a drawing together with its ground truth (docs/formats.md): one JSON
// file ("recurve-case"), or the pair `recurve eval --truth NAME.gt NAME.xy` reads, the
// points as .xy and the truth edges as `i j` lines of 0-based point indices.
import { coordinateLimit, pointLimit } from '../core/limits';
import { FileFormatError, parsePointFile } from './files';

/** A drawing with its ground truth. */
export interface CaseFile {
  name: string;
  xy: Float64Array;
  /** Flat pairs [i0, j0, ...] of point indices, i < j. */
  truth: Uint32Array;
}

export const caseFormat = 'recurve-case';
export const caseVersion = 1;
/** Extensions of truth-edge files (the CLI's dataset writes .gt). */
export const truthExtensions = ['.gt', '.edges'];
/** The core's limit on edges read from text. */
export const maxTruthEdges = 12_000_000;

const extensionOf = (name: string) => {
  const dot = name.lastIndexOf('.');
  return dot < 0 ? '' : name.slice(dot).toLowerCase();
};

export const isTruthFile = (name: string) => truthExtensions.includes(extensionOf(name));
export const isCaseFile = (name: string) => extensionOf(name) === '.json';

/** A file name without folders and extension, as the CLI names a case. */
export function caseName(file: string): string {
  const base = file.slice(Math.max(file.lastIndexOf('/'), file.lastIndexOf('\\')) + 1);
  const dot = base.lastIndexOf('.');
  return dot > 0 ? base.slice(0, dot) : base;
}

/** The truth as sorted pairs i < j. */
function normalisedPairs(truth: Uint32Array): [number, number][] {
  const pairs: [number, number][] = [];
  for (let k = 0; k + 1 < truth.length; k += 2) {
    const a = truth[k];
    const b = truth[k + 1];
    pairs.push(a < b ? [a, b] : [b, a]);
  }
  return pairs.sort((p, q) => p[0] - q[0] || p[1] - q[1]);
}

export function exportCaseJSON(c: CaseFile): string {
  const points: [number, number][] = [];
  for (let i = 0; i < c.xy.length; i += 2) points.push([c.xy[i], c.xy[i + 1]]);
  return (
    JSON.stringify(
      {
        format: caseFormat,
        version: caseVersion,
        name: c.name,
        points,
        truth: normalisedPairs(c.truth),
      },
      null,
      1,
    ) + '\n'
  );
}

/** The truth as the CLI's edge file: `i j` per line, 0-based, i < j, sorted. */
export function exportTruthEdges(truth: Uint32Array): string {
  const lines = ['# i j: ground-truth edges, 0-based indices into the .xy points (Recurve)'];
  for (const [a, b] of normalisedPairs(truth)) lines.push(`${a} ${b}`);
  return lines.join('\n') + '\n';
}

/** Checks one truth edge against the point count; returns it as i < j. */
export function checkEdge(
  file: string,
  line: number | null,
  where: string,
  a: number,
  b: number,
  points: number,
): [number, number] {
  const isIndex = (v: number) => Number.isInteger(v) && v >= 0 && v <= 0xffffffff;
  if (!isIndex(a) || !isIndex(b) || a === b) {
    throw new FileFormatError(
      file,
      line,
      `${where}expected an edge \`i j\` of two different non-negative integers`,
    );
  }
  if (a >= points || b >= points) {
    throw new FileFormatError(
      file,
      line,
      `${where}edge ${a} ${b} names point ${Math.max(a, b)}, but there are ${points} points`,
    );
  }
  return a < b ? [a, b] : [b, a];
}

/** Parses a truth-edge file as the CLI does (`#` lines and blank lines skipped, fields
 * split by whitespace or a comma) and checks it against the points. */
export function parseTruthFile(file: string, text: string, points: number): Uint32Array {
  const out: number[] = [];
  const lines = text.replace(/^\uFEFF/, '').split(/\r\n|\n|\r/);
  lines.forEach((raw, k) => {
    const t = raw.trim();
    if (t === '' || t.startsWith('#')) return;
    const fields = t.split(/[\s,]+/);
    const numbers = fields.map((f) => (/^\d+$/.test(f) ? Number(f) : Number.NaN));
    if (fields.length !== 2) {
      throw new FileFormatError(
        file,
        k + 1,
        `expected an edge \`i j\`, found ${fields.length} fields`,
      );
    }
    if (out.length / 2 >= maxTruthEdges) {
      throw new FileFormatError(file, k + 1, `more than ${maxTruthEdges} edges, the limit`);
    }
    out.push(...checkEdge(file, k + 1, '', numbers[0], numbers[1], points));
  });
  return Uint32Array.from(out);
}

/** A JSON file's "points": a non-empty array of [x, y], flat; every problem names the
 * entry. */
export function parsePointArray(file: string, points: unknown): Float64Array {
  if (!Array.isArray(points) || points.length === 0) {
    throw new FileFormatError(file, null, '"points" must be a non-empty array of [x, y]');
  }
  if (points.length > pointLimit) {
    throw new FileFormatError(
      file,
      null,
      `"points" holds ${points.length.toLocaleString('en-US')} points, more than the ${pointLimit.toLocaleString('en-US')} the core takes`,
    );
  }
  const xy = new Float64Array(2 * points.length);
  points.forEach((p: unknown, i) => {
    const [x, y] = Array.isArray(p) && p.length === 2 ? (p as unknown[]) : [];
    if (typeof x !== 'number' || typeof y !== 'number') {
      throw new FileFormatError(file, null, `points[${i}] must be [x, y], two numbers`);
    }
    if (!(Math.abs(x) <= coordinateLimit && Math.abs(y) <= coordinateLimit)) {
      throw new FileFormatError(
        file,
        null,
        `points[${i}] (${x}, ${y}) lies beyond ±${coordinateLimit}, the largest coordinate the core accepts`,
      );
    }
    xy[2 * i] = x;
    xy[2 * i + 1] = y;
  });
  return xy;
}

/** Parses a "recurve-case" JSON file; every problem names the field and entry. */
export function parseCaseJSON(file: string, text: string): CaseFile {
  let data: unknown;
  try {
    data = JSON.parse(text);
  } catch (error) {
    throw new FileFormatError(file, null, `not JSON: ${(error as Error).message}`);
  }
  const record = (typeof data === 'object' && data !== null ? data : {}) as Record<string, unknown>;
  if (record.format !== caseFormat) {
    throw new FileFormatError(
      file,
      null,
      `not a Recurve case file (expected "format": "${caseFormat}")`,
    );
  }
  if (record.version !== caseVersion) {
    throw new FileFormatError(
      file,
      null,
      `case file version ${String(record.version)} is not ${caseVersion}`,
    );
  }
  const { points, truth } = record;
  const xy = parsePointArray(file, points);
  if (!Array.isArray(truth))
    throw new FileFormatError(file, null, '"truth" must be an array of [i, j]');
  if (truth.length > maxTruthEdges) {
    throw new FileFormatError(file, null, `more than ${maxTruthEdges} truth edges, the limit`);
  }
  const flat = new Uint32Array(2 * truth.length);
  truth.forEach((e: unknown, k) => {
    const [a, b] = Array.isArray(e) && e.length === 2 ? (e as unknown[]) : [];
    const pair = checkEdge(file, null, `truth[${k}]: `, a as number, b as number, xy.length / 2);
    flat[2 * k] = pair[0];
    flat[2 * k + 1] = pair[1];
  });
  const name =
    typeof record.name === 'string' && record.name.trim()
      ? record.name.slice(0, 200)
      : caseName(file);
  return { name, xy, truth: flat };
}

/** Reads an .xy (or other point file) and its truth-edge file as one case. */
export function parseCasePair(
  pointsFile: { name: string; text: string },
  truthFile: { name: string; text: string },
): CaseFile {
  const { xy } = parsePointFile(pointsFile.name, pointsFile.text);
  const truth = parseTruthFile(truthFile.name, truthFile.text, xy.length / 2);
  return { name: caseName(pointsFile.name), xy, truth };
}
