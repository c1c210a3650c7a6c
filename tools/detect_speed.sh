#!/bin/sh
# Reruns the speed benchmark of doc/detector.md: detection time for 1024 x 768 images with one
# and two threads next to cv::Canny on the same images, into doc/data/detect_speed.md.
# Timings depend on the machine and on its load; the file records both.
# Usage: tools/detect_speed.sh [BUILD_DIR] [RUNS]
set -eu
root=$(cd "$(dirname "$0")/.." && pwd)
build=$(cd "${1:-$root/build}" && pwd)
runs=${2:-21}
[ -x "$build/bench/bench_detect" ] || cmake --build "$build" --target bench_detect
mkdir -p "$root/doc/data"
out="$root/doc/data/detect_speed.md"
{
    echo "Machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //'),"
    echo "load average before the run: $(cut -d' ' -f1-3 /proc/loadavg)."
    echo
    "$build/bench/bench_detect" --runs "$runs"
} > "$out"
echo "wrote $out"
