#!/usr/bin/env python3
# SPDX-License-Identifier: Apache-2.0
# The Python call overhead over the C++ detect() (issue 17, item 5; the table in doc/python.md).
# On one 1024x768 image (the bundled sample), in one process, alternating in rounds:
#   C++      LineImageDetector::detect() alone, timed in C++ (omnilines._time_detect_cpp)
#   Python   detector.detect(image, model, principal_point): argument checks, GIL release,
#            the same C++ call, the result object
#   Python+  the same, and every line-image's normal and inliers read as numpy arrays
# Prints a Markdown table of the medians and the overhead over C++; and, paired, per call, the
# Python time minus the C++ time inside that same call (omnilines._last_detect_seconds), which
# the load of a shared machine does not blur.
#   PYTHONPATH=build/python/package python3 python/bench/overhead.py [--rounds 15] [--repeats 4]
import argparse
import pathlib
import statistics
import time

import cv2

import omnilines

root = pathlib.Path(__file__).resolve().parents[2]
ap = argparse.ArgumentParser()
ap.add_argument("--image", default=str(root / "samples/data/corridor_equiangular.png"))
ap.add_argument("--rounds", type=int, default=15)
ap.add_argument("--repeats", type=int, default=4, help="calls of each kind per round")
a = ap.parse_args()

image = cv2.imread(a.image, cv2.IMREAD_GRAYSCALE)
pp = ((image.shape[1] - 1) / 2, (image.shape[0] - 1) / 2)
detector = omnilines.LineImageDetector.create()


def python_call(read_arrays):
    t0 = time.perf_counter()
    r = detector.detect(image, "equiangular", pp)
    if read_arrays:
        for line in r.lines:
            line.normal, line.inliers
    total = time.perf_counter() - t0
    inner = omnilines._last_detect_seconds()
    paired[read_arrays].append((total - inner) / inner)
    return total


times = {"cpp": [], "py": [], "py_arrays": []}
paired = {False: [], True: []}
omnilines._time_detect_cpp(detector, image, "equiangular", pp, 3)  # warm-up
for _ in range(a.rounds):
    times["cpp"] += omnilines._time_detect_cpp(detector, image, "equiangular", pp, a.repeats)
    times["py"] += [python_call(False) for _ in range(a.repeats)]
    times["py_arrays"] += [python_call(True) for _ in range(a.repeats)]

cpp = statistics.median(times["cpp"])
lines = len(detector.detect(image, "equiangular", pp).lines)
print(f"{image.shape[1]}x{image.shape[0]}, {lines} line-images, "
      f"{a.rounds * a.repeats} calls of each, medians:\n")
print("| call | median ms | overhead over C++ (medians) | overhead in the same call (median) |")
print("|---|---:|---:|---:|")
for key, name in [("cpp", "C++ `detect()` (timed in C++)"),
                  ("py", "Python `detector.detect(...)`"),
                  ("py_arrays", "Python, and every line's `normal` and `inliers` read")]:
    m = statistics.median(times[key])
    over = "-" if key == "cpp" else f"{100 * (m - cpp) / cpp:+.2f} %"
    same = "-" if key == "cpp" else f"{100 * statistics.median(paired[key == 'py_arrays']):+.3f} %"
    print(f"| {name} | {1000 * m:.2f} | {over} | {same} |")
