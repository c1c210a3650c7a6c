#!/bin/sh
# SPDX-License-Identifier: Apache-2.0
# Reruns the speed benchmark of doc/detector.md: detection time for 1024 x 768 images with one
# and two threads next to cv::Canny on the same images, into doc/data/detect_speed.md.
# Timings depend on the machine and on its load; the file records both.
# With the real sample images present (../shared/data/real), two of them are timed too.
# Usage: tools/detect_speed.sh [BUILD_DIR] [RUNS] [REAL_IMAGES_DIR]
set -eu
root=$(cd "$(dirname "$0")/.." && pwd)
build=$(cd "${1:-$root/build}" && pwd)
runs=${2:-21}
real=${3:-$root/../shared/data/real}
[ -x "$build/bench/bench_detect" ] || cmake --build "$build" --target bench_detect
mkdir -p "$root/doc/data"
out="$root/doc/data/detect_speed.md"
{
    echo "Machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //'),"
    echo "load average before the run: $(cut -d' ' -f1-3 /proc/loadavg)."
    echo
    "$build/bench/bench_detect" --runs "$runs"
    if [ -f "$real/fisheyeEquiangular_1024x768_03.jpg" ]; then
        echo
        echo "Real images (no mask: the valid area is found automatically):"
        echo
        "$build/bench/bench_detect" --runs "$runs" --model equiangular \
            --image "$real/fisheyeEquiangular_1024x768_03.jpg" | sed -n '3,5p'
        "$build/bench/bench_detect" --runs "$runs" --model para \
            --image "$real/paracat_1024x768_01.jpg" | sed -n '5p'
    fi
} > "$out"
echo "wrote $out"
