// SPDX-License-Identifier: Apache-2.0
// Gradient-based solvers [BC §4.2-4.3, eq 24-33, Appendix B]: the exact ones recover the truth
// on noise-free data; the first- and second-order approximations have their bias measured and
// bounded (measured values next to the bounds).
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>

#include "solvers/solver_polynomial.hpp"
#include "test_minimal_solvers_support.hpp"

using namespace cv::omnilines;
using namespace omnilines_test;

namespace {

struct PairSample {
    std::vector<cv::Point2d> points;
    std::vector<cv::Vec2d> gradients;
};

//! Pairs of a simulated line: its two ends, and the points at a quarter and three quarters.
std::vector<PairSample> pairsOf(const CameraModel& cam, const SyntheticLine& l) {
    const int n = static_cast<int>(l.truePoints.size());
    const int idx[][2] = {{0, n - 1}, {n / 4, 3 * n / 4}};
    std::vector<PairSample> out;
    for (const auto& t : idx) {
        PairSample s;
        for (int k : t) {
            s.points.push_back(centred(cam, l.truePoints[k]));
            s.gradients.push_back(l.gradients[k]);
        }
        out.push_back(s);
    }
    return out;
}

double median(std::vector<double> v) {
    if (v.empty()) return INFINITY;
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
}

//! Median relative r_vl error and normal error (rad) of one two-point solver over noise-free
//! pairs of every case of @p type, and the fraction of pairs without a solution.
struct Bias {
    double rvl, normal, failures;
};

template <class Solver>
Bias measureBias(int type, Solver&& solve) {
    std::vector<double> er, en;
    int total = 0, failed = 0;
    uint64_t seed = 300;
    std::vector<LineImageCandidate> sols;
    for (const SolverCase& c : solverCases()) {
        if (c.camera.type() != type) continue;
        for (const SyntheticLine& line : noiseFreeLines(c, 8, 33, 40, seed++)) {
            for (const PairSample& p : pairsOf(c.camera, line)) {
                sols.clear();
                ++total;
                if (solve(c.camera, p, &sols) == 0) {
                    ++failed;
                    continue;
                }
                const SolutionError e = closestSolution(sols, c.camera.rvl(), line.normal);
                er.push_back(e.rvl);
                en.push_back(e.normal);
            }
        }
    }
    return {median(er), median(en), double(failed) / total};
}

//! The dispatcher's solver of @p order, with the normal from @p normal (a TwoPointNormal).
Bias orderBias(int type, int order, int normal) {
    return measureBias(type, [order, normal](const CameraModel& cam, const PairSample& p,
                                             std::vector<LineImageCandidate>* out) {
        return order == 1 ? solveTwoPointsFirstOrder(cam.type(), cam.hyperFocal(), p.points,
                                                     p.gradients, out, normal)
                          : solveTwoPointsSecondOrder(cam.type(), cam.hyperFocal(), p.points,
                                                      p.gradients, out, normal);
    });
}

}  // namespace

TEST_CASE("one point and its gradient give the exact normal [BC eq 24-25]", "[solvers][2pt]") {
    uint64_t seed = 400;
    int checked = 0;
    for (const SolverCase& c : solverCases()) {
        INFO(describeCase(c));
        for (const SyntheticLine& line : noiseFreeLines(c, 4, 9, 60, seed++)) {
            for (size_t k = 0; k < line.truePoints.size(); ++k) {
                cv::Vec3d n;
                // Any gradient length and sign.
                const cv::Vec2d g = (k % 2 ? -3.5 : 0.25) * line.gradients[k];
                REQUIRE(solveOnePointGradientNormal(c.camera, centred(c.camera, line.truePoints[k]),
                                                    g, &n) == 1);
                CHECK(normalAngle(n, line.normal) < 1e-9);
                ++checked;
            }
        }
    }
    CHECK(checked > 1000);
}

TEST_CASE("second order is exact for para and stereographic [BC eq 31]", "[solvers][2pt]") {
    uint64_t seed = 500;
    std::vector<LineImageCandidate> sols;
    for (const SolverCase& c : solverCases()) {
        const int t = c.camera.type();
        if (t != MODEL_PARA && t != MODEL_STEREOGRAPHIC) continue;
        INFO(describeCase(c));
        for (const SyntheticLine& line : noiseFreeLines(c, 6, 33, 50, seed++)) {
            for (const PairSample& p : pairsOf(c.camera, line)) {
                REQUIRE(solveLineImageTwoPointsGradients(t, 0, 2, p.points, p.gradients, &sols) ==
                        1);
                const SolutionError e = closestSolution(sols, c.camera.rvl(), line.normal);
                CHECK(e.rvl < 1e-6);
                CHECK(e.normal < 1e-6);
            }
        }
    }
}

TEST_CASE("the model-free first-order r_vl [BC eq 27] is the one of eq 28 for every model",
          "[solvers][2pt]") {
    uint64_t seed = 600;
    std::vector<LineImageCandidate> sols;
    for (const SolverCase& c : solverCases()) {
        INFO(describeCase(c));
        for (const SyntheticLine& line : noiseFreeLines(c, 2, 33, 50, seed++)) {
            for (const PairSample& p : pairsOf(c.camera, line)) {
                double rvl = 0;
                const int a =
                    solveTwoPointsFirstOrderRvl(c.camera.mirrorSign(), p.points, p.gradients, &rvl);
                sols.clear();
                const int b = solveTwoPointsFirstOrder(c.camera.type(), c.camera.hyperFocal(),
                                                       p.points, p.gradients, &sols);
                if (b == 1) {
                    REQUIRE(a == 1);
                    CHECK(sols[0].rvl == Approx(rvl).epsilon(1e-12));
                }
            }
        }
    }
}

TEST_CASE("hypercatadioptric focal from three points and gradients [BC Appendix B]",
          "[solvers][2pt][derivation]") {
    uint64_t seed = 700;
    std::vector<double> focals;
    std::vector<LineImageCandidate> sols;
    int checked = 0;
    for (const SolverCase& c : solverCases()) {
        if (c.camera.type() != MODEL_HYPER) continue;
        INFO(describeCase(c));
        for (const SyntheticLine& line : noiseFreeLines(c, 4, 31, 70, seed++)) {
            const int n = static_cast<int>(line.truePoints.size());
            const int idx[3] = {0, n / 2, n - 1};
            std::vector<cv::Point2d> pts;
            std::vector<cv::Vec2d> grads;
            for (int k : idx) {
                pts.push_back(centred(c.camera, line.truePoints[k]));
                grads.push_back(line.gradients[k]);
            }
            focals.clear();
            REQUIRE(solveHyperFocalThreePointsGradients(pts, grads, &focals) >= 1);
            double best = INFINITY, bestF = 0;
            for (double f : focals) {
                const double e = std::abs(f - c.camera.hyperFocal()) / c.camera.hyperFocal();
                if (e < best) {
                    best = e;
                    bestF = f;
                }
            }
            CHECK(best < 1e-6);  // measured <= 1e-11
            // The full hyper calibration: f, then r_vl and n from [BC eq 20].
            REQUIRE(solveThreePointsHyper(bestF, pts, &sols) >= 1);
            const SolutionError e = closestSolution(sols, c.camera.rvl(), line.normal);
            CHECK(e.rvl < 1e-6);  // measured <= 1e-13
            CHECK(e.normal < 1e-6);
            sols.clear();
            ++checked;
        }
    }
    CHECK(checked >= 30);
}

// Bias of the approximate solvers on noise-free data: median relative r_vl error, median normal
// error (rad) and the fraction of samples without an admissible solution, over pairs from arcs
// of 40 deg on the sphere (ends, and quarter points) of every case of solverCases() of the model
// (r_vl 300-1000 px, fields of view 150-220 deg). The approximations of alpha about r_vl are
// poor far inside the vanishing-line circle, where most of these points lie: the numbers are
// large, and they are what the model error costs (doc/solvers.md). Measured values in comments.
TEST_CASE("first-order bias per model [BC eq 26-28]", "[solvers][2pt][bias]") {
    struct Expect {
        int model;
        double rvl, normal, failures;
    };
    const Expect expected[] = {
        {MODEL_PARA, 0.50, 0.30, 0.02},           // measured 0.415, 0.230, 0
        {MODEL_STEREOGRAPHIC, 0.50, 0.30, 0.02},  // measured 0.415, 0.230, 0
        {MODEL_HYPER, 0.45, 0.15, 0.02},          // measured 0.366, 0.102, 0
        {MODEL_EQUIANGULAR, 0.35, 0.25, 0.30},    // measured 0.265, 0.187, 0.229
        {MODEL_ORTHOGRAPHIC, 0.30, 0.20, 0.65},   // measured 0.221, 0.150, 0.563
        {MODEL_EQUISOLID, 0.30, 0.22, 0.45},      // measured 0.229, 0.169, 0.361
    };
    for (const Expect& e : expected) {
        INFO(cameraModelName(e.model));
        const Bias b = orderBias(e.model, 1, NORMAL_THROUGH_POINTS);
        CHECK(b.rvl < e.rvl);
        CHECK(b.normal < e.normal);
        CHECK(b.failures < e.failures);
        if (e.model != MODEL_ORTHOGRAPHIC) {
            // The normal through the points [BC §5] beats the one read off m (eq 28):
            // e.g. para 0.230 vs 0.299 rad, equisolid 0.169 vs 0.315 rad measured.
            CHECK(b.normal < orderBias(e.model, 1, NORMAL_FROM_SYSTEM).normal);
        }
    }
}

TEST_CASE("second-order bias per model [BC eq 29-33]", "[solvers][2pt][bias]") {
    struct Expect {
        int model;
        double rvl, normal, failures;
    };
    const Expect expected[] = {
        {MODEL_HYPER, 0.08, 0.03, 0.02},         // measured 0.058, 0.0208, 0 (fixed point on K)
        {MODEL_EQUIANGULAR, 0.35, 0.20, 0.02},   // measured 0.275, 0.158, 0 (eq 32)
        {MODEL_ORTHOGRAPHIC, 0.16, 0.10, 0.80},  // measured 0.119, 0.0755, 0.729 (eq 33)
        {MODEL_EQUISOLID, 3.5, 0.65, 0.60},      // measured 2.62, 0.510, 0.514 (eq 31)
    };
    for (const Expect& e : expected) {
        INFO(cameraModelName(e.model));
        const Bias b = orderBias(e.model, 2, NORMAL_THROUGH_POINTS);
        CHECK(b.rvl < e.rvl);
        CHECK(b.normal < e.normal);
        CHECK(b.failures < e.failures);
    }
}

TEST_CASE("equiangular second order [BC eq 32] on equisolid data beats equisolid's own eq 31",
          "[solvers][2pt][bias]") {
    // What the authors' release did for every model; on equisolid it is measured better than
    // the model's own expansion (K2 = 6 is large: the expansion of alpha about r_vl even changes
    // sign at the image centre). Measured: 0.193 vs 2.62 median relative r_vl error.
    const Bias own = orderBias(MODEL_EQUISOLID, 2, NORMAL_THROUGH_POINTS);
    const Bias eq32 = measureBias(MODEL_EQUISOLID, [](const CameraModel&, const PairSample& p,
                                                      std::vector<LineImageCandidate>* out) {
        return solveTwoPointsSecondOrderEquiangular(p.points, p.gradients, out);
    });
    CHECK(eq32.rvl < 0.25);  // measured 0.193
    CHECK(eq32.rvl < own.rvl);
}

TEST_CASE("hyper focal quartic [BC eq 46-51]: re-derived coefficients",
          "[solvers][2pt][derivation]") {
    // P(u) = H(X1, X2, X3), X_i = w_i^2 (u + a_j)(u + a_k), a_i = r_i^2, u = f^2
    // (doc/derivations/hyper-focal-three-gradients.md). With W_i = w_i^2, summed over the cyclic
    // (i, j, k):
    //   beta_4 = -W_i^2 + 2 W_j W_k                                           (= eq 51)
    //   beta_3 = 2 a_i (W_i (W_j + W_k) + 2 W_j W_k - W_j^2 - W_k^2)          (eq 50 lacks the 2)
    //   beta_2 = a_j a_k (4 W_i (W_j + W_k - W_i) + 2 W_j W_k) - a_i^2 (W_j - W_k)^2   (= eq 49)
    //   beta_1 = 2 (2 a_i a_j a_k + a_i^2 (a_j + a_k)) W_j W_k - 2 W_i^2 a_j a_k (a_j + a_k)
    //            (eq 48 prints W_j + W_k where a_j + a_k belongs)
    //   beta_0 = -W_i^2 a_j^2 a_k^2 + 2 a_i^2 a_j a_k W_j W_k                 (= eq 47)
    using namespace cv::omnilines::solvers;
    cv::RNG rng(4242);
    for (int trial = 0; trial < 20; ++trial) {
        double a[3], W[3];
        for (int i = 0; i < 3; ++i) {
            a[i] = rng.uniform(0.05, 2.0);
            W[i] = std::pow(rng.uniform(-1.0, 1.0), 2);
        }
        Polynomial b[3];
        for (int i = 0; i < 3; ++i) b[i] = Polynomial::linear(a[i], 1.0);
        const Polynomial P =
            heronProduct(W[0] * (b[1] * b[2]), W[1] * (b[0] * b[2]), W[2] * (b[0] * b[1]));
        REQUIRE(P.degree == 4);
        double beta[5] = {0, 0, 0, 0, 0}, beta3printed = 0, beta1printed = 0;
        for (int i = 0; i < 3; ++i) {
            const int j = (i + 1) % 3, k = (i + 2) % 3;
            beta[4] += -W[i] * W[i] + 2 * W[j] * W[k];
            const double b3 =
                a[i] * (W[i] * (W[j] + W[k]) + 2 * W[j] * W[k] - W[j] * W[j] - W[k] * W[k]);
            beta[3] += 2 * b3;
            beta3printed += b3;
            beta[2] += a[j] * a[k] * (4 * W[i] * (W[j] + W[k] - W[i]) + 2 * W[j] * W[k]) -
                       a[i] * a[i] * (W[j] - W[k]) * (W[j] - W[k]);
            beta[1] += 2 * (2 * a[i] * a[j] * a[k] + a[i] * a[i] * (a[j] + a[k])) * W[j] * W[k] -
                       2 * W[i] * W[i] * a[j] * a[k] * (a[j] + a[k]);
            beta1printed +=
                2 * (2 * a[i] * a[j] * a[k] + a[i] * a[i] * (W[j] + W[k])) * W[j] * W[k] -
                2 * W[i] * W[i] * a[j] * a[k] * (a[j] + a[k]);
            beta[0] += -W[i] * W[i] * a[j] * a[j] * a[k] * a[k] +
                       2 * a[i] * a[i] * a[j] * a[k] * W[j] * W[k];
        }
        double scale = 0;
        for (int m = 0; m <= 4; ++m) scale = std::max(scale, std::abs(P.c[m]));
        for (int m = 0; m <= 4; ++m) CHECK(std::abs(P.c[m] - beta[m]) < 1e-12 * scale);
        CHECK(std::abs(P.c[3] - beta3printed) > 1e-6 * scale);
        CHECK(std::abs(P.c[1] - beta1printed) > 1e-6 * scale);
    }
}
