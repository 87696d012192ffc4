// A small mutation check of the C++ suite: applies one-line mutations to the core, one at
// a time, rebuilds the test binary incrementally, runs ctest, restores the file, and
// reports which mutations no test caught (they survived) and the mutation score.
// Slow (an incremental rebuild per mutation), so not part of npm test.
// Usage: node tests/mutation/run.mjs [--build build/native] [--timeout 300] [--only N,N]
import { spawnSync } from 'node:child_process';
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../..');
const args = process.argv.slice(2);
const option = (name, fallback) => {
  const i = args.indexOf(`--${name}`);
  return i >= 0 ? args[i + 1] : fallback;
};
const build = path.resolve(root, option('build', 'build/native'));
const timeout = Number(option('timeout', '300'));

// Each mutation replaces one exact (unique) text in one file: a mistake a person could
// plausibly make there.
const mutations = [
  {
    file: 'cpp/src/core/scaled_length.hpp',
    from: 'return std::ldexp(std::sqrt(b.q), b.e - a.e) >= factor * std::sqrt(a.q);',
    to: 'return std::ldexp(std::sqrt(b.q), b.e - a.e) > factor * std::sqrt(a.q);',
    what: 'cncur: delta test strict',
  },
  {
    file: 'cpp/src/algorithms/sig/sigdt.cpp',
    from: '(lengths.nearest[p] + lengths.nearest[q]) * (1 + kTouchTolerance)',
    to: '(lengths.nearest[p] + lengths.nearest[q]) * 1.01 * (1 + kTouchTolerance)',
    what: 'sigdt: sphere-of-influence reach 1% longer',
  },
  {
    file: 'cpp/src/algorithms/sig/sig_connect2d.cpp',
    from: 'for (int k = 0; k < 3; ++k) {\n      const std::int32_t n = region.neighbor(t, k);\n      if (n >= 0 && candidate(',
    to: 'for (int k = 0; k < 2; ++k) {\n      const std::int32_t n = region.neighbor(t, k);\n      if (n >= 0 && candidate(',
    what: 'sig-connect2d: inflate re-queues one neighbour short',
  },
  {
    file: 'cpp/src/algorithms/cncur.cpp',
    from: '(c1 == 0 && pointLess(w, w1))',
    to: '(c1 == 0 && pointLess(w1, w))',
    what: 'cncur: tie broken towards the larger neighbour',
  },
  {
    file: 'cpp/src/algorithms/nn_crust.cpp',
    from: 'if (dotSign(v, q, r) > 0) return;',
    to: 'if (dotSign(v, q, r) >= 0) return;',
    what: 'nn-crust: half neighbour must be strictly beyond 90 degrees',
  },
  {
    file: 'cpp/src/core/delaunay.cpp',
    from: 'for (std::size_t k = 0; k + 1 < m; ++k) {',
    to: 'for (std::size_t k = 0; k + 2 < m; ++k) {',
    what: 'collinear Delaunay graph: last edge of the line dropped',
  },
  {
    file: 'cpp/src/core/delaunay.cpp',
    from: 'if (orientation(p, q, Kernel::Point_2(points[k].x, points[k].y)) != CGAL::COLLINEAR)\n      return false;',
    to: 'if (orientation(p, q, Kernel::Point_2(points[k].x, points[k].y)) == CGAL::LEFT_TURN)\n      return false;',
    what: 'collinearity test ignores points right of the line',
  },
  {
    file: 'cpp/src/algorithms/registry.cpp',
    from: 'const int e = -std::ilogb(side);',
    to: 'const int e = 0 * std::ilogb(side);',
    what: 'reconstruct: no power-of-two frame',
  },
  {
    file: 'cpp/src/algorithms/sig/sigdt.cpp',
    from: 'if (graph.degree[g.edges[e].first] < 2 || graph.degree[g.edges[e].second] < 2)',
    to: 'if (graph.degree[g.edges[e].first] < 1 || graph.degree[g.edges[e].second] < 1)',
    what: 'sigdt: leaf elimination misses leaves of degree 1',
  },
  {
    file: 'cpp/src/core/polylines.cpp',
    from: 'std::uint32_t group, first, second;',
    to: 'std::uint32_t group, second, first;',
    what: 'polylines: sort key fields swapped',
  },
];

const only = option('only', '').split(',').filter(Boolean).map(Number);
const run = (cmd, argv) =>
  spawnSync(cmd, argv, { cwd: root, encoding: 'utf8', stdio: ['ignore', 'pipe', 'pipe'] });

let restore = null;
const restoreNow = () => {
  if (restore) restore();
  restore = null;
};
process.on('SIGINT', () => {
  restoreNow();
  process.exit(130);
});

const results = [];
for (const [index, m] of mutations.entries()) {
  if (only.length && !only.includes(index)) continue;
  const file = path.join(root, m.file);
  const original = fs.readFileSync(file, 'utf8');
  const count = original.split(m.from).length - 1;
  if (count !== 1) {
    console.error(`#${index} ${m.what}: the text occurs ${count} times in ${m.file}; skipped`);
    results.push({ index, m, outcome: 'invalid' });
    continue;
  }
  restore = () => fs.writeFileSync(file, original);
  try {
    fs.writeFileSync(file, original.replace(m.from, m.to));
    const made = run('cmake', ['--build', build, '--target', 'recurve_tests', '-j2']);
    let outcome;
    if (made.status !== 0) {
      outcome = 'killed (does not compile)';
    } else {
      const tested = run('ctest', [
        '--test-dir',
        build,
        '-j2',
        '--timeout',
        String(timeout),
        '--stop-on-failure',
      ]);
      outcome = tested.status === 0 ? 'SURVIVED' : 'killed';
    }
    console.error(`#${index} ${m.what}: ${outcome}`);
    results.push({ index, m, outcome });
  } finally {
    restoreNow();
  }
}
// Leave the build matching the sources again.
run('cmake', ['--build', build, '--target', 'recurve_tests', '-j2']);

const valid = results.filter((r) => r.outcome !== 'invalid');
const killed = valid.filter((r) => r.outcome.startsWith('killed'));
console.log('| # | file | mutation | outcome |');
console.log('|---:|---|---|---|');
for (const r of results) console.log(`| ${r.index} | ${r.m.file} | ${r.m.what} | ${r.outcome} |`);
console.log('');
console.log(
  `Mutation score: ${killed.length}/${valid.length}` +
    (valid.length ? ` (${Math.round((100 * killed.length) / valid.length)}%)` : ''),
);
process.exitCode = killed.length === valid.length ? 0 : 1;
