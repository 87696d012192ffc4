// The pictures of docs/auto.md and docs/benchmark.md: what each figure shows, on which
// points, from which CLI run. Drawing is draw.mjs's; every result and stage is the
// native CLI's (`recurve reconstruct`), on cases of `recurve dataset --seed 1` (named in
// each figure's description) or on points made here.
import { execFileSync } from 'node:child_process';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { barChart, figure, logLogChart } from './draw.mjs';
import { readNumberRows } from '../bench/numberFile.mjs';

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

const dataset = 'recurve dataset --seed 1';

// A panel is a CLI result (`args`: reconstruct's options, drawn by the CLI) or a stage
// (`stage`, drawn against the stage `against` when given, its new edges in red and the
// edges it dropped dashed; 'result' is the last stage).
const crossingPanels = [
  { caption: 'the clean rule (stage caps)', stage: 'caps' },
  { caption: 'auto (the edges the repair made in red)', stage: 'result', against: 'caps' },
];

/** The figures of docs/auto.md, by file name. */
export const autoFigures = [
  {
    name: 'rule-open-ends',
    title: 'Leaf elimination: ends are joined only where the spacing reaches',
    input: { case: 'components-lines-sparse' },
    panels: [
      { caption: 'sigdt (ρ = 4): ends joined across the gaps', args: ['--algorithm', 'sigdt'] },
      { caption: 'auto (ρ = 1): every open end kept', args: [] },
    ],
  },
  {
    name: 'rule-corners',
    title: 'Degree reduction keeps the corners of a sparse star',
    input: { case: 'corners-star5-sparse' },
    panels: [
      { caption: 'SIG ∩ Delaunay (stage sig)', stage: 'sig' },
      {
        caption: 'degree reduction: longest edges dropped (dashed)',
        stage: 'degrees',
        against: 'sig',
      },
    ],
  },
  {
    name: 'rule-three-samples',
    title: 'Three samples: a piece that turns by 60° or less is open, three corners a triangle',
    input: {
      points: [
        [0, 0],
        [1, 0.3],
        [2, 0],
        [4, 0],
        [5, 1.7],
        [6, 0],
      ],
      made: 'three along an arc and three corners',
    },
    panels: [
      { caption: 'degree reduction (stage degrees)', stage: 'degrees' },
      { caption: 'open ends: the chord cut (dashed)', stage: 'caps', against: 'degrees' },
    ],
  },
  {
    name: 'repair-crossing-sample',
    title: 'Two circles crossing at shared samples',
    input: { case: 'crossings-two-circles-sparse' },
    panels: [
      { caption: 'the clean rule (stage crossings)', stage: 'crossings' },
      {
        caption: 'repairs: both passes through the crossing samples',
        stage: 'repairs',
        against: 'crossings',
      },
    ],
  },
  {
    name: 'repair-gap',
    title: 'A gap aimed at from both sides, where noise shrank a sphere of influence',
    input: { case: 'noise-mid-ellipse-sparse' },
    panels: [
      { caption: 'the clean rule (stage crossings)', stage: 'crossings' },
      { caption: 'repairs: the gap closed', stage: 'repairs', against: 'crossings' },
    ],
  },
  {
    name: 'crossing-between-samples',
    title: 'Two strokes crossing at 70°, no sample at the crossing',
    input: { points: segmentsCrossing(70), made: 'two segments sampled at spacings 1 and 0.8' },
    panels: crossingPanels,
  },
  {
    name: 'crossing-shallow',
    title: 'Two strokes crossing at 30°',
    input: { points: segmentsCrossing(30), made: 'two segments sampled at spacings 1 and 0.8' },
    panels: crossingPanels,
  },
  {
    name: 'crossing-circles',
    title: 'Two overlapping circles of 40 and 36 samples',
    input: {
      points: [...circle(0, 0, 1, 40, 0.1), ...circle(1, 0.05, 1, 36, 0.37)],
      made: 'two circles of 40 and 36 samples',
    },
    panels: crossingPanels,
  },
  {
    name: 'crossing-refused-corners',
    title: 'Two sharp corners 0.7 spacings apart: kept, not read as a crossing',
    input: { points: facingCorners(45, 0.7), made: 'two facing V shapes' },
    panels: crossingPanels,
  },
  {
    name: 'rule-noisy-regions',
    title: 'Noise breaks the clean rule into pieces with zigzagging ends',
    input: { case: 'noise-high-peanut-sparse' },
    panels: [
      { caption: 'the clean rule (stage repairs)', stage: 'repairs' },
      { caption: 'the noisy region (ringed, stage regions)', stage: 'regions' },
    ],
  },
  {
    name: 'rule-proxy',
    title: 'The noisy samples ordered along the coarse curve of their clusters',
    input: { case: 'noise-high-peanut-sparse' },
    panels: [
      { caption: 'denoise = 0: the clean rule only', args: ['--denoise', '0'] },
      { caption: 'clusters and centroids (stage proxy)', stage: 'proxy', against: 'regions' },
      { caption: 'auto: the samples in order along the proxy', args: [] },
    ],
  },
  {
    name: 'stray-points',
    title: 'Stray points around a hook',
    input: { case: 'outliers-hook-dense' },
    panels: [
      { caption: 'outliers = 0: every point on a curve', args: ['--outliers', '0'] },
      { caption: 'auto: the stray points left out', args: [] },
    ],
  },
];

/** Draws every figure of docs/auto.md with the CLI at `cli`; returns [name, svg] pairs. */
export function drawAutoFigures(cli) {
  const dir = fs.mkdtempSync(path.join(os.tmpdir(), 'recurve-docs-'));
  try {
    execFileSync(cli, ['dataset', dir, '--seed', '1'], { stdio: 'ignore' });
    return autoFigures.map((spec) => {
      const file = spec.input.case ? path.join(dir, `${spec.input.case}.xy`) : '-';
      const points = spec.input.case ? readNumberRows(file) : spec.input.points;
      const input = spec.input.case ? undefined : points.map(([x, y]) => `${x} ${y}`).join('\n');
      const reconstruct = (args) =>
        execFileSync(cli, ['reconstruct', file, ...args], {
          input,
          encoding: 'utf8',
          // A noisy input's warning goes to stderr; the figure shows what it is about.
          stdio: ['pipe', 'pipe', 'ignore'],
        });
      const stages = JSON.parse(reconstruct(['--format', 'json', '--stages'])).stages;
      const stage = (id) => {
        const found = id === 'result' ? stages.at(-1) : stages.find((s) => s.id === id);
        if (!found) throw new Error(`docs: auto has no stage ${id} (figure ${spec.name})`);
        return found;
      };
      const panels = spec.panels.map((p) =>
        p.args
          ? { caption: p.caption, svg: reconstruct([...p.args, '--format', 'svg']) }
          : {
              caption: p.caption,
              stage: stage(p.stage),
              previous: p.against ? stage(p.against) : undefined,
            },
      );
      const source = spec.input.case
        ? `Points: case ${spec.input.case} of ${dataset}.`
        : `Points: ${spec.input.made ?? `${points.length} points`}, made in tests/docs/figures.mjs.`;
      const description = `${spec.title}. ${source} Drawn by npm run docs from recurve reconstruct (auto unless named; its --stages for a stage).`;
      return [
        `${spec.name}.svg`,
        figure({ title: spec.title, source, description, points, panels }),
      ];
    });
  } finally {
    fs.rmSync(dir, { recursive: true, force: true });
  }
}

/** The class groups of the quality charts, in the tables' order: each class at each
 * noise level, without the totals. */
function qualityGroups(summary) {
  const groups = [];
  for (const r of summary) {
    if (r.class.startsWith('all ')) continue;
    const label = r.noise > 0 ? `${r.class} σ=${r.noise}` : r.class;
    if (!groups.some((g) => g.label === label))
      groups.push({ label, featureClass: r.class, noise: r.noise });
  }
  return groups;
}

/** The quality charts of docs/benchmark.md from a recorded evaluation (the record
 * docs/figures/quality.json that `npm run eval` writes); returns [name, svg] pairs. */
export function drawQualityCharts(quality) {
  const algorithms = [...new Set(quality.summary.map((r) => r.algorithm))];
  const groups = qualityGroups(quality.summary);
  const bars = (field) =>
    algorithms.map((name) => ({
      name,
      values: groups.map(
        (g) =>
          quality.summary.find(
            (r) => r.algorithm === name && r.class === g.featureClass && r.noise === g.noise,
          )?.[field] ?? null,
      ),
    }));
  const labels = groups.map((g) => g.label);
  const seed = `recurve dataset --seed ${quality.seed}, ${quality.cases} cases`;
  const charts = [
    [
      'benchmark-exact.svg',
      barChart({
        title: `Exact reconstructions by class (${seed})`,
        yLabel: 'exact %',
        groups: labels,
        series: bars('exactPercent'),
      }),
    ],
    [
      'benchmark-topology.svg',
      barChart({
        title: `Right topology by class (${seed})`,
        yLabel: 'topology %',
        groups: labels,
        series: bars('topologyPercent'),
      }),
    ],
  ];
  return charts;
}

/** The speed chart of docs/benchmark.md from a recorded run of tests/bench/run.mjs (its
 * --json record, docs/figures/speed.json); returns a [name, svg] pair. */
export function drawSpeedChart(speed) {
  const ids = [...new Set(speed.rows.map((r) => r.algorithm))];
  const series = ids.flatMap((name) =>
    [
      ['native', 'nativeMilliseconds'],
      ['wasm (Node)', 'wasmMilliseconds'],
    ].map(([style, field]) => ({
      name,
      style,
      points: speed.rows
        .filter((r) => r.algorithm === name)
        .map((r) => [r.points, r[field]])
        .sort((a, b) => a[0] - b[0]),
    })),
  );
  return [
    'benchmark-speed.svg',
    logLogChart({
      title: 'reconstruct() time against points (a closed curve, shuffled)',
      note: `${speed.machine}, Node ${speed.node}, ${speed.date}, load average ${speed.loadAverage.join(' to ')}; ${speed.repeats}; ${speed.command}`,
      xLabel: 'points',
      yLabel: 'milliseconds',
      series,
      styles: [
        { name: 'native', dash: '' },
        { name: 'wasm (Node)', dash: '6 4' },
      ],
    }),
  ];
}
