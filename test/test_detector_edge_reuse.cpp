// SPDX-License-Identifier: Apache-2.0
// LineImageDetector::findValidArea and the edges it keeps: a detect() after it, or a second
// detect() of the same image, gives exactly what a fresh detector gives; another image or other
// edge settings compute the edges again (the key is the image's pixels, the settings reset it).
#include <catch2/catch.hpp>
#include <opencv2/omnilines/model_selection.hpp>
#include <opencv2/omnilines/synthetic_scene.hpp>

#include "test_support.hpp"

using namespace cv::omnilines;

namespace {

SyntheticImage render(cv::Point2d pp, uint64 seed) {
    const Scene scene = Scene::corridor();
    const CameraModel camera(MODEL_EQUIANGULAR, 250, pp);
    RenderParams rp;
    rp.maxElevationDegrees = 105;
    rp.rimBand = true;
    rp.noiseSeed = seed;
    return renderSyntheticImage(camera, cv::Size(640, 480), scene,
                                presetPose(scene, VIEW_CORRIDOR).perturbed(scene, 2.0, 0.1, seed),
                                rp);
}

void requireSame(const DetectionResult& a, const DetectionResult& b) {
    REQUIRE(a.found());
    CHECK(a.rvl == b.rvl);
    REQUIRE(a.lines.size() == b.lines.size());
    for (size_t i = 0; i < a.lines.size(); ++i) {
        CHECK(a.lines[i].normal == b.lines[i].normal);
        CHECK(a.lines[i].inliers == b.lines[i].inliers);
    }
    CHECK(a.validArea.outerFound == b.validArea.outerFound);
    CHECK(a.validArea.outerCentre == b.validArea.outerCentre);
    CHECK(a.validArea.validFraction == b.validArea.validFraction);
}

}  // namespace

TEST_CASE("findValidArea, and the edges kept for the next detection of the same image",
          "[detector][valid_area]") {
    const cv::Point2d pp(325.5, 236.5);
    const SyntheticImage a = render(pp, 3), b = render(pp + cv::Point2d(4, -3), 4);

    DetectionResult fresh;
    LineImageDetector::create()->detect(a.image, MODEL_EQUIANGULAR, pp, fresh);

    const cv::Ptr<LineImageDetector> det = LineImageDetector::create();
    ValidArea area;
    cv::Mat valid;
    det->findValidArea(a.image, pp, area, valid);
    // The rim band of the render is the outer border: found, about the principal point.
    REQUIRE(area.outerFound);
    CHECK(cv::norm(area.outerCentre - pp) < 1.0);
    CHECK(area.outerCentre == fresh.validArea.outerCentre);
    CHECK(area.validFraction == fresh.validArea.validFraction);
    CHECK(valid.size() == a.image.size());
    CHECK(cv::countNonZero(valid) == cvRound(area.validFraction * double(valid.total())));

    DetectionResult reused;
    det->detect(a.image, MODEL_EQUIANGULAR, pp, reused);
    requireSame(reused, fresh);
    det->detect(a.image, MODEL_EQUIANGULAR, pp, reused);
    requireSame(reused, fresh);

    // Another image: its own edges, not the kept ones.
    DetectionResult other, otherFresh;
    det->detect(b.image, MODEL_EQUIANGULAR, pp, other);
    LineImageDetector::create()->detect(b.image, MODEL_EQUIANGULAR, pp, otherFresh);
    requireSame(other, otherFresh);
    CHECK(other.rvl != fresh.rvl);

    // Other edge settings: the kept edges are dropped.
    LineImageDetector::Params p;
    p.cannyLow = 35;
    p.cannyHigh = 70;
    det->setParams(p);
    DetectionResult strict, strictFresh;
    det->detect(b.image, MODEL_EQUIANGULAR, pp, strict);
    LineImageDetector::create(p)->detect(b.image, MODEL_EQUIANGULAR, pp, strictFresh);
    requireSame(strict, strictFresh);

    // Bad input is refused as detect() refuses it.
    CHECK_THROWS_AS(det->findValidArea(cv::Mat(), pp, area), cv::Exception);
    CHECK_THROWS_AS(det->findValidArea(a.image, cv::Point2d(-1, 5), area), cv::Exception);
    CHECK_THROWS_AS(det->findValidArea(a.image, pp, area, cv::noArray(),
                                       cv::Mat(10, 10, CV_8UC1, cv::Scalar(255))),
                    cv::Exception);
}

TEST_CASE("getStageTimes: one entry per stage of the last detection, in order", "[detector]") {
    const cv::Point2d pp(325.5, 236.5);
    const SyntheticImage a = render(pp, 3);
    const cv::Ptr<LineImageDetector> det = LineImageDetector::create();
    std::vector<cv::String> names;
    std::vector<double> ms;
    det->getStageTimes(names, ms);
    CHECK(names.empty());  // before the first call
    DetectionResult r;
    det->detect(a.image, MODEL_EQUIANGULAR, pp, r);
    det->getStageTimes(names, ms);
    REQUIRE(names.size() == ms.size());
    REQUIRE(names.size() >= 8);
    CHECK(names.front() == "input");
    CHECK(names.back() == "line statistics");
    const std::vector<cv::String> order = {"input", "valid area", "edge chains", "ransac",
                                           "refinement"};
    size_t at = 0;
    for (const cv::String& n : names)
        if (at < order.size() && n == order[at]) ++at;
    CHECK(at == order.size());
    for (double t : ms) CHECK(t >= 0);
}

TEST_CASE("selectCameraModel with the point estimated: the right family, two estimates at most",
          "[model_selection]") {
    // The equiangular render of this file, its point 6 px off the image centre: the candidates
    // are detected at the border's centre, the two best are estimated, the rest scored there.
    const cv::Point2d pp(325.5, 236.5);
    const SyntheticImage a = render(pp, 3);
    ModelSelectionParams sp;
    sp.estimatePrincipalPoint = true;
    DetectionResult result;
    ModelSelection selection;
    PrincipalPointEstimate estimate;
    selectCameraModel(LineImageDetector::create(), a.image, sp, result, selection, estimate);
    REQUIRE(result.found());
    CHECK(selection.family == "equiangular");
    CHECK(estimate.status == PRINCIPAL_POINT_ESTIMATED);
    CHECK(cv::norm(estimate.principalPoint - pp) < 2.0);
    CHECK(std::abs(result.rvl / 250 - 1) < 0.01);
    int estimated = 0;
    for (const ModelCandidate& c : selection.candidates) {
        estimated += c.ownPointEstimated ? 1 : 0;
        if (c.model == selection.model) CHECK(c.ownPointEstimated);
    }
    CHECK(estimated >= 1);
    CHECK(estimated <= 2);
}
