// SPDX-License-Identifier: Apache-2.0
// Chain selection of LineImageDetector [BC §5]: kappa = s_size * delta_theta, where s_size is
// the chain's size and delta_theta the angle it covers about the principal point. Chains with
// a large kappa are long and bend around the principal point, which is what carries r_vl
// (radial line-images carry none). Also the rejection of circles about the principal point.
#include <algorithm>
#include <cmath>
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
