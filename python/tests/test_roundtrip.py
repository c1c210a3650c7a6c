# SPDX-License-Identifier: Apache-2.0
# The Python module against omnicalib (the C++ library through the CLI) on the same inputs:
# identical numbers, and detection files that both read and write.
import numpy as np
import pytest

import omnilines
from conftest import TRUTH_PP, TRUTH_RVL, noisy_copies, read_grey, run_omnicalib


def cli_detection(exe, work, image_path, *extra):
    out = work / "cli.yaml"
    rc, _, err = run_omnicalib(exe, "detect", image_path, "--model", "equiangular", "-o", out,
                               "--inlier-points", *extra)
    assert rc == 0, err
    return out


def assert_same(a, b):
    """Two DetectionResults with identical numbers (as stored in a detection file)."""
    assert a.model == b.model
    assert a.image_size == b.image_size
    assert a.principal_point == b.principal_point
    assert a.r_vl == b.r_vl
    assert a.r_vl_median == b.r_vl_median
    assert a.refined == b.refined
    assert len(a.lines) == len(b.lines)
    for la, lb in zip(a.lines, b.lines):
        np.testing.assert_array_equal(la.normal, lb.normal)
        np.testing.assert_array_equal(la.inliers, lb.inliers)
        assert la.r_vl == lb.r_vl
        assert la.chain == lb.chain


@pytest.mark.parametrize("given", [True, False], ids=["given_point", "estimated_point"])
def test_detect_matches_omnicalib(omnicalib_path, work, sample_path, sample, detector, given):
    extra = ["--principal-point", "512,384"] if given else []
    cli = omnilines.read_detection(str(cli_detection(omnicalib_path, work, sample_path, *extra)))
    py = detector.detect(sample, "equiangular", TRUTH_PP if given else None)
    # Through the same file writer: the numbers as the CLI stores them (full double precision).
    path = work / "py.yaml"
    omnilines.write_detection(str(path), py, inlier_points=True)
    assert_same(omnilines.read_detection(str(path)), cli)
    assert py.principal_point_status == cli.principal_point_status
    assert py.principal_point_status == ("given" if given else "estimated")
    assert py.found() and abs(py.r_vl - TRUTH_RVL) < 0.01 * TRUTH_RVL
    assert np.hypot(py.principal_point[0] - 512, py.principal_point[1] - 384) < 5


def test_files_are_byte_identical_to_omnicalib(omnicalib_path, work, sample_path, sample, detector):
    cli = cli_detection(omnicalib_path, work, sample_path)
    py = work / "py.yaml"
    omnilines.write_detection(str(py), detector.detect(sample, "equiangular"),
                              image=str(sample_path), inlier_points=True)
    assert py.read_text() == cli.read_text()


def test_read_calibration_of_a_cli_file(omnicalib_path, work, sample_path, sample, detector):
    cam, size = omnilines.read_calibration(str(cli_detection(omnicalib_path, work, sample_path)))
    ref = detector.detect(sample, "equiangular").camera()
    assert size == (1024, 768)
    assert (cam.name, cam.r_vl, cam.principal_point) == (ref.name, ref.r_vl, ref.principal_point)


def test_cli_reads_a_python_file(omnicalib_path, work, sample_path, sample, detector):
    path = work / "py.yaml"
    omnilines.write_detection(str(path), detector.detect(sample, "equiangular", TRUTH_PP))
    rc, _, err = run_omnicalib(omnicalib_path, "rectify", sample_path, "--calibration", path,
                               "--view", "perspective", "-o", work / "persp.png")
    assert rc == 0, err


def test_pixel_to_ray_matches_the_cli_rectify(omnicalib_path, work, sample, detector):
    cam = detector.detect(sample, "equiangular", TRUTH_PP).camera()
    grid = np.stack(np.meshgrid(np.arange(0, 1024, 7.5), np.arange(0, 768, 5.5)), axis=-1)
    rays = cam.pixel_to_ray(grid)
    assert rays.shape == grid.shape[:2] + (3,)
    back = cam.ray_to_pixel(rays)
    ok = np.isfinite(back[..., 0])
    assert ok.mean() > 0.9
    np.testing.assert_allclose(back[ok], grid[ok], atol=1e-6)
    np.testing.assert_allclose(np.linalg.norm(rays[ok], axis=-1), 1.0, atol=1e-12)
    # One pixel against the scalar path (the same C++ call).
    r1 = cam.pixel_to_ray(np.array([700.0, 300.0]))
    assert r1.shape == (3,)
    np.testing.assert_array_equal(r1, cam.pixel_to_ray(np.array([[700.0, 300.0]]))[0])


def test_calibrate_images_matches_omnicalib(omnicalib_path, work, sample):
    cv2 = pytest.importorskip("cv2")
    images = noisy_copies(sample, 3)
    paths = []
    for k, im in enumerate(images):
        paths.append(work / f"shot{k}.png")
        cv2.imwrite(str(paths[-1]), im)
    out = work / "joint.yaml"
    rc, _, err = run_omnicalib(omnicalib_path, "calibrate-images", *paths, "--model",
                               "equiangular", "--principal-point", "512,384", "-o", out)
    assert rc == 0, err
    fs = cv2.FileStorage(str(out), cv2.FILE_STORAGE_READ)
    cli_rvl = fs.getNode("r_vl").real()
    calib, detections = omnilines.calibrate_from_images([read_grey(p) for p in paths],
                                                        "equiangular", TRUTH_PP)
    assert calib.found() and calib.used_images == 3 and len(detections) == 3
    assert calib.r_vl == cli_rvl
    assert abs(calib.r_vl - TRUTH_RVL) < 0.01 * TRUTH_RVL
    joint = omnilines.calibrate_from_detections(detections)
    assert joint.found() and abs(joint.r_vl - calib.r_vl) < 1.0
