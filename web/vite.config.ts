// One config for the dev server (`npm start`), the production build (dist/) and Vitest.
import { fileURLToPath } from 'node:url';
import { defineConfig } from 'vitest/config';

const repoRoot = fileURLToPath(new URL('..', import.meta.url));

export default defineConfig({
  root: fileURLToPath(new URL('.', import.meta.url)),
  publicDir: fileURLToPath(new URL('../public', import.meta.url)),
  build: {
    outDir: fileURLToPath(new URL('../dist', import.meta.url)),
    emptyOutDir: true,
    target: 'es2022',
  },
  worker: { format: 'es' },
  server: { open: false },
  test: {
    dir: repoRoot,
    include: ['tests/web/**/*.test.ts'],
    environment: 'node',
    testTimeout: 30_000,
  },
});
