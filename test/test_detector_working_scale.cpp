// SPDX-License-Identifier: Apache-2.0
// The working resolution (Params::workingScale, maxWorkingSide; issue 13, item 8): an image
// upscaled 4x (edges four pixels wide) is detected on the pyramid level that brings it back to
// sharp edges, and the result is in the image's own pixels: the same relative r_vl as the
// original, inliers on the upscaled curves, the valid area at the upscaled size.
#include <catch2/catch.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/omnilines/synthetic_scene.hpp>

#include "test_support.hpp"

using namespace cv::omnilines;

TEST_CASE("detection on a pyramid level, reported in the image's pixels",
          "[detector][working_scale]") {
    const Scene scene = Scene::corridor();
    const cv::Point2d pp(322.5, 236.5);
    const CameraModel camera(MODEL_EQUIANGULAR, 250, pp);
    RenderParams rp;
    rp.maxElevationDegrees = 100;
    rp.noiseSeed = 9;
    const SyntheticImage img =
        renderSyntheticImage(camera, cv::Size(640, 480), scene,
                             presetPose(scene, VIEW_CORRIDOR).perturbed(scene, 2.0, 0.1, 9), rp);
    const int k = 4;
    cv::Mat big;
    cv::resize(img.image, big, cv::Size(), k, k, cv::INTER_LINEAR);
    const cv::Point2d ppBig((pp.x + 0.5) * k - 0.5, (pp.y + 0.5) * k - 0.5);

    DetectionResult small;
    LineImageDetector::create()->detect(img.image, MODEL_EQUIANGULAR, pp, small);
    REQUIRE(small.found());
    CHECK(small.workingScale == 1);

    LineImageDetector::Params p;
    p.maxWorkingSide = 700;  // 2560 px wide: the level of factor 4, 640 px
    const cv::Ptr<LineImageDetector> det = LineImageDetector::create(p);
    DetectionResult r;
    det->detect(big, MODEL_EQUIANGULAR, ppBig, r);
    REQUIRE(r.found());
    CHECK(r.workingScale == k);
    CHECK(r.imageSize == big.size());
    CHECK(r.principalPoint == ppBig);
    INFO("r_vl " << r.rvl << " at 4x, " << small.rvl << " at 1x");
    CHECK(std::abs(r.rvl / (k * small.rvl) - 1) < 0.005);  // measured 0.1 %
    CHECK(std::abs(r.rvl / (k * 250.0) - 1) < 0.005);
    // The inliers are in the upscaled image, on the upscaled truth's curves: each lies within
    // a few (upscaled) pixels of the curve of its own normal at the true calibration.
    const CameraModel bigCamera(MODEL_EQUIANGULAR, k * 250.0, ppBig);
    for (const DetectedLineImage& l : r.lines) {
        CHECK(l.residual < 1.0 * k);
        for (size_t i = 0; i < l.inliers.size(); i += 17) {
            const cv::Point2f q = l.inliers[i];
            REQUIRE(q.x >= 0);
            REQUIRE(q.y >= 0);
            REQUIRE(q.x <= big.cols - 1);
            REQUIRE(q.y <= big.rows - 1);
            cv::Vec3d ray;
            REQUIRE(bigCamera.pixelToRay(cv::Point2d(q), ray));
            CHECK(std::abs(ray.dot(l.normal)) / cv::norm(ray) < 0.02);
        }
    }
    cv::Mat valid;
    det->getValidArea(valid);
    CHECK(valid.size() == big.size());
    std::vector<std::vector<cv::Point2f> > chains;
    std::vector<int> selected;
    det->getEdgeChains(chains, selected);
    REQUIRE_FALSE(chains.empty());
    float maxX = 0;
    for (const auto& c : chains)
        for (const cv::Point2f& q : c) maxX = std::max(maxX, q.x);
    CHECK(maxX > big.cols / 2);  // chain points in the image's pixels, not the level's

    // Full resolution when asked.
    p.workingScale = 1;
    DetectionResult full;
    LineImageDetector::create(p)->detect(big, MODEL_EQUIANGULAR, ppBig, full);
    CHECK(full.workingScale == 1);

    p.workingScale = 3;
    CHECK_THROWS_AS(LineImageDetector::create(p), cv::Exception);
}
