#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Reproduces [BC §6.2, Fig 22b] on a rendered sequence of a moving camera with a fixed lens:
# per-frame r_vl against the truth, its mean and spread; then measures the throughput of
# omnicalib video and of bench_video (decode + Canny vs decode + detect, 1 and 2 threads).
#   bash tools/video_experiment.sh [BUILD_DIR] [FRAMES]
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${1:-$root/build}"
frames="${2:-200}"
omnicalib="$build/apps/omnicalib/omnicalib"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
mkdir -p "$root/doc/data" "$root/doc/figures"
"$omnicalib" simulate sequence --model equiangular --frames "$frames" --seed 5 -o "$work/seq"
truth=$(awk '/^r_vl:/ {printf "%.2f", $2; exit}' "$work/seq/sequence.yaml")
"$omnicalib" video "$work/seq/frames/%04d.png" --model equiangular --threads 2 \
    -o "$root/doc/data/video_frames.csv" --summary "$root/doc/data/video_summary.yaml"
# The same run on one thread: the frame-parallel speed-up of the run above (same rows).
"$omnicalib" video "$work/seq/frames/%04d.png" --model equiangular --threads 1 \
    -o "$work/frames_1thread.csv" --summary "$work/summary_1thread.yaml"
cmp -s "$work/frames_1thread.csv" "$root/doc/data/video_frames.csv" || echo "video_experiment: rows differ between --threads 1 and 2" >&2
{
    awk '/^frames_per_second:/ {printf "omnicalib video --threads 2: %.1f frames/s\n", $2}' "$root/doc/data/video_summary.yaml"
    awk '/^frames_per_second:/ {printf "omnicalib video --threads 1: %.1f frames/s\n", $2}' "$work/summary_1thread.yaml"
    "$build/bench/bench_video" "$work/seq/frames/%04d.png" equiangular "$frames"
} | tee "$root/doc/data/video_bench.txt"
mean=$(awk '/^r_vl_mean:/ {print $2}' "$root/doc/data/video_summary.yaml")
gnuplot <<GP
set terminal pngcairo size 900,420 font "DejaVu Sans,11"
set output "$root/doc/figures/video_rvl.png"
set datafile separator ","
set key top right
set xlabel "frame"
set ylabel "r_vl (px)"
set title "Per-frame r_vl on a rendered equiangular sequence (omnicalib video, 3pt)"
plot "$root/doc/data/video_frames.csv" every ::1 using 1:2 with linespoints pt 7 ps 0.4 lc rgb "#1f77b4" title "per frame", \
     $truth with lines lw 2 lc rgb "#2ca02c" title "truth ($truth px)", \
     $mean with lines dt 2 lw 2 lc rgb "#d62728" title sprintf("mean (%.2f px)", $mean)
GP
echo "video_experiment: doc/figures/video_rvl.png, doc/data/video_{frames.csv,summary.yaml,bench.txt}"
