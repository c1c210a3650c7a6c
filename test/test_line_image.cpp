// SPDX-License-Identifier: Apache-2.0
// Line-images [BC §3, Appendix A] and the point simulation of [BA §5.1].
#include <catch2/catch.hpp>
#include <cmath>

#include "test_support.hpp"

using namespace cv::omnilines;
using omnilines_test::cameraZoo;
using omnilines_test::describe;

static SyntheticLineParams noiseFree(int lines, int points, double arc, uint64 seed) {
    SyntheticLineParams p;
    p.lines = lines;
    p.pointsPerLine = points;
    p.arcDegrees = arc;
    p.maxElevationDegrees = 100;
    p.seed = seed;
    return p;
}

TEST_CASE("simulated points lie on their line-image [BC eq 10]", "[lineimage]") {
    uint64 seed = 11;
    for (const CameraModel& cam : cameraZoo(false)) {
        INFO(describe(cam));
        SyntheticLineParams p = noiseFree(6, 40, 80, seed++);
        if (cam.type() == MODEL_ORTHOGRAPHIC) p.maxElevationDegrees = 89;
        const auto lines = simulateLineImages(cam, p);
        REQUIRE(lines.size() == 6u);
        for (const SyntheticLine& l : lines) {
            REQUIRE(l.points.size() == 40u);
            const LineImage li(cam, l.normal);
            for (size_t i = 0; i < l.points.size(); ++i) {
                CHECK(l.points[i] == l.truePoints[i]);  // sigma = 0
                CHECK(std::abs(li.algebraicDistance(l.truePoints[i])) < 1e-9 * cam.rvl());
                // the ray is on the plane
                cv::Vec3d ray;
                REQUIRE(cam.pixelToRay(l.truePoints[i], ray));
                CHECK(std::abs(ray.dot(l.normal)) < 1e-12);
                // gradient is the unit curve normal
                const cv::Vec2d g = li.distanceGradient(l.truePoints[i]);
                CHECK(std::abs(g.dot(l.gradients[i]) / cv::norm(g)) == Approx(1.0).epsilon(1e-12));
            }
        }
    }
}

TEST_CASE("simulation is seeded, honours sigma, and rejects bad settings", "[lineimage]") {
    const CameraModel cam(MODEL_PARA, 400, cv::Point2d(320, 240));
    SyntheticLineParams p = noiseFree(3, 200, 120, 5);
    p.sigma = 2.0;
    const auto a = simulateLineImages(cam, p), b = simulateLineImages(cam, p);
    double sum2 = 0;
    int n = 0;
    for (size_t k = 0; k < a.size(); ++k) {
        CHECK(a[k].normal == b[k].normal);
        for (size_t i = 0; i < a[k].points.size(); ++i) {
            CHECK(a[k].points[i] == b[k].points[i]);
            const cv::Point2d e = a[k].points[i] - a[k].truePoints[i];
            sum2 += e.dot(e);
            n += 2;
        }
    }
    // 1200 samples of N(0, 2^2): the estimate of sigma is within 10 %.
    CHECK(std::sqrt(sum2 / n) == Approx(2.0).epsilon(0.1));
    p.seed = 6;
    CHECK(simulateLineImages(cam, p)[0].normal != a[0].normal);
    SyntheticLineParams bad = p;
    bad.lines = 0;
    CHECK_THROWS_AS(simulateLineImages(cam, bad), cv::Exception);
    bad = p;
    bad.pointsPerLine = 1;
    CHECK_THROWS_AS(simulateLineImages(cam, bad), cv::Exception);
    bad = p;
    bad.sigma = NAN;
    CHECK_THROWS_AS(simulateLineImages(cam, bad), cv::Exception);
    bad = p;
    bad.maxElevationDegrees = 30;
    bad.arcDegrees = 170;  // no great circle has 170 deg above 60 deg of zenith distance
    CHECK_THROWS_AS(simulateLineImages(cam, bad), cv::Exception);
}

TEST_CASE("the visible arc has the requested amplitude on the sphere [BA §5.1]", "[lineimage]") {
    const CameraModel cam(MODEL_EQUIANGULAR, 400, cv::Point2d(0, 0));
    const auto lines = simulateLineImages(cam, noiseFree(5, 50, 70, 3));
    for (const SyntheticLine& l : lines) {
        cv::Vec3d first, last;
        REQUIRE(cam.pixelToRay(l.truePoints.front(), first));
        REQUIRE(cam.pixelToRay(l.truePoints.back(), last));
        CHECK(std::acos(first.dot(last)) * 180 / CV_PI == Approx(70).epsilon(1e-9));
        for (const cv::Point2d& px : l.truePoints) {
            cv::Vec3d ray;
            REQUIRE(cam.pixelToRay(px, ray));
            CHECK(ray[2] >= std::cos(100 * CV_PI / 180) - 1e-12);
        }
    }
}

TEST_CASE("distance gradient agrees with central differences [BC eq 21-22]", "[lineimage]") {
    cv::RNG rng(42);
    for (const CameraModel& cam : cameraZoo(false)) {
        INFO(describe(cam));
        const LineImage li(cam, cv::Vec3d(rng.uniform(-1.0, 1.0), rng.uniform(-1.0, 1.0), 0.8));
        const double rmax = std::isfinite(cam.maxRadius()) ? 0.9 * cam.maxRadius() : 2 * cam.rvl();
        for (int i = 0; i < 20; ++i) {
            const double r = rng.uniform(0.05, 1.0) * rmax, t = rng.uniform(0.0, 2 * CV_PI);
            const cv::Point2d p =
                cam.principalPoint() + cv::Point2d(r * std::cos(t), r * std::sin(t));
            const double h = 1e-3;
            const cv::Vec2d num((li.algebraicDistance(p + cv::Point2d(h, 0)) -
                                 li.algebraicDistance(p - cv::Point2d(h, 0))) /
                                    (2 * h),
                                (li.algebraicDistance(p + cv::Point2d(0, h)) -
                                 li.algebraicDistance(p - cv::Point2d(0, h))) /
                                    (2 * h));
            const cv::Vec2d g = li.distanceGradient(p);
            CHECK(cv::norm(g - num) < 1e-5 * std::max(1.0, cv::norm(g)));
        }
    }
}

TEST_CASE("normal from two or more pixels [BC eq 11-12]", "[lineimage]") {
    uint64 seed = 100;
    for (const CameraModel& cam : cameraZoo(false)) {
        INFO(describe(cam));
        SyntheticLineParams p = noiseFree(4, 30, 60, seed++);
        if (cam.type() == MODEL_ORTHOGRAPHIC) p.maxElevationDegrees = 89;
        for (const SyntheticLine& l : simulateLineImages(cam, p)) {
            cv::Vec3d n;
            REQUIRE(LineImage::normalFromPixels(cam, l.truePoints, n));
            CHECK(std::abs(n.dot(l.normal)) == Approx(1.0).epsilon(1e-12));
            // the minimal case of eq 12: two pixels
            REQUIRE(LineImage::normalFromPixels(cam, {l.truePoints[0], l.truePoints[29]}, n));
            CHECK(std::abs(n.dot(l.normal)) == Approx(1.0).epsilon(1e-10));
        }
    }
    const CameraModel cam(MODEL_PARA, 300, cv::Point2d(0, 0));
    cv::Vec3d n(7, 7, 7);
    CHECK_FALSE(LineImage::normalFromPixels(cam, {cv::Point2d(3, 4)}, n));
    CHECK_FALSE(LineImage::normalFromPixels(cam, {cv::Point2d(3, 4), cv::Point2d(3, 4)}, n));
    CHECK_FALSE(LineImage::normalFromPixels(cam, {cv::Point2d(NAN, 4), cv::Point2d(3, 4)}, n));
    CHECK(n == cv::Vec3d(7, 7, 7));
}

TEST_CASE("conic and quartic forms agree with the alpha form [BC Appendix A]", "[lineimage]") {
    uint64 seed = 300;
    for (const CameraModel& cam : cameraZoo(false)) {
        if (cam.type() == MODEL_EQUIANGULAR) continue;  // not polynomial [BC §3.1]
        INFO(describe(cam));
        SyntheticLineParams p = noiseFree(5, 25, 150, seed++);
        if (cam.type() == MODEL_ORTHOGRAPHIC) p.maxElevationDegrees = 89;
        for (const SyntheticLine& l : simulateLineImages(cam, p)) {
            const LineImage li(cam, l.normal);
            for (const cv::Point2d& px : l.truePoints)
                CHECK(std::abs(li.polynomialResidual(px)) < 1e-9);
            // Off the curve the polynomial does not vanish: move 3 px along the curve normal.
            const cv::Point2d px = l.truePoints[12];
            const cv::Vec2d g = li.distanceGradient(px) / cv::norm(li.distanceGradient(px));
            const cv::Point2d off = px + 3.0 * cv::Point2d(g[0], g[1]);
            CHECK(std::abs(li.polynomialResidual(off)) > 1e-6);
        }
    }
    const LineImage eq(CameraModel(MODEL_EQUIANGULAR, 300, cv::Point2d(0, 0)), cv::Vec3d(0, 0, 1));
    CHECK_THROWS_AS(eq.conic(), cv::Exception);
    CHECK_THROWS_AS(eq.equisolidQuartic(), cv::Exception);
}

TEST_CASE("the vanishing line is the circle of radius r_vl; radial lines are straight",
          "[lineimage]") {
    for (const CameraModel& cam : cameraZoo(false)) {
        INFO(describe(cam));
        const LineImage vl(cam, cv::Vec3d(0, 0, 1));
        for (const auto& poly : vl.samplePolylines(2.0, 1e9))
            for (const cv::Point2d& px : poly)
                CHECK(cv::norm(px - cam.principalPoint()) == Approx(cam.rvl()).epsilon(1e-9));
        const LineImage radial(cam, cv::Vec3d(0.6, 0.8, 0));
        for (const auto& poly : radial.samplePolylines(2.0, 1e9))
            for (const cv::Point2d& px : poly) {
                const cv::Point2d c = px - cam.principalPoint();
                CHECK(std::abs(0.6 * c.x + cam.mirrorSign() * 0.8 * c.y) <
                      1e-8 * std::max(1.0, cv::norm(c)));
            }
    }
}

TEST_CASE("sampled polylines lie on the curve with bounded steps", "[lineimage]") {
    for (const CameraModel& cam : cameraZoo(false)) {
        INFO(describe(cam));
        const LineImage li(cam, cv::Vec3d(0.3, -0.5, 0.8));
        const double maxR = 1.5 * cam.rvl();
        const auto polys = li.samplePolylines(1.5, maxR);
        REQUIRE_FALSE(polys.empty());
        size_t total = 0;
        for (const auto& poly : polys) {
            for (size_t i = 0; i < poly.size(); ++i) {
                CHECK(std::abs(li.algebraicDistance(poly[i])) < 1e-7 * cam.rvl());
                CHECK(cv::norm(poly[i] - cam.principalPoint()) < maxR);
                if (i) CHECK(cv::norm(poly[i] - poly[i - 1]) <= 1.5 + 1e-9);
            }
            total += poly.size();
        }
        CHECK(total > 100);
    }
}
