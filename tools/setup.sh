#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# The README's first command, for a fresh Debian 12 machine: installs the dependencies
# (tools/deps.sh: apt-get as root, or through sudo for a normal user), builds omnicalib in build/
# with the flags of tools/run_tests.sh (so the test command reuses this build), and runs
# omnicalib detect on the bundled sample. Results go to out/.
# Run it as yourself, without sudo: build/ and out/ then belong to you. Started through sudo by
# a normal user, it installs the packages as root and builds as that user all the same.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
if [ "$(id -u)" -eq 0 ] && [ -n "${SUDO_USER:-}" ] && [ "$SUDO_USER" != root ]; then
  bash tools/deps.sh
  echo "setup: started through sudo; building as $SUDO_USER so that build/ and out/ are theirs"
  exec sudo -H -u "$SUDO_USER" bash "$root/tools/setup.sh" --no-deps
fi
[ "${1:-}" = "--no-deps" ] || bash tools/deps.sh
for d in build out; do
  if [ -e "$d" ] && [ ! -w "$d" ]; then
    echo "setup: $root/$d is not writable by $(id -un) (left by an earlier run as root?);" \
         "sudo chown -R $(id -un) $root/$d" >&2
    exit 1
  fi
done
bash tools/run_tests.sh --build-only omnicalib
mkdir -p out
omnicalib=./build/apps/omnicalib/omnicalib
# The main job on the bundled sample (a fisheye corridor rendered by omnilines' own simulator,
# samples/data/corridor_equiangular_truth.yaml has its ground truth: r_vl = 448 px).
"$omnicalib" detect samples/data/corridor_equiangular.png --model equiangular \
    -o out/calibration.yaml --overlay out/overlay.png
echo "setup: done. omnicalib is $omnicalib"
echo "       out/calibration.yaml holds r_vl and the line-images; out/overlay.png shows them"
echo "       next: bash tools/run_tests.sh (builds the rest and runs the test suite)"
