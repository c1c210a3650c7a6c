#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Regenerates the tables and figures of doc/beyond.md:
#  * the vanishing-point experiment of [BA §6, Table 3] on rendered images
#    (bench/exp_vanishing_points): doc/data/vp_trials.csv, vp_summary.csv, vp_table.md,
#    doc/figures/vp_errors.png and doc/figures/vp_example_{para,equiangular}.jpg;
#  * the rectification examples (omnicalib simulate render + omnicalib rectify):
#    doc/figures/rectify_*.
#
#   tools/vanishing_points.sh [BUILD_DIR] [TRIALS]    (defaults: build, 20)
#
# BUILD_DIR must hold a Release build with the benchmarks and the CLI
# (cmake --build BUILD_DIR --target exp_vanishing_points omnicalib). About 8 minutes for 20
# trials on one core.
set -euo pipefail

repo="$(cd "$(dirname "$0")/.." && pwd)"
build="${1:-$repo/build}"
trials="${2:-20}"
exp="$build/bench/exp_vanishing_points"
cli="$build/apps/omnicalib/omnicalib"
for b in "$exp" "$cli"; do
  [ -x "$b" ] || { echo "vanishing_points.sh: $b not found (build it first)" >&2; exit 1; }
done
data="$repo/doc/data"
fig="$repo/doc/figures"
mkdir -p "$data" "$fig"

# --- Vanishing points and angles -----------------------------------------------------------
"$exp" --trials "$trials" --csv "$data/vp_trials.csv" --summary "$data/vp_summary.csv" \
  --example "$fig/vp_example.jpg" > "$data/vp_table.md"
cat "$data/vp_table.md"

# Mean angle error per method, one cluster per camera and condition (methods missing for a
# camera are left out: '?' is gnuplot's missing value).
awk -F, 'NR > 1 {
    key = $1 " " $2; if (!(key in seen)) { seen[key] = 1; order[++n] = key }
    v[key, $3] = $8; methods[$3] = 1
  }
  END {
    split("line-image CATPARB DLE PER-axis PER-view PER-image", m, " ")
    printf "group"; for (i = 1; i <= 6; ++i) printf " %s", m[i]; printf "\n"
    for (k = 1; k <= n; ++k) {
      g = order[k]; gsub(" ", "/", g); printf "%s", g
      for (i = 1; i <= 6; ++i) printf " %s", ((order[k], m[i]) in v) ? v[order[k], m[i]] : "?"
      printf "\n"
    }
  }' "$data/vp_summary.csv" > "$data/vp_errors.dat"
gnuplot <<EOF
set terminal pngcairo size 1100,520 font "Sans,11"
set output "$fig/vp_errors.png"
set datafile missing "?"
set style data histograms
set style histogram clustered gap 1.5
set style fill solid 0.85 border -1
set boxwidth 0.9
set key top left
set xtics rotate by 15 right
set bmargin 5
set ylabel "mean |angle - 90 deg|, degrees"
set title "Angles between corridor directions from pairs of parallel lines ($trials rendered images per bar)"
set grid ytics
set yrange [0:*]
plot for [i=2:7] "$data/vp_errors.dat" using i:xtic(1) title columnheader(i)
EOF

# --- Rectification examples ----------------------------------------------------------------
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
"$cli" simulate render --model equiangular --size 800x600 --rvl 450 --view corridor \
  --sampling adaptive -o "$tmp/fisheye.png" --truth "$tmp/fisheye.yaml" > /dev/null
"$cli" simulate render --model equiangular --size 800x600 --rvl 450 --view corridor \
  --sampling adaptive -o "$fig/rectify_source_fisheye.jpg" > /dev/null
"$cli" rectify "$tmp/fisheye.png" --calibration "$tmp/fisheye.yaml" --view perspective \
  --fov 100 -o "$fig/rectify_perspective.jpg" > /dev/null
"$cli" rectify "$tmp/fisheye.png" --calibration "$tmp/fisheye.yaml" --view perspective \
  --fov 70 --yaw 40 --pitch 10 -o "$fig/rectify_perspective_yaw40.jpg" > /dev/null
"$cli" rectify "$tmp/fisheye.png" --calibration "$tmp/fisheye.yaml" --view cylindrical \
  --fov 160 --size 1000x400 -o "$fig/rectify_cylindrical.jpg" > /dev/null
"$cli" simulate render --model para --size 800x600 --rvl 200 --view vertical \
  --sampling adaptive -o "$tmp/para.png" --truth "$tmp/para.yaml" > /dev/null
"$cli" simulate render --model para --size 800x600 --rvl 200 --view vertical \
  --sampling adaptive -o "$fig/rectify_source_para.jpg" > /dev/null
"$cli" rectify "$tmp/para.png" --calibration "$tmp/para.yaml" --view equirectangular \
  --frame axis-up --size 1200x600 -o "$fig/rectify_equirectangular.jpg" > /dev/null
echo "vanishing_points.sh: wrote $data/vp_*, $fig/vp_* and $fig/rectify_*"
