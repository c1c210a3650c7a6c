// SPDX-License-Identifier: Apache-2.0
// calibrateFromDetections / calibrateFromImages: exact recovery of one r_vl (and one principal
// point) from exact line-images of several images, rejection of an image of another camera, of
// an empty detection and of another image size, bad input, and rendered images.
#include <catch2/catch.hpp>
#include <cmath>
#include <opencv2/omnilines/multi_image_calibration.hpp>
#include <opencv2/omnilines/synthetic_scene.hpp>
#include <random>

#include "multi_image_scenes.hpp"
#include "test_support.hpp"

using namespace cv::omnilines;

namespace {

const cv::Size kSize(640, 480);
const cv::Point2d kPP(319.5, 239.5);

/** A detection of @p camera holding @p lines exact line-images with random normals, sampled
    every 2 degrees along their great circle inside 0.9 of the domain and the image; its own
    r_vl is the truth times (1 + @p rvlError), its principal point @p pp. */
DetectionResult exactDetection(const CameraModel& camera, int lines, double rvlError,
                               cv::Point2d pp, unsigned seed) {
    std::mt19937 rng(seed);
    std::normal_distribution<double> g;
    DetectionResult d;
    d.model = camera.type();
    d.imageSize = kSize;
    d.principalPoint = pp;
    d.hyperFocal = camera.hyperFocal();
    d.rvl = camera.rvl() * (1 + rvlError);
    const double rMax = std::min(0.9 * camera.maxRadius(), 1e9);
    while (static_cast<int>(d.lines.size()) < lines) {
        cv::Vec3d n(g(rng), g(rng), g(rng));
        n /= cv::norm(n);
        if (n[2] < 0) n = -n;
        if (n[2] > 0.95 || n[2] < 0.2) continue;  // neither nearly a circle nor nearly radial
        cv::Vec3d a = n.cross(cv::Vec3d(0, 0, 1));
        a /= cv::norm(a);
        const cv::Vec3d b = n.cross(a);
        DetectedLineImage l;
        l.normal = n;
        for (int t = 0; t < 360; t += 2) {
            const double th = t * CV_PI / 180;
            const cv::Vec3d ray = std::cos(th) * a + std::sin(th) * b;
            cv::Point2d p;
            if (!camera.rayToPixel(ray, p)) continue;
            if (cv::norm(p - camera.principalPoint()) > rMax) continue;
            if (p.x < 0 || p.y < 0 || p.x > kSize.width - 1 || p.y > kSize.height - 1) continue;
            l.inliers.emplace_back(static_cast<float>(p.x), static_cast<float>(p.y));
        }
        if (l.inliers.size() >= 20) d.lines.push_back(l);
    }
    return d;
}

}  // namespace

TEST_CASE("calibrateFromDetections recovers r_vl exactly from exact line-images of 5 images",
          "[multi_image]") {
    for (int model : {MODEL_PARA, MODEL_HYPER, MODEL_EQUIANGULAR, MODEL_STEREOGRAPHIC,
                      MODEL_ORTHOGRAPHIC, MODEL_EQUISOLID}) {
        const double rvl = 300;
        const CameraModel camera(model, rvl, kPP, model == MODEL_HYPER ? 300 : 0);
        std::vector<DetectionResult> dets;
        for (int i = 0; i < 5; ++i)
            dets.push_back(exactDetection(camera, 6, 0.01 + 0.004 * (i - 2), kPP, 10u + i));
        MultiImageCalibration c;
        calibrateFromDetections(dets, c);
        INFO(camera.name());
        REQUIRE(c.found());
        CHECK(c.refined);
        CHECK(c.usedImages == 5);
        CHECK(c.usedLines == 30);
        // Points are rounded to float: measured below 2e-6 relative for every model.
        CHECK(std::abs(c.rvl / rvl - 1) < 2e-5);
        CHECK(c.rmsResidual < 1e-3);
        CHECK(c.rvlSigmaCurvature < 1e-2);
        // Own r_vl 298.8 ... 301.2: 1.4826 MAD / sqrt 5 = 1.2 * 1.4826 / 2.236 = 0.796 px.
        CHECK(c.rvlSigmaSpread == Approx(1.2 * 1.4826 / std::sqrt(5.0)).epsilon(1e-6));
        CHECK(c.principalPoint == kPP);
        for (const ImageCalibrationEstimate& e : c.images) CHECK(e.reason.empty());
    }
}

TEST_CASE("calibrateFromDetections refines one principal point across images", "[multi_image]") {
    for (int model : {MODEL_PARA, MODEL_EQUIANGULAR, MODEL_EQUISOLID}) {
        const CameraModel camera(model, 300, kPP);
        const cv::Point2d start = kPP + cv::Point2d(3, -2);
        std::vector<DetectionResult> dets;
        for (int i = 0; i < 5; ++i) dets.push_back(exactDetection(camera, 6, 0.01, start, 40u + i));
        MultiImageCalibrationParams p;
        p.refinePrincipalPoint = true;
        MultiImageCalibration c;
        calibrateFromDetections(dets, c, p);
        INFO(camera.name());
        REQUIRE(c.refined);
        CHECK(c.principalPointRefined);
        // measured below 1e-3 px and 1e-6 relative
        CHECK(cv::norm(c.principalPoint - kPP) < 0.01);
        CHECK(std::abs(c.rvl / 300 - 1) < 1e-4);
        CHECK(c.principalPointSigma.x < 0.01);
        // Without refinement the offset principal point biases r_vl.
        MultiImageCalibration fixedPP;
        calibrateFromDetections(dets, fixedPP);
        CHECK(std::abs(fixedPP.rvl / 300 - 1) > 10 * std::abs(c.rvl / 300 - 1));
    }
}

TEST_CASE("calibrateFromDetections rejects another camera, an empty detection, another size",
          "[multi_image]") {
    const CameraModel camera(MODEL_EQUIANGULAR, 320, kPP);
    const CameraModel other(MODEL_EQUIANGULAR, 400, kPP);
    std::vector<DetectionResult> dets;
    for (int i = 0; i < 4; ++i)
        dets.push_back(exactDetection(camera, 5, 0.005 * (i - 1.5), kPP, 70u + i));
    dets.insert(dets.begin() + 2, exactDetection(other, 5, 0, kPP, 99u));
    DetectionResult empty;
    empty.model = MODEL_EQUIANGULAR;
    empty.imageSize = kSize;
    empty.principalPoint = kPP;
    dets.push_back(empty);
    DetectionResult small = exactDetection(camera, 5, 0, kPP, 98u);
    small.imageSize = cv::Size(320, 240);
    dets.push_back(small);
    MultiImageCalibration c;
    calibrateFromDetections(dets, c);
    REQUIRE(c.images.size() == 7);
    CHECK(c.usedImages == 4);
    CHECK_FALSE(c.images[2].used);
    CHECK(c.images[2].reason.find("consensus") != std::string::npos);
    CHECK(c.images[5].reason == "no line-image found");
    CHECK(c.images[6].reason.find("320x240") != std::string::npos);
    CHECK(std::abs(c.rvl / 320 - 1) < 2e-5);
}

TEST_CASE("calibrateFromDetections bad input", "[multi_image]") {
    MultiImageCalibration c;
    CHECK_THROWS_AS(calibrateFromDetections({}, c), cv::Exception);
    const CameraModel a(MODEL_EQUIANGULAR, 320, kPP), b(MODEL_EQUISOLID, 320, kPP);
    std::vector<DetectionResult> mixed{exactDetection(a, 3, 0, kPP, 1u),
                                       exactDetection(b, 3, 0, kPP, 2u)};
    CHECK_THROWS_AS(calibrateFromDetections(mixed, c), cv::Exception);
    MultiImageCalibrationParams p;
    p.rejectSigmas = 0;
    CHECK_THROWS_AS(calibrateFromDetections({mixed[0]}, c, p), cv::Exception);
    p = MultiImageCalibrationParams();
    p.reextractionPrior = 0.7;
    CHECK_THROWS_AS(p.validate(), cv::Exception);
    // Nothing found anywhere: no calibration, every image says why.
    DetectionResult empty;
    calibrateFromDetections({empty, empty}, c);
    CHECK_FALSE(c.found());
    CHECK_THROWS_AS(c.camera(), cv::Exception);
    CHECK(c.images[1].reason == "no line-image found");
}

TEST_CASE("calibrateFromImages on rendered images, one of another camera mixed in",
          "[multi_image][rendered]") {
    const cv::Size size(512, 384);
    const cv::Point2d pp(255.5, 191.5);
    const double rvl = rvlForImage(size, 0.7);
    std::vector<cv::Mat> images;
    for (int i = 0; i < 5; ++i) {
        // The third image comes from a lens with 25 % larger r_vl.
        const CameraModel cam(MODEL_EQUIANGULAR, i == 2 ? 1.25 * rvl : rvl, pp);
        images.push_back(omnilines_test::renderSetImage(cam, size, i));
    }
    MultiImageCalibration c;
    std::vector<DetectionResult> dets;
    calibrateFromImages(images, MODEL_EQUIANGULAR, pp, LineImageDetector::Params(), c,
                        MultiImageCalibrationParams(), &dets);
    REQUIRE(c.found());
    CHECK(c.usedImages == 4);
    CHECK_FALSE(c.images[2].used);
    CHECK(c.images[2].reason.find("consensus") != std::string::npos);
    INFO("joint r_vl " << c.rvl << " truth " << rvl);
    CHECK(std::abs(c.rvl / rvl - 1) < 0.006);  // measured 0.18 %
    CHECK(c.rvlSigmaCurvature > 0);
    CHECK(dets.size() == 5);
}

TEST_CASE("calibrateFromImages refines the principal point of rendered images",
          "[multi_image][rendered]") {
    const cv::Size size(512, 384);
    const cv::Point2d pp(255.5, 191.5);
    const double rvl = rvlForImage(size, 0.7);
    const CameraModel cam(MODEL_EQUISOLID, rvl, pp);
    std::vector<cv::Mat> images;
    for (int i = 0; i < 4; ++i) images.push_back(omnilines_test::renderSetImage(cam, size, i));
    MultiImageCalibrationParams mp;
    mp.refinePrincipalPoint = true;
    MultiImageCalibration c;
    // Started 3.6 px from the truth.
    calibrateFromImages(images, MODEL_EQUISOLID, pp + cv::Point2d(3, -2),
                        LineImageDetector::Params(), c, mp);
    REQUIRE(c.refined);
    CHECK(c.principalPointRefined);
    CHECK(c.usedImages == 4);
    INFO("principal point " << c.principalPoint << ", r_vl " << c.rvl << " truth " << rvl);
    CHECK(cv::norm(c.principalPoint - pp) < 1.0);  // measured 0.45 px
    CHECK(std::abs(c.rvl / rvl - 1) < 0.003);      // measured 0.075 %
    CHECK(c.principalPointSigma.x > 0);
}

TEST_CASE("the curvature uncertainty of r_vl matches the scatter under independent pixel noise",
          "[multi_image]") {
    const CameraModel camera(MODEL_EQUIANGULAR, 300, kPP);
    std::vector<double> rvls, sigmas;
    for (unsigned trial = 0; trial < 60; ++trial) {
        std::mt19937 rng(1000u + trial);
        std::normal_distribution<double> noise(0, 0.5);
        std::vector<DetectionResult> dets;
        for (int i = 0; i < 5; ++i) {
            DetectionResult d = exactDetection(camera, 4, 0.01, kPP, 200u + i);
            for (DetectedLineImage& l : d.lines)
                for (cv::Point2f& p : l.inliers)
                    p +=
                        cv::Point2f(static_cast<float>(noise(rng)), static_cast<float>(noise(rng)));
            dets.push_back(d);
        }
        MultiImageCalibration c;
        calibrateFromDetections(dets, c);
        REQUIRE(c.refined);
        rvls.push_back(c.rvl);
        sigmas.push_back(c.rvlSigmaCurvature);
    }
    double mean = 0, meanSigma = 0, var = 0;
    for (size_t i = 0; i < rvls.size(); ++i) {
        mean += rvls[i] / rvls.size();
        meanSigma += sigmas[i] / sigmas.size();
    }
    for (double r : rvls) var += (r - mean) * (r - mean) / (rvls.size() - 1);
    const double ratio = meanSigma / std::sqrt(var);
    INFO("scatter " << std::sqrt(var) << " px, curvature sigma " << meanSigma << " px");
    // measured 0.94 (0.95 over 120 trials; the Gauss-Newton sigma^2 (J^T W J)^-1 gave 0.79)
    CHECK(ratio > 0.75);
    CHECK(ratio < 1.3);
    CHECK(std::abs(mean / 300 - 1) < 3 * std::sqrt(var) / 300 + 1e-5);
}
