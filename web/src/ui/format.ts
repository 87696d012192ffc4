// Text shown in the status bar.
import type { Stats } from '../core/types';

export function plural(count: number, one: string, many = `${one}s`): string {
  return `${count.toLocaleString('en')} ${count === 1 ? one : many}`;
}

export function formatMilliseconds(ms: number): string {
  if (ms < 10) return `${ms.toFixed(1)} ms`;
  if (ms < 10_000) return `${Math.round(ms)} ms`;
  return `${(ms / 1000).toFixed(1)} s`;
}

/** e.g. "120 points · 120 edges · 1 curve · 0.4 ms" */
export function formatStats(stats: Stats): string {
  return [
    plural(stats.points, 'point'),
    plural(stats.edges, 'edge'),
    plural(stats.curves, 'curve'),
    formatMilliseconds(stats.milliseconds),
  ].join(' · ');
}

/** How a result compares with an example's ground truth. */
export function compareWithTruth(edges: Uint32Array, truth: Uint32Array): string {
  const keys = new Set<number>();
  // Pairs (i < j) packed into one number; exact for up to 2^26 points.
  const pack = (a: number, b: number) => (a < b ? a * 67_108_864 + b : b * 67_108_864 + a);
  for (let k = 0; k < truth.length; k += 2) keys.add(pack(truth[k], truth[k + 1]));
  let found = 0;
  for (let k = 0; k < edges.length; k += 2) if (keys.has(pack(edges[k], edges[k + 1]))) ++found;
  const extra = edges.length / 2 - found;
  if (found === keys.size && extra === 0) return 'matches the ground truth';
  return `${found.toLocaleString('en')} of ${plural(keys.size, 'true edge')} found, ${plural(extra, 'extra edge')}`;
}
