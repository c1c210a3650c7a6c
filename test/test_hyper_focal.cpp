// SPDX-License-Identifier: Apache-2.0
// The hyper focal from line-images: the three-point gradient condition of [BC App. B, eq 45]
// (exact on points of a hyper line-image with their curve normals, blind to r_vl, to the scale
// and sign of each gradient), and estimateHyperFocal() (exact recovery of f, r_vl and the point
// from noise-free pixels started from a parabolic detection; honest sigmas on noisy pixels;
// clear errors).
#include <catch2/catch.hpp>
#include <cmath>
#include <opencv2/omnilines/hyper_focal.hpp>
#include <opencv2/omnilines/synthetic_lines.hpp>

#include "test_support.hpp"

using namespace cv::omnilines;

namespace {

//! Points of the line-image n of @p camera at the azimuths @p phis, centred on its point, and
//! the gradient of n . (x, s y, -alpha(r)) there [BC eq 23]: the curve's normal.
void pointsWithGradients(const CameraModel& camera, const cv::Vec3d& n,
                         const std::vector<double>& angles, std::vector<cv::Point2d>& centred,
                         std::vector<cv::Point2d>& gradients) {
    // An orthonormal basis (u, v) of the plane n: the rays of the great circle.
    const cv::Vec3d a = std::abs(n[0]) < 0.9 ? cv::Vec3d(1, 0, 0) : cv::Vec3d(0, 1, 0);
    const cv::Vec3d u = cv::normalize(n.cross(a)), v = cv::normalize(n.cross(u));
    centred.clear();
    gradients.clear();
    const double h = 1e-4;
    for (double t : angles) {
        cv::Point2d px;
        REQUIRE(camera.rayToPixel(std::cos(t) * u + std::sin(t) * v, px));
        const cv::Point2d c = px - camera.principalPoint();
        centred.push_back(c);
        // The gradient of d(x, y) = n . ray(x, y) by central differences of the ray map.
        const auto d = [&](double x, double y) {
            cv::Vec3d ray;  // the unit ray
            REQUIRE(camera.pixelToRay(camera.principalPoint() + cv::Point2d(x, y), ray));
            // d = n . (x, s y, -alpha): the unit ray scaled back to that form.
            const double r = std::hypot(x, y);
            return n.dot(ray) * r / std::hypot(ray[0], ray[1]);
        };
        gradients.emplace_back((d(c.x + h, c.y) - d(c.x - h, c.y)) / (2 * h),
                               (d(c.x, c.y + h) - d(c.x, c.y - h)) / (2 * h));
    }
}

}  // namespace

TEST_CASE("hyper focal from three points and their gradients: exact, blind to r_vl",
          "[hyper_focal]") {
    const cv::Point2d pp(512, 384);
    const cv::Vec3d n = cv::normalize(cv::Vec3d(0.4, -0.3, 0.8));
    for (double f : {150.0, 700.0, 3000.0}) {
        for (double rvl : {250.0, 400.0}) {
            const CameraModel camera(MODEL_HYPER, rvl, pp, f);
            INFO("f " << f << " r_vl " << rvl);
            std::vector<cv::Point2d> c, g;
            pointsWithGradients(camera, n, {-0.9, 0.1, 1.2}, c, g);
            std::vector<double> roots;
            REQUIRE(hyperFocalFromGradients(c, g, 0.05 * rvl, 40 * rvl, roots) >= 1);
            double best = roots[0];
            for (double r : roots)
                if (std::abs(r - f) < std::abs(best - f)) best = r;
            // Gradients by central differences of pixelToRay (h = 1e-4 px): measured 1e-7.
            CHECK(best == Approx(f).epsilon(1e-5));
            // Each gradient's scale and sign are free (the w_i change together).
            g[0] *= -3.0;
            g[2] *= 0.25;
            std::vector<double> again;
            hyperFocalFromGradients(c, g, 0.05 * rvl, 40 * rvl, again);
            REQUIRE(again.size() == roots.size());
            for (size_t i = 0; i < roots.size(); ++i)
                CHECK(again[i] == Approx(roots[i]).epsilon(1e-9));
        }
    }
}

TEST_CASE("hyper focal from gradients: bad input is refused", "[hyper_focal]") {
    std::vector<double> roots;
    const std::vector<cv::Point2d> three(3, cv::Point2d(1, 2)), two(2, cv::Point2d(1, 2));
    CHECK_THROWS_AS(hyperFocalFromGradients(two, two, 1, 10, roots), cv::Exception);
    CHECK_THROWS_AS(hyperFocalFromGradients(three, three, 0, 10, roots), cv::Exception);
    CHECK_THROWS_AS(hyperFocalFromGradients(three, three, 10, 1, roots), cv::Exception);
    // Degenerate gradients (all parallel) give w = 0: no sign change, no root.
    CHECK(hyperFocalFromGradients(three, three, 1, 10, roots) == 0);
}

namespace {

DetectionResult hyperDetection(double f, double sigma, uint64 seed, cv::Point2d startPoint,
                               double startRvl, int startModel) {
    const CameraModel truth(MODEL_HYPER, 300, cv::Point2d(515.5, 381.25), f);
    DetectionResult d =
        omnilines_test::detectionOfTwelveLines(truth, sigma, seed, startPoint, startRvl);
    d.model = startModel;  // as a parabolic detection would report it
    d.hyperFocal = 0;
    return d;
}

}  // namespace

TEST_CASE("hyper focal estimated from line-images: exact on noise-free pixels", "[hyper_focal]") {
    for (double f : {200.0, 450.0, 1200.0}) {
        INFO("f " << f);
        // Started from a parabolic detection: r_vl 2 % off, the point 2 px off.
        const DetectionResult d = hyperDetection(f, 0.0, 5, cv::Point2d(514, 383), 306, MODEL_PARA);
        HyperFocalFit fit;
        estimateHyperFocal({d}, cv::noArray(), true, fit);
        INFO(fit.status);
        REQUIRE(fit.hyperFocal > 0);
        CHECK(fit.hyperFocal == Approx(f).epsilon(1e-4));
        CHECK(fit.rvl == Approx(300).epsilon(1e-5));
        CHECK(std::abs(fit.principalPoint.x - 515.5) < 1e-3);
        CHECK(std::abs(fit.principalPoint.y - 381.25) < 1e-3);
        CHECK(fit.rms < 1e-4);
        CHECK(fit.determined);
        CHECK(fit.xi == Approx(f / std::hypot(300.0, f)).epsilon(1e-4));
        CHECK(fit.camera().hyperFocal() == Approx(fit.hyperFocal));
    }
}

TEST_CASE("hyper focal estimated from noisy line-images: within its sigma", "[hyper_focal]") {
    // 0.5 px of noise on 12 line-images; the error against the reported sd over 8 seeds:
    // |error| / sd must stay below 3.5 in every run (a Gaussian would exceed 3 once in 370).
    int within1 = 0;
    for (uint64 seed = 1; seed <= 8; ++seed) {
        const DetectionResult d =
            hyperDetection(450, 0.5, seed, cv::Point2d(515.5, 381.25), 300, MODEL_PARA);
        HyperFocalFit fit;
        estimateHyperFocal({d}, cv::noArray(), false, fit);
        INFO(fit.status);
        REQUIRE(fit.hyperFocal > 0);
        REQUIRE(fit.hyperFocalSigma > 0);
        const double z = (fit.hyperFocal - 450) / fit.hyperFocalSigma;
        CHECK(std::abs(z) < 3.5);
        within1 += std::abs(z) < 1;
    }
    CHECK(within1 >= 3);  // about 5 of 8 for an honest sigma
}

TEST_CASE("hyper focal estimation: bad input and too few line-images", "[hyper_focal]") {
    HyperFocalFit fit;
    CHECK_THROWS_AS(estimateHyperFocal({}, cv::noArray(), false, fit), cv::Exception);
    DetectionResult empty;
    CHECK_THROWS_AS(estimateHyperFocal({empty}, cv::noArray(), false, fit), cv::Exception);
    DetectionResult d = hyperDetection(450, 0.0, 3, cv::Point2d(515.5, 381.25), 300, MODEL_PARA);
    // An image of another size than the detection's.
    const cv::Mat small(10, 10, CV_8UC1, cv::Scalar(0));
    CHECK_THROWS_AS(estimateHyperFocal({d}, std::vector<cv::Mat>{small}, false, fit),
                    cv::Exception);
    d.lines.resize(2);
    estimateHyperFocal({d}, cv::noArray(), false, fit);
    CHECK(fit.hyperFocal == 0);
    CHECK(fit.status.find("at least 3") != std::string::npos);
}
