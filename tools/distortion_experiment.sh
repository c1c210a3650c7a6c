#!/bin/sh
# SPDX-License-Identifier: Apache-2.0
# Radial distortion from line-images, for doc/distortion.md: rendered distorted corridors of every
# model and the real cameras of SHARED_DATA_DIR/real-calibrated against their reference profiles
# (tools/distortion_experiment.py). Writes doc/data/distortion.md and the profile curves
# doc/data/distortion_curves.csv, what line-images cannot see of the reference profiles
# (tools/invisible_scale.py: doc/data/invisible_scale.md), then the plot
# doc/images/distortion_profiles.png. Needs the
# Python module and python3-opencv. About 10 min on 2 cores.
# Usage: tools/distortion_experiment.sh [BUILD_DIR] [SHARED_DATA_DIR]
set -eu
root=$(cd "$(dirname "$0")/.." && pwd)
build=$(cd "${1:-$root/build}" && pwd)
shared=${2:-$root/../shared/data}
cmake --build "$build" --target omnicalib omnilines_python
mkdir -p "$root/doc/data" "$root/doc/images"
trap 'rm -f "$root/doc/data/distortion.md.tmp" "$root/doc/data/distortion_curves.csv.tmp"' EXIT
PYTHONPATH="$build/python/package" /usr/bin/python3 "$root/tools/distortion_experiment.py" \
    --omnicalib "$build/apps/omnicalib/omnicalib" --calibrated "$shared/real-calibrated" \
    --curves "$root/doc/data/distortion_curves.csv.tmp" > "$root/doc/data/distortion.md.tmp"
mv "$root/doc/data/distortion.md.tmp" "$root/doc/data/distortion.md"
mv "$root/doc/data/distortion_curves.csv.tmp" "$root/doc/data/distortion_curves.csv"
PYTHONPATH="$build/python/package" /usr/bin/python3 "$root/tools/invisible_scale.py" \
    "$shared/real-calibrated" > "$root/doc/data/invisible_scale.md"
/usr/bin/python3 "$root/tools/plot_distortion_profiles.py" "$root/doc/data/distortion_curves.csv" \
    "$root/doc/images/distortion_profiles.png"
cat "$root/doc/data/distortion.md" "$root/doc/data/invisible_scale.md"
