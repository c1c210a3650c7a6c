// SPDX-License-Identifier: Apache-2.0
// The five standard conic fitters of [BA §2.2]: exact recovery, scale invariance through the
// Hartley conditioning, noisy accuracy bounds and degenerate input.
#include <catch2/catch.hpp>
#include <cmath>
#include <opencv2/omnilines/conic.hpp>

using namespace cv;
using namespace cv::omnilines;

static const int kMethods[] = {CONIC_FIT_LMS, CONIC_FIT_AMS, CONIC_FIT_FF, CONIC_FIT_GRAD,
                               CONIC_FIT_ORTHO};

//! Points of the ellipse @p box on the arc [t0, t0 + arc] of the parametric angle.
static std::vector<Point2d> arcPoints(const RotatedRect& box, double t0, double arc, int n,
                                      double sigma, RNG& rng) {
    const double A = box.size.width / 2.0, B = box.size.height / 2.0;
    const double th = box.angle * CV_PI / 180, c = std::cos(th), s = std::sin(th);
    std::vector<Point2d> out;
    for (int i = 0; i < n; ++i) {
        const double t = t0 + arc * i / (n - 1);
        const double x = A * std::cos(t), y = B * std::sin(t);
        out.emplace_back(box.center.x + c * x - s * y + rng.gaussian(sigma),
                         box.center.y + s * x + c * y + rng.gaussian(sigma));
    }
    return out;
}

//! Largest distance from the true ellipse (sampled) to the fitted conic, over the scale.
static double relativeError(const Conic& truth, const Conic& fit, double scale) {
    double worst = 0;
    for (const Point2d& p : truth.sampleEllipse(64)) worst = std::max(worst, fit.distance(p));
    return worst / scale;
}

TEST_CASE("every fitter recovers a noise-free ellipse at 200 px and 8000 px", "[conic][fit]") {
    RNG rng(3);
    for (double scale : {200.0, 8000.0}) {
        const RotatedRect box(Point2f(float(0.7 * scale), float(0.5 * scale)),
                              Size2f(float(0.8 * scale), float(0.35 * scale)), 25);
        const Conic truth = Conic::fromRotatedRect(box);
        const std::vector<Point2d> pts = arcPoints(box, 0.3, 2.0, 40, 0, rng);  // 115 deg arc
        for (int m : kMethods) {
            INFO(conicFitMethodName(m) << " scale " << scale);
            Conic c;
            REQUIRE(fitConic(pts, m, c) == CONIC_FIT_OK);
            CHECK(relativeError(truth, c, scale) < 1e-9);
        }
    }
}

TEST_CASE("noisy full ellipse: every fitter is close, the geometric ones closest", "[conic][fit]") {
    // [BA Fig 2a] setting: 100 points on the whole ellipse, sigma = 2 px.
    RNG rng(5);
    const RotatedRect box(Point2f(320, 240), Size2f(400, 200), 30);
    const Conic truth = Conic::fromRotatedRect(box);
    double err[5] = {0, 0, 0, 0, 0};
    const int runs = 20;
    for (int run = 0; run < runs; ++run) {
        const std::vector<Point2d> pts = arcPoints(box, 0, 2 * CV_PI * 99 / 100, 100, 2.0, rng);
        for (int m : kMethods) {
            Conic c;
            REQUIRE(fitConic(pts, m, c) == CONIC_FIT_OK);
            err[m] += relativeError(truth, c, 1.0) / runs;
        }
    }
    // Measured mean worst-case distances (px): LMS 2.3, AMS 1.2, FF 1.4, GRAD 1.1, ORTHO 1.1.
    for (int m : kMethods) {
        INFO(conicFitMethodName(m) << " mean worst distance " << err[m]);
        CHECK(err[m] < 4.0);
    }
    CHECK(err[CONIC_FIT_ORTHO] <= err[CONIC_FIT_LMS]);
    CHECK(err[CONIC_FIT_GRAD] <= err[CONIC_FIT_LMS]);
}

TEST_CASE("FF always returns an ellipse; GRAD and ORTHO reduce their costs", "[conic][fit]") {
    RNG rng(9);
    const RotatedRect box(Point2f(0, 0), Size2f(300, 100), 0);
    // A short noisy arc: the unconstrained fits may return hyperbolae, FF may not.
    for (int run = 0; run < 20; ++run) {
        const std::vector<Point2d> pts = arcPoints(box, 1.0, 0.8, 30, 3.0, rng);
        Conic ff, ams, grad, ortho;
        REQUIRE(fitConic(pts, CONIC_FIT_FF, ff) == CONIC_FIT_OK);
        CHECK(ff.isEllipse());
        REQUIRE(fitConic(pts, CONIC_FIT_AMS, ams) == CONIC_FIT_OK);
        const int sg = fitConic(pts, CONIC_FIT_GRAD, grad);
        REQUIRE((sg == CONIC_FIT_OK || sg == CONIC_FIT_NOT_CONVERGED));
        double sAms = 0, sGrad = 0;
        for (const Point2d& p : pts) {
            sAms += std::pow(ams.sampsonDistance(p), 2);
            sGrad += std::pow(grad.sampsonDistance(p), 2);
        }
        CHECK(sGrad <= sAms * (1 + 1e-9));  // GRAD minimises the Sampson cost from AMS
        const int so = fitConic(pts, CONIC_FIT_ORTHO, ortho);
        REQUIRE((so == CONIC_FIT_OK || so == CONIC_FIT_NOT_CONVERGED));
        double dGrad = 0, dOrtho = 0;
        for (const Point2d& p : pts) {
            dGrad += std::pow(grad.distance(p), 2);
            dOrtho += std::pow(ortho.distance(p), 2);
        }
        CHECK(dOrtho <= dGrad * (1 + 1e-9));
    }
}

TEST_CASE("fitters report degenerate input and reject bad arguments", "[conic][fit]") {
    std::vector<Point2d> four{{0, 0}, {1, 0}, {0, 1}, {1, 1}};
    std::vector<Point2d> line;
    for (int i = 0; i < 10; ++i) line.emplace_back(i, 2 * i + 1);
    std::vector<Point2d> repeated(10, Point2d(3, 4));
    for (int m : kMethods) {
        Conic c(1, 0, 1, 0, 0, -1);
        CHECK(fitConic(four, m, c) == CONIC_FIT_TOO_FEW_POINTS);
        CHECK(fitConic(repeated, m, c) == CONIC_FIT_TOO_FEW_POINTS);
        CHECK(fitConic(line, m, c) == CONIC_FIT_DEGENERATE);
        CHECK(c.coefficients() == Vec6d(1, 0, 1, 0, 0, -1));  // untouched
    }
    std::vector<Point2d> nan = line;
    nan[3].x = NAN;
    Conic c;
    CHECK_THROWS_AS(fitConic(nan, CONIC_FIT_AMS, c), cv::Exception);
    CHECK_THROWS_AS(fitConic(line, 17, c), cv::Exception);
    CHECK_THROWS_AS(conicFitMethodFromName("taubin"), cv::Exception);
    CHECK(conicFitMethodFromName("ortho") == CONIC_FIT_ORTHO);
    // A Mat of float points works like a vector of Point2d.
    RNG rng(1);
    const std::vector<Point2d> pts =
        arcPoints(RotatedRect(Point2f(5, 5), Size2f(8, 4), 10), 0, 3, 20, 0, rng);
    Mat m(static_cast<int>(pts.size()), 2, CV_32F);
    for (int i = 0; i < m.rows; ++i) {
        m.at<float>(i, 0) = static_cast<float>(pts[i].x);
        m.at<float>(i, 1) = static_cast<float>(pts[i].y);
    }
    Conic a, b;
    REQUIRE(fitConic(m, CONIC_FIT_AMS, a) == CONIC_FIT_OK);
    REQUIRE(fitConic(pts, CONIC_FIT_AMS, b) == CONIC_FIT_OK);
    CHECK(norm(a.coefficients() - b.coefficients()) < 1e-5);
}
