#!/bin/sh
# SPDX-License-Identifier: Apache-2.0
# Reruns the principal-point experiments of doc/principal-point-and-model.md:
#   doc/data/principal_point_frame.csv,  principal_point_frame.md   (full frame, r_vl 750 px)
#   doc/data/principal_point_circle.csv, principal_point_circle.md  (image circle 370 px, r_vl 330 px)
# Usage: tools/principal_point.sh [BUILD_DIR] [IMAGES_PER_MODEL]
#        (defaults: build, 20; the program is built if missing)
set -eu
root=$(cd "$(dirname "$0")/.." && pwd)
build=$(cd "${1:-$root/build}" && pwd)
images=${2:-20}
[ -x "$build/bench/exp_principal_point" ] || cmake --build "$build" --target exp_principal_point
mkdir -p "$root/doc/data"
cd "$root"
"$build/bench/exp_principal_point" --images "$images" --rvl 750 --data doc/data --tag frame \
    > doc/data/principal_point_frame.md
"$build/bench/exp_principal_point" --images "$images" --rvl 330 --circle 370 --data doc/data \
    --tag circle > doc/data/principal_point_circle.md
cat doc/data/principal_point_frame.md doc/data/principal_point_circle.md
