#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Builds OpenCV's core, imgproc, imgcodecs and calib3d from Debian's opencv source package
# together with modules/omnilines as an extra module (OPENCV_EXTRA_MODULES_PATH), installs it
# into a scratch prefix, and runs a smoke test that links the in-tree opencv_omnilines.
# Proves that modules/omnilines drops into an OpenCV source tree as a contrib module.
#
#   tools/build_opencv_intree.sh [WORK_DIR]        (default /tmp/opencv-intree)
#
# Slow (about an hour on 2 shared cores): run it in the background. It is not part of .ci/run.
# The deb-src line lives in a private apt configuration under WORK_DIR (own sources list,
# package lists and cache), so the machine's apt sources and lists are left as they are.
# Re-running skips the download when the source is already unpacked; the build itself starts
# from an empty build folder (OMNILINES_INTREE_KEEP_BUILD=1 builds incrementally instead, for
# iterating on modules/omnilines). Timings and the result go to WORK_DIR/result.txt; logs to
# WORK_DIR/logs/.
set -euo pipefail

repo="$(cd "$(dirname "$0")/.." && pwd)"
work="${1:-/tmp/opencv-intree}"
jobs="${OMNILINES_INTREE_JOBS:-2}"
mkdir -p "$work/logs"
work="$(cd "$work" && pwd)"
result="$work/result.txt"
: > "$result"
note() { echo "$*" | tee -a "$result"; }
stamp() { date +%s; }

version="$(dpkg-query -W -f='${source:Version}' libopencv-core-dev 2>/dev/null || true)"
if [ -z "$version" ]; then
  echo "build_opencv_intree: libopencv-core-dev is not installed; cannot tell which source to fetch" >&2
  exit 1
fi
note "opencv source package: opencv $version"
note "machine: $(nproc) cores ($(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ *//')), load average at start: $(cut -d' ' -f1-3 /proc/loadavg)"

# --- 1. Source: apt-get source with a private, temporary deb-src configuration -------------
src="$(find "$work/src" -maxdepth 1 -type d -name 'opencv-*' 2>/dev/null | head -n 1 || true)"
t0=$(stamp)
if [ -z "$src" ]; then
  apt_dir="$work/apt"
  mkdir -p "$apt_dir/lists/partial" "$apt_dir/cache/archives/partial" "$work/src"
  echo "deb-src [signed-by=/usr/share/keyrings/debian-archive-keyring.gpg] http://deb.debian.org/debian bookworm main" \
    > "$apt_dir/sources.list"
  apt_opts=(-o "Dir::Etc::SourceList=$apt_dir/sources.list" -o "Dir::Etc::SourceParts=$apt_dir/none"
            -o "Dir::State::Lists=$apt_dir/lists" -o "Dir::Cache=$apt_dir/cache"
            -o "APT::Sandbox::User=root")
  echo "build_opencv_intree: fetching the opencv $version source (private apt config in $apt_dir)"
  apt-get "${apt_opts[@]}" update > "$work/logs/apt-update.log" 2>&1
  (cd "$work/src" && apt-get "${apt_opts[@]}" source "opencv=$version") > "$work/logs/apt-source.log" 2>&1
  rm -rf "$apt_dir"   # the temporary apt configuration goes away with its lists
  src="$(find "$work/src" -maxdepth 1 -type d -name 'opencv-*' | head -n 1)"
fi
[ -d "$src/modules/core" ] || { echo "build_opencv_intree: no OpenCV source in '$src'" >&2; exit 1; }
note "source: $src (fetch $(( $(stamp) - t0 )) s)"

# --- 2. Configure: only the four modules and omnilines, nothing downloaded -------------------
build="$work/build"
install="$work/install"
if [ "${OMNILINES_INTREE_KEEP_BUILD:-0}" != 1 ]; then
  rm -rf "$build" "$install"
fi
t0=$(stamp)
cmake -S "$src" -B "$build" -G "Unix Makefiles" \
  -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_INSTALL_PREFIX="$install" \
  -DBUILD_LIST=core,imgproc,imgcodecs,calib3d,omnilines \
  -DOPENCV_EXTRA_MODULES_PATH="$repo/modules" \
  -DBUILD_TESTS=OFF -DBUILD_PERF_TESTS=OFF -DBUILD_EXAMPLES=OFF -DBUILD_DOCS=OFF \
  -DBUILD_opencv_apps=OFF -DBUILD_opencv_python2=OFF -DBUILD_opencv_python3=OFF \
  -DBUILD_JAVA=OFF -DBUILD_opencv_js=OFF \
  -DWITH_EIGEN=ON -DWITH_IPP=OFF -DWITH_ITT=OFF -DWITH_OPENCL=OFF -DWITH_CUDA=OFF \
  -DWITH_PROTOBUF=OFF -DWITH_ADE=OFF -DWITH_QUIRC=OFF -DWITH_FFMPEG=OFF -DWITH_GSTREAMER=OFF \
  -DWITH_GTK=OFF -DWITH_QT=OFF -DWITH_VTK=OFF -DWITH_OPENEXR=OFF -DWITH_JASPER=OFF \
  -DWITH_OPENJPEG=OFF -DWITH_TIFF=OFF -DWITH_WEBP=OFF -DWITH_1394=OFF -DWITH_V4L=OFF \
  -DBUILD_ZLIB=OFF -DBUILD_PNG=OFF -DBUILD_JPEG=OFF \
  -DCPU_DISPATCH= \
  -DOPENCV_GENERATE_PKGCONFIG=OFF \
  > "$work/logs/configure.log" 2>&1 || { tail -n 40 "$work/logs/configure.log" >&2; note "result: configure FAILED"; exit 1; }
note "configure: $(( $(stamp) - t0 )) s"
if grep -qi "downloading" "$work/logs/configure.log"; then
  note "warning: the configure step tried to download something (see logs/configure.log)"
fi
grep -A3 -E "OpenCV modules:" "$work/logs/configure.log" | sed 's/^/  /' | tee -a "$result"
if ! grep -A2 -E "To be built:" "$work/logs/configure.log" | grep -q omnilines; then
  grep -n -i -E "omnilines|nlopt|eigen" "$work/logs/configure.log" | tail -n 20 >&2 || true
  note "result: omnilines is not among the modules to be built"
  exit 1
fi

# --- 3. Build and install (niced: the machine is shared) -------------------------------------
t0=$(stamp)
nice -n 19 make -C "$build" -j"$jobs" > "$work/logs/build.log" 2>&1 \
  || { grep -n -E "error|Error" "$work/logs/build.log" | head -n 30 >&2; note "result: build FAILED after $(( $(stamp) - t0 )) s"; exit 1; }
note "build (nice -n 19 make -j$jobs): $(( $(stamp) - t0 )) s, load average after: $(cut -d' ' -f1-3 /proc/loadavg)"
t0=$(stamp)
nice -n 19 make -C "$build" install > "$work/logs/install.log" 2>&1
note "install: $(( $(stamp) - t0 )) s"

# --- 4. Smoke test: a consumer of the installed OpenCV links opencv_omnilines ---------------
smoke="$work/smoke"
rm -rf "$smoke"
mkdir -p "$smoke"
cat > "$smoke/CMakeLists.txt" <<'EOF'
cmake_minimum_required(VERSION 3.16)
project(omnilines_intree_smoke CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(OpenCV REQUIRED COMPONENTS core imgproc omnilines)
add_executable(smoke smoke.cpp)
target_link_libraries(smoke PRIVATE ${OpenCV_LIBS})
EOF
cat > "$smoke/smoke.cpp" <<'EOF'
// Camera-model round trip through the in-tree opencv_omnilines: pixel -> ray -> pixel for
// every model, and one rectification map.
#include <cmath>
#include <cstdio>
#include <opencv2/omnilines.hpp>

int main() {
    using namespace cv::omnilines;
    double worst = 0;
    int checked = 0;
    for (int type = 1; type < CAMERA_MODEL_COUNT; ++type) {
        const CameraModel cam(type, 400, cv::Point2d(512, 384), type == MODEL_HYPER ? 600 : 0);
        for (double r = 5; r < 380; r += 15)
            for (double a = 0; a < 6.28; a += 0.5) {
                const cv::Point2d px(512 + r * std::cos(a), 384 + r * std::sin(a));
                cv::Vec3d ray;
                cv::Point2d back;
                if (!cam.pixelToRay(px, ray) || !cam.rayToPixel(ray, back)) return 2;
                worst = std::max(worst, cv::norm(back - px));
                ++checked;
            }
    }
    cv::Mat mx, my;
    computeRectificationMaps(CameraModel(MODEL_EQUIANGULAR, 400, cv::Point2d(320, 240)),
                             RECTIFY_PERSPECTIVE, cv::Size(64, 48), 90, 0, 0, mx, my);
    std::printf("omnilines %s: %d round trips, worst %.3g px; map centre (%.2f, %.2f)\n",
                CV_VERSION, checked, worst, mx.at<float>(24, 32), my.at<float>(24, 32));
    return worst < 1e-6 ? 0 : 1;
}
EOF
t0=$(stamp)
cmake -S "$smoke" -B "$smoke/build" -DOpenCV_DIR="$install/lib/cmake/opencv4" \
  > "$work/logs/smoke.log" 2>&1
nice -n 19 cmake --build "$smoke/build" >> "$work/logs/smoke.log" 2>&1
lib_dir="$(dirname "$(find "$install" -name 'libopencv_omnilines.so*' | head -n 1)")"
if out="$(LD_LIBRARY_PATH="$lib_dir" "$smoke/build/smoke")"; then
  note "smoke: $out"
  note "smoke test: $(( $(stamp) - t0 )) s"
  note "linked: $(ldd "$smoke/build/smoke" | grep -o 'libopencv_omnilines[^ ]* => [^ ]*')"
  note "result: OK"
else
  note "smoke: FAILED ($out)"
  note "result: smoke test FAILED"
  exit 1
fi
