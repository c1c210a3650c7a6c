#!/bin/sh
# SPDX-License-Identifier: Apache-2.0
# Renders the figures of the harder scenes in doc/simulation.md with omnicalib:
#   doc/figures/simulated_distractors.png  stereographic, axis along the corridor, curved
#                                          distractors (0.5 per square metre), noise sigma 4
#   doc/figures/simulated_optics.png       para, axis vertical, rim band and camera reflection
# Usage: tools/render_hard_cases.sh [BUILD_DIR]   (default: build; omnicalib is built if missing)
set -eu
root=$(cd "$(dirname "$0")/.." && pwd)
build=$(cd "${1:-$root/build}" && pwd)
omnicalib="$build/apps/omnicalib/omnicalib"
[ -x "$omnicalib" ] || cmake --build "$build" --target omnicalib
mkdir -p "$root/doc/figures"
"$omnicalib" simulate render --model stereographic --size 640x480 --view corridor \
    --max-elevation 105 --distractors 0.5 --distractor-seed 3 --noise 4 \
    -o "$root/doc/figures/simulated_distractors.png"
"$omnicalib" simulate render --model para --size 640x480 --rvl 170 --view vertical \
    --max-elevation 105 --rim-band --reflection -o "$root/doc/figures/simulated_optics.png"
