#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Reproduces the experiments of Barreto & Araujo 2006 [BA] (Fig 2, 5, 6, 7, 9):
# runs bench/exp_ba_* (100 runs per setting), writes doc/data/ba_*.csv and renders
# doc/figures/ba_*.png with gnuplot.
#   tools/reproduce_barreto.sh [BUILD_DIR=build] [RUNS=100]
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
runs=${2:-100}
case "$build" in /*) ;; *) build="$PWD/$build" ;; esac
cmake --build "$build" --target exp_ba_fig2 exp_ba_fig5 exp_ba_fig67 exp_ba_fig9
mkdir -p doc/data doc/figures
for e in fig2 fig5 fig67 fig9; do "$build/bench/exp_ba_$e" doc/data "$runs"; done

gnuplot <<'GP'
set terminal pngcairo size 1000,420 font "sans,10"
set datafile separator ","
set key top left
set grid

set output "doc/figures/ba_fig2.png"
set multiplot layout 1,2 title "[BA Fig 2] standard conic fitters, 100 points (median over the runs)"
set logscale y
set xlabel "noise sigma (px), whole ellipse"
set ylabel "RMS distance of the true ellipse to the fit (px)"
plot "doc/data/ba_fig2_noise.csv" u 1:2 w lp t "LMS", "" u 1:5 w lp t "AMS", "" u 1:8 w lp t "FF", \
     "" u 1:11 w lp t "GRAD", "" u 1:14 w lp t "ORTHO"
set xlabel "occlusion (deg of the ellipse hidden), sigma = 2 px"
plot "doc/data/ba_fig2_occlusion.csv" u 1:2 w lp t "LMS", "" u 1:5 w lp t "AMS", "" u 1:8 w lp t "FF", \
     "" u 1:11 w lp t "GRAD", "" u 1:14 w lp t "ORTHO"
unset multiplot
unset logscale y

set terminal pngcairo size 1000,800 font "sans,10"
set output "doc/figures/ba_fig5.png"
set multiplot layout 2,2 title "[BA Fig 5] K = 3, skewless, known aspect ratio (closed form), 100 runs: RMS (top) and median (bottom)"
set xlabel "noise sigma (px)"
set logscale y
set ylabel "RMS error of f_c (px)"
plot for [s in "170,300 170,80 90,140 70,20"] "< awk -F, -v s=".s." 'NR>1 && $1\",\"$2==s' doc/data/ba_fig5.csv" u 3:4 w lp t "theta,N = ".s
set ylabel "RMS error of the centre (px)"
plot for [s in "170,300 170,80 90,140 70,20"] "< awk -F, -v s=".s." 'NR>1 && $1\",\"$2==s' doc/data/ba_fig5.csv" u 3:5 w lp t "theta,N = ".s
set ylabel "median error of f_c (% of f_c)"
plot for [s in "170,300 170,80 90,140 70,20"] "< awk -F, -v s=".s." 'NR>1 && $1\",\"$2==s' doc/data/ba_fig5.csv" u 3:($6*100) w lp t "theta,N = ".s
set ylabel "median error of the centre (% of f_c)"
plot for [s in "170,300 170,80 90,140 70,20"] "< awk -F, -v s=".s." 'NR>1 && $1\",\"$2==s' doc/data/ba_fig5.csv" u 3:($7*100) w lp t "theta,N = ".s
unset multiplot
set terminal pngcairo size 1000,420 font "sans,10"

set output "doc/figures/ba_fig6.png"
set key center right
set multiplot layout 1,2 title "[BA Fig 6] general case, K = 3, theta = 170"
unset logscale y
set xlabel "noise sigma (px)"
set ylabel "convergence failure rate"
set yrange [0:1]
plot for [n in "300 170 80"] "< awk -F, -v n=".n." 'NR>1 && $2==n' doc/data/ba_fig6.csv" u 4:5 w lp t "N = ".n." (two starts)", \
     for [n in "300 170 80"] "< awk -F, -v n=".n." 'NR>1 && $2==n' doc/data/ba_fig6.csv" u 4:6 w lp dt 2 t "N = ".n." (AMS start only, as in BA)"
set yrange [*:*]
set logscale y
set ylabel "median error of f_c (px)"
plot for [n in "300 170 80"] "< awk -F, -v n=".n." 'NR>1 && $2==n' doc/data/ba_fig6.csv" u 4:9 w lp t "N = ".n
unset multiplot

set terminal pngcairo size 1000,800 font "sans,10"
set output "doc/figures/ba_fig7.png"
set key top left
set multiplot layout 2,2 title "[BA Fig 7] general case, K = 3, 5, 7, 9 lines, theta = 140, N = 140 (median over successful runs)"
set xlabel "noise sigma (px)"
set ylabel "aspect ratio error"
plot for [k in "3 5 7 9"] "< awk -F, -v k=".k." 'NR>1 && $1==k' doc/data/ba_fig7.csv" u 4:7 w lp t "K = ".k
set ylabel "skew error (px)"
plot for [k in "3 5 7 9"] "< awk -F, -v k=".k." 'NR>1 && $1==k' doc/data/ba_fig7.csv" u 4:8 w lp t "K = ".k
set ylabel "focal length error (px)"
plot for [k in "3 5 7 9"] "< awk -F, -v k=".k." 'NR>1 && $1==k' doc/data/ba_fig7.csv" u 4:9 w lp t "K = ".k
set ylabel "image centre error (px)"
plot for [k in "3 5 7 9"] "< awk -F, -v k=".k." 'NR>1 && $1==k' doc/data/ba_fig7.csv" u 4:10 w lp t "K = ".k
unset multiplot

set terminal pngcairo size 700,450 font "sans,10"
set output "doc/figures/ba_fig9.png"
set title "[BA Fig 9] one line-image, theta = 80, N = 40: median RMS distance to the whole true line-image"
set xlabel "noise sigma (px)"
set ylabel "px"
plot "doc/data/ba_fig9.csv" u 1:2 w lp t "AMS", "" u 1:3 w lp t "FF", "" u 1:4 w lp t "DLE", "" u 1:5 w lp t "CATPARB"
GP
echo "figures in doc/figures/ba_*.png"
