#!/bin/sh
# SPDX-License-Identifier: Apache-2.0
# Reruns the multi-image experiment of doc/multi-image.md (exp_multi_image):
#   doc/data/multi_image.csv, multi_image_images.csv, multi_image.md        (principal point true)
#   doc/data/multi_image_pp.csv, multi_image_pp_images.csv, multi_image_pp.md
#       (principal point started 4 px off and refined jointly)
# Usage: tools/multi_image.sh [BUILD_DIR] [IMAGES] [SIZE]
#        (defaults: build, 10, 640x480; the program is built if missing)
set -eu
root=$(cd "$(dirname "$0")/.." && pwd)
build=$(cd "${1:-$root/build}" && pwd)
images=${2:-10}
size=${3:-640x480}
[ -x "$build/bench/exp_multi_image" ] || cmake --build "$build" --target exp_multi_image
mkdir -p "$root/doc/data"
cd "$root"
"$build/bench/exp_multi_image" --size "$size" --images "$images" --data doc/data \
    > doc/data/multi_image.md
"$build/bench/exp_multi_image" --size "$size" --images "$images" --data doc/data --tag pp \
    --pp-offset 3,-2.5 --refine-pp > doc/data/multi_image_pp.md
echo "wrote doc/data/multi_image*.csv and doc/data/multi_image*.md"
