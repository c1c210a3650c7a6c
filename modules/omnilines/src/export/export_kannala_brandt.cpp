// SPDX-License-Identifier: Apache-2.0
// Kannala-Brandt model of cv::fisheye fitted to a CameraModel, and the image's field of view.
#include <cmath>
#include <limits>

#include "export/export_fit_internal.hpp"
#include "export/export_frame_internal.hpp"
#include "models/camera_models.hpp"
#include "opencv2/omnilines/export_models.hpp"

namespace cv {
namespace omnilines {

using export_detail::RadialSamples;

double kannalaBrandtMaxElevation() {
    return 89.5 * CV_PI / 180;
}

double imageMaxElevation(const CameraModel& camera, Size imageSize) {
    if (imageSize.width < 1 || imageSize.height < 1)
        CV_Error(Error::StsBadArg, "the image size must be positive");
    const Point2d pp = camera.principalPoint();
    double r = 0;
    // Pixel centres are at integer coordinates: the image spans [-0.5, w - 0.5].
    for (double u : {-0.5, imageSize.width - 0.5})
        for (double v : {-0.5, imageSize.height - 0.5})
            r = std::max(r, std::hypot(u - pp.x, v - pp.y));
    const double phi = camera.elevationFromRadius(r);
    return std::isfinite(phi) ? phi : camera.maxElevation();
}

namespace {

constexpr int kFitSamples = 500;
constexpr int kCheckSamples = 2000;
constexpr int kLawsonIterations = 80;

//! r(theta) = a1 theta + a2 theta^3 + ... + a5 theta^9 [cv::fisheye, theta_d times f].
double kbRadius(const Eigen::VectorXd& a, double t) {
    const double t2 = t * t;
    return t * (a(0) + t2 * (a(1) + t2 * (a(2) + t2 * (a(3) + t2 * a(4)))));
}

struct KbFit {
    Eigen::VectorXd a;
    double maxError = std::numeric_limits<double>::infinity();
    double rmsError = 0;
};

//! Fits over [0, phi] and measures the largest error on a finer grid; +inf if not monotone.
KbFit fitKb(const CameraModel& camera, double phi) {
    KbFit fit;
    const RadialSamples s = export_detail::radialSamples(camera, phi, kFitSamples);
    if (s.phi.size() < 10) return fit;
    Eigen::MatrixXd a(s.phi.size(), 5);
    Eigen::VectorXd b(s.phi.size());
    for (size_t i = 0; i < s.phi.size(); ++i) {
        const double t = s.phi[i], t2 = t * t;
        a.row(i) << t, t * t2, t * t2 * t2, t * t2 * t2 * t2, t * t2 * t2 * t2 * t2;
        b(i) = s.radius[i];
    }
    double ignored = 0;
    const Eigen::VectorXd x = export_detail::minimaxFit(a, b, kLawsonIterations, &ignored);
    if (!(x(0) > 0)) return fit;
    const RadialSamples check = export_detail::radialSamples(camera, phi, kCheckSamples);
    double maxErr = 0, sum2 = 0, prev = 0;
    for (size_t i = 0; i < check.phi.size(); ++i) {
        const double r = kbRadius(x, check.phi[i]);
        if (!(r > prev)) return fit;  // the image radius must increase with the elevation
        prev = r;
        const double e = std::abs(r - check.radius[i]);
        maxErr = std::max(maxErr, e);
        sum2 += e * e;
    }
    fit.a = x;
    fit.maxError = maxErr;
    fit.rmsError = std::sqrt(sum2 / std::max<size_t>(1, check.phi.size()));
    return fit;
}

/** cv::fisheye's projection of a ray (exported frame): theta = atan(|(x/z, y/z)|), theta_d =
    theta (1 + k1 theta^2 + ... + k4 theta^8), then (fx (x_d + alpha y_d) + cx, fy y_d + cy). */
bool kannalaBrandtProject(const KannalaBrandtModel& m, const Vec3d& ray, Point2d& pixel) {
    if (!(ray[2] > 0)) return false;
    const double a = ray[0] / ray[2], b = ray[1] / ray[2], r = std::hypot(a, b);
    const double t = std::atan(r), t2 = t * t;
    const double td = t * (1 + t2 * (m.D[0] + t2 * (m.D[1] + t2 * (m.D[2] + t2 * m.D[3]))));
    const double s = r > 1e-12 ? td / r : 1.0;
    const double xd = s * a, yd = s * b;
    pixel = Point2d(m.K(0, 0) * xd + m.K(0, 1) * yd + m.K(0, 2), m.K(1, 1) * yd + m.K(1, 2));
    return true;
}

}  // namespace

KannalaBrandtModel fitKannalaBrandt(const CameraModel& camera, double maxElevation,
                                    double tolerancePixels, int frame,
                                    const Matx22d& pixelTransform, bool keepSkew) {
    export_detail::checkExportArguments(maxElevation, tolerancePixels, frame);
    const double stretch = export_detail::checkPixelTransform(pixelTransform);
    const double phiCap =
        std::min({maxElevation, kannalaBrandtMaxElevation(), camera.maxElevation() * (1 - 1e-9)});
    KannalaBrandtModel m;
    m.yNegated = export_detail::yNegated(camera, frame);
    const double ySign = export_detail::focalSignY(camera, frame);
    const Point2d pp = camera.principalPoint();
    double exactFocal = 0;
    // A distorted camera is never exact: its profile is fitted like any other.
    const bool exact = camera.distortion().empty() &&
                       models::modelOps(camera.type())
                           .exactKannalaBrandt(
                               models::ModelParams{camera.rvl(), camera.hyperFocal()}, &exactFocal);
    if (exact) {
        // The model's own conversion (equiangular: theta_d = theta, all k zero).
        m.K = export_detail::exportCameraMatrix(exactFocal, ySign, pp, pixelTransform, keepSkew,
                                                &m.droppedSkew);
        m.maxElevation = phiCap;
    } else {
        // The radial fit in square pixels, within the tolerance once stretched by T.
        const double covered = export_detail::largestCoveredElevation(
            [&](double phi) { return fitKb(camera, phi).maxError; }, CV_PI / 180, phiCap,
            tolerancePixels / stretch);
        if (covered <= 0)
            CV_Error_(Error::StsError,
                      ("the Kannala-Brandt model cannot follow the %s camera within %g px even "
                       "over 1 degree",
                       camera.name().c_str(), tolerancePixels));
        const KbFit fit = fitKb(camera, covered);
        const double f = fit.a(0);
        m.K = export_detail::exportCameraMatrix(f, ySign, pp, pixelTransform, keepSkew,
                                                &m.droppedSkew);
        m.D = Vec4d(fit.a(1) / f, fit.a(2) / f, fit.a(3) / f, fit.a(4) / f);
        m.maxElevation = covered;
    }
    m.maxError = export_detail::measuredImageError(
        camera, pixelTransform, m.yNegated, m.maxElevation,
        [&](const Vec3d& ray, Point2d& pixel) { return kannalaBrandtProject(m, ray, pixel); },
        &m.rmsError);
    m.exact = exact && m.droppedSkew == 0;
    return m;
}

}  // namespace omnilines
}  // namespace cv
