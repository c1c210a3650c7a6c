#!/bin/sh
# SPDX-License-Identifier: Apache-2.0
# The hyper focal estimated from line-images, for doc/hyper-focal.md: rendered hyperbolic-mirror
# corridors of known focal and the real hypercatadioptric images of SHARED_DATA_DIR/real
# (tools/hyper_focal_experiment.py). Writes doc/data/hyper_focal.md. Needs python3-opencv.
# About 3 min on 2 cores.
# Usage: tools/hyper_focal_experiment.sh [BUILD_DIR] [SHARED_DATA_DIR]
set -eu
root=$(cd "$(dirname "$0")/.." && pwd)
build=$(cd "${1:-$root/build}" && pwd)
shared=${2:-$root/../shared/data}
cmake --build "$build" --target omnicalib
mkdir -p "$root/doc/data"
trap 'rm -f "$root/doc/data/hyper_focal.md.tmp"' EXIT
/usr/bin/python3 "$root/tools/hyper_focal_experiment.py" \
    --omnicalib "$build/apps/omnicalib/omnicalib" --shared "$shared" \
    > "$root/doc/data/hyper_focal.md.tmp"
mv "$root/doc/data/hyper_focal.md.tmp" "$root/doc/data/hyper_focal.md"
cat "$root/doc/data/hyper_focal.md"
