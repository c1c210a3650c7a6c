// SPDX-License-Identifier: Apache-2.0
// fitRadialDistortion(): exact recovery of r_vl, the principal point and the terms from
// noise-free line-image pixels of a distorted camera, the number of terms chosen by held-out
// pixels (no terms on an ideal camera, the true number on a distorted one), and clear errors.
#include <catch2/catch.hpp>
#include <cmath>
#include <opencv2/omnilines/radial_distortion.hpp>
#include <opencv2/omnilines/synthetic_lines.hpp>

#include "test_support.hpp"

using namespace cv::omnilines;

namespace {

//! A detection holding the simulated line-images of @p camera as its inliers.
DetectionResult detectionOf(const CameraModel& camera, double sigma, uint64 seed,
                            cv::Point2d startPoint, double startRvl) {
    return omnilines_test::detectionOfTwelveLines(camera, sigma, seed, startPoint, startRvl);
}

}  // namespace

TEST_CASE("distortion fit: exact recovery on noise-free pixels", "[distortion]") {
    for (int model : {MODEL_EQUIANGULAR, MODEL_PARA, MODEL_HYPER, MODEL_STEREOGRAPHIC,
                      MODEL_ORTHOGRAPHIC, MODEL_EQUISOLID}) {
        const double f = model == MODEL_HYPER ? 350 : 0;
        const CameraModel truth =
            CameraModel(model, 300, cv::Point2d(515.5, 381.25), f).withDistortion({0.08, -0.03});
        INFO(truth.name());
        // Start where an ideal detection would be: r_vl 2 % off, the point 2 px off.
        const DetectionResult d = detectionOf(truth, 0.0, 7, cv::Point2d(514, 383), 306);
        DistortionFit fit;
        fitRadialDistortion({d}, 2, true, fit);
        INFO(fit.status);
        REQUIRE(fit.terms == 2);
        CHECK(fit.rvl == Approx(300).epsilon(1e-5));
        CHECK(std::abs(fit.principalPoint.x - 515.5) < 1e-3);
        CHECK(std::abs(fit.principalPoint.y - 381.25) < 1e-3);
        CHECK(fit.coefficients[0] == Approx(0.08).margin(1e-5));
        CHECK(fit.coefficients[1] == Approx(-0.03).margin(1e-5));
        CHECK(fit.rmsFitted < 1e-4);
        CHECK(fit.rmsIdeal > 100 * fit.rmsFitted);
        // The fitted camera's profile is the truth's.
        for (double r = 20; r < std::min(500.0, 0.98 * truth.maxRadius()); r += 40)
            CHECK(fit.camera().elevationFromRadius(r) ==
                  Approx(truth.elevationFromRadius(r)).margin(1e-7));
    }
}

TEST_CASE("distortion fit: the number of terms chosen by held-out line-images", "[distortion]") {
    const cv::Point2d pp(512, 384);
    SECTION("an ideal camera keeps the ideal model") {
        const CameraModel truth(MODEL_EQUIANGULAR, 300, pp);
        DistortionFit fit;
        fitRadialDistortion({detectionOf(truth, 0.3, 3, pp, 300)}, -1, true, fit);
        INFO(fit.status);
        CHECK(fit.terms == 0);
        CHECK(fit.heldOutCost.size() == 4);  // 0 to 3 terms tried
        CHECK(fit.rvl == Approx(300).epsilon(2e-3));
    }
    SECTION("a one-term camera gets one term") {
        const CameraModel truth = CameraModel(MODEL_STEREOGRAPHIC, 300, pp).withDistortion({0.1});
        DistortionFit fit;
        // Edge noise of 0.1 px, as on rendered and sharp real images (0.3 px: 1.9 standard
        // errors of held-out gain, not enough to take the term).
        fitRadialDistortion({detectionOf(truth, 0.1, 5, pp, 300)}, -1, true, fit);
        INFO(fit.status);
        CHECK(fit.terms == 1);
        REQUIRE(fit.coefficients.size() == 1);
        CHECK(fit.coefficients[0] == Approx(0.1).margin(0.01));
        CHECK(fit.rvl == Approx(300).epsilon(3e-3));
        CHECK(fit.sigmas[0] > 0);
        CHECK(std::abs(fit.rvlCorrelation[0]) <= 1);
        CHECK(fit.coveredElevationDegrees > 90);
    }
}

TEST_CASE("distortion fit: bad input is refused", "[distortion]") {
    const CameraModel c(MODEL_EQUIANGULAR, 300, cv::Point2d(512, 384));
    DistortionFit fit;
    CHECK_THROWS_WITH(fitRadialDistortion({}, -1, true, fit), Catch::Contains("no detections"));
    DetectionResult empty;
    CHECK_THROWS_WITH(fitRadialDistortion({empty}, -1, true, fit),
                      Catch::Contains("found no line-images"));
    const DetectionResult d = detectionOf(c, 0, 1, cv::Point2d(512, 384), 300);
    CHECK_THROWS_WITH(fitRadialDistortion({d}, 4, true, fit), Catch::Contains("terms must be"));
    DetectionResult other = d;
    other.model = MODEL_PARA;
    CHECK_THROWS_WITH(fitRadialDistortion({d, other}, -1, true, fit),
                      Catch::Contains("not of one camera"));
    DetectionResult few = d;
    few.lines.resize(3);
    fitRadialDistortion({few}, -1, true, fit);
    CHECK(fit.terms == 0);
    CHECK(fit.status.find("at least 4") != std::string::npos);
}
