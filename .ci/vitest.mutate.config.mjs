// The Vitest project Stryker runs (npm run mutate): the unit tests of web/, less the two
// that test nothing in web/src/core, io or editor and take most of the time (the wasm heap
// soak, and the native CLI parity, which needs build/native in the sandbox), and the
// tests at a million points and more: seconds each, rerun for every mutant they cover.
import { defineConfig, mergeConfig } from 'vitest/config';
import base from '../web/vite.config.ts';

export default mergeConfig(
  base,
  defineConfig({
    test: {
      // A mutant that leaves a promise pending makes its test wait for the timeout; the
      // tests take well under a second each here, so 10 s is ample and keeps such
      // mutants from costing half a minute each. (Tests that name a timeout keep it.)
      testTimeout: 10_000,
      exclude: [
        'tests/web/core/heap.test.ts',
        'tests/web/core/cli_parity.test.ts',
        'tests/web/core/atScale.test.ts',
        '**/node_modules/**',
      ],
    },
  }),
);
