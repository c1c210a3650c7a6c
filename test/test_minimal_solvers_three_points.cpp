// SPDX-License-Identifier: Apache-2.0
// Location-based three-point solvers [BC §4.1, eq 13-20, Table 3, Appendix C]: exact recovery
// on noise-free data of every model, every admissible root found, spurious roots of the squared
// equations rejected, and the re-derived polynomials pinned.
#include <catch2/catch.hpp>
#include <cmath>

#include "solvers/solver_polynomial.hpp"
#include "test_minimal_solvers_support.hpp"

using namespace cv::omnilines;
using namespace omnilines_test;

namespace {

//! Triples of a simulated line: its ends and middle, and two inner triples.
std::vector<std::vector<cv::Point2d>> triplesOf(const CameraModel& cam, const SyntheticLine& l) {
    const int n = static_cast<int>(l.truePoints.size());
    const int idx[][3] = {{0, n / 2, n - 1}, {0, n / 3, 2 * n / 3}, {n / 4, n / 2, n - 1}};
    std::vector<std::vector<cv::Point2d>> out;
    for (const auto& t : idx)
        out.push_back({centred(cam, l.truePoints[t[0]]), centred(cam, l.truePoints[t[1]]),
                       centred(cam, l.truePoints[t[2]])});
    return out;
}

//! Left side of [BC Table 3] in pixels: sum l_i alpha(r_i) over the rows of [BC eq 13], divided
//! by sum |l_i alpha(r_i)| (scale free).
double plumbLineResidual(const CameraModel& cam, const std::vector<cv::Point2d>& p) {
    const double s = cam.mirrorSign();
    const double x[3] = {p[0].x, p[1].x, p[2].x}, y[3] = {s * p[0].y, s * p[1].y, s * p[2].y};
    const double l[3] = {x[1] * y[2] - x[2] * y[1], x[2] * y[0] - x[0] * y[2],
                         x[0] * y[1] - x[1] * y[0]};
    double sum = 0, mag = 0;
    for (int i = 0; i < 3; ++i) {
        const double t = l[i] * cam.alpha(std::hypot(p[i].x, p[i].y));
        sum += t;
        mag += std::abs(t);
    }
    return sum / mag;
}

}  // namespace

TEST_CASE("three-point solvers recover r_vl and n exactly on every model", "[solvers][3pt]") {
    uint64_t seed = 101;
    std::vector<LineImageCandidate> sols;
    int checked = 0;
    for (const SolverCase& c : solverCases()) {
        INFO(describeCase(c));
        const auto lines = noiseFreeLines(c, 6, 31, 70, seed++);
        for (const SyntheticLine& line : lines) {
            for (const auto& pts : triplesOf(c.camera, line)) {
                const int n =
                    solveLineImageThreePoints(c.camera.type(), c.camera.hyperFocal(), pts, &sols);
                REQUIRE(n == static_cast<int>(sols.size()));
                REQUIRE(n >= 1);
                const SolutionError e = closestSolution(sols, c.camera.rvl(), line.normal);
                CHECK(e.rvl < 1e-6);
                CHECK(e.normal < 1e-6);
                // The closed forms (para, stereographic, hyper) have exactly one root.
                const int t = c.camera.type();
                if (t == MODEL_PARA || t == MODEL_STEREOGRAPHIC || t == MODEL_HYPER) CHECK(n == 1);
                // Every returned root satisfies the unsquared equation and is admissible.
                for (const LineImageCandidate& s : sols) {
                    const CameraModel cam = c.camera.withRvl(s.rvl);
                    CHECK(std::abs(plumbLineResidual(cam, pts)) < 1e-8);
                    for (const cv::Point2d& p : pts)
                        CHECK(std::isfinite(cam.elevationFromRadius(std::hypot(p.x, p.y))));
                    CHECK(cv::norm(s.normal) == Approx(1.0).epsilon(1e-12));
                    CHECK(s.normal[2] >= 0);
                }
                ++checked;
            }
        }
    }
    CHECK(checked > 500);
}

TEST_CASE("the dispatcher clears its output and matches the per-model solvers", "[solvers][3pt]") {
    const CameraModel cam(MODEL_EQUISOLID, 500, cv::Point2d(0, 0));
    const auto lines = noiseFreeLines({cam, 100}, 1, 21, 80, 7);
    const std::vector<cv::Point2d> pts = triplesOf(cam, lines[0])[0];
    std::vector<LineImageCandidate> a(5), b;
    const int n = solveLineImageThreePoints(MODEL_EQUISOLID, 0, pts, &a);
    CHECK(n == static_cast<int>(a.size()));
    CHECK(solveThreePointsEquisolid(pts, &b) == n);
    CHECK(solveThreePointsEquisolid(pts, &b) == n);  // appends
    REQUIRE(b.size() == 2u * n);
    for (int i = 0; i < n; ++i) CHECK(a[i].rvl == b[n + i].rvl);
}

TEST_CASE("bad arguments of the three-point dispatcher throw", "[solvers][3pt]") {
    std::vector<LineImageCandidate> out;
    const std::vector<cv::Point2d> pts = {{10, 0}, {0, 20}, {-30, 5}};
    CHECK_THROWS_AS(solveLineImageThreePoints(MODEL_PERSPECTIVE, 0, pts, &out), cv::Exception);
    CHECK_THROWS_AS(solveLineImageThreePoints(17, 0, pts, &out), cv::Exception);
    CHECK_THROWS_AS(solveLineImageThreePoints(MODEL_HYPER, 0, pts, &out), cv::Exception);
    CHECK_THROWS_AS(solveLineImageThreePoints(MODEL_HYPER, NAN, pts, &out), cv::Exception);
    CHECK_THROWS_AS(solveLineImageThreePoints(MODEL_PARA, 0, pts, nullptr), cv::Exception);
}

// Counts the sign changes of the unsquared plumb-line function [BC Table 3] over r_vl on a
// dense logarithmic grid of the admissible interval: the number of roots a solver must find.
static int denseRootCount(int model, const std::vector<cv::Point2d>& pts) {
    double rmax = 0;
    for (const auto& p : pts) rmax = std::max(rmax, std::hypot(p.x, p.y));
    const double lo = model == MODEL_EQUIANGULAR    ? rmax / 2
                      : model == MODEL_EQUISOLID    ? rmax / std::sqrt(2.0)
                      : model == MODEL_ORTHOGRAPHIC ? rmax
                                                    : 1e-3 * rmax;
    // Logarithmic in R - lo, from 1e-9 lo: roots hug the edge of the domain.
    const int steps = 40000;
    const double d0 = 1e-9 * lo, d1 = 1e4 * rmax - lo;
    int changes = 0;
    double prev = NAN;
    for (int k = 0; k <= steps; ++k) {
        const double R = lo + d0 * std::pow(d1 / d0, double(k) / steps);
        const double v = plumbLineResidual(CameraModel(model, R, cv::Point2d(0, 0)), pts);
        if (std::isfinite(prev) && (v < 0) != (prev < 0)) ++changes;
        prev = v;
    }
    return changes;
}

TEST_CASE("every admissible root is found (dense scan of the unsquared equation)",
          "[solvers][3pt]") {
    // Random triples of points, not necessarily on a line-image: any r_vl root counts.
    cv::RNG rng(2024);
    std::vector<LineImageCandidate> sols;
    int multi[3] = {0, 0, 0};
    const int models[3] = {MODEL_EQUIANGULAR, MODEL_EQUISOLID, MODEL_ORTHOGRAPHIC};
    for (int trial = 0; trial < 150; ++trial) {
        std::vector<cv::Point2d> pts(3);
        for (auto& p : pts) p = cv::Point2d(rng.uniform(-600.0, 600.0), rng.uniform(-600.0, 600.0));
        for (int m = 0; m < 3; ++m) {
            INFO("model " << cameraModelName(models[m]) << " trial " << trial);
            const int n = solveLineImageThreePoints(models[m], 0, pts, &sols);
            CHECK(n == denseRootCount(models[m], pts));
            if (n > 1) ++multi[m];
        }
    }
    // The scan above must have met several multi-root cases, or it proves little.
    CHECK(multi[0] + multi[1] + multi[2] >= 5);
}

TEST_CASE("equiangular: bracketing agrees with the NLopt search from [BC eq 14]",
          "[solvers][3pt]") {
    uint64_t seed = 5;
    int agreed = 0;
    for (double rvl : {300.0, 700.0}) {
        for (double halfFov : {75.0, 110.0}) {
            const SolverCase c{CameraModel(MODEL_EQUIANGULAR, rvl, cv::Point2d(0, 0)), halfFov};
            for (const SyntheticLine& line : noiseFreeLines(c, 5, 21, 60, seed++)) {
                const auto pts = triplesOf(c.camera, line)[0];
                std::vector<LineImageCandidate> fast, ref;
                solveThreePointsEquiangular(pts, &fast);
                if (solveThreePointsEquiangularNlopt(pts, &ref) == 0) continue;
                // The NLopt root is one of the bracketed ones.
                const SolutionError e = closestSolution(fast, ref[0].rvl, ref[0].normal);
                CHECK(e.rvl < 1e-7);
                ++agreed;
            }
        }
    }
    CHECK(agreed >= 15);  // NLopt from eq 14 finds the root on most noise-free samples
}

TEST_CASE("orthographic biquadratic [BC eq 15-18]: eq 17 needs the exponent delta + 1",
          "[solvers][3pt][derivation]") {
    // c1 = prod_{i=0..3} sum_j (-1)^(delta_ij + 1) l_j (eq 16), c3 the same with l_j r_j
    // (eq 18); with c2 = sum_i l_i^2 r_i^2 sum_j (-1)^(delta_ij + e) l_j^2 the true r_vl^2 is a
    // root for e = 1 and not for e = 0 as printed (doc/derivations/orthographic-three-point.md).
    const CameraModel cam(MODEL_ORTHOGRAPHIC, 700, cv::Point2d(0, 0));
    const auto lines = noiseFreeLines({cam, 85}, 4, 21, 70, 77);
    for (const SyntheticLine& line : lines) {
        const auto pts = triplesOf(cam, line)[0];
        double l[3], r[3];
        const double x[3] = {pts[0].x, pts[1].x, pts[2].x}, y[3] = {pts[0].y, pts[1].y, pts[2].y};
        for (int i = 0; i < 3; ++i) {
            const int j = (i + 1) % 3, k = (i + 2) % 3;
            l[i] = x[j] * y[k] - x[k] * y[j];
            r[i] = std::hypot(x[i], y[i]);
        }
        auto sgn = [](int i, int j, int e) { return ((i == j) + e) % 2 ? -1.0 : 1.0; };
        double c1 = 1, c3 = 1;
        for (int i = 0; i <= 3; ++i) {
            double s1 = 0, s3 = 0;
            for (int j = 1; j <= 3; ++j) {
                s1 += sgn(i, j, 1) * l[j - 1];
                s3 += sgn(i, j, 1) * l[j - 1] * r[j - 1];
            }
            c1 *= s1;
            c3 *= s3;
        }
        double c2fixed = 0, c2printed = 0;
        for (int i = 1; i <= 3; ++i) {
            double sf = 0, sp = 0;
            for (int j = 1; j <= 3; ++j) {
                sf += sgn(i, j, 1) * l[j - 1] * l[j - 1];
                sp += sgn(i, j, 0) * l[j - 1] * l[j - 1];
            }
            c2fixed += l[i - 1] * l[i - 1] * r[i - 1] * r[i - 1] * sf;
            c2printed += l[i - 1] * l[i - 1] * r[i - 1] * r[i - 1] * sp;
        }
        const double v = cam.rvl() * cam.rvl();
        const double scale = std::abs(c1) * v * v + std::abs(c3);
        CHECK(std::abs(c1 * v * v + 2 * c2fixed * v + c3) < 1e-10 * scale);
        CHECK(std::abs(c1 * v * v + 2 * c2printed * v + c3) > 1e-3 * scale);
    }
}

TEST_CASE("equisolid degree-8 polynomial [BC eq 19, 52]: re-derived coefficients",
          "[solvers][3pt][derivation]") {
    // P(w) = H(X1, X2, X3), X_i = A_i^2 B_j B_k, A_i = l_i (r_i^2 - w), B_i = 2 w - r_i^2
    // (doc/derivations/equisolid-three-point.md). Pinned: its degree, the coefficients of
    // [BC Appendix C] that survived the text conversion (omega_0, omega_7, omega_8: eq 53, 60,
    // 61), the closed form of omega_1 (eq 54 is garbled) and the true r_vl^2 as a root.
    using namespace cv::omnilines::solvers;
    const CameraModel cam(MODEL_EQUISOLID, 450, cv::Point2d(0, 0));
    const auto lines = noiseFreeLines({cam, 100}, 3, 21, 80, 99);
    for (const SyntheticLine& line : lines) {
        const auto pts = triplesOf(cam, line)[0];
        double l[3], r2[3];
        for (int i = 0; i < 3; ++i) {
            const int j = (i + 1) % 3, k = (i + 2) % 3;
            l[i] = (pts[j].x * pts[k].y - pts[k].x * pts[j].y) / 1e4;
            r2[i] = (pts[i].x * pts[i].x + pts[i].y * pts[i].y) / 1e4;
        }
        Polynomial a[3], b[3];
        for (int i = 0; i < 3; ++i) {
            a[i] = Polynomial::linear(l[i] * r2[i], -l[i]);
            b[i] = Polynomial::linear(-r2[i], 2.0);
        }
        const Polynomial P = heronProduct(a[0] * a[0] * b[1] * b[2], a[1] * a[1] * b[0] * b[2],
                                          a[2] * a[2] * b[0] * b[1]);
        REQUIRE(P.degree == 8);
        double w8 = 0, w0 = 0, w7 = 0, hla = 0;
        for (int i = 0; i < 3; ++i) {
            const int j = (i + 1) % 3, k = (i + 2) % 3;
            const double li2 = l[i] * l[i], lj2 = l[j] * l[j], lk2 = l[k] * l[k];
            w8 += 16 * (-li2 * li2 + 2 * lj2 * lk2);  // [BC eq 61]
            w0 += -li2 * li2 * std::pow(r2[i], 4) * r2[j] * r2[j] * r2[k] * r2[k] +
                  2 * r2[i] * r2[i] * lj2 * lk2 * std::pow(r2[j], 3) *
                      std::pow(r2[k], 3);  // [BC eq 53]
            // H(l^2 r^2) for omega_1 below
            hla += 2 * lj2 * r2[j] * lk2 * r2[k] - li2 * li2 * r2[i] * r2[i];
            // [BC eq 60], which the derivation reproduces.
            w7 += 16 * (li2 * li2 * (4 * r2[i] + r2[j] + r2[k]) - 2 * r2[i] * lj2 * lk2 -
                        5 * li2 * r2[i] * (lj2 + lk2));
        }
        const double mag8 = std::abs(P.c[8]) + 1e-300, mag0 = std::abs(P.c[0]) + 1e-300;
        CHECK(P.c[8] == Approx(w8).epsilon(1e-12).margin(1e-12 * mag8));
        CHECK(P.c[0] == Approx(w0).epsilon(1e-12).margin(1e-12 * mag0));
        CHECK(P.c[7] == Approx(w7).epsilon(1e-10));
        // omega_1 = -4 e s H(l_i^2 r_i^2), e = r1^2 r2^2 r3^2, s = sum_{i<j} r_i^2 r_j^2 (eq 54
        // drops a factor r_j^2 from its first term); omega_0 = e^2 H(l_i^2 r_i^2).
        const double e = r2[0] * r2[1] * r2[2];
        const double sig = r2[0] * r2[1] + r2[1] * r2[2] + r2[0] * r2[2];
        CHECK(P.c[1] == Approx(-4 * e * sig * hla).epsilon(1e-10));
        CHECK(P.c[0] == Approx(e * e * hla).epsilon(1e-10));
        const double w = cam.rvl() * cam.rvl() / 1e4;
        double mag = 0, pw = 1;
        for (int k = 0; k <= 8; ++k, pw *= w) mag += std::abs(P.c[k]) * pw;
        CHECK(std::abs(P(w)) < 1e-12 * mag);
    }
}
