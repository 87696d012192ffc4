// typescript-eslint, type-aware, over the app, its tests and the scripts; CI runs it with
// --max-warnings 0. The .mjs tests and benches are linted without type information and
// type-checked by tests/tsconfig.json (checkJs).
import js from '@eslint/js';
import globals from 'globals';
import tseslint from 'typescript-eslint';

export default tseslint.config(
  {
    ignores: [
      'build/**',
      'dist/**',
      'node_modules/**',
      'web/src/core/generated/**',
      'test-results/**',
      'package/dist/**',
      'tests/package/.consumer/**',
      // Type-checked by the consumer test against the installed package, where 'recurve'
      // resolves; no project here can resolve it.
      'tests/package/consumer/*.ts',
    ],
  },
  js.configs.recommended,
  {
    files: ['web/**/*.ts', 'tests/**/*.ts'],
    extends: [tseslint.configs.recommendedTypeChecked],
    languageOptions: {
      parserOptions: { project: ['web/tsconfig.json'], tsconfigRootDir: process.cwd() },
      globals: { ...globals.browser, ...globals.node },
    },
  },
  {
    files: ['tests/**/*.mjs', '.ci/**/*.mjs'],
    languageOptions: { globals: { ...globals.node, ...globals.browser } },
  },
);
