#!/bin/sh
# SPDX-License-Identifier: Apache-2.0
# How far the chessboard references of SHARED_DATA_DIR/real-calibrated are measured (the largest
# elevation theta of a board corner) and how the ideal models fitted by omnicalib detect compare
# with the reference profile r(theta) inside that field and beyond it, for doc/real_images.md:
# writes doc/data/reference_coverage.md. Needs the Python module (OMNILINES_PYTHON) and
# python3-opencv. About 2 min on 2 cores.
# Usage: tools/reference_coverage.sh [BUILD_DIR] [SHARED_DATA_DIR]
set -eu
root=$(cd "$(dirname "$0")/.." && pwd)
build=$(cd "${1:-$root/build}" && pwd)
shared=${2:-$root/../shared/data}
if [ ! -d "$shared/real-calibrated" ]; then
    echo "reference_coverage.sh: no real-calibrated/ in '$shared'" >&2
    exit 2
fi
cmake --build "$build" --target omnicalib omnilines_python
mkdir -p "$root/doc/data"
trap 'rm -f "$root/doc/data/reference_coverage.md.tmp"' EXIT
PYTHONPATH="$build/python/package" /usr/bin/python3 "$root/tools/reference_coverage.py" \
    --omnicalib "$build/apps/omnicalib/omnicalib" --calibrated "$shared/real-calibrated" \
    > "$root/doc/data/reference_coverage.md.tmp"
mv "$root/doc/data/reference_coverage.md.tmp" "$root/doc/data/reference_coverage.md"
cat "$root/doc/data/reference_coverage.md"
