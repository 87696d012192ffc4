// How much of the sampling order survives the noise, per noise level of a dataset: for
// each noisy case, the noise-to-spacing ratio k = σ / h (σ from the case's noise and its
// bounding diagonal, h from its truth edges, whose squared length averages h² + 4σ²), and
// the edge F1 of ordering samples with that ratio along the exact curve they came from
// (a long circle, with the same gaussian noise: an estimator that knows the curve and
// only has to order the samples along it). No reconstruction is involved.
// Usage: node tests/bench/order-ceiling.mjs <dataset dir from `recurve dataset`>
import fs from 'node:fs';
import path from 'node:path';
import { seededRandom } from '../../web/src/core/random.js';
import { readNumberRows } from './numberFile.mjs';

/** Edge F1 of ordering n samples of a unit circle, spaced h, with noise k·h, by angle. */
function orderF1(k, n = 2000, trials = 4) {
  let sum = 0;
  for (let trial = 0; trial < trials; ++trial) {
    const random = seededRandom(trial + 1);
    const gaussian = () =>
      Math.sqrt(-2 * Math.log(1 - random())) * Math.cos(2 * Math.PI * random());
    const h = (2 * Math.PI) / n;
    const byAngle = Array.from({ length: n }, (_, i) => {
      const x = Math.cos(i * h) + k * h * gaussian();
      const y = Math.sin(i * h) + k * h * gaussian();
      return { angle: Math.atan2(y, x), i };
    }).sort((p, q) => p.angle - q.angle);
    let kept = 0;
    for (let j = 0; j < n; ++j) {
      const d = Math.abs(byAngle[j].i - byAngle[(j + 1) % n].i);
      if (d === 1 || d === n - 1) ++kept;
    }
    sum += kept / n;
  }
  return sum / trials;
}

const numbers = readNumberRows;

const dir = process.argv[2];
if (!dir) throw new Error('usage: node tests/bench/order-ceiling.mjs <dataset dir>');
const index = JSON.parse(fs.readFileSync(path.join(dir, 'index.json'), 'utf8'));
/** Per noisy case: its noise, σ and the spacing estimate from its own truth edges. */
const cases = [];
for (const c of index.cases) {
  if (!(c.noise > 0)) continue;
  const points = numbers(path.join(dir, `${c.name}.xy`));
  const edges = numbers(path.join(dir, `${c.name}.gt`));
  const xs = points.map((p) => p[0]);
  const ys = points.map((p) => p[1]);
  const diagonal = Math.hypot(Math.max(...xs) - Math.min(...xs), Math.max(...ys) - Math.min(...ys));
  const sigma = c.noise * diagonal;
  let meanSquare = 0;
  for (const [a, b] of edges)
    meanSquare += (points[a][0] - points[b][0]) ** 2 + (points[a][1] - points[b][1]) ** 2;
  meanSquare /= edges.length;
  const h = Math.sqrt(Math.max(meanSquare - 4 * sigma * sigma, 0));
  cases.push({ noise: c.noise, family: `${c.shape}/${c.sampling}`, sigma, h });
}
// The least noisy case of each shape and sampling gives its spacing.
const spacing = new Map();
for (const c of [...cases].sort((p, q) => q.noise - p.noise)) spacing.set(c.family, c.h);
const levels = new Map();
for (const c of cases) {
  const k = c.sigma / spacing.get(c.family);
  const list = levels.get(c.noise) ?? [];
  list.push({ k, f1: orderF1(Math.round(k * 100) / 100) });
  levels.set(c.noise, list);
}
console.log(
  '| noise (of the diagonal) | cases | σ / spacing | F1 of ordering along the exact curve |',
);
console.log('|---:|---:|---|---:|');
let all = 0;
let count = 0;
for (const [noise, list] of [...levels].sort((p, q) => p[0] - q[0])) {
  const ks = list.map((r) => r.k);
  const f1 = list.reduce((s, r) => s + r.f1, 0) / list.length;
  all += f1 * list.length;
  count += list.length;
  console.log(
    `| ${noise} | ${list.length} | ${Math.min(...ks).toFixed(2)}–${Math.max(...ks).toFixed(2)} | ${f1.toFixed(3)} |`,
  );
}
console.log(`| all | ${count} | | ${(all / count).toFixed(3)} |`);
