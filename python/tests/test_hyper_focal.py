# SPDX-License-Identifier: Apache-2.0
# estimate_hyper_focal and hyper_focal_from_gradients against the C++ functions: the focal of a
# rendered hyperbolic-mirror corridor from a parabolic detection, and bad input refused.
import numpy as np
import pytest

import cv2
import omnilines
from conftest import run_omnicalib


def test_estimate_hyper_focal_from_a_parabolic_detection(omnicalib_path, work):
    image_path = work / "hyper.png"
    rc, _, err = run_omnicalib(omnicalib_path, "simulate", "render", "--model", "hyper", "--rvl",
                               "400", "--hyper-focal", "400", "--sampling", "adaptive", "-o",
                               image_path)
    assert rc == 0, err
    image = cv2.imread(str(image_path), cv2.IMREAD_GRAYSCALE)
    detection = omnilines.LineImageDetector.create().detect(image, "para", (512.0, 384.0))
    fit = omnilines.estimate_hyper_focal([detection], [image])
    assert fit.determined, fit.status
    # Measured: f 401 px from the parabolic line-images alone (the CLI refines it once more).
    assert fit.hyper_focal == pytest.approx(400, rel=0.03)
    assert abs(fit.hyper_focal - 400) < 4 * fit.hyper_focal_sigma
    assert fit.camera().hyper_focal == pytest.approx(fit.hyper_focal)
    assert fit.gradient_triples > 0 and fit.scan_seed > 0


def test_hyper_focal_from_gradients_refuses_bad_input():
    three = np.array([[1.0, 2.0], [3.0, -1.0], [-2.0, 5.0]])
    with pytest.raises(Exception, match="three points"):
        omnilines.hyper_focal_from_gradients(three[:2], three[:2], 1.0, 10.0)
    with pytest.raises(Exception, match="fMin"):
        omnilines.hyper_focal_from_gradients(three, three, 10.0, 1.0)
    assert omnilines.hyper_focal_from_gradients(three, three, 1.0, 10.0) == []
