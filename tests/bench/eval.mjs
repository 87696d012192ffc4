// npm run eval: regenerates docs/benchmark.md. Generates the ground-truth dataset (default
// seed, on which rules were measured, and a second seed that nothing was tuned on) into
// temporary directories, runs every registered algorithm on each with the native CLI, and
// writes the command, the machine, the per-class tables and a comparison with the
// published figures of other methods.
// By default every registered algorithm runs with its registry defaults, and CNCUR runs a
// second time with the app's δ (see cncurAppDelta below).
// It also records the seed's exact and topology figures per class in figures/quality.json
// beside the doc and draws their charts there (tests/docs/figures.mjs; `npm run docs`
// redraws them from that record).
// Usage: node tests/bench/eval.mjs [--algorithms a,b,...] [--out docs/benchmark.md]
// (--algorithms items may carry parameters, e.g. cncur:delta=1.8; RECURVE_CLI=path picks
// another build of the CLI than build/native/recurve.)
import { execFileSync } from 'node:child_process';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { drawQualityCharts } from '../docs/figures.mjs';

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../..');
const cli = process.env.RECURVE_CLI
  ? path.resolve(process.env.RECURVE_CLI)
  : path.join(root, 'build/native/recurve');
const args = process.argv.slice(2);
const option = (name, fallback) => {
  const i = args.indexOf(`--${name}`);
  return i >= 0 ? args[i + 1] : fallback;
};
const out = path.resolve(root, option('out', 'docs/benchmark.md'));

const run = (cmdArgs) =>
  execFileSync(cli, cmdArgs, {
    encoding: 'utf8',
    maxBuffer: 1 << 30,
    stdio: ['ignore', 'pipe', 'inherit'],
  });

// The registry leaves CNCUR's δ unset (closed curves only), which scores 0% on open curves;
// the app starts with δ = 1.8, measured by tests/bench/default-delta.mjs. Both are rows.
const cncurAppDelta = 1.8;
const defaultAlgorithms = () =>
  run(['algorithms'])
    .split('\n')
    // A line that starts with a tab is a parameter of the algorithm above it.
    .filter((line) => line && !line.startsWith('\t'))
    .map((line) => line.split('\t')[0])
    .flatMap((id) =>
      id === 'cncur'
        ? [id, `cncur:delta=${cncurAppDelta}`]
        : // auto leaves stray points out by default; its row with the rule off shows what
          // that changes.
          id === 'auto'
          ? [id, 'auto:outliers=0']
          : [id],
    )
    .join(',');
const algorithmArgs = ['--algorithms', option('algorithms') ?? defaultAlgorithms()];

/** Generates the dataset at `seed` and evaluates every algorithm on it. */
function evaluateSeed(seed) {
  const dir = fs.mkdtempSync(path.join(os.tmpdir(), 'recurve-eval-'));
  try {
    run(['dataset', dir, '--seed', String(seed)]);
    const index = JSON.parse(fs.readFileSync(path.join(dir, 'index.json'), 'utf8'));
    console.error(`eval: seed ${seed} dataset in ${dir}; running ${algorithmArgs[1]}`);
    const table = run(['eval', dir, ...algorithmArgs, '--format', 'markdown']);
    // The same run again as JSON, for the per-case figures quoted below (exactness and F1
    // are deterministic; only the times differ between the two runs).
    const results = JSON.parse(run(['eval', dir, ...algorithmArgs, '--format', 'json']));
    return { table, results, index };
  } finally {
    fs.rmSync(dir, { recursive: true, force: true });
  }
}
const untunedSeed = 2;
const { table, results, index } = evaluateSeed(1);
const untuned = evaluateSeed(untunedSeed);

// Machine line: CPU model, cores, OS, date.
const cpuinfo = fs.existsSync('/proc/cpuinfo') ? fs.readFileSync('/proc/cpuinfo', 'utf8') : '';
const cpu = (
  cpuinfo.match(/^model name\s*:\s*(.+)$/m)?.[1] ??
  os.cpus()[0]?.model ??
  'unknown CPU'
).trim();
const osRelease = fs.existsSync('/etc/os-release')
  ? fs.readFileSync('/etc/os-release', 'utf8')
  : '';
const osName = osRelease.match(/^PRETTY_NAME="?([^"\n]+)"?$/m)?.[1] ?? os.type();
const machine = `${cpu}, ${os.cpus().length} cores, ${osName} (${os.type()} ${os.release()}), ${new Date().toISOString().slice(0, 10)}`;

const summary = results.summary;
const cases = results.cases;
const algorithms = [...new Set(summary.map((r) => r.algorithm))];
const row = (algorithm, featureClass, noise) =>
  summary.find(
    (r) =>
      r.algorithm === algorithm &&
      r.class === featureClass &&
      (noise === undefined || r.noise === noise),
  );
const pct = (v) => `${v.toFixed(0)}%`;
const sizes = index.cases.map((c) => c.points);

// A percentage per class, one column per algorithm.
const groups = summary
  .filter((r) => r.algorithm === algorithms[0])
  .map((r) => ({ featureClass: r.class, noise: r.noise }));
const label = (g) =>
  g.featureClass === 'all clean' || g.featureClass === 'all noisy'
    ? `**${g.featureClass}**`
    : g.noise > 0
      ? `${g.featureClass} σ=${g.noise}`
      : g.featureClass;
/** @param {(r: any) => number} value */
const pivot = (value) =>
  [
    `| class | ${algorithms.join(' | ')} |`,
    `|---|${algorithms.map(() => '---:').join('|')}|`,
    ...groups.map(
      (g) =>
        `| ${label(g)} | ${algorithms
          .map((a) => {
            const r = row(
              a,
              g.featureClass,
              g.featureClass.startsWith('all ') ? undefined : g.noise,
            );
            return r ? value(r).toFixed(0) : '';
          })
          .join(' | ')} |`,
    ),
  ].join('\n');

// Who reconstructs the cases that the published methods miss.
/** @type {[string, (c: any) => boolean][]} */
const hard = [
  ['the figure eight', (c) => c.shape === 'figure-eight'],
  ['the two crossing lines', (c) => c.shape === 'x-cross'],
  ['the sparsely sampled stars', (c) => c.shape.startsWith('star') && c.sampling === 'sparse'],
];
const hardLines = hard.map(([name, match]) => {
  const total = new Set(cases.filter(match).map((c) => c.case)).size;
  const solved = algorithms
    .map((a) => [a, cases.filter((c) => c.algorithm === a && match(c) && c.exact).length])
    .filter(([, n]) => n > 0)
    .map(([a, n]) => `${a} ${n}/${total}`);
  return `${name} (${total} cases): ${solved.length ? solved.join(', ') : 'none'}`;
});

const ranked = [...algorithms].sort(
  (a, b) => (row(b, 'all clean')?.exactPercent ?? 0) - (row(a, 'all clean')?.exactPercent ?? 0),
);
const rankedText = ranked
  .map((a) => {
    const clean = row(a, 'all clean');
    const noisy = row(a, 'all noisy');
    return `${a} ${pct(clean?.exactPercent ?? 0)}${noisy ? ` (noisy: ${pct(noisy.exactPercent)} exact, ${pct(noisy.topologyPercent)} right topology, F1 ${noisy.f1.toFixed(2)})` : ''}`;
  })
  .join('; ');
const failures = summary
  .filter((r) => r.class === 'all clean' || r.class === 'all noisy')
  .reduce((sum, r) => sum + r.failures, 0);

const evalArgs = ['eval', 'DIR', ...algorithmArgs, '--format', 'markdown'].join(' ');
const doc = `# Benchmark: reconstruction against ground truth

Regenerate with \`npm run eval\` (tests/bench/eval.mjs), which runs

    build/native/recurve dataset DIR      # default seed ${index.seed}: ${index.cases.length} cases
    build/native/recurve ${evalArgs}

Machine: ${machine}. Native build, one thread, every algorithm with its default parameters${
  option('algorithms')
    ? ''
    : `, and CNCUR also with δ = ${cncurAppDelta} (\`cncur (delta=${cncurAppDelta})\`), the app's default
(measured by tests/bench/default-delta.mjs); the registry leaves δ unset, closed curves only;
and \`auto\` also with its stray-point rule off (\`auto (outliers=0)\`, docs/auto.md)`
}.

## The dataset

\`recurve dataset\` (and \`generateDataset\` in the app) samples known curves in eight feature
classes: smooth closed curves; open curves; several components (nested and side by side,
open and closed mixed); sharp corners (polygons, stars, an L, a zigzag); crossings and
junctions (figure eight, crossing lines, T and Y junctions, theta, overlapping circles, a
hash, a pentagram); variable density (spacing varying 3x along the curve); and Gaussian
noise with sigma 0.003, 0.01 and 0.03 of the bounding-box diagonal; and stray points
(outliers: 12 shapes of the other classes, dense, clean and at sigma 0.003, with 1-10% more
points uniform over the bounding box grown by 10%, each at least 4 spacings from every
curve; they have no truth edge). Each other class has 8 or 9 shapes, randomly rotated, each
at two densities: dense (spacing 1/50 of the diagonal) and sparse (1/16). Points are shuffled. The truth joins consecutive samples along each curve.
Corners, curve ends and crossing points are always samples, and curves that cross or meet
share the sample there, so the truth has a vertex of degree 3 or 4 at every junction and
no two truth edges cross. (Crossing between samples would make the truth non-planar, out of
reach of every Delaunay-based method.) Noise moves the samples after the truth is fixed.

## Metrics

- **exact**: the edge set equals the truth.
- **topology**: the reconstruction has as many connected pieces as the truth, counted over
  all points (an isolated point is a piece), and as many independent cycles (edges − points
  + pieces): one circle and not 23 fragments, an open curve and not a spurious loop.
- With outliers, **exact** and **topology** are over the curve points: the outliers and
  every edge at one are set aside. **outliers left out** is the share of outliers with no
  edge, **outlier precision** the share of points with no edge that are outliers (a dash
  where there are none).
- **F1**: of edge precision and recall against the truth edges.
- **Hausdorff** and **RMS**: symmetric distances between the reconstructed edges and the
  truth edges as segments, as a fraction of the bounding-box diagonal (both sampled every
  1/4000 of the diagonal; an empty reconstruction scores 1).
- **ms**: mean time of \`reconstruct()\` per case (Delaunay triangulation included);
  **failed**: cases on which the algorithm raised an error (scored as an empty result).

OTR is a simplification: it keeps a subset of the samples as vertices and the dropped
samples get no edges, so it cannot match a truth that joins every sample (exact and F1 stay
near 0 at any tolerance); its Hausdorff and RMS distances are the informative columns.

## Results

${table.trim()}

### Exact reconstructions (%) by class

${pivot((r) => r.exactPercent)}

### Right topology (%) by class

${pivot((r) => r.topologyPercent)}

![Exact reconstructions (%) per class and algorithm, seed ${index.seed}](figures/benchmark-exact.svg)

![Right topology (%) per class and algorithm, seed ${index.seed}](figures/benchmark-topology.svg)

## Speed against size

\`reconstruct()\` on points along a closed five-lobed curve, shuffled, native (the CLI's
\`bench\`) and wasm (the module in Node), from the record docs/figures/speed.json of
\`npm run docs -- --measure\` (the main table of \`npm run bench\` at its sizes, 1e3 to 1e6
points; the slow global baselines stop early: otr at 1e4, crust and alpha at 1e5). The
chart names the machine, the date and the load average of that run: other work on the
machine slows every row, so compare the algorithms within one run; README.md's "Speed"
section has the tables of an idle machine.

![reconstruct() time against points, log-log, every algorithm, native and wasm](figures/benchmark-speed.svg)

## Results at seed ${untunedSeed} (not tuned on)

The same generator with another seed: other rotations, other random spacing and noise. No
rule or constant was measured on it; it checks that the seed ${index.seed} figures are not
an artefact of that one draw.

${untuned.table.trim()}

## Against the field

Published research implementations, measured on a comparable ground-truth set (smooth
closed, open, several components, sharp corners, self-intersections, two noise levels):
HNN-Crust reconstructs 79% of the clean cases exactly (noisy: 18% exact, edge F1 0.90,
right topology on 19%),
Crawl 76%, Peel 71%, FitConnect 60%, and none of them reconstructs a figure eight, two
crossing lines or a sparsely sampled star. On this dataset the share of clean cases
reconstructed exactly is: ${rankedText}. Exact reconstructions of the cases the published
methods miss: ${hardLines.join('; ')}.${failures ? ` ${failures} algorithm runs raised an error (see the failed column).` : ''}

These are not the same cases, so the comparison is indicative only. Our crossings carry a
sample exactly at the crossing point, which is what makes them reachable for a Delaunay
subgraph at all (sampled curves in the wild rarely do). Our clean set also includes a
variable-density class, and our noisy set has three levels where the quoted figures use two;
at sigma 0.03 the noise exceeds the sample spacing, no interpolating method can be exact,
and F1 and the distances are the informative columns.
The run times above are for cases of ${Math.min(...sizes)} to ${Math.max(...sizes)} points; for the large-input comparison
(100k points along one closed curve) see \`npm run bench\`.
`;

// The seed's figures that the charts plot, without the times (which differ between runs),
// so that the same evaluation gives the same record and the same pictures.
const figures = path.join(path.dirname(out), 'figures');
const quality = {
  seed: index.seed,
  cases: index.cases.length,
  command: `recurve dataset DIR --seed ${index.seed}; recurve ${['eval', 'DIR', ...algorithmArgs, '--format', 'json'].join(' ')}`,
  summary: summary.map((r) => ({
    algorithm: r.algorithm,
    class: r.class,
    noise: r.noise,
    cases: r.cases,
    exactPercent: r.exactPercent,
    topologyPercent: r.topologyPercent,
  })),
};
fs.mkdirSync(figures, { recursive: true });
fs.writeFileSync(path.join(figures, 'quality.json'), JSON.stringify(quality, null, 1) + '\n');
for (const [name, svg] of drawQualityCharts(quality))
  fs.writeFileSync(path.join(figures, name), svg);

fs.writeFileSync(out, doc);
console.error(`eval: wrote ${path.relative(root, out)}`);
