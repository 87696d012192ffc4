// The Vitest project Stryker runs (npm run mutate): the unit tests of web/, less the two
// that test nothing in web/src/core, io or editor and take most of the time (the wasm heap
// soak, and the native CLI parity, which needs build/native in the sandbox), and the
// 4,000,001-point reads: seconds each, rerun for every mutant of the file readers.
import { defineConfig, mergeConfig } from 'vitest/config';
import base from '../web/vite.config.ts';

export default mergeConfig(
  base,
  defineConfig({
    test: {
      exclude: [
        'tests/web/heap.test.ts',
        'tests/web/cli_parity.test.ts',
        'tests/web/pointLimit.test.ts',
        '**/node_modules/**',
      ],
    },
  }),
);
