// SPDX-License-Identifier: Apache-2.0
// The unified (Mei) model of cv::omnidir for a CameraModel: exact for the sphere models,
// fitted (xi, gamma, k1, k2) for the other fisheyes.
#include <cmath>
#include <limits>
#include <nlopt.hpp>

#include "export/export_fit_internal.hpp"
#include "export/export_frame_internal.hpp"
#include "models/camera_models.hpp"
#include "opencv2/omnilines/export_models.hpp"

namespace cv {
namespace omnilines {

using export_detail::RadialSamples;

namespace {

constexpr int kFitSamples = 400;
constexpr int kCheckSamples = 2000;
constexpr int kLawsonIterations = 80;
constexpr double kXiMax = 8.0;
constexpr int kXiGrid = 160;
//! cos(phi) + xi stays above this over the covered range (the projection's denominator).
constexpr double kMinDenominator = 0.02;

//! m = sin(phi) / (cos(phi) + xi), the undistorted radius of a unit ray in cv::omnidir.
double meiM(double phi, double xi) {
    return std::sin(phi) / (std::cos(phi) + xi);
}

//! Image radius of the distorted model: gamma m (1 + k1 m^2 + k2 m^4) = c0 m + c1 m^3 + c2 m^5.
double meiRadius(const Eigen::Vector3d& c, double m) {
    const double m2 = m * m;
    return m * (c(0) + m2 * (c(1) + m2 * c(2)));
}

struct MeiFit {
    double xi = 0;
    Eigen::Vector3d c = Eigen::Vector3d::Zero();
    double maxError = std::numeric_limits<double>::infinity();
    double rmsError = 0;
};

//! Largest error of (xi, c) against the samples; +inf if the radius does not increase.
double meiError(const RadialSamples& s, double xi, const Eigen::Vector3d& c, double* rms) {
    double maxErr = 0, sum2 = 0, prev = 0;
    for (size_t i = 0; i < s.phi.size(); ++i) {
        if (!(std::cos(s.phi[i]) + xi >= kMinDenominator))
            return std::numeric_limits<double>::infinity();
        const double r = meiRadius(c, meiM(s.phi[i], xi));
        if (!(r > prev)) return std::numeric_limits<double>::infinity();
        prev = r;
        const double e = std::abs(r - s.radius[i]);
        maxErr = std::max(maxErr, e);
        sum2 += e * e;
    }
    if (rms) *rms = std::sqrt(sum2 / std::max<size_t>(1, s.phi.size()));
    return maxErr;
}

void designMatrix(const RadialSamples& s, double xi, Eigen::MatrixXd* a, Eigen::VectorXd* b) {
    a->resize(s.phi.size(), 3);
    b->resize(s.phi.size());
    for (size_t i = 0; i < s.phi.size(); ++i) {
        const double m = meiM(s.phi[i], xi), m2 = m * m;
        a->row(i) << m, m * m2, m * m2 * m2;
        (*b)(i) = s.radius[i];
    }
}

//! Least-squares coefficients for one xi and their largest error on the samples.
double leastSquaresAt(const RadialSamples& s, double xi, Eigen::Vector3d* c) {
    Eigen::MatrixXd a;
    Eigen::VectorXd b;
    designMatrix(s, xi, &a, &b);
    double ignored = 0;
    *c = export_detail::leastSquaresFit(a, b, &ignored);
    return meiError(s, xi, *c, nullptr);
}

//! xi by a grid over [xiLo, kXiMax] and NLopt's BOBYQA refinement, then minimax coefficients.
MeiFit fitMei(const CameraModel& camera, double phi) {
    MeiFit fit;
    const RadialSamples s = export_detail::radialSamples(camera, phi, kFitSamples);
    if (s.phi.size() < 10) return fit;
    const double xiLo = std::max(0.0, kMinDenominator - std::cos(phi));
    if (xiLo >= kXiMax) return fit;
    const double step = (kXiMax - xiLo) / kXiGrid;
    Eigen::Vector3d c;
    int best = -1;
    double bestErr = std::numeric_limits<double>::infinity();
    for (int j = 0; j <= kXiGrid; ++j) {
        const double e = leastSquaresAt(s, xiLo + j * step, &c);
        if (e < bestErr) {
            bestErr = e;
            best = j;
        }
    }
    if (best < 0) return fit;
    // The least-squares error refined around the best grid value by NLopt's BOBYQA, to a
    // bracket of 2 grid steps x 0.618^40 (what a golden-section search of 40 steps, used here
    // before, reached). Measured against that golden section (bench_mei_xi_search, commit
    // "Mei export: NLopt's BOBYQA as an alternative refinement of xi"): on 45 equiangular,
    // equisolid and orthographic cameras xi moved by a median 4e-10 (relative, at most 1.1e-6),
    // the covered field (0.1 deg) and the largest error (3 digits) of doc/beyond.md did not move,
    // and the time was the same (67.3 vs 67.7 ms a fit).
    const double lo = xiLo + std::max(0, best - 1) * step;
    const double hi = xiLo + std::min(kXiGrid, best + 1) * step;
    nlopt::opt opt(nlopt::LN_BOBYQA, 1);
    opt.set_lower_bounds(std::vector<double>{lo});
    opt.set_upper_bounds(std::vector<double>{hi});
    opt.set_xtol_abs(std::vector<double>{(hi - lo) * std::pow(0.5 * (std::sqrt(5.0) - 1), 40)});
    opt.set_maxeval(200);
    struct Data {
        const RadialSamples* s;
    } data{&s};
    opt.set_min_objective(
        [](unsigned, const double* x, double*, void* d) {
            Eigen::Vector3d cx;
            const double e = leastSquaresAt(*static_cast<Data*>(d)->s, x[0], &cx);
            return std::isfinite(e) ? e : HUGE_VAL;
        },
        &data);
    std::vector<double> xs{xiLo + best * step};
    double fx = 0;
    try {
        opt.optimize(xs, fx);
    } catch (const std::exception&) {
        // roundoff_limited and the like: xs holds the best point found
    }
    double xi = xs[0];
    if (!(leastSquaresAt(s, xi, &c) <= bestErr)) xi = xiLo + best * step;
    Eigen::MatrixXd a;
    Eigen::VectorXd b;
    designMatrix(s, xi, &a, &b);
    double ignored = 0;
    const Eigen::VectorXd x = export_detail::minimaxFit(a, b, kLawsonIterations, &ignored);
    const RadialSamples check = export_detail::radialSamples(camera, phi, kCheckSamples);
    fit.xi = xi;
    fit.c = x;
    fit.maxError = x(0) > 0 ? meiError(check, xi, fit.c, &fit.rmsError)
                            : std::numeric_limits<double>::infinity();
    return fit;
}

//! The exact unified model of the sphere-model cameras: (xi, gamma) [BC eq 3, Table 2], from
//! the model's own conversion (camera_models.hpp); none for a distorted camera.
bool exactMei(const CameraModel& camera, double* xi, double* gamma) {
    if (!camera.distortion().empty()) return false;
    return models::modelOps(camera.type())
        .exactMei(models::ModelParams{camera.rvl(), camera.hyperFocal()}, xi, gamma);
}

//! cv::omnidir's projection of a ray (exported frame) with the model's xi, K and k1, k2.
bool meiProject(const MeiModel& m, const Vec3d& ray, Point2d& pixel) {
    const double len = norm(ray);
    const double den = ray[2] / len + m.xi;
    if (!(len > 0) || !(den > 0)) return false;
    const double x = ray[0] / len / den, y = ray[1] / len / den, r2 = x * x + y * y;
    const double d = 1 + m.D[0] * r2 + m.D[1] * r2 * r2;
    pixel =
        Point2d(m.K(0, 0) * x * d + m.K(0, 1) * y * d + m.K(0, 2), m.K(1, 1) * y * d + m.K(1, 2));
    return true;
}

}  // namespace

MeiModel fitMeiModel(const CameraModel& camera, double maxElevation, double tolerancePixels,
                     int frame, const Matx22d& pixelTransform, bool keepSkew) {
    export_detail::checkExportArguments(maxElevation, tolerancePixels, frame);
    const double stretch = export_detail::checkPixelTransform(pixelTransform);
    const double phiCap = std::min(maxElevation, camera.maxElevation() * (1 - 1e-9));
    MeiModel m;
    m.yNegated = export_detail::yNegated(camera, frame);
    const double ySign = export_detail::focalSignY(camera, frame);
    const Point2d pp = camera.principalPoint();
    double xi = 0, gamma = 0;
    if (exactMei(camera, &xi, &gamma)) {
        m.xi = xi;
        m.K = export_detail::exportCameraMatrix(gamma, ySign, pp, pixelTransform, keepSkew,
                                                &m.droppedSkew);
        m.maxElevation = phiCap;
    } else {
        // The radial fit in square pixels, within the tolerance once stretched by T.
        const double tolerance = tolerancePixels / stretch;
        const double covered = export_detail::largestCoveredElevation(
            [&](double phi) { return fitMei(camera, phi).maxError; }, CV_PI / 180, phiCap,
            tolerance);
        if (covered <= 0)
            CV_Error_(Error::StsError, ("the unified model cannot follow the %s camera within %g "
                                        "px even over 1 degree",
                                        camera.name().c_str(), tolerancePixels));
        const MeiFit fit = fitMei(camera, covered);
        const double g = fit.c(0);
        m.xi = fit.xi;
        m.K = export_detail::exportCameraMatrix(g, ySign, pp, pixelTransform, keepSkew,
                                                &m.droppedSkew);
        m.D = Vec4d(fit.c(1) / g, fit.c(2) / g, 0, 0);
        m.maxElevation = covered;
    }
    m.maxError = export_detail::measuredImageError(
        camera, pixelTransform, m.yNegated, m.maxElevation,
        [&](const Vec3d& ray, Point2d& pixel) { return meiProject(m, ray, pixel); }, &m.rmsError);
    m.exact = exactMei(camera, &xi, &gamma) && m.droppedSkew == 0;
    return m;
}

}  // namespace omnilines
}  // namespace cv
