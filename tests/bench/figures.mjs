// npm run figures: the pictures in docs/auto.md, drawn from the native CLI's own output
// (reconstruct --format json --stages) on small point sets made here. Each figure has two
// panels: the clean rule's edges before a repair (a named stage) and auto's result, with
// the edges the repair added in red. Usage: node tests/bench/figures.mjs [OUTDIR]
import { execFileSync } from 'node:child_process';
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../..');
const cli = process.env.RECURVE_CLI ?? path.join(root, 'build/native/recurve');
const out = path.resolve(process.argv[2] ?? path.join(root, 'docs/figures'));

const degrees = (d) => (d * Math.PI) / 180;

// Samples along two segments crossing at `angle` degrees, spacings 1 and 0.8, from
// phases 0.5 and 0.3 of a spacing: no sample lies at the crossing.
function segmentsCrossing(angle) {
  const points = [];
  for (let i = -8; i < 8; i++) points.push([i + 0.5, 0]);
  const c = Math.cos(degrees(angle)),
    s = Math.sin(degrees(angle));
  for (let i = -8; i < 8; i++) points.push([0.8 * (i + 0.3) * c, 0.8 * (i + 0.3) * s]);
  return points;
}

function circle(x, y, r, n, phase) {
  return Array.from({ length: n }, (_, i) => {
    const t = (2 * Math.PI * (i + phase)) / n;
    return [x + r * Math.cos(t), y + r * Math.sin(t)];
  });
}

// Two V shapes, the second upside down, whose sampled corners face each other across
// `gap` spacings.
function facingCorners(slope, gap) {
  const points = [];
  for (const [side, angle, spacing] of [
    [1, slope, 1],
    [-1, slope + 4, 0.9],
  ]) {
    const c = Math.cos(degrees(angle)),
      s = Math.sin(degrees(angle));
    for (let i = -6; i <= 6; i++)
      points.push([i * spacing * c, side * (gap / 2 + Math.abs(i) * spacing * s)]);
  }
  return points;
}

const figures = [
  {
    name: 'crossing-between-samples',
    before: 'caps',
    title: 'Two strokes crossing at 70°, no sample at the crossing',
    points: segmentsCrossing(70),
  },
  {
    name: 'crossing-shallow',
    before: 'caps',
    title: 'Two strokes crossing at 30°',
    points: segmentsCrossing(30),
  },
  {
    name: 'crossing-circles',
    before: 'caps',
    title: 'Two overlapping circles of 40 and 36 samples',
    points: [...circle(0, 0, 1, 40, 0.1), ...circle(1, 0.05, 1, 36, 0.37)],
  },
  {
    name: 'crossing-refused-corners',
    before: 'caps',
    title: 'Two sharp corners 0.7 spacings apart: kept, not read as a crossing',
    points: facingCorners(45, 0.7),
  },
];

function run(points) {
  const input = points.map(([x, y]) => `${x} ${y}`).join('\n');
  const text = execFileSync(cli, ['reconstruct', '-', '--format', 'json', '--stages'], {
    input,
    encoding: 'utf8',
  });
  return JSON.parse(text);
}

const key = ([a, b]) => (a < b ? `${a} ${b}` : `${b} ${a}`);

// One panel of `size` pixels: the edges (added ones in red) and the samples.
function panel(points, edges, added, offset, size, caption) {
  const xs = points.map((p) => p[0]),
    ys = points.map((p) => p[1]);
  const minX = Math.min(...xs),
    maxX = Math.max(...xs),
    minY = Math.min(...ys),
    maxY = Math.max(...ys);
  const scale = (size - 40) / Math.max(maxX - minX, maxY - minY);
  const at = ([x, y]) => [
    offset + 20 + (x - minX) * scale,
    20 + (maxY - y) * scale + (size - 40 - (maxY - minY) * scale) / 2,
  ];
  const parts = [];
  for (const e of edges) {
    const [x1, y1] = at(points[e[0]]),
      [x2, y2] = at(points[e[1]]);
    const colour = added.has(key(e)) ? '#c62828' : '#37474f';
    const width = added.has(key(e)) ? 2.5 : 1.5;
    parts.push(
      `<line x1="${x1.toFixed(1)}" y1="${y1.toFixed(1)}" x2="${x2.toFixed(1)}" y2="${y2.toFixed(1)}" stroke="${colour}" stroke-width="${width}"/>`,
    );
  }
  for (const p of points) {
    const [x, y] = at(p);
    parts.push(`<circle cx="${x.toFixed(1)}" cy="${y.toFixed(1)}" r="2.5" fill="#1565c0"/>`);
  }
  parts.push(
    `<text x="${offset + size / 2}" y="${size + 14}" text-anchor="middle" font-family="sans-serif" font-size="13">${caption}</text>`,
  );
  return parts.join('\n');
}

fs.mkdirSync(out, { recursive: true });
for (const figure of figures) {
  const result = run(figure.points);
  const stage = result.stages.find((s) => s.id === figure.before);
  if (!stage) throw new Error(`figures: auto has no stage ${figure.before}`);
  const before = new Set(stage.edges.map(key));
  const added = new Set(result.edges.map(key).filter((k) => !before.has(k)));
  const size = 300;
  const svg = [
    `<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 ${2 * size} ${size + 44}" role="img">`,
    `<title>${figure.title}</title>`,
    `<rect width="100%" height="100%" fill="#fff"/>`,
    panel(figure.points, stage.edges, new Set(), 0, size, `clean rule (stage ${figure.before})`),
    panel(figure.points, result.edges, added, size, size, 'auto (added edges in red)'),
    `<text x="${size}" y="${size + 34}" text-anchor="middle" font-family="sans-serif" font-size="12" fill="#555">${figure.title}</text>`,
    '</svg>',
    '',
  ].join('\n');
  fs.writeFileSync(path.join(out, `${figure.name}.svg`), svg);
  console.log(`figures: ${path.relative(root, path.join(out, figure.name + '.svg'))}`);
}
