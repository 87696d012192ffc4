// A small mutation check of the C++ suite: applies one-line mutations to the core, one at
// a time, rebuilds the test binary and the CLI incrementally, runs ctest, restores the
// file, and reports which mutations no test caught (they survived) and the mutation score.
// Two sets: a hand-written list of plausible mistakes (the default), and, with
// --generated, a seeded random sample of every relational operator in cpp/src mutated
// at its boundary (< and <=, > and >=) or negated (== and !=, < and >=, ...).
// Slow (an incremental rebuild per mutation), so not part of npm test.
// Usage: node tests/mutation/run.mjs [--build build/native] [--timeout 300] [--only N,N]
//        node tests/mutation/run.mjs --generated [--sample 40] [--seed 1] [--list] [--only N,N]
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

// ---- generated mutations --------------------------------------------------------------

/** The text with comments, string and character literals blanked (offsets kept), so that
 * only operators in code are found. */
function codeOnly(text) {
  return text.replace(/\/\/[^\n]*|\/\*[\s\S]*?\*\/|"(?:\\.|[^"\\\n])*"|'(?:\\.|[^'\\\n])*'/g, (m) =>
    m.replace(/[^\n]/g, ' '),
  );
}

// Each relational operator's boundary mutation, then its negation.
const replacements = {
  '<': ['<=', '>='],
  '<=': ['<', '>'],
  '>': ['>=', '<='],
  '>=': ['>', '<'],
  '==': ['!='],
  '!=': ['=='],
};

/** Every relational operator in cpp/src written as a binary operator (spaces around it,
 * as clang-format writes them; template brackets and shifts have none), each with its
 * mutations, in file and offset order. */
function relationalMutations() {
  const files = [];
  const walk = (dir) => {
    for (const entry of fs.readdirSync(path.join(root, dir), { withFileTypes: true })) {
      const rel = path.join(dir, entry.name);
      if (entry.isDirectory()) walk(rel);
      else if (/\.(cpp|hpp)$/.test(entry.name)) files.push(rel);
    }
  };
  walk('cpp/src');
  files.sort();
  const found = [];
  for (const file of files) {
    const text = fs.readFileSync(path.join(root, file), 'utf8');
    const code = codeOnly(text);
    for (const match of code.matchAll(/(?<= )(<=|>=|==|!=|<|>)(?= )/g)) {
      const offset = match.index;
      const lineStart = text.lastIndexOf('\n', offset) + 1;
      const line = text.slice(0, offset).split('\n').length;
      // Preprocessor lines (#if A > 1) are left alone.
      if (text.slice(lineStart).trimStart().startsWith('#')) continue;
      const source = text.slice(lineStart, text.indexOf('\n', offset)).trim();
      for (const to of replacements[match[1]]) {
        found.push({
          file,
          offset,
          from: match[1],
          to,
          what: `${file}:${line} ${match[1]} -> ${to}: ${source}`,
        });
      }
    }
  }
  return found;
}

/** A seeded shuffle (mulberry32), so a sample is the same for the same sources and seed. */
function shuffled(items, seed) {
  let state = seed >>> 0;
  const random = () => {
    state = (state + 0x6d2b79f5) >>> 0;
    let t = state;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
  const out = items.slice();
  for (let i = out.length - 1; i > 0; --i) {
    const j = Math.floor(random() * (i + 1));
    [out[i], out[j]] = [out[j], out[i]];
  }
  return out;
}

const generated = args.includes('--generated');
const sampleSize = Number(option('sample', '40'));
const seed = Number(option('seed', '1'));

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

/** Applies `text`'s mutation, rebuilds, runs ctest; returns the outcome. */
function tryMutation(file, mutated) {
  const original = fs.readFileSync(file, 'utf8');
  restore = () => fs.writeFileSync(file, original);
  try {
    fs.writeFileSync(file, mutated);
    // The CLI too: the CLI tests run it, and it links the same core.
    const made = run('cmake', ['--build', build, '--target', 'recurve_tests', 'recurve', '-j2']);
    if (made.status !== 0) return 'does not compile';
    const tested = run('ctest', [
      '--test-dir',
      build,
      '-j2',
      '--timeout',
      String(timeout),
      '--stop-on-failure',
    ]);
    return tested.status === 0 ? 'SURVIVED' : 'killed';
  } finally {
    restoreNow();
  }
}

if (generated) {
  const all = relationalMutations();
  const order = shuffled(all, seed);
  if (args.includes('--list')) {
    console.log(`${all.length} mutations; the first ${sampleSize} of seed ${seed}:`);
    for (const m of order.slice(0, sampleSize)) console.log(m.what);
    process.exit(0);
  }
  console.error(
    `${all.length} relational mutations in cpp/src; sampling ${sampleSize} (seed ${seed})`,
  );
  // Mutations that do not compile (an operator that is not relational after all) are
  // replaced by the next one drawn, so the sample holds `sampleSize` that ran.
  // --only reruns some of them by their index in the draw.
  for (const [index, m] of order.entries()) {
    if (only.length ? !only.includes(index) : index >= order.length) continue;
    if (!only.length && results.filter((r) => r.outcome !== 'invalid').length >= sampleSize) break;
    const file = path.join(root, m.file);
    const text = fs.readFileSync(file, 'utf8');
    const mutated = text.slice(0, m.offset) + m.to + text.slice(m.offset + m.from.length);
    const started = Date.now();
    const outcome = tryMutation(file, mutated);
    const seconds = Math.round((Date.now() - started) / 1000);
    console.error(`#${index} ${m.what}: ${outcome} (${seconds} s)`);
    results.push({ index, m, outcome: outcome === 'does not compile' ? 'invalid' : outcome });
  }
} else {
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
    let outcome = tryMutation(file, original.replace(m.from, m.to));
    if (outcome === 'does not compile') outcome = 'killed (does not compile)';
    console.error(`#${index} ${m.what}: ${outcome}`);
    results.push({ index, m, outcome });
  }
}
// Leave the build matching the sources again.
run('cmake', ['--build', build, '--target', 'recurve_tests', 'recurve', '-j2']);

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
