#!/usr/bin/env bash
# The native test suite under AddressSanitizer + UndefinedBehaviorSanitizer (clang), and
# the libFuzzer targets, from one instrumented build in build/sanitize.
#   bash .ci/sanitize.sh tests        ctest under the sanitizers
#   bash .ci/sanitize.sh fuzz [SECS]  each fuzz target for SECS seconds (default 60)
set -euo pipefail
cd "$(dirname "$0")/.."
# Lets ccache reuse objects across clones of the repository in other folders.
export CCACHE_BASEDIR="$PWD"
mode=${1:-tests}
seconds=${2:-60}
for p in clang libclang-rt-14-dev; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    if [[ $(id -u) == 0 ]]; then
      apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq "$p" >/dev/null
    else
      echo "sanitize: missing $p. Install it with: sudo apt-get install -y $p"; exit 1
    fi
  fi
done
if [[ ! -f build/sanitize/CMakeCache.txt ]]; then
  CC=clang CXX=clang++ cmake -S . -B build/sanitize -DCMAKE_BUILD_TYPE=RelWithDebInfo -DRECURVE_FUZZ=ON >/dev/null
fi
cmake --build build/sanitize -j"$(nproc)" -- --no-print-directory | grep -vE '^\[ *[0-9]+%\]' || true

export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
export LSAN_OPTIONS=suppressions=$PWD/tests/fuzz/lsan.supp:print_suppressions=0
if [[ $mode == tests ]]; then
  echo "== C++ under AddressSanitizer + UndefinedBehaviorSanitizer"
  ctest --test-dir build/sanitize --output-on-failure -j2
  exit
fi

status=0
for target in parse_points reconstruct; do
  corpus=build/sanitize/corpus/$target
  mkdir -p "$corpus"
  seeds=tests/fuzz/corpus/${target/parse_/}
  echo "== fuzz_$target for ${seconds}s"
  # A fixed seed makes a CI run repeatable; -max_len keeps point sets small and fast.
  if ! build/sanitize/fuzz_$target -seed=1 -max_total_time="$seconds" -max_len=4096 -timeout=20 \
      -rss_limit_mb=4096 -artifact_prefix=build/sanitize/ -print_final_stats=1 \
      "$corpus" "$seeds" 2>build/sanitize/fuzz_$target.log; then
    tail -40 build/sanitize/fuzz_$target.log
    status=1
  else
    grep -E "stat::number_of_executed_units|Done" build/sanitize/fuzz_$target.log || true
  fi
done
exit $status
