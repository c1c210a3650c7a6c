// SPDX-License-Identifier: Apache-2.0
// CameraDescription, the one camera input: detect(), estimatePrincipalPoint(),
// selectCameraModel() and calibrateFromImages() given a description give exactly what their
// model/point/Params forms give; the hyper focal comes from the description; invalid
// descriptions are rejected with a message.
#include <catch2/catch.hpp>
#include <opencv2/omnilines/model_selection.hpp>
#include <opencv2/omnilines/multi_image_calibration.hpp>
#include <opencv2/omnilines/synthetic_scene.hpp>

#include "test_support.hpp"

using namespace cv::omnilines;

namespace {

SyntheticImage render(int model, cv::Point2d pp, double hyperFocal, uint64 seed) {
    const Scene scene = Scene::corridor();
    RenderParams rp;
    rp.maxElevationDegrees = 105;
    rp.noiseSeed = seed;
    return renderSyntheticImage(CameraModel(model, 250, pp, hyperFocal), cv::Size(640, 480), scene,
                                presetPose(scene, VIEW_CORRIDOR).perturbed(scene, 2.0, 0.1, seed),
                                rp);
}

void requireSame(const DetectionResult& a, const DetectionResult& b) {
    REQUIRE(a.found());
    CHECK(a.rvl == b.rvl);
    CHECK(a.principalPoint == b.principalPoint);
    CHECK(a.hyperFocal == b.hyperFocal);
    REQUIRE(a.lines.size() == b.lines.size());
    for (size_t i = 0; i < a.lines.size(); ++i) CHECK(a.lines[i].normal == b.lines[i].normal);
}

}  // namespace

TEST_CASE("detect with a camera description is detect with its model and point",
          "[camera_description]") {
    const cv::Point2d pp(321.5, 241.5);
    const SyntheticImage eq = render(MODEL_EQUIANGULAR, pp, 0, 5);
    DetectionResult a, b;
    LineImageDetector::create()->detect(eq.image, MODEL_EQUIANGULAR, pp, a);
    LineImageDetector::create()->detect(eq.image, CameraDescription(MODEL_EQUIANGULAR, pp), b);
    requireSame(a, b);

    // Hyper: the focal from the description, the detector's Params untouched.
    const SyntheticImage hy = render(MODEL_HYPER, pp, 300, 6);
    LineImageDetector::Params withFocal;
    withFocal.hyperFocal = 300;
    LineImageDetector::create(withFocal)->detect(hy.image, MODEL_HYPER, pp, a);
    const cv::Ptr<LineImageDetector> plain = LineImageDetector::create();
    plain->detect(hy.image, CameraDescription(MODEL_HYPER, pp, true, 300), b);
    requireSame(a, b);
    CHECK(b.hyperFocal == 300);
    CHECK(plain->getParams().hyperFocal == 0);
    CHECK_THROWS_WITH(plain->detect(hy.image, MODEL_HYPER, pp, b),
                      Catch::Contains("hyper focal > 0"));
}

TEST_CASE("estimatePrincipalPoint with a description: known, a start, none",
          "[camera_description]") {
    const cv::Point2d pp(326.5, 237.5);
    const SyntheticImage eq = render(MODEL_EQUIANGULAR, pp, 0, 7);
    DetectionResult a, b;
    PrincipalPointEstimate ea, eb;
    // No point: the same as the model-only form.
    estimatePrincipalPoint(LineImageDetector::create(), eq.image, MODEL_EQUIANGULAR, a, ea);
    estimatePrincipalPoint(LineImageDetector::create(), eq.image,
                           CameraDescription(MODEL_EQUIANGULAR), b, eb);
    requireSame(a, b);
    CHECK(ea.principalPoint == eb.principalPoint);
    CHECK(eb.status == PRINCIPAL_POINT_ESTIMATED);
    CHECK(cv::norm(eb.principalPoint - pp) < 2.0);
    // Known: not estimated.
    estimatePrincipalPoint(LineImageDetector::create(), eq.image,
                           CameraDescription(MODEL_EQUIANGULAR, pp, true), b, eb);
    CHECK(eb.status == PRINCIPAL_POINT_GIVEN);
    CHECK(b.principalPoint == pp);
    // A start 8 px off: estimated from there, to the same place within the noise.
    estimatePrincipalPoint(LineImageDetector::create(), eq.image,
                           CameraDescription(MODEL_EQUIANGULAR, pp + cv::Point2d(6, -5), false), b,
                           eb);
    CHECK(eb.startName == "given_start");
    CHECK(eb.status == PRINCIPAL_POINT_ESTIMATED);
    CHECK(cv::norm(eb.principalPoint - pp) < 2.0);
}

TEST_CASE("selectCameraModel and calibrateFromImages take the description",
          "[camera_description]") {
    const cv::Point2d pp(321.5, 241.5);
    const SyntheticImage eq = render(MODEL_EQUIANGULAR, pp, 0, 8);
    ModelSelectionParams sp;
    sp.principalPoint = pp;
    DetectionResult a, b;
    ModelSelection sa, sb;
    PrincipalPointEstimate ea, eb;
    selectCameraModel(LineImageDetector::create(), eq.image, sp, a, sa, ea);
    selectCameraModel(LineImageDetector::create(), eq.image,
                      CameraDescription(MODEL_PARA, pp, true), sp, b, sb, eb);
    requireSame(a, b);
    CHECK(sa.family == "equiangular");
    CHECK(sb.family == sa.family);
    CHECK(sb.score == sa.score);

    const std::vector<cv::Mat> images = {eq.image, render(MODEL_EQUIANGULAR, pp, 0, 9).image};
    MultiImageCalibration ca, cb;
    calibrateFromImages(images, MODEL_EQUIANGULAR, pp, LineImageDetector::Params(), ca);
    calibrateFromImages(images, CameraDescription(MODEL_EQUIANGULAR, pp, true),
                        LineImageDetector::Params(), cb);
    REQUIRE(ca.found());
    CHECK(cb.rvl == ca.rvl);
    CHECK(!cb.principalPointRefined);
    // Unknown point: refined jointly from the first image's estimate.
    calibrateFromImages(images, CameraDescription(MODEL_EQUIANGULAR), LineImageDetector::Params(),
                        cb);
    REQUIRE(cb.found());
    CHECK(cb.principalPointRefined);
    CHECK(cv::norm(cb.principalPoint - pp) < 2.0);
    CHECK(std::abs(cb.rvl / 250 - 1) < 0.01);
}

TEST_CASE("invalid camera descriptions are rejected by name", "[camera_description]") {
    CHECK_THROWS_WITH(CameraDescription(MODEL_PERSPECTIVE).validate(),
                      Catch::Contains("perspective"));
    CHECK_THROWS_WITH(CameraDescription(99).validate(), Catch::Contains("unknown model"));
    CameraDescription known(MODEL_PARA);
    known.principalPointKnown = true;
    CHECK_THROWS_WITH(known.validate(), Catch::Contains("no principal point"));
    CHECK_THROWS_WITH(CameraDescription(MODEL_HYPER, -1.0).validate(),
                      Catch::Contains("hyperFocal"));
    CHECK_THROWS_WITH(CameraDescription(MODEL_PARA, cv::Point2d(std::nan(""), 3), false).validate(),
                      Catch::Contains("not finite"));
    DetectionResult r;
    const cv::Mat image(480, 640, CV_8UC1, cv::Scalar(0));
    CHECK_THROWS_WITH(LineImageDetector::create()->detect(image, CameraDescription(MODEL_PARA), r),
                      Catch::Contains("no principal point"));
}
