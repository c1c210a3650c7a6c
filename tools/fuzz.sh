#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Builds the libFuzzer targets of fuzz/ with clang (ASan + UBSan + libFuzzer) in build-fuzz/ and
# runs each for a bounded time on a scratch copy of its committed seed corpus (fuzz/corpus/).
#   bash tools/fuzz.sh [SECONDS_PER_TARGET]    default 60
# Exits non-zero when a target crashes, printing the reproducer; replay one with
#   build-fuzz/fuzz/fuzz_<target> <reproducer>
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
seconds="${1:-60}"
build="$root/build-fuzz"
targets=(points_csv calibration_yaml detector)
command -v clang++ >/dev/null || { echo "fuzz: clang++ not found (bash tools/deps.sh)"; exit 1; }
# Only the library and the three targets: no CLI11, tests, benchmarks or samples.
cmake -S "$root" -B "$build" -DCMAKE_CXX_COMPILER=clang++ \
  -DCMAKE_BUILD_TYPE=RelWithDebInfo "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -g1" \
  -DOMNILINES_WERROR=ON -DOMNILINES_SANITIZE=ON -DOMNILINES_FUZZ=ON -DBUILD_SHARED_LIBS=OFF \
  -DOMNILINES_BUILD_APPS=OFF -DOMNILINES_BUILD_TESTS=OFF -DOMNILINES_BUILD_BENCHMARKS=OFF \
  -DOMNILINES_BUILD_SAMPLES=OFF >/dev/null
cmake --build "$build" -j2 --target "${targets[@]/#/fuzz_}"
export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"
export LSAN_OPTIONS="${LSAN_OPTIONS:-suppressions=$root/tools/lsan.supp}"
export OPENCV_LOG_LEVEL=ERROR
scratch="$(mktemp -d)"  # a fresh scratch folder under $TMPDIR
failed=0
for t in "${targets[@]}"; do
  work="$scratch/$t"
  mkdir -p "$work/corpus" "$work/artifacts"
  cp "$root/fuzz/corpus/$t/"* "$work/corpus/"
  log="$work/log.txt"
  if "$build/fuzz/fuzz_$t" -max_total_time="$seconds" -timeout=30 -rss_limit_mb=2048 \
       -print_final_stats=1 -artifact_prefix="$work/artifacts/" "$work/corpus" >"$log" 2>&1; then
    runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log")
    speed=$(sed -n 's/^stat::average_exec_per_sec: *//p' "$log")
    echo "fuzz: $t ok: $runs runs in ${seconds} s ($speed exec/s), corpus $(ls "$work/corpus" | wc -l) files"
  else
    failed=1
    echo "fuzz: $t FAILED; log $log"
    grep -m 3 -E "ERROR|SUMMARY|runtime error" "$log" || true
    for a in "$work/artifacts/"*; do [ -e "$a" ] && echo "fuzz: reproducer $a"; done
  fi
done
[ "$failed" -eq 0 ] && rm -rf "$scratch"
exit "$failed"
