// SPDX-License-Identifier: Apache-2.0
// Vanishing directions and points (vanishing_points.hpp) [BA §6]: exact recovery from the
// planes of parallel lines, vanishing points on both line-images (and on both conics for the
// conic models), angles, and the directions of a rendered corridor.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <random>

#include "simulation/vanishing_edges.hpp"
#include "test_support.hpp"

using namespace cv::omnilines;
using omnilines_test::cameraZoo;
using omnilines_test::describe;
namespace vd = cv::omnilines::vanishing_detail;

namespace {

cv::Vec3d randomUnit(std::mt19937& rng) {
    std::normal_distribution<double> n(0, 1);
    return cv::normalize(cv::Vec3d(n(rng), n(rng), n(rng)));
}

//! Normal of the plane through the viewpoint and the 3D line through p with direction d.
cv::Vec3d planeNormal(const cv::Vec3d& p, const cv::Vec3d& d) {
    return cv::normalize(p.cross(p + d));
}

}  // namespace

TEST_CASE("two parallel lines give their direction exactly", "[vanishing]") {
    std::mt19937 rng(21);
    for (int i = 0; i < 200; ++i) {
        const cv::Vec3d d = randomUnit(rng);
        const cv::Vec3d p1 = 3.0 * randomUnit(rng), p2 = 2.0 * randomUnit(rng);
        const cv::Vec3d n1 = planeNormal(p1, d), n2 = planeNormal(p2, d);
        INFO("planes " << angleBetweenLines(n1, n2) << " deg apart");
        if (angleBetweenLines(n1, n2) < 1) continue;  // nearly one plane: ill-conditioned
        cv::Vec3d est;
        REQUIRE(vanishingDirection(n1, n2, est));
        CHECK(angleBetweenLines(est, d) < 1e-9);
        CHECK(cv::norm(est) == Approx(1.0));
    }
}

TEST_CASE("degenerate pairs are refused", "[vanishing]") {
    cv::Vec3d d(7, 7, 7);
    CHECK_FALSE(vanishingDirection(cv::Vec3d(0, 0, 1), cv::Vec3d(0, 0, 2), d));
    CHECK_FALSE(vanishingDirection(cv::Vec3d(0, 0, 1), cv::Vec3d(0, 0, -1), d));
    CHECK_FALSE(vanishingDirection(cv::Vec3d(0, 0, 0), cv::Vec3d(1, 0, 0), d));
    CHECK_FALSE(vanishingDirection(cv::Vec3d(NAN, 0, 1), cv::Vec3d(1, 0, 0), d));
    // Planes 0.05 deg apart: refused at the default 0.1 deg, accepted below.
    const double a = 0.05 * CV_PI / 180;
    const cv::Vec3d n2(std::sin(a), 0, std::cos(a));
    CHECK_FALSE(vanishingDirection(cv::Vec3d(0, 0, 1), n2, d));
    CHECK(d == cv::Vec3d(7, 7, 7));  // untouched
    REQUIRE(vanishingDirection(cv::Vec3d(0, 0, 1), n2, d, 0.01));
    CHECK(std::abs(d[1]) == Approx(1.0));
    std::vector<cv::Vec3d> same{cv::Vec3d(0, 0, 1), cv::Vec3d(0, 0, 3)};
    CHECK_FALSE(vanishingDirectionFromNormals(same, d));
    CHECK_FALSE(vanishingDirectionFromNormals({cv::Vec3d(1, 0, 0)}, d));
}

TEST_CASE("the least-squares direction of many parallel lines", "[vanishing]") {
    std::mt19937 rng(5);
    std::normal_distribution<double> noise(0, 1e-3);
    const cv::Vec3d d = cv::normalize(cv::Vec3d(1, -2, 0.5));
    std::vector<cv::Vec3d> exact, noisy;
    for (int i = 0; i < 12; ++i) {
        const cv::Vec3d n = planeNormal(4.0 * randomUnit(rng), d);
        exact.push_back(n);
        noisy.push_back(n + cv::Vec3d(noise(rng), noise(rng), noise(rng)));
    }
    cv::Vec3d est;
    REQUIRE(vanishingDirectionFromNormals(exact, est));
    CHECK(angleBetweenLines(est, d) < 1e-9);
    REQUIRE(vanishingDirectionFromNormals(noisy, est));
    // 1e-3 of noise per normal component: measured 0.03 deg.
    CHECK(angleBetweenLines(est, d) < 0.2);
}

TEST_CASE("vanishing points lie on both line-images, and on both conics", "[vanishing]") {
    std::mt19937 rng(8);
    for (const CameraModel& cam : cameraZoo(false)) {
        INFO(describe(cam));
        for (int i = 0; i < 20; ++i) {
            const cv::Vec3d d = randomUnit(rng);
            const LineImage a(cam, planeNormal(2.0 * randomUnit(rng), d));
            const LineImage b(cam, planeNormal(5.0 * randomUnit(rng), d));
            cv::Vec3d est;
            REQUIRE(vanishingDirectionOfLineImages(a, b, est));
            std::vector<cv::Point2d> vps;
            const int n = vanishingPoints(cam, est, vps);
            REQUIRE(n == static_cast<int>(vps.size()));
            // +d and -d: both imaged where the model sees all directions but the axis' back.
            if (cam.maxElevation() >= CV_PI - 1e-9) CHECK(n == 2);
            for (const cv::Point2d& p : vps) {
                const double scale = std::max(1.0, cam.rvl());
                CHECK(std::abs(a.algebraicDistance(p)) < 1e-7 * scale);
                CHECK(std::abs(b.algebraicDistance(p)) < 1e-7 * scale);
                if (a.hasConic()) {
                    // [BA §6]: the vanishing points are intersections of the two conics.
                    CHECK(std::abs(a.polynomialResidual(p)) < 1e-6 * scale);
                    CHECK(std::abs(b.polynomialResidual(p)) < 1e-6 * scale);
                }
            }
        }
    }
}

TEST_CASE("angles between line directions", "[vanishing]") {
    CHECK(angleBetweenLines(cv::Vec3d(1, 0, 0), cv::Vec3d(0, 3, 0)) == Approx(90));
    CHECK(angleBetweenLines(cv::Vec3d(1, 0, 0), cv::Vec3d(-2, 0, 0)) == Approx(0).margin(1e-12));
    const double a = 30 * CV_PI / 180;
    CHECK(angleBetweenLines(cv::Vec3d(1, 0, 0), cv::Vec3d(std::cos(a), std::sin(a), 0)) ==
          Approx(30));
    // Undirected: 150 deg between the vectors is 30 deg between the lines.
    CHECK(angleBetweenLines(cv::Vec3d(1, 0, 0), cv::Vec3d(-std::cos(a), std::sin(a), 0)) ==
          Approx(30));
    CHECK(std::isnan(angleBetweenLines(cv::Vec3d(0, 0, 0), cv::Vec3d(1, 0, 0))));
}

TEST_CASE("a perspective view's image line gives the plane of the 3D line", "[vanishing]") {
    // Two points of a 3D line projected into a turned perspective view: the image line
    // through them maps back (R K^T l) to the true plane normal.
    const RectifiedView view(RECTIFY_PERSPECTIVE, cv::Size(640, 480), 90, 25, -10);
    const cv::Vec3d p0(1.0, -0.5, 3.0), p1(-0.4, 0.8, 2.5);
    cv::Point2d a, b;
    REQUIRE(view.rayToPixel(p0, a));
    REQUIRE(view.rayToPixel(p1, b));
    const cv::Vec3d line = cv::Vec3d(a.x, a.y, 1).cross(cv::Vec3d(b.x, b.y, 1));
    CHECK(angleBetweenLines(view.planeNormalOfLine(line), p0.cross(p1)) < 1e-9);
}

TEST_CASE("the three corridor directions from a rendered fisheye image", "[vanishing]") {
    const cv::Size size(480, 360);
    const Scene scene = Scene::corridor();
    const CameraModel cam(MODEL_EQUIANGULAR, rvlForImage(size, 0.9), cv::Point2d(239.5, 179.5));
    const CameraPose pose = presetPose(scene, VIEW_CORRIDOR).perturbed(scene, 4, 0.05, 3);
    const SyntheticImage img = renderSyntheticImage(cam, size, scene, pose);
    const vd::EdgeImage edges = vd::detectEdges(img.image, 30, 70, img.fieldOfViewMask);
    std::vector<std::vector<cv::Point2d> > curves;
    for (const SyntheticSegment& s : img.lines)
        curves.push_back(s.imagePolylines.empty() ? std::vector<cv::Point2d>()
                                                  : s.imagePolylines[0]);
    // The longest line of each world direction, then the longest one >= 20 deg from it.
    cv::Vec3d dir[3];
    for (int axis = 0; axis < 3; ++axis) {
        std::vector<std::pair<double, size_t> > byLength;
        for (size_t i = 0; i < img.lines.size(); ++i) {
            const cv::Vec3d d = cv::Vec3d(img.lines[i].p1) - cv::Vec3d(img.lines[i].p0);
            if (std::abs(d[axis]) > 0.99 * cv::norm(d) && img.lines[i].imageLength > 80)
                byLength.emplace_back(-img.lines[i].imageLength, i);
        }
        std::sort(byLength.begin(), byLength.end());
        std::vector<cv::Vec3d> normals;
        for (const auto& c : byLength) {
            const auto pts = vd::edgePointsNearCurve(edges, curves, c.second, 2.0, 8.0);
            cv::Vec3d n;
            if (pts.size() < 30 || !LineImage::normalFromPixels(cam, pts, n)) continue;
            if (!normals.empty() && angleBetweenLines(normals[0], n) < 20) continue;
            // Each fitted plane is close to the truth: measured below 0.05 deg.
            CHECK(angleBetweenLines(n, img.lines[c.second].normal) < 0.3);
            normals.push_back(n);
            if (normals.size() == 2) break;
        }
        INFO("axis " << axis);
        REQUIRE(normals.size() == 2);
        REQUIRE(vanishingDirection(normals[0], normals[1], dir[axis]));
        const cv::Vec3d truth = pose.rotation.t() * cv::Vec3d(axis == 0, axis == 1, axis == 2);
        // Measured: 0.01-0.05 deg.
        CHECK(angleBetweenLines(dir[axis], truth) < 0.3);
    }
    // The corridor's directions are orthogonal: measured within 0.05 deg.
    CHECK(std::abs(angleBetweenLines(dir[0], dir[1]) - 90) < 0.3);
    CHECK(std::abs(angleBetweenLines(dir[0], dir[2]) - 90) < 0.3);
    CHECK(std::abs(angleBetweenLines(dir[1], dir[2]) - 90) < 0.3);
}
