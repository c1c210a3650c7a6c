#!/bin/sh
# SPDX-License-Identifier: Apache-2.0
# Reproduces the accuracy study of the minimal solvers in doc/solvers.md:
#   doc/data/solver_accuracy_<model>.csv     bench/exp_solver_accuracy (seeded, deterministic)
#   doc/figures/solver_accuracy_<model>.png  gnuplot: median r_vl and normal error vs pixel noise
# Usage: tools/solver_accuracy.sh [BUILD_DIR] [TRIALS]   (default: build, 400 samples per point;
#        the experiment is built if missing)
set -eu
root=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$root/build}
trials=${2:-400}
exp="$build/bench/exp_solver_accuracy"
if [ ! -x "$exp" ]; then
    cmake --build "$build" --target exp_solver_accuracy
fi
mkdir -p "$root/doc/data" "$root/doc/figures"
"$exp" "$root/doc/data" "$trials"

for model in para hyper equiangular stereographic orthographic equisolid; do
    csv="$root/doc/data/solver_accuracy_$model.csv"
    png="$root/doc/figures/solver_accuracy_$model.png"
    gnuplot <<EOF
set terminal pngcairo size 1100,500 font "Sans,10"
set output "$png"
set datafile separator ","
set multiplot layout 1,2 title "$model: minimal solvers under pixel noise (r_{vl} = 400 px; median over $trials samples)"
set key below horizontal maxrows 2 font "Sans,8" width -2
set xlabel "pixel noise sigma (px)" offset 0,0.4
set grid
set xlabel "pixel noise sigma (px)"
set xrange [0.4:3.1]
set logscale y
# one line per solver (colour) and sample spread (solid: 200 px, dashed: 60 px); sigma = 0 (the
# bias, in the tables of doc/solvers.md) is left out of the log plots
rows(s, spread) = sprintf("< awk -F, '\$3 == \"%s\" && \$1 == %d && \$2 > 0' $csv", s, spread)
set ylabel "median |r_{vl} error| (%)"
plot rows("3pt", 200) using 2:4 with linespoints lw 2 lc rgb "#1f77b4" pt 7 title "3 points, S = 200 px", \
     rows("2pt_first", 200) using 2:4 with linespoints lw 2 lc rgb "#d62728" pt 5 title "2 points 1st order, 200", \
     rows("2pt_second", 200) using 2:4 with linespoints lw 2 lc rgb "#2ca02c" pt 9 title "2 points 2nd order, 200", \
     rows("2pt_eq32", 200) using 2:4 with linespoints lw 2 lc rgb "#9467bd" pt 11 title "2 points eq 32, 200", \
     rows("3pt", 60) using 2:4 with linespoints lw 2 dt 2 lc rgb "#1f77b4" pt 6 title "3 points, S = 60 px", \
     rows("2pt_first", 60) using 2:4 with linespoints lw 2 dt 2 lc rgb "#d62728" pt 4 title "2 points 1st order, 60", \
     rows("2pt_second", 60) using 2:4 with linespoints lw 2 dt 2 lc rgb "#2ca02c" pt 8 title "2 points 2nd order, 60", \
     rows("2pt_eq32", 60) using 2:4 with linespoints lw 2 dt 2 lc rgb "#9467bd" pt 10 title "2 points eq 32, 60"
set ylabel "median normal error (deg)"
plot rows("3pt", 200) using 2:5 with linespoints lw 2 lc rgb "#1f77b4" pt 7 notitle, \
     rows("2pt_first", 200) using 2:5 with linespoints lw 2 lc rgb "#d62728" pt 5 notitle, \
     rows("2pt_second", 200) using 2:5 with linespoints lw 2 lc rgb "#2ca02c" pt 9 notitle, \
     rows("2pt_eq32", 200) using 2:5 with linespoints lw 2 lc rgb "#9467bd" pt 11 notitle, \
     rows("3pt", 60) using 2:5 with linespoints lw 2 dt 2 lc rgb "#1f77b4" pt 6 notitle, \
     rows("2pt_first", 60) using 2:5 with linespoints lw 2 dt 2 lc rgb "#d62728" pt 4 notitle, \
     rows("2pt_second", 60) using 2:5 with linespoints lw 2 dt 2 lc rgb "#2ca02c" pt 8 notitle, \
     rows("2pt_eq32", 60) using 2:5 with linespoints lw 2 dt 2 lc rgb "#9467bd" pt 10 notitle
unset multiplot
EOF
    echo "wrote $png"
done

# The summary table of doc/solvers.md: bias (sigma = 0) and sigma = 1, 3 px, per model, solver
# and spread: median r_vl error (%), median normal error (deg), failure rate.
summary="$root/doc/data/solver_accuracy_summary.md"
{
    echo "| model | solver | S (px) | bias: r_vl % / n deg | sigma 1: r_vl % / n deg / fail | sigma 3: r_vl % / n deg / fail |"
    echo "|---|---|---:|---|---|---|"
    for model in para hyper equiangular stereographic orthographic equisolid; do
        awk -F, -v model="$model" '
            NR > 1 { key = $3 "," $1; r[key "," $2] = $4; n[key "," $2] = $5; f[key "," $2] = $6
                     if (!(key in seen)) { seen[key] = 1; order[++k] = key } }
            function g(x) { return x == 0 ? "0" : x < 0.01 ? sprintf("%.1e", x) : sprintf("%.3g", x) }
            END { for (i = 1; i <= k; ++i) { split(order[i], a, ",")
                      printf "| %s | %s | %s | %s / %s | %s / %s / %.2f | %s / %s / %.2f |\n", model, a[1], a[2],
                          g(r[order[i] ",0"]), g(n[order[i] ",0"]),
                          g(r[order[i] ",1"]), g(n[order[i] ",1"]), f[order[i] ",1"],
                          g(r[order[i] ",3"]), g(n[order[i] ",3"]), f[order[i] ",3"] } }' \
            "$root/doc/data/solver_accuracy_$model.csv"
    done
} > "$summary"
echo "wrote $summary"
