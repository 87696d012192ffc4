// A Reconstruction and its flat form (FlatReconstruction), both ways. The module returns
// the flat form, and it is what crosses postMessage: the worker flattens its result again
// with its buffers transferred, the client rebuilds it with the same function the engine
// uses on the module's results.
import type { FlatReconstruction, Polyline, Reconstruction } from './types';

/** Polylines in the flat form: offsets[k] to offsets[k + 1] are the indices of line k. */
export type FlatPolylines = Pick<
  FlatReconstruction,
  'polylineOffsets' | 'polylineIndices' | 'polylineClosed'
>;

/** The polylines' flat form, in new arrays. */
export function packPolylines(polylines: readonly Polyline[]): FlatPolylines {
  const offsets = new Uint32Array(polylines.length + 1);
  let total = 0;
  for (let k = 0; k < polylines.length; ++k) {
    total += polylines[k].indices.length;
    offsets[k + 1] = total;
  }
  const indices = new Uint32Array(total);
  const closed = new Uint8Array(polylines.length);
  polylines.forEach((line, k) => {
    indices.set(line.indices, offsets[k]);
    closed[k] = line.closed ? 1 : 0;
  });
  return { polylineOffsets: offsets, polylineIndices: indices, polylineClosed: closed };
}

/** The flat form of `r`, sharing its typed arrays, and the buffers to transfer with it
 * (each once). */
export function packReconstruction(r: Reconstruction): {
  packed: FlatReconstruction;
  transfer: ArrayBuffer[];
} {
  const lines = packPolylines(r.polylines);
  const packed: FlatReconstruction = {
    edges: r.edges,
    ...lines,
    stats: r.stats,
    warnings: r.warnings,
  };
  const transfer = [
    r.edges.buffer,
    lines.polylineOffsets.buffer,
    lines.polylineIndices.buffer,
    lines.polylineClosed.buffer,
  ];
  if (r.graphEdges) {
    packed.graphEdges = r.graphEdges;
    transfer.push(r.graphEdges.buffer);
  }
  if (r.proxyPoints && r.proxyEdges) {
    packed.proxyPoints = r.proxyPoints;
    packed.proxyEdges = r.proxyEdges;
    transfer.push(r.proxyPoints.buffer, r.proxyEdges.buffer);
  }
  if (r.outliers) {
    packed.outliers = r.outliers;
    transfer.push(r.outliers.buffer);
  }
  if (r.stages) {
    packed.stages = r.stages;
    for (const s of r.stages) transfer.push(s.edges.buffer, s.circles.buffer, s.points.buffer);
  }
  return { packed, transfer: transfer as ArrayBuffer[] };
}

/** Splits the flat polyline arrays into one view per polyline (no copies). */
function splitPolylines(flat: FlatReconstruction): Polyline[] {
  const count = flat.polylineClosed.length;
  const out = new Array<Polyline>(count);
  for (let k = 0; k < count; ++k) {
    out[k] = {
      indices: flat.polylineIndices.subarray(flat.polylineOffsets[k], flat.polylineOffsets[k + 1]),
      closed: flat.polylineClosed[k] === 1,
    };
  }
  return out;
}

/** The reconstruction a flat one holds, over the same typed arrays: a module result as the
 * UI sees it (the arrays are the module's own copies), or one that crossed postMessage.
 * A proxy without its edges is dropped. */
export function unpackReconstruction(flat: FlatReconstruction): Reconstruction {
  const out: Reconstruction = {
    edges: flat.edges,
    polylines: splitPolylines(flat),
    stats: { ...flat.stats },
    warnings: [...flat.warnings],
  };
  if (flat.graphEdges instanceof Uint32Array) out.graphEdges = flat.graphEdges;
  if (flat.outliers instanceof Uint32Array) out.outliers = flat.outliers;
  if (flat.proxyPoints instanceof Float64Array && flat.proxyEdges instanceof Uint32Array) {
    out.proxyPoints = flat.proxyPoints;
    out.proxyEdges = flat.proxyEdges;
  }
  if (Array.isArray(flat.stages)) {
    out.stages = flat.stages.map(({ id, caption, edges, circles, points }) => ({
      id,
      caption,
      edges,
      circles,
      points,
    }));
  }
  return out;
}
