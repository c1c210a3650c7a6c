# SPDX-License-Identifier: Apache-2.0
# The GIL is released during detection: several images detected at once from threads give the
# results of one-at-a-time detection, and Python code runs meanwhile.
import threading
import time

import numpy as np

import omnilines
from conftest import TRUTH_PP, noisy_copies


def test_threads_detect_several_images_at_once(sample):
    images = noisy_copies(sample, 4)
    sequential = [omnilines.LineImageDetector.create().detect(im, "equiangular", TRUTH_PP)
                  for im in images]
    results = [None] * len(images)

    def work(k):
        results[k] = omnilines.LineImageDetector.create().detect(images[k], "equiangular",
                                                                 TRUTH_PP)

    threads = [threading.Thread(target=work, args=(k,)) for k in range(len(images))]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    for a, b in zip(results, sequential):
        assert a.r_vl == b.r_vl and len(a.lines) == len(b.lines)
        for la, lb in zip(a.lines, b.lines):
            np.testing.assert_array_equal(la.normal, lb.normal)


def test_python_runs_while_a_detection_runs(sample):
    detector = omnilines.LineImageDetector.create()
    done = threading.Event()
    ticks = 0

    def detect():
        for _ in range(5):
            detector.detect(sample, "equiangular")  # the principal point estimate: several runs
        done.set()

    t = threading.Thread(target=detect)
    t0 = time.perf_counter()
    t.start()
    while not done.is_set():
        ticks += 1
        time.sleep(0.001)
    t.join()
    # With the GIL held for the whole detection the loop would tick only between calls.
    assert ticks > 20, (ticks, time.perf_counter() - t0)


def test_one_detector_shared_by_threads_is_safe(sample):
    detector = omnilines.LineImageDetector.create()
    ref = detector.detect(sample, "equiangular", TRUTH_PP)
    out = []
    threads = [threading.Thread(target=lambda: out.append(
        detector.detect(sample, "equiangular", TRUTH_PP))) for _ in range(3)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert [r.r_vl for r in out] == [ref.r_vl] * 3
