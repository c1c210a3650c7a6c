#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Installs the Debian 12 packages omnilines needs to build and test. Installs nothing when they
# are all present; otherwise runs apt-get as root directly, or through sudo for a normal user
# (so it works in a fresh container's root shell, which has no sudo, and on a desktop).
set -euo pipefail
packages=(build-essential cmake pkg-config ccache libopencv-dev libeigen3-dev libnlopt-cxx-dev
          libcli11-dev catch2 gnuplot-nox doxygen
          clang libclang-rt-14-dev
          python3-yaml   # the second YAML reader of the file-format tests (/usr/bin/python3)
          python3-dev pybind11-dev python3-numpy python3-pytest  # the Python module (python/)
          python3-opencv)  # cv2 beside it: the Python tests read images as users do
missing=()
for p in "${packages[@]}"; do
  dpkg -s "$p" >/dev/null 2>&1 || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "deps: all ${#packages[@]} packages present"
  exit 0
fi
as_root=()
if [ "$(id -u)" -ne 0 ]; then
  if ! command -v sudo >/dev/null; then
    echo "deps: missing ${missing[*]}; installing them needs root: run this as root, or install sudo" >&2
    exit 1
  fi
  as_root=(sudo)
fi
echo "deps: installing ${missing[*]}"
"${as_root[@]}" apt-get update -qq
"${as_root[@]}" env DEBIAN_FRONTEND=noninteractive \
  apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
