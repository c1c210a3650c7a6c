#!/bin/sh
# SPDX-License-Identifier: Apache-2.0
# Reruns the model-selection experiments of doc/principal-point-and-model.md:
#   doc/data/model_selection_given_pp.csv,     model_selection_given_pp.md     (true point given)
#   doc/data/model_selection_estimated_pp.csv, model_selection_estimated_pp.md (point estimated)
# Usage: tools/model_selection.sh [BUILD_DIR] [IMAGES_PER_MODEL]
#        (defaults: build, 20; the program is built if missing)
set -eu
root=$(cd "$(dirname "$0")/.." && pwd)
build=$(cd "${1:-$root/build}" && pwd)
images=${2:-20}
[ -x "$build/bench/exp_model_selection" ] || cmake --build "$build" --target exp_model_selection
mkdir -p "$root/doc/data"
cd "$root"
"$build/bench/exp_model_selection" --images "$images" --rvl 500 --data doc/data \
    > doc/data/model_selection_given_pp.md
"$build/bench/exp_model_selection" --images "$images" --rvl 500 --estimate-pp --data doc/data \
    > doc/data/model_selection_estimated_pp.md
cat doc/data/model_selection_given_pp.md doc/data/model_selection_estimated_pp.md
