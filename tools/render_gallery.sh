#!/bin/sh
# SPDX-License-Identifier: Apache-2.0
# Renders the figures of doc/simulation.md with the render_corridor sample:
#   doc/figures/simulated_models.png  one image per camera model, corridor and vertical views
#   doc/figures/simulated_truth.png   one image with its ground-truth curves drawn on it
# Usage: tools/render_gallery.sh [BUILD_DIR]    (default: build; the sample is built if missing)
set -eu
root=$(cd "$(dirname "$0")/.." && pwd)
build=$(cd "${1:-$root/build}" && pwd)
sample="$build/samples/omnilines_sample_render_corridor"
if [ ! -x "$sample" ]; then
    cmake --build "$build" --target omnilines_sample_render_corridor
fi
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
(cd "$tmp" && "$sample")
mkdir -p "$root/doc/figures"
cp "$tmp/simulated_models.png" "$tmp/simulated_truth.png" "$root/doc/figures/"
echo "wrote $root/doc/figures/simulated_models.png and simulated_truth.png"
