#!/bin/sh
# SPDX-License-Identifier: Apache-2.0
# The straightness check of issue 16 for doc/distortion.md: per camera of
# SHARED_DATA_DIR/real-calibrated, calibrations with --distortion none, 2 and auto, the RMS
# distance of the line-images' pixels to straight lines in perspective views under each, and
# rectified views before and after (tools/straightness_check.py). Writes
# doc/data/straightness.md and doc/images/straightness_*.png; the omnicalib results stay in
# BUILD_DIR/straightness. The input images are read in place, never copied. Needs the Python
# module and python3-opencv. About 3 min on 2 cores (omnicalib --threads 1).
# Usage: tools/straightness_check.sh [BUILD_DIR] [SHARED_DATA_DIR]
#   BUILD_DIR        default: build (configured with cmake; omnicalib and the Python module built)
#   SHARED_DATA_DIR  default: ../shared/data
set -eu
root=$(cd "$(dirname "$0")/.." && pwd)
build=$(cd "${1:-$root/build}" && pwd)
shared=${2:-$root/../shared/data}
if [ ! -d "$shared/real-calibrated" ]; then
    echo "straightness_check.sh: no real-calibrated/ in '$shared' (the shared data folder)" >&2
    exit 2
fi
cmake --build "$build" --target omnicalib omnilines_python
mkdir -p "$root/doc/data" "$root/doc/images" "$build/straightness"
PYTHONPATH="$build/python/package" /usr/bin/python3 "$root/tools/straightness_check.py" \
    --omnicalib "$build/apps/omnicalib/omnicalib" --shared "$shared" \
    --markdown "$root/doc/data/straightness.md" --figures "$root/doc/images" \
    --work "$build/straightness"
echo "wrote doc/data/straightness.md and doc/images/straightness_*.png"
