// SPDX-License-Identifier: Apache-2.0
// Chain selection of LineImageDetector [BC §5]: kappa = s_size * delta_theta, where s_size is
// the chain's size and delta_theta the angle it covers about the principal point. Chains with
// a large kappa are long and bend around the principal point, which is what carries r_vl
// (radial line-images carry none). Also the rejection of circles about the principal point.
#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "detector/detector_internal.hpp"
#include "numerics/robust_statistics.hpp"

namespace cv {
namespace omnilines {
namespace detection {

//! Unwrapped azimuth range about the principal point (radians) of the points idx(0..n-1).
template <class Index>
static double azimuthRange(const EdgeChains& chains, int n, Index idx, Point2d pp) {
    if (n < 2) return 0;
    double prev = std::atan2(chains.y[idx(0)] - pp.y, chains.x[idx(0)] - pp.x);
    double acc = 0, lo = 0, hi = 0;
    for (int j = 1; j < n; ++j) {
        const int i = idx(j);
        const double a = std::atan2(chains.y[i] - pp.y, chains.x[i] - pp.x);
        double step = a - prev;
        if (step > models::kPi) step -= 2 * models::kPi;
        if (step < -models::kPi) step += 2 * models::kPi;
        acc += step;
        prev = a;
        lo = std::min(lo, acc);
        hi = std::max(hi, acc);
    }
    return std::min(hi - lo, 2 * models::kPi);
}

//! Unwrapped azimuth range of chain c about the principal point (radians).
static double azimuthRange(const EdgeChains& chains, int c, Point2d pp) {
    const int b = chains.begin[c];
    return azimuthRange(
        chains, chains.size(c), [b](int j) { return b + j; }, pp);
}

double pointsKappa(const EdgeChains& chains, const std::vector<int>& idx, Point2d principalPoint) {
    const int n = static_cast<int>(idx.size());
    return n * azimuthRange(
                   chains, n, [&idx](int j) { return idx[j]; }, principalPoint);
}

double chainKappa(const EdgeChains& chains, int c, Point2d principalPoint) {
    return chains.size(c) * azimuthRange(chains, c, principalPoint);
}

bool isConcentricCircle(const EdgeChains& chains, int c, Point2d pp, double tolerancePx,
                        double minAngleRad) {
    const int b = chains.begin[c], e = chains.begin[c + 1];
    if (e - b < 3 || azimuthRange(chains, c, pp) <= minAngleRad) return false;
    // A circle about pp (up to a small principal-point error) that the chain follows closely.
    robust::CircleFit circle;
    if (!robust::fitCircleKasa(chains.x.data() + b, chains.y.data() + b, e - b, pp, circle))
        return false;
    return circle.rms < 1.0 && std::hypot(circle.centre.x, circle.centre.y) <
                                   std::max(tolerancePx, 0.03 * circle.radius);
}

/* The spread of the distances of the points from c: sqrt(mean (|p - c| - mean)^2). */
static double radialSpread(const EdgeChains& chains, const std::vector<int>& idx, Point2d c) {
    double sum = 0, sum2 = 0;
    for (int i : idx) {
        const double r = std::hypot(chains.x[i] - c.x, chains.y[i] - c.y);
        sum += r;
        sum2 += r * r;
    }
    const double n = static_cast<double>(idx.size()), mean = sum / n;
    return std::sqrt(std::max(0.0, sum2 / n - mean * mean));
}

double concentricCircleSpread(const EdgeChains& chains, const std::vector<int>& idx, Point2d pp,
                              double tolerancePx, double minAngleRad, double below,
                              double relativeTolerance) {
    const double kUntested = std::numeric_limits<double>::infinity();
    const int n = static_cast<int>(idx.size());
    if (n < 8 || pointsKappa(chains, idx, pp) <= n * minAngleRad) return kUntested;
    // Linearised about pp: |p - pp - d| = r - d.u (u the unit radial direction), so the circle
    // with centre pp + d and radius rho is the least squares of r_i = rho + d.u_i (3 unknowns).
    Matx33d A = Matx33d::zeros();
    Vec3d rhs(0, 0, 0);
    double sumR = 0, sumR2 = 0;
    for (int i : idx) {
        const double dx = chains.x[i] - pp.x, dy = chains.y[i] - pp.y, r = std::hypot(dx, dy);
        if (!(r > 0)) return kUntested;
        const Vec3d row(1.0, dx / r, dy / r);
        A += row * row.t();
        rhs += r * row;
        sumR += r;
        sumR2 += r * r;
    }
    const double meanR = sumR / n, tol = std::max(tolerancePx, relativeTolerance * meanR);
    // Every centre tried lies within tol of pp, so every spread is at least this (less a
    // margin for the rounding of the sums).
    const double bound = std::sqrt(std::max(0.0, sumR2 / n - meanR * meanR)) - tol - 1e-6 * meanR;
    if (bound >= below) return bound;
    double best = kUntested;
    Vec3d sol;
    if (solve(A, rhs, sol, DECOMP_CHOLESKY) && std::hypot(sol[1], sol[2]) <= tol)
        best = radialSpread(chains, idx, Point2d(pp.x + sol[1], pp.y + sol[2]));
    if (best < kUntested) return best;
    // The best centre outside the tolerance disc lies on its edge: scanned every 11.25 deg.
    const int kEdgeCentres = 32;
    for (int k = 0; k < kEdgeCentres; ++k) {
        const double a = 2 * models::kPi * k / kEdgeCentres;
        best = std::min(
            best,
            radialSpread(chains, idx, Point2d(pp.x + tol * std::cos(a), pp.y + tol * std::sin(a))));
    }
    return best;
}

std::vector<int> selectChainsByKappa(const std::vector<double>& kappa, double fraction) {
    std::vector<int> order(kappa.size());
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(),
              [&](int a, int b) { return kappa[a] != kappa[b] ? kappa[a] > kappa[b] : a < b; });
    double total = 0;
    for (double k : kappa) total += std::max(0.0, k);
    std::vector<int> chosen;
    if (!(total > 0)) return chosen;
    double acc = 0;
    for (int i : order) {
        if (!(kappa[i] > 0)) break;
        chosen.push_back(i);
        acc += kappa[i];
        if (acc >= fraction * total) break;
    }
    return chosen;
}

}  // namespace detection
}  // namespace omnilines
}  // namespace cv
