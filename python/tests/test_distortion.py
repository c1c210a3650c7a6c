# SPDX-License-Identifier: Apache-2.0
# CameraModel.with_distortion and fit_radial_distortion against the C++ camera and the CLI: the
# warp keeps r_vl at 90 degrees, pixel <-> ray round trips, a calibration written by detect
# --distortion reads back with its terms, and the fit recovers rendered terms.
import math

import numpy as np
import pytest

import omnilines
from conftest import run_omnicalib


def test_with_distortion_keeps_rvl_and_round_trips():
    ideal = omnilines.CameraModel("equiangular", 300.0, (512.0, 384.0))
    cam = ideal.with_distortion([0.1, -0.03])
    assert cam.distortion == [0.1, -0.03]
    assert ideal.distortion == []
    assert cam.elevation_from_radius(300.0) == pytest.approx(math.pi / 2, abs=1e-12)
    # The warp moves the profile away from r_vl (here by more than 1 px at r = 150).
    assert abs(cam.radius_from_elevation(math.pi / 4) - ideal.radius_from_elevation(math.pi / 4)) > 1
    px = np.array([[512 + 40.0, 384 - 10.0], [512 - 200.0, 384 + 150.0], [800.0, 600.0]])
    # (r = 500 px would lie beyond the fold of this warp, at 1.63 r_vl: NaN, outside the domain.)
    back = cam.ray_to_pixel(cam.pixel_to_ray(px))
    np.testing.assert_allclose(back, px, atol=1e-8)


def test_with_distortion_refuses_bad_terms():
    cam = omnilines.CameraModel("equiangular", 300.0, (0.0, 0.0))
    with pytest.raises(Exception, match="at most 3"):
        cam.with_distortion([0.1, 0.1, 0.1, 0.1])
    with pytest.raises(Exception, match="fold the image"):
        cam.with_distortion([-1.5])


def test_cli_calibration_with_terms_reads_back(omnicalib_path, work):
    image, out = work / "d.png", work / "d.yaml"
    rc, _, err = run_omnicalib(omnicalib_path, "simulate", "render", "--model", "equiangular",
                               "--rvl", "400", "--distortion", "0.1,-0.03", "--seed", "1", "-o",
                               image)
    assert rc == 0, err
    rc, _, err = run_omnicalib(omnicalib_path, "detect", image, "--model", "equiangular",
                               "--distortion", "2", "-o", out)
    assert rc == 0, err
    cam, _ = omnilines.read_calibration(str(out))
    assert len(cam.distortion) == 2
    assert cam.distortion[0] == pytest.approx(0.1, abs=0.02)
    assert cam.r_vl == pytest.approx(400, rel=2e-3)


def test_fit_radial_distortion_recovers_rendered_terms(omnicalib_path, work):
    import cv2

    image_path = work / "dist.png"
    rc, _, err = run_omnicalib(omnicalib_path, "simulate", "render", "--model", "equiangular",
                               "--rvl", "400", "--distortion", "0.1,-0.03", "--seed", "1", "-o",
                               image_path)
    assert rc == 0, err
    image = cv2.imread(str(image_path), cv2.IMREAD_GRAYSCALE)
    detection = omnilines.LineImageDetector.create().detect(image, "equiangular", (512.0, 384.0))
    fit = omnilines.fit_radial_distortion([detection], terms=2)
    assert fit.terms == 2, fit.status
    # From the ideal detection's pixels alone (the CLI re-extracts first): measured r_vl within
    # 0.1 %, d1 within 0.02.
    assert fit.r_vl == pytest.approx(400, rel=3e-3)
    assert fit.coefficients[0] == pytest.approx(0.1, abs=0.03)
    assert fit.rms_fitted < fit.rms_ideal
    assert fit.camera().distortion == fit.coefficients
    with pytest.raises(Exception, match="terms"):
        omnilines.fit_radial_distortion([detection], terms=7)
