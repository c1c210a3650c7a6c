#!/bin/sh
# SPDX-License-Identifier: Apache-2.0
# Reruns the accuracy experiments of doc/detector.md and draws their figures:
#   doc/data/detect_accuracy*.csv, detect_accuracy_summary.md   (exp_detect_accuracy)
#   doc/data/detect_pp_error.csv, detect_pp_error.md            (exp_detect_pp_error)
#   doc/figures/detect_rvl_error.png, detect_estimated_rvl.png, detect_normal_error.png,
#   detect_pp_error.png, detect_examples.jpg
# Usage: tools/detect_accuracy.sh [BUILD_DIR] [IMAGES_PER_SETTING]
#        (defaults: build, 5; the programs are built if missing; about 10 min on 2 cores)
set -eu
root=$(cd "$(dirname "$0")/.." && pwd)
build=$(cd "${1:-$root/build}" && pwd)
images=${2:-5}
for t in exp_detect_accuracy exp_detect_pp_error; do
    [ -x "$build/bench/$t" ] || cmake --build "$build" --target "$t"
done
mkdir -p "$root/doc/data" "$root/doc/figures"
cd "$root"
"$build/bench/exp_detect_accuracy" --images "$images" --data doc/data --figures doc/figures \
    > doc/data/detect_accuracy_summary.md
"$build/bench/exp_detect_pp_error" --images $((4 * images)) --data doc/data \
    > doc/data/detect_pp_error.md

gnuplot <<'EOF'
set datafile separator ','
set terminal pngcairo size 1500,460 font 'Sans,11'
models = "para hyper equiangular stereographic orthographic equisolid"
solvers = "3pt 2pt 2pt2"
titles = "'3 points [BC 4.1]' '2 points, first order [BC eq 28]' '2 points, second order [BC eq 31]'"
sel(m, s, col) = (strcol(1) eq m && strcol(2) eq s) ? column(col) : 1/0
set key top right font ',9'
set grid

set output 'doc/figures/detect_rvl_error.png'
set multiplot layout 1,3 title 'r_{vl} error, 1024x768, principal point given (median over images)'
do for [k=1:3] {
    s = word(solvers, k)
    set title word(titles, k)
    set xlabel 'true r_{vl} / half-diagonal'
    set ylabel '|r_{vl} / true - 1| (%)'
    set yrange [0:*]
    plot for [m in models] 'doc/data/detect_accuracy_by_rvl.csv' \
        using (sel(m, s, 3)):(sel(m, s, 5)) with linespoints title m
}
unset multiplot

set output 'doc/figures/detect_estimated_rvl.png'
set multiplot layout 1,3 title 'Estimated against true r_{vl}, normalised by the half-diagonal (mean over images) [BC Fig. 17]'
do for [k=1:3] {
    s = word(solvers, k)
    set title word(titles, k)
    set xlabel 'true r_{vl} / half-diagonal'
    set ylabel 'estimated r_{vl} / half-diagonal'
    set xrange [0.4:1]
    set yrange [0.4:1]
    plot x with lines lc 'gray' title 'exact', \
        for [m in models] 'doc/data/detect_accuracy_by_rvl.csv' \
        using (sel(m, s, 3)):(sel(m, s, 4)) with points pt 7 ps 0.8 title m
}
unset multiplot
set xrange [*:*]
set yrange [0:*]

set output 'doc/figures/detect_normal_error.png'
set multiplot layout 1,3 title 'Angle between detected and true plane normals (median over line-images) [BC Fig. 18]'
do for [k=1:3] {
    s = word(solvers, k)
    set title word(titles, k)
    set xlabel 'true r_{vl} / half-diagonal'
    set ylabel 'normal error (deg)'
    plot for [m in models] 'doc/data/detect_accuracy_by_rvl.csv' \
        using (sel(m, s, 3)):(sel(m, s, 6)) with linespoints title m
}
unset multiplot

set terminal pngcairo size 1100,460 font 'Sans,11'
set output 'doc/figures/detect_pp_error.png'
selm(m, col) = strcol(1) eq m ? column(col) : 1/0
set multiplot layout 1,2 title 'Principal point error, r_{vl} = 750 px, 1024x768, 3-point solver [BC Fig. 19]'
set title '(a) r_{vl} error'
set xlabel 'principal point noise sigma (px, per axis)'
set ylabel 'median |r_{vl} / true - 1| (%)'
plot for [m in models] 'doc/data/detect_pp_error.csv' using (selm(m, 2)):(selm(m, 5)) \
    with linespoints title m
set title '(b) normal error'
set ylabel 'median angle to the true normal (deg)'
plot for [m in models] 'doc/data/detect_pp_error.csv' using (selm(m, 2)):(selm(m, 7)) \
    with linespoints title m
unset multiplot
EOF
echo "wrote doc/data/detect_*.csv, doc/data/detect_*.md and doc/figures/detect_*"
