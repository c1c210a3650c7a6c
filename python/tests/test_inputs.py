# SPDX-License-Identifier: Apache-2.0
# Wrong inputs give TypeError / ValueError with a clear message (the library's or omnicalib's),
# never a crash; None and empty inputs; the camera and line-image functions over arrays.
import numpy as np
import pytest

import omnilines
from conftest import TRUTH_PP


def test_image_dtype_shape_and_contiguity(detector, sample):
    with pytest.raises(TypeError, match="uint8"):
        detector.detect(sample.astype(np.float32), "equiangular", TRUTH_PP)
    with pytest.raises(TypeError, match="numpy array"):
        detector.detect(sample.tolist(), "equiangular", TRUTH_PP)
    with pytest.raises(TypeError, match="not None"):
        detector.detect(None, "equiangular", TRUTH_PP)
    with pytest.raises(ValueError, match=r"shape \(H, W\)"):
        detector.detect(np.zeros((4, 768, 1024), np.uint8), "equiangular", TRUTH_PP)
    with pytest.raises(ValueError, match=r"shape"):
        detector.detect(np.zeros(100, np.uint8), "equiangular", TRUTH_PP)
    with pytest.raises(ValueError, match="C-contiguous"):
        detector.detect(np.asfortranarray(sample), "equiangular", TRUTH_PP)
    with pytest.raises(ValueError, match="C-contiguous"):
        detector.detect(sample[:, ::2], "equiangular", TRUTH_PP)


def test_empty_image_and_mask(detector, sample):
    with pytest.raises(ValueError, match="empty"):
        detector.detect(np.zeros((0, 0), np.uint8), "equiangular", TRUTH_PP)
    with pytest.raises(ValueError, match="empty"):
        detector.detect(np.zeros((0, 0), np.uint8), "equiangular")
    with pytest.raises(ValueError):
        detector.detect(sample, "equiangular", TRUTH_PP, mask=np.zeros((10, 10), np.uint8))
    with pytest.raises(TypeError, match="uint8"):
        detector.detect(sample, "equiangular", TRUTH_PP, mask=np.zeros(sample.shape, bool))


def test_colour_image_is_accepted(detector, sample):
    colour = np.ascontiguousarray(np.repeat(sample[:, :, None], 3, axis=2))
    r = detector.detect(colour, "equiangular", TRUTH_PP)
    assert r.found()


def test_image_without_lines_is_not_an_error(detector):
    r = detector.detect(np.full((480, 640), 128, np.uint8), "equiangular", (320, 240))
    assert not r.found() and r.lines == [] and r.r_vl == 0
    with pytest.raises(ValueError, match="nothing was detected"):
        r.camera()


def test_model_and_point_errors_carry_the_library_messages(detector, sample):
    with pytest.raises(ValueError, match="unknown camera model 'fisheye'.*equiangular"):
        detector.detect(sample, "fisheye", TRUTH_PP)
    with pytest.raises(ValueError):
        detector.detect(sample, 99, TRUTH_PP)
    with pytest.raises(TypeError, match="model"):
        detector.detect(sample, 3.5, TRUTH_PP)
    with pytest.raises(ValueError, match="principal point"):
        detector.detect(sample, "equiangular", (5000, 10))
    with pytest.raises(TypeError, match="pair of numbers"):
        detector.detect(sample, "equiangular", (1, 2, 3))
    with pytest.raises(ValueError, match="hyper"):
        detector.detect(sample, "hyper", TRUTH_PP)


def test_params(sample):
    p = omnilines.LineImageDetector.Params(seed=7, threshold_px=2.0)
    assert p.seed == 7 and p.threshold_px == 2.0 and p.min_inliers == 30
    with pytest.raises(TypeError, match="unexpected keyword argument 'colour'"):
        omnilines.LineImageDetector.Params(colour=1)
    with pytest.raises(ValueError, match="threshold"):
        omnilines.LineImageDetector.create(omnilines.LineImageDetector.Params(threshold_px=-1))
    d = omnilines.LineImageDetector.create(p)
    assert d.params.seed == 7


def test_points_dtype_and_shape():
    cam = omnilines.CameraModel("equiangular", 448, TRUTH_PP)
    with pytest.raises(TypeError, match="float32 or float64"):
        cam.pixel_to_ray(np.zeros((5, 2), np.int32))
    with pytest.raises(ValueError, match=r"\(N, 2\)"):
        cam.pixel_to_ray(np.zeros((5, 3)))
    with pytest.raises(ValueError, match=r"\(N, 3\)"):
        cam.ray_to_pixel(np.zeros((5, 2)))
    with pytest.raises(TypeError, match="not None"):
        cam.pixel_to_ray(None)
    assert cam.pixel_to_ray(np.zeros((0, 2))).shape == (0, 3)
    # float32, non-contiguous and lists are read (converted), as cv2 reads points.
    pts = np.array([[700.0, 300.0, 0.0], [600.0, 200.0, 0.0]])[:, :2]
    np.testing.assert_allclose(cam.pixel_to_ray(pts.astype(np.float32)), cam.pixel_to_ray(pts),
                               atol=1e-6)
    np.testing.assert_array_equal(cam.pixel_to_ray(pts.tolist()), cam.pixel_to_ray(pts))


def test_camera_model():
    with pytest.raises(ValueError):
        omnilines.CameraModel("equiangular", -1, TRUTH_PP)
    cam = omnilines.CameraModel("equidistant", 448, TRUTH_PP)
    assert cam.name == "equiangular" and cam.model == omnilines.MODEL_EQUIANGULAR
    assert "equiangular" in omnilines.camera_model_names()
    # Outside the domain: NaN rows.
    far = cam.pixel_to_ray(np.array([[512.0 + 3000, 384.0]]))
    assert np.isnan(far).all()
    behind = cam.ray_to_pixel(np.array([[0.0, 0.0, 0.0]]))
    assert np.isnan(behind).all()
    np.testing.assert_allclose(cam.elevation_from_radius(np.array([0.0, 448.0])),
                               [0.0, np.pi / 2])


def test_line_image():
    cam = omnilines.CameraModel("para", 300, (400, 300))
    line = omnilines.LineImage(cam, (0.3, -0.2, 0.9))
    np.testing.assert_allclose(np.linalg.norm(line.normal), 1.0)
    polys = line.sample_polylines(2.0)
    assert polys and polys[0].shape[1] == 2
    d = line.approximate_distance(polys[0])
    assert d.shape == (len(polys[0]),) and np.nanmax(np.abs(d)) < 1e-6
    n = omnilines.LineImage.normal_from_pixels(cam, polys[0])
    assert abs(abs(np.dot(n, line.normal)) - 1) < 1e-9
    assert line.has_conic and line.conic().shape == (3, 3)
    assert omnilines.LineImage.normal_from_pixels(cam, np.zeros((1, 2))) is None
    with pytest.raises(ValueError):
        omnilines.LineImage(cam, (0, 0, 0))


def test_draw_detection(detector, sample):
    r = detector.detect(sample, "equiangular", TRUTH_PP)
    before = sample.copy()
    drawn = omnilines.draw_detection(sample, r)
    assert drawn.shape == sample.shape + (3,) and drawn.dtype == np.uint8
    np.testing.assert_array_equal(sample, before)


def test_bad_files(work):
    with pytest.raises(ValueError, match="cannot open detection file"):
        omnilines.read_detection(str(work / "missing.yaml"))
    bad = work / "bad.yaml"
    bad.write_text("%YAML:1.0\nformat: something\n")
    with pytest.raises(ValueError, match="'format' is not 'omnilines-detection'"):
        omnilines.read_detection(str(bad))
    with pytest.raises(ValueError, match="key 'model' is missing"):
        omnilines.read_calibration(str(bad))
