#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Regenerates the README's picture and caption numbers: the README's first command
# (omnicalib detect on the bundled rendered sample), with its overlay written as a JPEG.
#   bash tools/readme_figure.sh [BUILD_DIR]
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${1:-$root/build}"
out="$(mktemp -d)"
trap 'rm -rf "$out"' EXIT
"$build/apps/omnicalib/omnicalib" detect "$root/samples/data/corridor_equiangular.png" \
    --model equiangular -o "$out/calibration.yaml" --overlay "$root/doc/figures/readme_detection.jpg"
grep -E '^(r_vl|principal_point_status):' "$out/calibration.yaml"
grep -A2 '^principal_point:' "$out/calibration.yaml" | tr -d '\n'; echo
echo "truth: $(grep -E '^(r_vl|principal_point):' "$root/samples/data/corridor_equiangular_truth.yaml" | tr '\n' ' ')"
