// Curves as JSON, one format for the app and the CLI (docs/formats.md): what
// `recurve reconstruct --format json` writes (edges as [i, j] pairs of point indices,
// polylines with `closed` and `indices`, outliers, stats, warnings) and what the app's
// "Curves (JSON)" export writes, which is the same with the points, the algorithm and
// its parameters added. The CLI's file holds no points: it opens in the app together with
// the point file it was made from. Either opens as a case, the curves' edges as the truth,
// so the score says how the app's reconstruction compares with them.
import type { Reconstruction } from '../core/types';
import {
  caseFormat,
  caseName,
  checkEdge,
  maxTruthEdges,
  parseCaseJSON,
  parsePointArray,
  type CaseFile,
} from './caseFiles';
import { FileFormatError, parsePointFile } from './files';

export const curvesFormat = 'recurve-curves';
export const curvesVersion = 1;

export interface CurveExport {
  algorithm: string;
  params: Record<string, number>;
}

/** The drawing's curves in the CLI's JSON form, with the points and the options added. */
export function exportCurvesJSON(
  xy: Float64Array,
  r: Reconstruction | null,
  meta: CurveExport,
): string {
  const points: [number, number][] = [];
  for (let i = 0; i < xy.length; i += 2) points.push([xy[i], xy[i + 1]]);
  const edges: [number, number][] = [];
  for (let k = 0; r && k < r.edges.length; k += 2) edges.push([r.edges[k], r.edges[k + 1]]);
  return JSON.stringify(
    {
      format: curvesFormat,
      version: curvesVersion,
      algorithm: meta.algorithm,
      params: meta.params,
      points,
      edges,
      polylines: (r?.polylines ?? []).map((p) => ({
        closed: p.closed,
        indices: Array.from(p.indices),
        points: Array.from(p.indices, (i) => [xy[2 * i], xy[2 * i + 1]]),
      })),
      outliers: Array.from(r?.outliers ?? []),
      stats: r?.stats ?? null,
      warnings: r?.warnings ?? [],
    },
    null,
    1,
  );
}

function parseJSON(file: string, text: string): Record<string, unknown> {
  let data: unknown;
  try {
    data = JSON.parse(text.replace(/^\uFEFF/, ''));
  } catch (error) {
    throw new FileFormatError(file, null, `not JSON: ${(error as Error).message}`);
  }
  if (typeof data !== 'object' || data === null || Array.isArray(data)) {
    throw new FileFormatError(file, null, 'not a JSON object');
  }
  return data as Record<string, unknown>;
}

/** Whether a record looks like curves (the CLI's result has no "format"). */
function isCurves(record: Record<string, unknown>): boolean {
  return record.format === curvesFormat || (record.format === undefined && 'polylines' in record);
}

/** The curves' edges over `points` points: "edges" when the file has them, else those of
 * the polylines (an app export from before it wrote "edges"). */
function curveEdges(file: string, record: Record<string, unknown>, points: number): Uint32Array {
  const { edges, polylines } = record;
  if (!Array.isArray(polylines)) {
    throw new FileFormatError(file, null, '"polylines" must be an array of {closed, indices}');
  }
  const pairs: [number, number][] = [];
  polylines.forEach((line: unknown, k) => {
    const { closed, indices } = (typeof line === 'object' && line !== null ? line : {}) as Record<
      string,
      unknown
    >;
    if (typeof closed !== 'boolean' || !Array.isArray(indices)) {
      throw new FileFormatError(
        file,
        null,
        `polylines[${k}] must be {closed, indices}: a boolean and an array of point indices`,
      );
    }
    indices.forEach((i: unknown, j) => {
      if (!Number.isInteger(i) || (i as number) < 0 || (i as number) >= points) {
        throw new FileFormatError(
          file,
          null,
          `polylines[${k}].indices[${j}]: ${String(i)} is not the index of one of the ${points} points`,
        );
      }
    });
    if (edges !== undefined) return;
    const chain = indices as number[];
    for (let j = 0; j + 1 < chain.length; ++j) pairs.push([chain[j], chain[j + 1]]);
    if (closed && chain.length > 2) pairs.push([chain[chain.length - 1], chain[0]]);
  });
  const list = edges === undefined ? pairs : edges;
  if (!Array.isArray(list))
    throw new FileFormatError(file, null, '"edges" must be an array of [i, j]');
  if (list.length > maxTruthEdges) {
    throw new FileFormatError(file, null, `more than ${maxTruthEdges} edges, the limit`);
  }
  const flat = new Uint32Array(2 * list.length);
  list.forEach((e: unknown, k) => {
    const [a, b] = Array.isArray(e) && e.length === 2 ? (e as unknown[]) : [];
    const pair = checkEdge(file, null, `edges[${k}]: `, a as number, b as number, points);
    flat[2 * k] = pair[0];
    flat[2 * k + 1] = pair[1];
  });
  return flat;
}

/** Checks the curves' own count of points, when they have one, against the points. */
function checkPointCount(
  file: string,
  record: Record<string, unknown>,
  points: number,
  source: string,
) {
  const stats = record.stats as { points?: unknown } | null | undefined;
  if (typeof stats?.points === 'number' && stats.points !== points) {
    throw new FileFormatError(
      file,
      null,
      `the curves were reconstructed from ${stats.points} points, but ${source} holds ${points}`,
    );
  }
}

/** Parses a curves file that holds its points (the app's export); the CLI's, which does
 * not, is refused with what to do instead. */
export function parseCurvesJSON(file: string, text: string): CaseFile {
  const record = parseJSONFile(file, text);
  if (!('points' in record)) {
    throw new FileFormatError(
      file,
      null,
      'holds curves over point indices but not the points (as `recurve reconstruct --format json` writes them): import it together with the point file they were reconstructed from',
    );
  }
  const xy = parsePointArray(file, record.points);
  checkPointCount(file, record, xy.length / 2, 'its "points"');
  return { name: caseName(file), xy, truth: curveEdges(file, record, xy.length / 2) };
}

/** Parses the CLI's curves (or the app's) over the points of a point file. */
export function parseCurvesPair(
  pointsFile: { name: string; text: string },
  curvesFile: { name: string; text: string },
): CaseFile {
  const record = parseJSONFile(curvesFile.name, curvesFile.text);
  const { xy } = parsePointFile(pointsFile.name, pointsFile.text);
  const points = xy.length / 2;
  checkPointCount(curvesFile.name, record, points, pointsFile.name);
  return {
    name: caseName(pointsFile.name),
    xy,
    truth: curveEdges(curvesFile.name, record, points),
  };
}

function parseJSONFile(file: string, text: string): Record<string, unknown> {
  const record = parseJSON(file, text);
  if (!isCurves(record)) {
    throw new FileFormatError(
      file,
      null,
      `not curves: neither "format": "${curvesFormat}" nor the "polylines" of \`recurve reconstruct --format json\``,
    );
  }
  if (record.format === curvesFormat && record.version !== curvesVersion) {
    throw new FileFormatError(
      file,
      null,
      `curves file version ${String(record.version)} is not ${curvesVersion}`,
    );
  }
  return record;
}

/** Parses a JSON file the app opens on its own: a case, or curves with their points. */
export function parseJSONDrawing(file: string, text: string): CaseFile {
  const record = parseJSON(file, text);
  if (record.format === caseFormat || !isCurves(record)) return parseCaseJSON(file, text);
  return parseCurvesJSON(file, text);
}
