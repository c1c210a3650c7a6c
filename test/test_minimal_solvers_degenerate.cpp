// SPDX-License-Identifier: Apache-2.0
// Degenerate input of the minimal solvers [BC §4] gives zero solutions, never NaN or a wrong
// answer: points collinear with the principal point (radial line-images, n_z = 0), coincident
// points, zero or straight-segment gradients, points outside the domain, non-finite values.
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>

#include "test_minimal_solvers_support.hpp"

using namespace cv::omnilines;
using namespace omnilines_test;

namespace {

const int kModels[] = {MODEL_PARA,          MODEL_HYPER,        MODEL_EQUIANGULAR,
                       MODEL_STEREOGRAPHIC, MODEL_ORTHOGRAPHIC, MODEL_EQUISOLID};
const double kHyperFocal = 400;
const double kNaN = std::numeric_limits<double>::quiet_NaN();
const double kInf = std::numeric_limits<double>::infinity();

int threePoints(int model, const std::vector<cv::Point2d>& pts) {
    std::vector<LineImageCandidate> out(3);  // stale content must be cleared
    const int n = solveLineImageThreePoints(model, kHyperFocal, pts, &out);
    CHECK(static_cast<int>(out.size()) == n);
    return n;
}

int twoPoints(int model, int order, const std::vector<cv::Point2d>& pts,
              const std::vector<cv::Vec2d>& grads) {
    std::vector<LineImageCandidate> out(3);
    const int n = solveLineImageTwoPointsGradients(model, kHyperFocal, order, pts, grads, &out);
    CHECK(static_cast<int>(out.size()) == n);
    return n;
}

//! A valid three-point sample of @p model, to corrupt in the tests.
std::vector<cv::Point2d> validTriple(int model) {
    const CameraModel cam(model, 500, cv::Point2d(0, 0), kHyperFocal);
    const auto lines =
        noiseFreeLines({cam, model == MODEL_ORTHOGRAPHIC ? 85.0 : 100.0}, 1, 21, 60, 31);
    const auto& p = lines[0].truePoints;
    return {p[0], p[10], p[20]};
}

}  // namespace

TEST_CASE("three-point solvers: degenerate input gives zero solutions", "[solvers][degenerate]") {
    for (int model : kModels) {
        INFO(cameraModelName(model));
        const std::vector<cv::Point2d> good = validTriple(model);
        REQUIRE(threePoints(model, good) >= 1);
        // too few points
        CHECK(threePoints(model, {good[0], good[1]}) == 0);
        CHECK(threePoints(model, {}) == 0);
        // non-finite values
        for (double bad : {kNaN, kInf, -kInf}) {
            auto p = good;
            p[1].x = bad;
            CHECK(threePoints(model, p) == 0);
            p = good;
            p[2].y = bad;
            CHECK(threePoints(model, p) == 0);
        }
        // coincident points
        CHECK(threePoints(model, {good[0], good[1], good[1]}) == 0);
        CHECK(threePoints(model, {good[2], good[1], good[2]}) == 0);
        // collinear with the principal point: a radial line-image (n_z = 0) carries no r_vl
        CHECK(threePoints(model, {{10, 20}, {25, 50}, {-30, -60}}) == 0);
        CHECK(threePoints(model, {{0, 0}, {0, 70}, {0, -130}}) == 0);
        CHECK(threePoints(model, {{0, 0}, {140, 0}, {300, 0}}) == 0);
        // all three at the principal point
        CHECK(threePoints(model, {{0, 0}, {0, 0}, {0, 0}}) == 0);
    }
}

TEST_CASE("three points on a simulated radial line-image give zero solutions",
          "[solvers][degenerate]") {
    for (int model : kModels) {
        INFO(cameraModelName(model));
        const CameraModel cam(model, 500, cv::Point2d(0, 0), kHyperFocal);
        // n = (cos t, sin t, 0): the plane contains the axis.
        const LineImage li(cam, cv::Vec3d(std::cos(0.7), std::sin(0.7), 0));
        std::vector<cv::Point2d> pts;
        for (double t : {0.3, 0.9, 1.4}) {
            cv::Point2d p;
            REQUIRE(li.pointAt(t, p));
            pts.push_back(p);
        }
        CHECK(threePoints(model, pts) == 0);
    }
}

TEST_CASE("three collinear points (a straight line) have no finite r_vl for the conic models",
          "[solvers][degenerate]") {
    // sum l_i = 0 for collinear points: [BC Table 3(b, c, e)] give r_vl = infinity.
    const std::vector<cv::Point2d> pts = {{-200, 150}, {0, 150}, {260, 150}};
    for (int model : {MODEL_PARA, MODEL_STEREOGRAPHIC, MODEL_HYPER}) {
        INFO(cameraModelName(model));
        CHECK(threePoints(model, pts) == 0);
    }
}

TEST_CASE("a root beyond the domain is not a solution", "[solvers][degenerate]") {
    // The squared orthographic equation [BC eq 15] of this sample has one positive root,
    // r_vl^2 = 0.4956 r_max^2: r_vl = 0.70 r_max would put the farthest point beyond the rim
    // r = r_vl (found by a seeded random search over integer pixel triples).
    const std::vector<cv::Point2d> pts = {{382, -318}, {-446, -350}, {420, 174}};
    CHECK(threePoints(MODEL_ORTHOGRAPHIC, pts) == 0);
    // Orthographic rim: a point at r > r_vl gives no normal.
    cv::Vec3d n;
    CHECK_FALSE(lineImageNormalFromTwoPoints(MODEL_ORTHOGRAPHIC, 400, 0, {401, 0}, {0, 10}, &n));
    CHECK(lineImageNormalFromTwoPoints(MODEL_ORTHOGRAPHIC, 400, 0, {400, 0}, {0, 10}, &n));
}

TEST_CASE("solutions always keep the sample inside the model's domain", "[solvers][degenerate]") {
    // Random triples and pairs anywhere in a large image: whatever is returned is admissible.
    cv::RNG rng(99);
    std::vector<LineImageCandidate> out;
    for (int trial = 0; trial < 300; ++trial) {
        std::vector<cv::Point2d> pts(3);
        std::vector<cv::Vec2d> grads(3);
        for (int i = 0; i < 3; ++i) {
            pts[i] = cv::Point2d(rng.uniform(-900.0, 900.0), rng.uniform(-900.0, 900.0));
            grads[i] = cv::Vec2d(rng.gaussian(1), rng.gaussian(1));
        }
        for (int model : kModels) {
            for (int solver = 0; solver < 3; ++solver) {
                INFO(cameraModelName(model) << " solver " << solver << " trial " << trial);
                if (solver == 0)
                    solveLineImageThreePoints(model, kHyperFocal, pts, &out);
                else
                    solveLineImageTwoPointsGradients(model, kHyperFocal, solver, pts, grads, &out);
                for (const LineImageCandidate& c : out) {
                    REQUIRE(std::isfinite(c.rvl));
                    REQUIRE(c.rvl > 0);
                    CHECK(cv::norm(c.normal) == Approx(1).epsilon(1e-12));
                    CHECK(c.normal[2] >= 0);
                    const CameraModel cam(model, c.rvl, cv::Point2d(0, 0), kHyperFocal);
                    for (int i = 0; i < (solver == 0 ? 3 : 2); ++i)
                        CHECK(
                            std::isfinite(cam.elevationFromRadius(std::hypot(pts[i].x, pts[i].y))));
                }
            }
        }
    }
}

TEST_CASE("two-point solvers: degenerate input gives zero solutions", "[solvers][degenerate]") {
    for (int model : kModels) {
        const CameraModel cam(model, 500, cv::Point2d(0, 0), kHyperFocal);
        const auto lines =
            noiseFreeLines({cam, model == MODEL_ORTHOGRAPHIC ? 85.0 : 100.0}, 1, 21, 60, 32);
        const std::vector<cv::Point2d> pts = {lines[0].truePoints[0], lines[0].truePoints[20]};
        const std::vector<cv::Vec2d> grads = {lines[0].gradients[0], lines[0].gradients[20]};
        for (int order : {1, 2}) {
            INFO(cameraModelName(model) << " order " << order);
            // too few
            CHECK(twoPoints(model, order, {pts[0]}, grads) == 0);
            CHECK(twoPoints(model, order, pts, {grads[0]}) == 0);
            // zero gradient
            CHECK(twoPoints(model, order, pts, {grads[0], cv::Vec2d(0, 0)}) == 0);
            // non-finite
            for (double bad : {kNaN, kInf}) {
                CHECK(twoPoints(model, order, {pts[0], cv::Point2d(bad, 3)}, grads) == 0);
                CHECK(twoPoints(model, order, pts, {grads[0], cv::Vec2d(1, bad)}) == 0);
            }
            // coincident points
            CHECK(twoPoints(model, order, {pts[0], pts[0]}, grads) == 0);
            // radial line-image: points on a line through the principal point, gradients
            // normal to it (n_z = 0)
            const cv::Vec2d g(-0.8, 0.6);  // normal of the direction (0.6, 0.8)
            CHECK(twoPoints(model, order, {{60, 80}, {-150, -200}}, {g, -2.0 * g}) == 0);
            // a straight segment: gradients parallel to each other and normal to the chord
            CHECK(twoPoints(model, order, {{-100, 300}, {200, 300}},
                            {cv::Vec2d(0, 1), cv::Vec2d(0, -3)}) == 0);
        }
    }
}

TEST_CASE("parallel gradients on a curved line-image are not degenerate", "[solvers][degenerate]") {
    // Para line-images are circles: antipodal points have antiparallel gradients, and the exact
    // second-order solver must still recover r_vl (not reject "parallel gradients" blindly).
    const CameraModel cam(MODEL_PARA, 400, cv::Point2d(0, 0));
    const cv::Vec3d n = cv::normalize(cv::Vec3d(0.5, -0.3, 0.6));
    const LineImage li(cam, n);
    const cv::Matx33d C = li.conic();  // x^T C x = 0, a circle
    const double a = C(0, 0);
    const cv::Point2d centre(-C(0, 2) / a, -C(1, 2) / a);
    const double radius = std::sqrt(centre.x * centre.x + centre.y * centre.y - C(2, 2) / a);
    const cv::Point2d d(std::cos(0.4), std::sin(0.4));
    const std::vector<cv::Point2d> pts = {centre + radius * d, centre - radius * d};
    REQUIRE(std::abs(li.algebraicDistance(pts[0])) < 1e-9);
    REQUIRE(std::abs(li.algebraicDistance(pts[1])) < 1e-9);
    const std::vector<cv::Vec2d> grads = {li.distanceGradient(pts[0]), li.distanceGradient(pts[1])};
    const cv::Vec2d g0 = grads[0], g1 = grads[1];
    REQUIRE(std::abs(g0[0] * g1[1] - g0[1] * g1[0]) < 1e-9 * cv::norm(g0) * cv::norm(g1));
    std::vector<LineImageCandidate> out;
    REQUIRE(solveLineImageTwoPointsGradients(MODEL_PARA, 0, 2, pts, grads, &out) == 1);
    CHECK(out[0].rvl == Approx(400).epsilon(1e-9));
    CHECK(normalAngle(out[0].normal, n) < 1e-9);
}

TEST_CASE("one-point normal and two-point normal: degenerate input", "[solvers][degenerate]") {
    const CameraModel ortho(MODEL_ORTHOGRAPHIC, 500, cv::Point2d(0, 0));
    const CameraModel eqa(MODEL_EQUIANGULAR, 500, cv::Point2d(0, 0));
    cv::Vec3d n(7, 7, 7);
    CHECK(solveOnePointGradientNormal(eqa, {100, 50}, cv::Vec2d(0, 0), &n) == 0);
    CHECK(solveOnePointGradientNormal(eqa, {100, kNaN}, cv::Vec2d(1, 0), &n) == 0);
    CHECK(solveOnePointGradientNormal(eqa, {100, 50}, cv::Vec2d(kInf, 0), &n) == 0);
    // outside the domain: orthographic r > r_vl, equiangular r >= 2 r_vl
    CHECK(solveOnePointGradientNormal(ortho, {400, 400}, cv::Vec2d(1, 0), &n) == 0);
    CHECK(solveOnePointGradientNormal(eqa, {1000, 0}, cv::Vec2d(1, 0), &n) == 0);
    CHECK(n == cv::Vec3d(7, 7, 7));  // untouched on failure
    // two-point normal [BC eq 12]
    CHECK_FALSE(lineImageNormalFromTwoPoints(MODEL_ORTHOGRAPHIC, 500, 0, {400, 400}, {10, 0}, &n));
    CHECK_FALSE(lineImageNormalFromTwoPoints(MODEL_EQUISOLID, 500, 0, {800, 0}, {10, 0}, &n));
    CHECK_FALSE(lineImageNormalFromTwoPoints(MODEL_PARA, 500, 0, {10, 20}, {10, 20}, &n));
    CHECK_FALSE(lineImageNormalFromTwoPoints(MODEL_PARA, kNaN, 0, {10, 20}, {30, 20}, &n));
    CHECK_FALSE(lineImageNormalFromTwoPoints(MODEL_PARA, -5, 0, {10, 20}, {30, 20}, &n));
    CHECK(lineImageNormalFromTwoPoints(MODEL_PARA, 500, 0, {10, 20}, {30, 20}, &n));
}

TEST_CASE("hyper focal from gradients: parallel gradients give zero solutions",
          "[solvers][degenerate]") {
    std::vector<double> f;
    const std::vector<cv::Point2d> pts = {{100, 30}, {-50, 200}, {300, -120}};
    CHECK(solveHyperFocalThreePointsGradients(pts, {{1, 1}, {2, 2}, {-1, -1}}, &f) == 0);
    CHECK(solveHyperFocalThreePointsGradients(pts, {{1, 1}, {0, 0}, {-1, 2}}, &f) == 0);
    CHECK(solveHyperFocalThreePointsGradients({pts[0], pts[1]}, {{1, 0}, {0, 1}}, &f) == 0);
    CHECK(f.empty());
}

TEST_CASE("bad arguments of the two-point dispatcher throw", "[solvers][degenerate]") {
    std::vector<LineImageCandidate> out;
    const std::vector<cv::Point2d> pts = {{10, 0}, {0, 20}};
    const std::vector<cv::Vec2d> g = {{1, 0}, {0, 1}};
    CHECK_THROWS_AS(solveLineImageTwoPointsGradients(MODEL_PARA, 0, 3, pts, g, &out),
                    cv::Exception);
    CHECK_THROWS_AS(solveLineImageTwoPointsGradients(MODEL_PARA, 0, 0, pts, g, &out),
                    cv::Exception);
    CHECK_THROWS_AS(solveLineImageTwoPointsGradients(MODEL_PERSPECTIVE, 0, 1, pts, g, &out),
                    cv::Exception);
    CHECK_THROWS_AS(solveLineImageTwoPointsGradients(MODEL_HYPER, -1, 1, pts, g, &out),
                    cv::Exception);
    CHECK_THROWS_AS(solveLineImageTwoPointsGradients(MODEL_PARA, 0, 1, pts, g, nullptr),
                    cv::Exception);
    CHECK_THROWS_AS(solveTwoPointsSecondOrder(MODEL_PARA, 0, pts, g, &out, 7), cv::Exception);
}
