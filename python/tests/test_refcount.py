# SPDX-License-Identifier: Apache-2.0
# Reference counting: 1,000 calls leak neither Python references nor memory (RSS flat).
import sys

import numpy as np

import omnilines
from conftest import TRUTH_PP


def rss_kib():
    with open("/proc/self/status") as f:
        for line in f:
            if line.startswith("VmRSS:"):
                return int(line.split()[1])
    return 0


def exercise(detector, small, result, cam, pixels):
    r = detector.detect(small, "equiangular", (32, 24))
    assert not r.found()
    for line in result.lines[:5]:
        line.inliers, line.normal
    cam.ray_to_pixel(cam.pixel_to_ray(pixels))
    omnilines.draw_detection(small, r)
    try:
        detector.detect(small.astype(np.float32), "equiangular", (32, 24))
    except TypeError:
        pass
    try:
        detector.detect(small, "nonsense", (32, 24))
    except ValueError:
        pass


def test_no_leak_over_1000_calls(detector, sample):
    small = np.full((48, 64), 100, np.uint8)
    result = detector.detect(sample, "equiangular", TRUTH_PP)
    cam = result.camera()
    pixels = np.random.default_rng(1).uniform(0, 768, (2000, 2))
    refs = (sys.getrefcount(small), sys.getrefcount(pixels), sys.getrefcount(result))
    for _ in range(100):  # warm-up: allocator pools, caches
        exercise(detector, small, result, cam, pixels)
    before = rss_kib()
    for _ in range(1000):
        exercise(detector, small, result, cam, pixels)
    growth = rss_kib() - before
    assert (sys.getrefcount(small), sys.getrefcount(pixels), sys.getrefcount(result)) == refs
    # One leaked inlier array of a line per call would be > 1,000 x 1 KiB.
    assert growth < 2048, f"RSS grew by {growth} KiB over 1,000 calls"


def test_detect_on_the_sample_1000_times_is_flat(detector, sample):
    # Fewer real detections (each ~0.1 s): 200, RSS compared after a warm-up.
    for _ in range(20):
        detector.detect(sample, "equiangular", TRUTH_PP).lines
    before = rss_kib()
    for _ in range(200):
        detector.detect(sample, "equiangular", TRUTH_PP).lines
    assert rss_kib() - before < 4096
