// SPDX-License-Identifier: Apache-2.0
// Chain selection of LineImageDetector [BC §5]: kappa = s_size * delta_theta, where s_size is
// the chain's size and delta_theta the angle it covers about the principal point. Chains with
// a large kappa are long and bend around the principal point, which is what carries r_vl
// (radial line-images carry none). Also the rejection of circles about the principal point.
#include <algorithm>
#include <cmath>
#include <numeric>

#include "detector_internal.hpp"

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
    // Algebraic circle fit (Kasa): x^2 + y^2 + D x + E y + F = 0 in coordinates about pp.
    Matx33d A = Matx33d::zeros();
    Vec3d rhs(0, 0, 0);
    for (int i = b; i < e; ++i) {
        const double x = chains.x[i] - pp.x, y = chains.y[i] - pp.y;
        const Vec3d row(x, y, 1);
        const double q = -(x * x + y * y);
        for (int r = 0; r < 3; ++r) {
            rhs[r] += row[r] * q;
            for (int k = 0; k < 3; ++k) A(r, k) += row[r] * row[k];
        }
    }
    Vec3d sol;
    if (!solve(A, rhs, sol, DECOMP_CHOLESKY)) return false;
    const double cx = -sol[0] / 2, cy = -sol[1] / 2;
    const double rr = cx * cx + cy * cy - sol[2];
    if (!(rr > 0)) return false;
    const double radius = std::sqrt(rr);
    double sq = 0;
    for (int i = b; i < e; ++i) {
        const double d = std::hypot(chains.x[i] - pp.x - cx, chains.y[i] - pp.y - cy) - radius;
        sq += d * d;
    }
    const double rms = std::sqrt(sq / (e - b));
    // A circle about pp (up to a small principal-point error) that the chain follows closely.
    return rms < 1.0 && std::hypot(cx, cy) < std::max(tolerancePx, 0.03 * radius);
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

double median(std::vector<double> v) {
    CV_Assert(!v.empty());
    const size_t h = v.size() / 2;
    std::nth_element(v.begin(), v.begin() + h, v.end());
    if (v.size() % 2) return v[h];
    return 0.5 * (v[h] + *std::max_element(v.begin(), v.begin() + h));
}

double weightedMedian(const std::vector<double>& values, const std::vector<double>& weights) {
    CV_Assert(!values.empty() && values.size() == weights.size());
    std::vector<int> order(values.size());
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(),
              [&](int a, int b) { return values[a] != values[b] ? values[a] < values[b] : a < b; });
    double total = 0;
    for (double w : weights) total += std::max(0.0, w);
    if (!(total > 0)) return values[order[(order.size() - 1) / 2]];
    double acc = 0;
    for (int i : order) {
        acc += std::max(0.0, weights[i]);
        if (acc >= 0.5 * total) return values[i];
    }
    return values[order.back()];
}

}  // namespace detection
}  // namespace omnilines
}  // namespace cv
