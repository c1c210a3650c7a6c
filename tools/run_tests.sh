#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Builds omnilines (warnings are errors) and runs the whole test suite with CTest.
#   bash tools/run_tests.sh             Release build in build/
#   bash tools/run_tests.sh --sanitize  AddressSanitizer + UndefinedBehaviorSanitizer build in build-asan/
#   bash tools/run_tests.sh --build-only TARGET...
#                                       configure build/ exactly as the first form and build only
#                                       TARGET (tools/setup.sh builds omnicalib so; the test run
#                                       after it then reuses that build instead of redoing it)
# Compiles through ccache when it is installed (the OMNILINES_CCACHE option); uses every core.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
jobs="$(nproc)"
build="$root/build"
flags=(-DCMAKE_BUILD_TYPE=Release -DOMNILINES_WERROR=ON)
targets=()
run_ctest=1
case "${1:-}" in
  --sanitize)
    build="$root/build-asan"
    # -O1 -g1: line tables for the reports, and a build that fits the CI budget on 2 cores.
    flags=(-DCMAKE_BUILD_TYPE=RelWithDebInfo "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -g1" -DOMNILINES_WERROR=ON -DOMNILINES_SANITIZE=ON
           -DOMNILINES_BUILD_BENCHMARKS=OFF)
    export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1}"
    export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"
    export LSAN_OPTIONS="${LSAN_OPTIONS:-suppressions=$root/tools/lsan.supp}"
    ;;
  --build-only)
    shift
    [ $# -gt 0 ] || { echo "run_tests: --build-only needs at least one target" >&2; exit 2; }
    targets=(--target "$@")
    run_ctest=0
    ;;
  "") ;;
  *) echo "run_tests: unknown option '$1' (--sanitize or --build-only TARGET...)" >&2; exit 2 ;;
esac
cmake -S "$root" -B "$build" "${flags[@]}" >/dev/null
cmake --build "$build" -j"$jobs" "${targets[@]}"
if [ "$run_ctest" -eq 1 ]; then
  ctest --test-dir "$build" --output-on-failure -j"$jobs"
fi
