#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# One command for a fresh Debian 12 machine: installs the dependencies, builds omnilines, and
# runs omnicalib on the bundled sample. Results go to out/.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
bash tools/deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j2
mkdir -p out
omnicalib=./build/apps/omnicalib/omnicalib
# The main job on the bundled sample (a fisheye corridor rendered by omnilines' own simulator,
# samples/data/corridor_equiangular_truth.yaml has its ground truth: r_vl = 448 px).
"$omnicalib" detect samples/data/corridor_equiangular.png --model equiangular \
    -o out/calibration.yaml --overlay out/overlay.png
echo "setup: done. omnicalib is $omnicalib"
echo "       out/calibration.yaml holds r_vl and the line-images; out/overlay.png shows them"
