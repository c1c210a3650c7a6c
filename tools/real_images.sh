#!/bin/sh
# SPDX-License-Identifier: Apache-2.0
# The real-image benchmark of issue 13 for doc/real_images.md: the omnicalib binary (detect with
# the principal point given and estimated, calibrate-images) on every camera of
# SHARED_DATA_DIR/real-calibrated and SHARED_DATA_DIR/real. Writes doc/data/real_images.csv,
# doc/data/real_images_per_image.csv, doc/data/real_images.md and the overlays
# doc/figures/real_images_*.jpg (512 px wide); the YAML results stay in BUILD_DIR/real-images.
# The input images are read in place, never copied. Takes about 2 min on 2 cores.
# Usage: tools/real_images.sh [BUILD_DIR] [SHARED_DATA_DIR]
#   BUILD_DIR        default: build (configured with cmake; omnicalib and exp_real_images built)
#   SHARED_DATA_DIR  default: ../shared/data
set -eu
root=$(cd "$(dirname "$0")/.." && pwd)
build=$(cd "${1:-$root/build}" && pwd)
shared=${2:-$root/../shared/data}
if [ ! -d "$shared/real-calibrated" ] && [ ! -d "$shared/real" ]; then
    echo "real_images.sh: no real-calibrated/ or real/ in '$shared'" >&2
    exit 2
fi
cmake --build "$build" --target omnicalib exp_real_images
mkdir -p "$root/doc/data" "$root/doc/figures"
cd "$root"
trap 'rm -f doc/data/real_images.md.tmp' EXIT
"$build/bench/exp_real_images" --omnicalib "$build/apps/omnicalib/omnicalib" \
    --calibrated "$shared/real-calibrated" --real "$shared/real" --data doc/data \
    --figures doc/figures --work "$build/real-images" --threads 1 > doc/data/real_images.md.tmp
mv doc/data/real_images.md.tmp doc/data/real_images.md
echo "wrote doc/data/real_images.csv, doc/data/real_images_per_image.csv, doc/data/real_images.md and doc/figures/real_images_*.jpg"
