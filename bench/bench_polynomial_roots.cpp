// SPDX-License-Identifier: Apache-2.0
// Why solver_polynomial.cpp has its own real-root finder: it against Eigen's PolynomialSolver
// (the eigenvalues of the companion matrix, Eigen's unsupported Polynomials module) on the
// degree-8 Heron polynomials of the equisolid three-point solver [BC eq 19, 52] (degree 16 in
// r_vl), built from exact samples: the share of samples whose true root w = r_vl~^2 is among the
// roots found (relative error below 1e-6, before the Brent refinement on the unsquared equation
// that both would be followed by), and the time per call. Seeded; a benchmark, never a test.
// Usage: bench_polynomial_roots [--samples N]
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <random>
#include <unsupported/Eigen/Polynomials>
#include <vector>

#include "solvers/solver_polynomial.hpp"

using namespace cv::omnilines::solvers;

namespace {

const double kPi = 3.14159265358979323846;

//! Three points of the equisolid image (r_vl = 1) of a random plane, scaled to rho_max = 1; false
//! when a point is beyond 0.9 pi from the axis or the sample is radial.
bool equisolidSample(std::mt19937& rng, WorkPoint p[3], double l[3], double* wTrue) {
    std::uniform_real_distribution<double> uni(-1, 1);
    const double nx = uni(rng), ny = uni(rng), nz = 0.2 + 0.4 * (uni(rng) + 1);
    const double nn = std::sqrt(nx * nx + ny * ny + nz * nz);
    const double n[3] = {nx / nn, ny / nn, nz / nn};
    const double h = std::hypot(n[0], n[1]);
    const double e1[3] = {-n[1] / h, n[0] / h, 0};
    const double e2[3] = {n[1] * e1[2] - n[2] * e1[1], n[2] * e1[0] - n[0] * e1[2],
                          n[0] * e1[1] - n[1] * e1[0]};
    double rmax = 0;
    for (int i = 0; i < 3; ++i) {
        const double t = kPi * (uni(rng) + 1);
        double ray[3];
        for (int k = 0; k < 3; ++k) ray[k] = std::cos(t) * e1[k] + std::sin(t) * e2[k];
        const double rho = std::hypot(ray[0], ray[1]);
        const double phi = std::atan2(rho, ray[2]);
        if (phi > 0.9 * kPi) return false;
        const double r = std::sqrt(2.0) * std::sin(phi / 2);  // r = sqrt(2) r_vl sin(phi / 2)
        p[i].x = r * ray[0] / rho;
        p[i].y = r * ray[1] / rho;
        rmax = std::max(rmax, r);
    }
    for (int i = 0; i < 3; ++i) {
        p[i].x /= rmax;
        p[i].y /= rmax;
        p[i].rho = std::hypot(p[i].x, p[i].y);
    }
    *wTrue = 1 / (rmax * rmax);
    return threePointCofactors(p, l);
}

}  // namespace

int main(int argc, char** argv) {
    int count = 20000;
    for (int i = 1; i + 1 < argc; ++i)
        if (!std::strcmp(argv[i], "--samples")) count = std::atoi(argv[i + 1]);
    std::mt19937 rng(15);
    int samples = 0, foundOwn = 0, foundEigen = 0;
    double secondsOwn = 0, secondsEigen = 0;
    typedef std::chrono::steady_clock Clock;
    for (int trial = 0; trial < count; ++trial) {
        WorkPoint p[3];
        double l[3], wTrue;
        if (!equisolidSample(rng, p, l, &wTrue)) continue;
        // The polynomial of solveThreePointsEquisolid(): X_i = A_i^2 B_j B_k.
        Polynomial a[3], b[3];
        for (int i = 0; i < 3; ++i) {
            const double r2 = p[i].rho * p[i].rho;
            a[i] = Polynomial::linear(l[i] * r2, -l[i]);
            b[i] = Polynomial::linear(-r2, 2.0);
        }
        const Polynomial h = heronProduct(a[0] * a[0] * b[1] * b[2], a[1] * a[1] * b[0] * b[2],
                                          a[2] * a[2] * b[0] * b[1]);
        const double lo = 0.5 * (1 + 1e-12), hi = kMaxRvlOverRadius * kMaxRvlOverRadius;
        ++samples;
        double roots[kMaxPolyDegree];
        Clock::time_point t0 = Clock::now();
        const int n = realRootsOnHalfLine(h, lo, hi, roots);
        secondsOwn += std::chrono::duration<double>(Clock::now() - t0).count();
        bool own = false;
        for (int k = 0; k < n; ++k) own = own || std::abs(roots[k] / wTrue - 1) < 1e-6;
        foundOwn += own;
        Eigen::VectorXd c(h.degree + 1);
        for (int k = 0; k <= h.degree; ++k) c(k) = h.c[k];
        t0 = Clock::now();
        const Eigen::PolynomialSolver<double, Eigen::Dynamic> solver(c);
        std::vector<double> real;
        solver.realRoots(real, 1e-8);
        secondsEigen += std::chrono::duration<double>(Clock::now() - t0).count();
        bool eig = false;
        for (double w : real) eig = eig || (w >= lo && w <= hi && std::abs(w / wTrue - 1) < 1e-6);
        foundEigen += eig;
    }
    std::printf("| root finder | samples | true root found | time per call |\n|---|---|---|---|\n");
    std::printf("| realRootsOnHalfLine (solver_polynomial.cpp) | %d | %.2f %% | %.1f us |\n",
                samples, 100.0 * foundOwn / samples, 1e6 * secondsOwn / samples);
    std::printf("| Eigen::PolynomialSolver (companion matrix) | %d | %.2f %% | %.1f us |\n",
                samples, 100.0 * foundEigen / samples, 1e6 * secondsEigen / samples);
    return 0;
}
