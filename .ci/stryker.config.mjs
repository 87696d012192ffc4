import { fileURLToPath } from 'node:url';

// Mutation testing of the TypeScript (npm run mutate; not part of npm test or CI): Stryker
// mutates web/src/core, model, io and editor and runs, for each mutant, the unit tests that
// cover it. Incremental: results are kept in build/stryker/ and reused for code and tests that
// did not change, so a rerun after an edit tests only what the edit touched. The report
// (per file and folder) is printed and written to build/stryker/all-report.html and .json.
// RECURVE_MUTATE=core|model|io|editor limits a run to one folder (its own incremental file
// and report), for a quicker pass over the module being worked on.
const only = process.env.RECURVE_MUTATE;
const folders = only ? [only] : ['core', 'model', 'io', 'editor'];
const name = only ?? 'all';

process.env.RECURVE_CLI ??= fileURLToPath(new URL('../build/native/recurve', import.meta.url));

/** @type {import('@stryker-mutator/api/core').PartialStrykerOptions} */
export default {
  testRunner: 'vitest',
  // The tests live outside the Vite root (web/), so the runner is pointed at the repository.
  vitest: { configFile: '.ci/vitest.mutate.config.mjs', dir: '.', related: false },
  coverageAnalysis: 'perTest',
  // A static mutant (a module-level constant) runs under every test with the modules
  // reloaded: minutes each on this machine. They are left out of the score.
  ignoreStatic: true,
  mutate: [
    ...folders.map((folder) => `web/src/${folder}/**/*.ts`),
    '!web/src/core/generated/**',
    '!**/*.d.ts',
    // Code that needs a browser: the worker's message loop (a Web Worker scope). Vitest
    // cannot run it; the E2E tests in tests/e2e do, which Stryker does not run. (The Share
    // dialog and the file pickers live in web/src/ui, which is not mutated.)
    '!web/src/core/worker.ts',
  ],
  // What the tests need is web/, tests/ and the built wasm in web/src/core/generated; the
  // native build, the C++ and the docs stay out of the sandbox. The case-file tests run
  // the native CLI: the one in build/native, or RECURVE_CLI when that build is busy (as
  // when the C++ mutation check is running).
  ignorePatterns: ['/build', '/dist', '/cpp', '/docs', '/package', '/test-results', '/.git'],
  tempDirName: 'build/stryker-tmp',
  incremental: true,
  incrementalFile: `build/stryker/${name}-incremental.json`,
  // Two slow shared cores: one test process each; RECURVE_MUTATE_JOBS=1 on a busy machine.
  concurrency: Number(process.env.RECURVE_MUTATE_JOBS ?? 2),
  // Added to 1.5 times a mutant's tests' own time: a mutant that loops is given up on
  // after that (counted as detected) and its test process restarted.
  timeoutMS: 10_000,
  reporters: ['clear-text', 'progress', 'html', 'json'],
  htmlReporter: { fileName: `build/stryker/${name}-report.html` },
  jsonReporter: { fileName: `build/stryker/${name}-report.json` },
  clearTextReporter: { allowColor: false, logTests: false, reportScoreTable: true },
  thresholds: { high: 80, low: 60, break: null },
};
