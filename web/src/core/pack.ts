// Flattening a Reconstruction for postMessage and rebuilding it on the other side.
import type { PackedReconstruction } from './protocol';
import type { Reconstruction } from './types';

export function packReconstruction(
  r: Reconstruction,
  delaunayEdges: Uint32Array | null,
): { packed: PackedReconstruction; transfer: ArrayBuffer[] } {
  const offsets = new Uint32Array(r.polylines.length + 1);
  let total = 0;
  for (let k = 0; k < r.polylines.length; ++k) {
    total += r.polylines[k].indices.length;
    offsets[k + 1] = total;
  }
  const indices = new Uint32Array(total);
  const closed = new Uint8Array(r.polylines.length);
  r.polylines.forEach((line, k) => {
    indices.set(line.indices, offsets[k]);
    closed[k] = line.closed ? 1 : 0;
  });
  const packed: PackedReconstruction = {
    edges: r.edges,
    polylineOffsets: offsets,
    polylineIndices: indices,
    polylineClosed: closed,
    stats: r.stats,
    warnings: r.warnings,
    delaunayEdges,
    graphEdges: r.graphEdges ?? null,
    proxyPoints: r.proxyPoints ?? null,
    proxyEdges: r.proxyEdges ?? null,
    outliers: r.outliers ?? null,
    stages: r.stages ?? null,
  };
  const transfer = [r.edges.buffer, offsets.buffer, indices.buffer, closed.buffer];
  if (r.graphEdges) transfer.push(r.graphEdges.buffer);
  if (r.proxyPoints) transfer.push(r.proxyPoints.buffer);
  if (r.proxyEdges) transfer.push(r.proxyEdges.buffer);
  if (r.outliers) transfer.push(r.outliers.buffer);
  if (delaunayEdges) transfer.push(delaunayEdges.buffer);
  for (const s of r.stages ?? []) transfer.push(s.edges.buffer, s.circles.buffer, s.points.buffer);
  return { packed, transfer: transfer as ArrayBuffer[] };
}

export function unpackReconstruction(p: PackedReconstruction): Reconstruction {
  const polylines = Array.from(p.polylineClosed, (closed, k) => ({
    indices: p.polylineIndices.subarray(p.polylineOffsets[k], p.polylineOffsets[k + 1]),
    closed: closed === 1,
  }));
  const out: Reconstruction = { edges: p.edges, polylines, stats: p.stats, warnings: p.warnings };
  if (p.graphEdges) out.graphEdges = p.graphEdges;
  if (p.proxyPoints && p.proxyEdges) {
    out.proxyPoints = p.proxyPoints;
    out.proxyEdges = p.proxyEdges;
  }
  if (p.outliers) out.outliers = p.outliers;
  if (p.stages) out.stages = p.stages;
  return out;
}
