# SPDX-License-Identifier: Apache-2.0
# Shared fixtures of the Python module's tests (run by CTest: python/CMakeLists.txt sets
# PYTHONPATH to the built module, OMNILINES_SOURCE_DIR, OMNICALIB and OMNILINES_TEST_WORK).
import os
import pathlib
import subprocess

import numpy as np
import pytest

import omnilines

SOURCE_DIR = pathlib.Path(os.environ.get("OMNILINES_SOURCE_DIR",
                                         pathlib.Path(__file__).resolve().parents[2]))
SAMPLE = SOURCE_DIR / "samples" / "data" / "corridor_equiangular.png"
TRUTH_RVL = 448.0
TRUTH_PP = (512.0, 384.0)


def read_grey(path):
    """The image as omnicalib reads it (cv2.imread, grey), without needing cv2 in the test."""
    cv2 = pytest.importorskip("cv2")
    img = cv2.imread(str(path), cv2.IMREAD_GRAYSCALE)
    assert img is not None, path
    return img


@pytest.fixture(scope="session")
def sample_path():
    return SAMPLE


@pytest.fixture(scope="session")
def sample():
    return read_grey(SAMPLE)


@pytest.fixture(scope="session")
def omnicalib_path():
    path = os.environ.get("OMNICALIB")
    if not path or not os.path.exists(path):
        pytest.skip("omnicalib was not built (OMNILINES_BUILD_APPS=OFF)")
    return path


@pytest.fixture
def work(tmp_path):
    return tmp_path


def run_omnicalib(exe, *args):
    """Runs omnicalib; returns (exit code, stdout, stderr)."""
    p = subprocess.run([exe, *map(str, args)], capture_output=True, text=True, timeout=600)
    return p.returncode, p.stdout, p.stderr


def noisy_copies(image, n, sigma=2.0):
    """n images of one camera: the sample with independent pixel noise (seeded)."""
    out = []
    for k in range(n):
        rng = np.random.default_rng(100 + k)
        noise = rng.normal(0.0, sigma, image.shape)
        out.append(np.clip(image.astype(np.float64) + noise, 0, 255).astype(np.uint8))
    return out


@pytest.fixture(scope="session")
def detector():
    return omnilines.LineImageDetector.create()
