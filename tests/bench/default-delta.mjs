// Measures which CNCUR δ suits the app as its default: the share of closed and of open
// sample curves reconstructed exactly (edges equal to the ground-truth chain), for each δ.
// Run: node tests/bench/default-delta.mjs  (after .ci/setup.sh built the wasm module)
import { readFileSync } from 'node:fs';
import { seededRandom } from '../../web/src/core/random.js';

// Imported by URL so that checkJs types the module by its declared factory instead of
// type-checking the generated Emscripten code.
const generated = new URL('../../web/src/core/generated/', import.meta.url);
const { default: createRecurveModule } =
  /** @type {{ default: import('../../web/src/core/types.js').ModuleFactory }} */ (
    await import(new URL('recurve.mjs', generated).href)
  );
const core = await createRecurveModule({
  wasmBinary: readFileSync(new URL('recurve.wasm', generated)),
});

// Curves as functions of t in [0, 1].
const closedCurves = {
  circle: (t) => [Math.cos(2 * Math.PI * t), Math.sin(2 * Math.PI * t)],
  ellipse: (t) => [2 * Math.cos(2 * Math.PI * t), 0.8 * Math.sin(2 * Math.PI * t)],
  blob: (t) => {
    const a = 2 * Math.PI * t,
      r = 1 + 0.25 * Math.sin(5 * a);
    return [r * Math.cos(a), r * Math.sin(a)];
  },
};
const openCurves = {
  arc: (t) => [Math.cos(Math.PI * t), Math.sin(Math.PI * t)],
  sine: (t) => [4 * t, 0.5 * Math.sin(4 * Math.PI * t)],
  spiral: (t) => {
    const a = 3 * Math.PI * t,
      r = 0.3 + t;
    return [r * Math.cos(a), r * Math.sin(a)];
  },
  line: (t) => [3 * t, t],
};

// Samples by arc length with spacing varying by ±jitter of the mean (0 = even, as the
// stroke tool lays points; 0.3 roughly like clicking by hand).
function sample(curve, n, closed, jitter, rand) {
  const fine = 4000,
    pts = [],
    len = [0];
  for (let i = 0; i <= fine; ++i) pts.push(curve(i / fine));
  for (let i = 1; i <= fine; ++i)
    len.push(len[i - 1] + Math.hypot(pts[i][0] - pts[i - 1][0], pts[i][1] - pts[i - 1][1]));
  const steps = Array.from({ length: closed ? n : n - 1 }, () => 1 + jitter * (2 * rand() - 1));
  const total = steps.reduce((a, b) => a + b, 0);
  const out = [];
  let s = 0,
    j = 0;
  for (let k = 0; k < n; ++k) {
    const target = (s / total) * len[fine];
    while (j < fine && len[j + 1] < target) ++j;
    const f = (target - len[j]) / Math.max(1e-12, len[j + 1] - len[j]);
    out.push([
      pts[j][0] + f * (pts[j + 1][0] - pts[j][0]),
      pts[j][1] + f * (pts[j + 1][1] - pts[j][1]),
    ]);
    s += steps[k] ?? 0;
  }
  return out;
}

function exact(points, closed, params) {
  const xy = new Float64Array(points.flat());
  const r = core.reconstruct(xy, 'cncur', params);
  const n = points.length;
  if ('error' in r || r.edges.length / 2 !== (closed ? n : n - 1)) return false;
  for (let k = 0; k < r.edges.length; k += 2) {
    const a = r.edges[k],
      b = r.edges[k + 1];
    if (!(b === a + 1 || (closed && a === 0 && b === n - 1))) return false;
  }
  return true;
}

const cases = [];
let seed = 1;
for (const [family, curves] of [
  ['closed', closedCurves],
  ['open', openCurves],
]) {
  for (const [name, curve] of Object.entries(curves)) {
    for (const n of [20, 40, 80, 160, 400]) {
      for (const jitter of [0, 0.15, 0.3, 0.45]) {
        for (let rep = 0; rep < 5; ++rep) {
          const rand = seededRandom(seed++);
          cases.push({
            family,
            name,
            jitter,
            points: sample(curve, n, family === 'closed', jitter, rand),
          });
        }
      }
    }
  }
}

const deltas = [];
for (let d = 1.1; d <= 3.001; d += 0.1) deltas.push(Math.round(d * 100) / 100);
const rows = [['δ', 'closed', 'open', 'closed j=0', 'open j=0', 'closed j=.3', 'open j=.3', 'all']];
const pct = (xs) => `${((100 * xs.filter(Boolean).length) / xs.length).toFixed(1)}%`;
function row(label, params) {
  const res = cases.map((c) => ({ c, ok: exact(c.points, c.family === 'closed', params) }));
  const pick = (f) => res.filter(({ c }) => f(c)).map(({ ok }) => ok);
  return [
    label,
    pct(pick((c) => c.family === 'closed')),
    pct(pick((c) => c.family === 'open')),
    pct(pick((c) => c.family === 'closed' && c.jitter === 0)),
    pct(pick((c) => c.family === 'open' && c.jitter === 0)),
    pct(pick((c) => c.family === 'closed' && c.jitter === 0.3)),
    pct(pick((c) => c.family === 'open' && c.jitter === 0.3)),
    pct(res.map(({ ok }) => ok)),
  ];
}
rows.push(row('off', {}));
for (const d of deltas) rows.push(row(d.toFixed(2), { delta: d }));
console.log(
  `${cases.length} cases (${cases.filter((c) => c.family === 'closed').length} closed, ${cases.filter((c) => c.family === 'open').length} open); jitter = spacing variation`,
);
for (const r of rows) console.log(r.map((x) => String(x).padStart(12)).join(''));
