#!/usr/bin/env bash
# The whole test pipeline, after .ci/setup.sh has built everything.
set -euo pipefail
cd "$(dirname "$0")/.."
status=0
echo "== No tracked file may refer to the team's shared folder (a user's clone has none)"
# The pattern is split so that this line does not match itself.
if git rev-parse --git-dir >/dev/null 2>&1 && git grep -nE '\.\.''/shared' -- .; then
  echo "test: the files above refer to the shared folder beside the repository; vendor what they need"
  status=1
fi
echo "== Formatting (prettier, clang-format) and lint (typescript-eslint, type-aware, zero warnings)"
npx prettier --check web tests .ci || status=1
git ls-files -z '*.cpp' '*.hpp' | xargs -0 clang-format --dry-run -Werror || status=1
npx eslint --config .ci/eslint.config.mjs --max-warnings 0 web tests .ci || status=1
echo "== Type check of the .mjs tests and benches (checkJs)"
npx tsc -p tests/tsconfig.json || status=1
echo "== C++ (GoogleTest via ctest)"
ctest --test-dir build/native --output-on-failure -j2 || status=1
echo "== Web units and the wasm module in Node (Vitest), after a strict type check"
npx tsc -p web/tsconfig.json || status=1
npx vitest run --config web/vite.config.ts || status=1
echo "== End to end in headless Chromium (node --test)"
npx vite build --config web/vite.config.ts --logLevel warn || status=1
node --test --test-concurrency=1 tests/e2e/ || status=1
echo "== Docs: every picture the docs show exists and regenerates (npm run docs, recorded benchmark data)"
node --test --test-concurrency=1 tests/docs/ || status=1
echo "== The npm package: packed, installed into a throwaway project, used from Node, a Vite build and a plain page"
node --test --test-concurrency=1 tests/package/ || status=1
exit $status
