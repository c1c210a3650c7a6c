// SPDX-License-Identifier: Apache-2.0
// Radial samples, minimax linear fits, the covered-range search and the measured image error
// of the model exports.
#include <cmath>
#include <limits>

#include "export/export_fit_internal.hpp"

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

double checkPixelTransform(const Matx22d& t) {
    for (int i = 0; i < 4; ++i)
        if (!std::isfinite(t.val[i]))
            CV_Error(Error::StsBadArg, "the pixel transform must be finite");
    if (t(1, 0) != 0 || !(t(0, 0) > 0) || !(t(1, 1) > 0))
        CV_Error(Error::StsBadArg,
                 "the pixel transform must be upper triangular with a positive diagonal");
    Mat w;
    SVD::compute(Mat(t), w, SVD::NO_UV);
    return w.at<double>(0);
}

Matx33d exportCameraMatrix(double focal, double ySign, const Point2d& pp, const Matx22d& t,
                           bool keepSkew, double* droppedSkew) {
    const Matx22d k = t * Matx22d(focal, 0, 0, ySign * focal);
    *droppedSkew = keepSkew ? 0.0 : k(0, 1);
    return Matx33d(k(0, 0), keepSkew ? k(0, 1) : 0.0, pp.x, 0, k(1, 1), pp.y, 0, 0, 1);
}

double measuredImageError(const CameraModel& camera, const Matx22d& t, bool yNegated,
                          double maxElevation, const ExportProjection& project, double* rms) {
    constexpr int kElevations = 240, kAzimuths = 72;
    const Point2d pp = camera.principalPoint();
    double worst = 0, sum2 = 0;
    int n = 0;
    for (int i = 1; i <= kElevations; ++i) {
        const double phi = maxElevation * i / kElevations;
        for (int j = 0; j < kAzimuths; ++j) {
            const double az = 2 * CV_PI * j / kAzimuths;
            const Vec3d ray(std::sin(phi) * std::cos(az), std::sin(phi) * std::sin(az),
                            std::cos(phi));
            Point2d q, exported;
            if (!camera.rayToPixel(ray, q)) continue;  // outside the camera: nothing to match
            const Vec2d d = t * Vec2d(q.x - pp.x, q.y - pp.y);
            const Point2d truth(pp.x + d[0], pp.y + d[1]);
            const Vec3d e = yNegated ? Vec3d(ray[0], -ray[1], ray[2]) : ray;
            if (!project(e, exported)) return std::numeric_limits<double>::infinity();
            const double err = norm(exported - truth);
            if (!std::isfinite(err)) return std::numeric_limits<double>::infinity();
            worst = std::max(worst, err);
            sum2 += err * err;
            ++n;
        }
    }
    if (rms) *rms = n > 0 ? std::sqrt(sum2 / n) : 0.0;
    return worst;
}

}  // namespace export_detail
}  // namespace omnilines
}  // namespace cv
