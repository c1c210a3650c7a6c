#!/bin/sh
# SPDX-License-Identifier: Apache-2.0
# Reruns the detector on the real sample images (../shared/data/real, see its README) for
# doc/detector.md: doc/data/detect_real.csv, doc/data/detect_real.md and the overlays
# doc/figures/real_*.jpg (512 px wide). The input images are read in place, never copied.
# Usage: tools/detect_real.sh [BUILD_DIR] [REAL_IMAGES_DIR]
set -eu
root=$(cd "$(dirname "$0")/.." && pwd)
build=$(cd "${1:-$root/build}" && pwd)
real=${2:-$root/../shared/data/real}
[ -x "$build/bench/exp_detect_real" ] || cmake --build "$build" --target exp_detect_real
mkdir -p "$root/doc/data" "$root/doc/figures"
cd "$root"
"$build/bench/exp_detect_real" --real "$real" --data doc/data --figures doc/figures \
    > doc/data/detect_real.md
echo "wrote doc/data/detect_real.csv, doc/data/detect_real.md and doc/figures/real_*.jpg"
