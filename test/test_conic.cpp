// SPDX-License-Identifier: Apache-2.0
// The Conic type and the projective geometry of conics used by [BA Table 1].
#include <catch2/catch.hpp>
#include <cmath>
#include <opencv2/omnilines/conic.hpp>

using namespace cv;
using namespace cv::omnilines;

static double onCurve(const Conic& c, const ComplexPoint& p) {
    // |X^T C X| for a complex X, relative to |X|^2 |C|.
    const Matx33d C = c.normalized().matrix();
    const Vec3d r = p.re, i = p.im;
    const double re = r.dot(C * r) - i.dot(C * i), im = 2 * r.dot(C * i);
    return std::hypot(re, im) / (r.dot(r) + i.dot(i));
}

TEST_CASE("conic matrix form and point transforms [BA eq 4, 6-7]", "[conic]") {
    const Conic c(2, 0.5, 3, -1, 4, -7);
    const Matx33d M = c.matrix();
    CHECK(M(0, 1) == 0.5);
    CHECK(M(1, 2) == 4);
    CHECK(Conic::fromMatrix(M).coefficients() == c.coefficients());
    const Point2d p(1.5, -2.25);
    const Vec3d ph(p.x, p.y, 1);
    // eq. 7: a x^2 + 2 b x y + c y^2 + 2 d x + 2 e y + f = p^T C p
    CHECK(c.evaluate(p) == Approx(ph.dot(M * ph)).epsilon(1e-14));
    // The conic under x' = H x: every point of C maps onto C'.
    const Conic circle(1, 0, 1, -3, -4, 25 - 4);  // centre (3, 4), radius 2
    const Matx33d H(2, 0.3, 5, -0.1, 1.5, -2, 0.001, 0.002, 1);
    const Conic t = circle.transformed(H);
    for (int k = 0; k < 12; ++k) {
        const double a = k * CV_PI / 6;
        const Vec3d x(3 + 2 * std::cos(a), 4 + 2 * std::sin(a), 1);
        const Vec3d y = H * x;
        CHECK(std::abs(t.normalized().evaluate(Point2d(y[0] / y[2], y[1] / y[2]))) < 1e-12);
    }
}

TEST_CASE("ellipse geometry round trips", "[conic]") {
    const RotatedRect box(Point2f(320, 240), Size2f(300, 120), 35);
    const Conic c = Conic::fromRotatedRect(box);
    REQUIRE(c.isEllipse());
    RotatedRect back;
    REQUIRE(c.toRotatedRect(back));
    CHECK(back.center.x == Approx(320).epsilon(1e-6));
    CHECK(back.size.width == Approx(300).epsilon(1e-6));
    CHECK(back.size.height == Approx(120).epsilon(1e-6));
    // Same ellipse: the angle is defined modulo 180 degrees.
    CHECK(std::fmod(back.angle - 35 + 720, 180.0) == Approx(0).margin(1e-4));
    for (const Point2d& p : c.sampleEllipse(50)) CHECK(std::abs(c.sampsonDistance(p)) < 1e-9);
    CHECK_FALSE(Conic(1, 0, -1, 0, 0, -1).isEllipse());  // hyperbola
    CHECK_FALSE(Conic(1, 0, 1, 0, 0, 1).isEllipse());    // no real points
}

TEST_CASE("orthogonal distance to a conic is exact at every scale", "[conic]") {
    // A point pushed along the curve normal by delta is at distance |delta| (delta below the
    // radius of curvature), for ellipses of 200 px to 8000 px.
    for (double scale : {200.0, 1000.0, 8000.0}) {
        const RotatedRect box(Point2f(float(0.6 * scale), float(0.4 * scale)),
                              Size2f(float(scale), float(0.45 * scale)), -20);
        const Conic c = Conic::fromRotatedRect(box);
        const double rmin = 0.45 * scale / 2 * (0.45 * scale / 2) / (scale / 2);  // b^2 / a
        for (const Point2d& p : c.sampleEllipse(37)) {
            Vec2d n = c.gradient(p);
            n /= norm(n);
            for (double delta : {-0.5 * rmin, -1.0, 0.3, 2.0, 0.5 * rmin}) {
                const Point2d q = p + Point2d(n[0], n[1]) * delta;
                CHECK(c.distance(q) == Approx(std::abs(delta)).epsilon(1e-9).margin(1e-9 * scale));
            }
        }
    }
    // The centre of a circle is at distance r from it; a line-pair conic is handled.
    CHECK(Conic(1, 0, 1, -2, 0, 4 - 9).distance(Point2d(2, 0)) == Approx(3).epsilon(1e-12));
    const Conic lines(0, 0.5, 0, 0, 0, 0);  // x y = 0
    CHECK(lines.distance(Point2d(3, 5)) == Approx(3).epsilon(1e-12));
    CHECK(std::isinf(Conic(1, 0, 1, 0, 0, 1).distance(Point2d(0, 0))));
}

TEST_CASE("line-conic intersections, real and complex", "[conic]") {
    const Conic unit(1, 0, 1, 0, 0, -1);
    std::vector<ComplexPoint> pts;
    REQUIRE(intersectLineConic(Vec3d(0, 1, -0.6), unit, &pts) == 2);  // y = 0.6 -> x = +-0.8
    std::vector<double> xs;
    for (const ComplexPoint& p : pts) {
        Point2d q;
        REQUIRE(p.toPoint(q));
        CHECK(q.y == Approx(0.6).epsilon(1e-14));
        xs.push_back(q.x);
    }
    CHECK(std::abs(xs[0] * xs[1] + 0.64) < 1e-14);
    // y = 2 misses the circle: x = +-i sqrt(3), complex conjugate points on the curve.
    REQUIRE(intersectLineConic(Vec3d(0, 1, -2), unit, &pts) == 2);
    for (const ComplexPoint& p : pts) {
        CHECK_FALSE(p.isReal());
        CHECK(onCurve(unit, p) < 1e-14);
    }
    CHECK(norm(pts[0].im + pts[1].im) < 1e-12 * norm(pts[0].im));  // conjugates
    // The line at infinity meets every circle in the circular points (1, +-i, 0).
    REQUIRE(intersectLineConic(Vec3d(0, 0, 1), Conic(1, 0, 1, 3, -2, 5), &pts) == 2);
    for (const ComplexPoint& p : pts) {
        CHECK(std::abs(p.re[2]) + std::abs(p.im[2]) < 1e-14);
        CHECK(onCurve(unit, p) < 1e-14);
    }
    // Tangent: a double point.
    REQUIRE(intersectLineConic(Vec3d(0, 1, -1), unit, &pts) == 2);
    Point2d t0, t1;
    REQUIRE(pts[0].toPoint(t0, 1e-6));
    REQUIRE(pts[1].toPoint(t1, 1e-6));
    CHECK(norm(t0 - Point2d(0, 1)) < 1e-7);
    CHECK(norm(t1 - Point2d(0, 1)) < 1e-7);
}

TEST_CASE("conic-conic intersections through the pencil", "[conic]") {
    std::vector<ComplexPoint> pts;
    SECTION("two circles: two real points and the circular points") {
        const Conic a(1, 0, 1, 0, 0, -25), b(1, 0, 1, -8, 0, 64 - 25);  // |p|=5, |p-(8,0)|=5
        REQUIRE(intersectConics(a, b, &pts) == 4);
        int real = 0, infinite = 0;
        for (const ComplexPoint& p : pts) {
            CHECK(onCurve(a, p) < 1e-12);
            CHECK(onCurve(b, p) < 1e-12);
            Point2d q;
            if (p.toPoint(q)) {
                ++real;
                CHECK(q.x == Approx(4).epsilon(1e-12));
                CHECK(std::abs(q.y) == Approx(3).epsilon(1e-12));
            } else if (std::abs(p.re[2]) + std::abs(p.im[2]) < 1e-12) {
                ++infinite;
            }
        }
        CHECK(real == 2);
        CHECK(infinite == 2);
    }
    SECTION("random conics through four known real points, at pixel scale") {
        RNG rng(17);
        for (int trial = 0; trial < 50; ++trial) {
            std::vector<Point2d> four;
            for (int i = 0; i < 4; ++i)
                four.emplace_back(rng.uniform(0.0, 4000.0), rng.uniform(0.0, 3000.0));
            // Conics of the pencil through the four points: fit through them plus a fifth.
            auto through = [&](Point2d fifth) {
                std::vector<Point2d> five = four;
                five.push_back(fifth);
                Conic c;
                REQUIRE(fitConic(five, CONIC_FIT_LMS, c) == CONIC_FIT_OK);
                return c;
            };
            const Conic a = through(Point2d(rng.uniform(0.0, 4000.0), rng.uniform(0.0, 3000.0)));
            const Conic b = through(Point2d(rng.uniform(0.0, 4000.0), rng.uniform(0.0, 3000.0)));
            REQUIRE(intersectConics(a, b, &pts) == 4);
            for (const Point2d& q : four) {
                double best = 1e300;
                for (const ComplexPoint& p : pts) {
                    Point2d r;
                    if (p.toPoint(r, 1e-6)) best = std::min(best, norm(r - q));
                }
                // The error grows as the curves get tangent: 1/sin(crossing angle).
                Vec2d ga = a.gradient(q), gb = b.gradient(q);
                const double sine = std::abs(ga[0] * gb[1] - ga[1] * gb[0]) / (norm(ga) * norm(gb));
                INFO("trial " << trial << " crossing sine " << sine);
                CHECK(best * sine < 1e-7 * 4000);
            }
        }
    }
}

TEST_CASE("conic through complex-conjugate point pairs [BA Table 1 step 6]", "[conic]") {
    // The image of the absolute conic H^-T H^-1 has no real points; three of its complex
    // points (each standing for a conjugate pair) determine it.
    const Matx33d H(250, 3, 330, 0, 240, 238, 0, 0, 1);
    const Matx33d Hi = H.inv();
    const Conic omega = Conic::fromMatrix(Hi.t() * Hi);
    std::vector<ComplexPoint> pts;
    for (const Vec3d& l : {Vec3d(1, 0.2, -400), Vec3d(-0.3, 1, -100), Vec3d(0.7, 0.7, -500)}) {
        std::vector<ComplexPoint> two;
        REQUIRE(intersectLineConic(l, omega, &two) == 2);
        CHECK_FALSE(two[0].isReal());
        pts.push_back(two[0]);
    }
    Conic fitted;
    REQUIRE(conicThroughPoints(pts, &fitted));
    CHECK(norm(fitted.normalized().coefficients() - omega.normalized().coefficients()) < 1e-10);
    pts.pop_back();  // 4 equations do not determine a conic
    CHECK_FALSE(conicThroughPoints(pts, &fitted));
}
