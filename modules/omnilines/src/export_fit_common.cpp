// SPDX-License-Identifier: Apache-2.0
// Radial samples, minimax linear fits and the covered-range search of the model exports.
#include <cmath>
#include <limits>

#include "export_fit_internal.hpp"

namespace cv {
namespace omnilines {
namespace export_detail {

RadialSamples radialSamples(const CameraModel& camera, double phiMax, int n) {
    RadialSamples s;
    s.phi.reserve(n);
    s.radius.reserve(n);
    for (int i = 1; i <= n; ++i) {
        const double phi = phiMax * i / n;
        const double r = camera.radiusFromElevation(phi);
        if (!std::isfinite(r)) continue;
        s.phi.push_back(phi);
        s.radius.push_back(r);
    }
    return s;
}

static Eigen::VectorXd columnScales(const Eigen::MatrixXd& a) {
    Eigen::VectorXd scale(a.cols());
    for (int j = 0; j < a.cols(); ++j) {
        const double m = a.col(j).cwiseAbs().maxCoeff();
        scale(j) = m > 0 ? 1.0 / m : 1.0;
    }
    return scale;
}

static Eigen::VectorXd weightedSolve(const Eigen::MatrixXd& a, const Eigen::VectorXd& b,
                                     const Eigen::VectorXd& w, const Eigen::VectorXd& scale) {
    const Eigen::VectorXd sw = w.cwiseSqrt();
    const Eigen::MatrixXd as = sw.asDiagonal() * a * scale.asDiagonal();
    const Eigen::VectorXd bs = sw.cwiseProduct(b);
    return scale.cwiseProduct(as.colPivHouseholderQr().solve(bs));
}

Eigen::VectorXd leastSquaresFit(const Eigen::MatrixXd& a, const Eigen::VectorXd& b,
                                double* maxResidual) {
    const Eigen::VectorXd x = weightedSolve(a, b, Eigen::VectorXd::Ones(a.rows()), columnScales(a));
    *maxResidual = (a * x - b).cwiseAbs().maxCoeff();
    return x;
}

Eigen::VectorXd minimaxFit(const Eigen::MatrixXd& a, const Eigen::VectorXd& b, int iterations,
                           double* maxResidual) {
    const Eigen::VectorXd scale = columnScales(a);
    Eigen::VectorXd w = Eigen::VectorXd::Constant(a.rows(), 1.0 / a.rows());
    Eigen::VectorXd best;
    double bestMax = std::numeric_limits<double>::infinity();
    for (int it = 0; it <= iterations; ++it) {
        const Eigen::VectorXd x = weightedSolve(a, b, w, scale);
        const Eigen::VectorXd e = (a * x - b).cwiseAbs();
        const double m = e.maxCoeff();
        if (m < bestMax) {
            bestMax = m;
            best = x;
        }
        if (!(m > 0)) break;
        w = w.cwiseProduct(e);
        const double sum = w.sum();
        if (!(sum > 0) || !std::isfinite(sum)) break;
        w /= sum;
        // Keep every sample a little weight so that the weighted system stays full rank.
        w = w.cwiseMax(1e-12);
    }
    *maxResidual = bestMax;
    return best;
}

double largestCoveredElevation(const std::function<double(double)>& fitAt, double minPhi,
                               double phiMax, double tolerance) {
    const auto ok = [&](double phi) {
        const double e = fitAt(phi);
        return std::isfinite(e) && (tolerance <= 0 || e <= tolerance);
    };
    if (ok(phiMax)) return phiMax;
    if (!ok(minPhi)) return -1;
    double lo = minPhi, hi = phiMax;
    const double step = 0.01 * CV_PI / 180;
    while (hi - lo > step) {
        const double mid = 0.5 * (lo + hi);
        (ok(mid) ? lo : hi) = mid;
    }
    return lo;
}

}  // namespace export_detail
}  // namespace omnilines
}  // namespace cv
