#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Builds omnilines (warnings are errors) and runs the whole test suite with CTest.
#   bash tools/run_tests.sh             Release build in build/
#   bash tools/run_tests.sh --sanitize  AddressSanitizer + UndefinedBehaviorSanitizer build in build-asan/
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="$root/build"
flags=(-DCMAKE_BUILD_TYPE=Release -DOMNILINES_WERROR=ON)
if [ "${1:-}" = "--sanitize" ]; then
  build="$root/build-asan"
  # -O1 -g1: line tables for the reports, and a build that fits the CI budget on 2 cores.
  flags=(-DCMAKE_BUILD_TYPE=RelWithDebInfo "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -g1" -DOMNILINES_WERROR=ON -DOMNILINES_SANITIZE=ON
         -DOMNILINES_BUILD_BENCHMARKS=OFF)
  export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1}"
  export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"
  export LSAN_OPTIONS="${LSAN_OPTIONS:-suppressions=$root/tools/lsan.supp}"
fi
cmake -S "$root" -B "$build" "${flags[@]}" >/dev/null
cmake --build "$build" -j2
ctest --test-dir "$build" --output-on-failure -j2
