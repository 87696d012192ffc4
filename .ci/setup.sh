#!/usr/bin/env bash
# Brings a fresh machine to a built tree: system packages, npm packages, native and wasm
# builds (incremental). Called by `npm start`, `npm test`, `npm run bench` and `npm run eval`.
set -euo pipefail
cd "$(dirname "$0")/.."
# Lets ccache reuse objects across clones of the repository in other folders.
export CCACHE_BASEDIR="$PWD"

packages=(cmake g++ make ccache emscripten libcgal-dev libboost-dev libgmp-dev libmpfr-dev
          googletest libgtest-dev chromium)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  if [[ $(id -u) == 0 ]]; then
    echo "setup: installing ${missing[*]}"
    apt-get update -qq
    DEBIAN_FRONTEND=noninteractive apt-get install -y -qq "${missing[@]}" >/dev/null
  else
    echo "setup: missing system packages. Install them with:"
    echo "  sudo apt-get install -y ${missing[*]}"
    exit 1
  fi
fi

# npm ci when node_modules is missing or was installed from another lock file. The lock
# file's hash, not its mtime, decides: a fresh checkout (a clone, a git worktree sharing
# node_modules) touches the lock file without changing it.
lock_hash=$(sha256sum package-lock.json | cut -d' ' -f1)
if [[ ! -f node_modules/.package-lock.json || "$(cat node_modules/.recurve-lock 2>/dev/null)" != "$lock_hash" ]]; then
  echo "setup: npm ci"
  npm ci --no-audit --no-fund --loglevel=error
  echo "$lock_hash" >node_modules/.recurve-lock
fi

jobs=$(nproc)
# Warnings are errors in CI (CI set), warnings elsewhere: passed at every run, so a tree
# first configured outside CI does not keep its choice when CI builds it.
werror=OFF
[[ -n "${CI:-}" ]] && werror=ON
if [[ ! -f build/native/CMakeCache.txt ]] ||
  ! grep -q "^RECURVE_WERROR:BOOL=$werror$" build/native/CMakeCache.txt; then
  cmake -S . -B build/native -DCMAKE_BUILD_TYPE=Release -DRECURVE_WERROR=$werror >/dev/null
fi
cmake --build build/native -j"$jobs" -- --no-print-directory | grep -vE '^\[ *[0-9]+%\]' || true
test -x build/native/recurve || { echo "setup: native build failed"; exit 1; }

# Debian's em++ loads acorn from the system node modules.
export NODE_PATH=/usr/share/nodejs
if [[ ! -f build/wasm/CMakeCache.txt ]] ||
  ! grep -q "^RECURVE_WERROR:BOOL=$werror$" build/wasm/CMakeCache.txt; then
  emcmake cmake -S . -B build/wasm -DCMAKE_BUILD_TYPE=Release -DRECURVE_WERROR=$werror >/dev/null
fi
cmake --build build/wasm -j"$jobs" -- --no-print-directory | grep -vE '^\[ *[0-9]+%\]' || true
generated=web/src/core/generated
mkdir -p "$generated"
for f in recurve.mjs recurve.wasm; do
  test -f "build/wasm/$f" || { echo "setup: wasm build failed"; exit 1; }
  cmp -s "build/wasm/$f" "$generated/$f" || cp "build/wasm/$f" "$generated/$f"
done
node .ci/algorithm-list.mjs
