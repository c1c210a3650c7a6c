#!/bin/sh
# SPDX-License-Identifier: Apache-2.0
# Measures LineImageDetector on the harder rendered cases (curved distractors with noise sigma 4;
# rim band and camera reflection), every model, both views, the three minimal solvers:
#   doc/data/detect_hard.csv   one row per image and solver
#   doc/data/detect_hard.md    the summary table (also printed), quoted in doc/simulation.md
# Usage: tools/detect_hard.sh [BUILD_DIR] [--quick | --images N | --solvers 3pt,2pt,2pt2 | ...]
#        (default build dir: build; the program is built if missing; the default run, 3 images
#        per model, view and scene, takes about 5 min on one core)
set -eu
root=$(cd "$(dirname "$0")/.." && pwd)
build="$root/build"
if [ $# -gt 0 ] && [ "${1#--}" = "$1" ]; then
    build=$1
    shift
fi
build=$(cd "$build" && pwd)
[ -x "$build/bench/exp_detect_hard" ] || cmake --build "$build" --target exp_detect_hard
mkdir -p "$root/doc/data"
cd "$root"
"$build/bench/exp_detect_hard" --data doc/data "$@"
