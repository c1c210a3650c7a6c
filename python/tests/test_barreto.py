# SPDX-License-Identifier: Apache-2.0
# [BA] from Python: the paracatadioptric calibration from three or more line-images, CATPARB,
# and the estimate / model selection of [BC] on the sample.
import numpy as np
import pytest

import omnilines
from conftest import TRUTH_RVL


def para_lines(rvl=300.0, pp=(400.0, 300.0), noise=0.0):
    cam = omnilines.CameraModel("para", rvl, pp)
    rng = np.random.default_rng(3)
    lines = []
    for n in [(0.3, -0.2, 0.9), (-0.5, 0.4, 0.6), (0.1, 0.8, 0.4), (0.7, 0.1, -0.3)]:
        pts = omnilines.LineImage(cam, n).sample_polylines(3.0, 2 * rvl)[0][::4]
        lines.append(pts + rng.normal(0, noise, pts.shape))
    return cam, lines


def test_paracatadioptric_calibration():
    cam, lines = para_lines()
    cal = omnilines.ParacatadioptricCalibrator.create(
        omnilines.ParacatadioptricCalibrator.Params(zero_skew=True, aspect_ratio=1.0))
    res = cal.calibrate(lines)
    k = res.intrinsics
    assert abs(k.fc - 300) < 1e-6 and abs(k.cx - 400) < 1e-6 and abs(k.cy - 300) < 1e-6
    assert len(res.conics) == 4 and res.rms_distance < 1e-6
    assert res.intrinsics.matrix().shape == (3, 3)
    with pytest.raises(RuntimeError, match="calibration failed: .*3"):
        cal.calibrate(lines[:2])
    with pytest.raises(ValueError):
        omnilines.ParacatadioptricCalibrator.create(
            omnilines.ParacatadioptricCalibrator.Params(max_iterations=0))


def test_catparb():
    cam, lines = para_lines(noise=0.5)
    k = omnilines.ParacatadioptricIntrinsics(1.0, 300.0, 0.0, 400.0, 300.0)
    for method in (omnilines.CATPARB_EIGEN, omnilines.CATPARB_DLE):
        fit = omnilines.CatParbFitter.create(
            omnilines.CatParbFitter.Params(method=method, intrinsics=k))
        conic, normal = fit.fit(lines[0])
        assert conic.coefficients.shape == (6,)
        assert abs(abs(np.dot(normal, [0.3, -0.2, 0.9] / np.linalg.norm([0.3, -0.2, 0.9]))) - 1) < 1e-3
        with pytest.raises(RuntimeError, match="fitting failed"):
            fit.fit(lines[0][:1])


def test_estimate_principal_point_and_model_selection(detector, sample):
    r = omnilines.estimate_principal_point(detector, sample, "equiangular")
    assert r.principal_point_estimate.status in ("estimated", "ill_conditioned")
    assert abs(r.r_vl - TRUTH_RVL) < 0.01 * TRUTH_RVL
    s = omnilines.select_camera_model(detector, sample, principal_point=(512, 384),
                                      candidates=["para", "equiangular", "equisolid"])
    assert s.model_selection.model == "equiangular" == s.model
    assert len(s.model_selection.candidates) == 3
    auto = detector.detect(sample, "auto", (512, 384))
    assert auto.model_selection.family == "equiangular"
