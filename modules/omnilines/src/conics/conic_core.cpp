// SPDX-License-Identifier: Apache-2.0
// The Conic value type of [BA eq 6-7]: matrix form, evaluation, transforms, ellipse geometry.
#include <cmath>

#include "conics/conic_internal.hpp"

namespace cv {
namespace omnilines {

Conic Conic::fromMatrix(const Matx33d& m) {
    return Conic(m(0, 0), 0.5 * (m(0, 1) + m(1, 0)), m(1, 1), 0.5 * (m(0, 2) + m(2, 0)),
                 0.5 * (m(1, 2) + m(2, 1)), m(2, 2));
}

Conic Conic::fromRotatedRect(const RotatedRect& box) {
    const double A = box.size.width / 2.0, B = box.size.height / 2.0;
    if (!(A > 0 && B > 0))
        CV_Error(Error::StsBadArg, "Conic::fromRotatedRect: the box must have positive size");
    const double t = box.angle * CV_PI / 180.0, ct = std::cos(t), st = std::sin(t);
    // (R^T (p - c))^T diag(1/A^2, 1/B^2) (R^T (p - c)) = 1 with R the rotation by t.
    const double ia = 1 / (A * A), ib = 1 / (B * B);
    const double qa = ct * ct * ia + st * st * ib, qb = ct * st * (ia - ib),
                 qc = st * st * ia + ct * ct * ib;
    const double cx = box.center.x, cy = box.center.y;
    const Matx33d T(1, 0, -cx, 0, 1, -cy, 0, 0, 1);
    const Matx33d Q(qa, qb, 0, qb, qc, 0, 0, 0, -1);
    return fromMatrix(T.t() * Q * T).normalized();
}

Matx33d Conic::matrix() const {
    return Matx33d(w_[0], w_[1], w_[3], w_[1], w_[2], w_[4], w_[3], w_[4], w_[5]);
}

bool Conic::isValid() const {
    bool nonzero = false;
    for (int i = 0; i < 6; ++i) {
        if (!std::isfinite(w_[i])) return false;
        if (w_[i] != 0) nonzero = true;
    }
    return nonzero;
}

Conic Conic::normalized() const {
    const double n = norm(w_);
    if (!(n > 0) || !std::isfinite(n)) return *this;
    Vec6d w = w_ * (1.0 / n);
    const double lead = w[0] != 0 ? w[0] : (w[2] != 0 ? w[2] : w[5]);
    if (lead < 0) w = -w;
    return Conic(w);
}

double Conic::evaluate(Point2d p) const {
    const double x = p.x, y = p.y;
    return w_[0] * x * x + 2 * w_[1] * x * y + w_[2] * y * y + 2 * w_[3] * x + 2 * w_[4] * y +
           w_[5];
}

Vec2d Conic::gradient(Point2d p) const {
    return Vec2d(2 * (w_[0] * p.x + w_[1] * p.y + w_[3]), 2 * (w_[1] * p.x + w_[2] * p.y + w_[4]));
}

double Conic::sampsonDistance(Point2d p) const {
    const double g = norm(gradient(p));
    const double v = std::abs(evaluate(p));
    if (g > 0) return v / g;
    return v == 0 ? 0.0 : std::numeric_limits<double>::infinity();
}

Conic Conic::transformed(const Matx33d& H) const {
    const Matx33d Hi = H.inv();
    return fromMatrix(Hi.t() * matrix() * Hi);
}

Vec3d Conic::polar(const Vec3d& point) const {
    return matrix() * point;
}

Vec3d polarLine(const Conic& conic, const Vec3d& point) {
    if (!conic.isValid())
        CV_Error(Error::StsBadArg, "polarLine: the conic has non-finite or all-zero coefficients");
    if (!(std::isfinite(point[0]) && std::isfinite(point[1]) && std::isfinite(point[2])) ||
        norm(point) == 0)
        CV_Error(Error::StsBadArg, "polarLine: the point must be finite and non-zero");
    return conic.polar(point);
}

bool Conic::center(Point2d& centre) const {
    // grad F = 0: [a b; b c] x = -(d, e)
    const double det = w_[0] * w_[2] - w_[1] * w_[1];
    const double scale = w_[0] * w_[0] + 2 * w_[1] * w_[1] + w_[2] * w_[2];
    if (!(std::abs(det) > 1e-14 * scale)) return false;
    centre =
        Point2d((-w_[3] * w_[2] + w_[4] * w_[1]) / det, (-w_[4] * w_[0] + w_[3] * w_[1]) / det);
    return std::isfinite(centre.x) && std::isfinite(centre.y);
}

bool Conic::isEllipse() const {
    if (!isValid()) return false;
    const double det = w_[0] * w_[2] - w_[1] * w_[1];
    if (!(det > 0)) return false;
    Point2d c;
    if (!center(c)) return false;
    // Real when F(centre) has the sign opposite to the quadratic part (a + c).
    return evaluate(c) * (w_[0] + w_[2]) < 0;
}

bool Conic::toRotatedRect(RotatedRect& box) const {
    if (!isEllipse()) return false;
    Point2d c;
    center(c);
    const double k = -evaluate(c);  // (p - c)^T Q (p - c) = k
    Eigen::Matrix2d Q;
    Q << w_[0], w_[1], w_[1], w_[2];
    Q /= k;
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> es(Q);
    const Eigen::Vector2d ev = es.eigenvalues();
    if (!(ev(0) > 0)) return false;
    // The major axis goes with the small eigenvalue.
    const Eigen::Vector2d major = es.eigenvectors().col(0);
    const double A = 1 / std::sqrt(ev(0)), B = 1 / std::sqrt(ev(1));
    const double angle = std::atan2(major(1), major(0)) * 180.0 / CV_PI;
    box = RotatedRect(Point2f(static_cast<float>(c.x), static_cast<float>(c.y)),
                      Size2f(static_cast<float>(2 * A), static_cast<float>(2 * B)),
                      static_cast<float>(angle));
    return true;
}

std::vector<Point2d> Conic::sampleEllipse(int n) const {
    std::vector<Point2d> out;
    if (n < 1 || !isEllipse()) return out;
    Point2d c;
    center(c);
    const double k = -evaluate(c);
    Eigen::Matrix2d Q;
    Q << w_[0], w_[1], w_[1], w_[2];
    Q /= k;
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> es(Q);
    const Eigen::Vector2d u = es.eigenvectors().col(0), v = es.eigenvectors().col(1);
    const double A = 1 / std::sqrt(es.eigenvalues()(0)), B = 1 / std::sqrt(es.eigenvalues()(1));
    out.reserve(n);
    for (int i = 0; i < n; ++i) {
        const double t = 2 * CV_PI * i / n;
        const Eigen::Vector2d p = A * std::cos(t) * u + B * std::sin(t) * v;
        out.emplace_back(c.x + p(0), c.y + p(1));
    }
    return out;
}

bool ComplexPoint::isReal(double tol) const {
    return norm(im) <= tol * std::max(norm(re), 1e-300);
}

bool ComplexPoint::toPoint(Point2d& p, double tol) const {
    if (!isReal(tol)) return false;
    const double n = norm(re);
    if (!(std::abs(re[2]) > tol * n)) return false;
    p = Point2d(re[0] / re[2], re[1] / re[2]);
    return std::isfinite(p.x) && std::isfinite(p.y);
}

std::string conicFitMethodName(int method) {
    switch (method) {
        case CONIC_FIT_LMS:
            return "lms";
        case CONIC_FIT_AMS:
            return "ams";
        case CONIC_FIT_FF:
            return "ff";
        case CONIC_FIT_GRAD:
            return "grad";
        case CONIC_FIT_ORTHO:
            return "ortho";
        default:
            break;
    }
    CV_Error(Error::StsBadArg, "conicFitMethodName: unknown method " + std::to_string(method));
}

int conicFitMethodFromName(const std::string& name) {
    for (int m = CONIC_FIT_LMS; m <= CONIC_FIT_ORTHO; ++m)
        if (conicFitMethodName(m) == name) return m;
    CV_Error(Error::StsBadArg,
             "unknown conic fit method '" + name + "' (valid: lms, ams, ff, grad, ortho)");
}

std::string conicFitStatusMessage(int status) {
    switch (status) {
        case CONIC_FIT_OK:
            return "ok";
        case CONIC_FIT_TOO_FEW_POINTS:
            return "fewer than 5 distinct points";
        case CONIC_FIT_DEGENERATE:
            return "the points are collinear or do not determine a conic";
        case CONIC_FIT_NO_ELLIPSE:
            return "no ellipse fits the points";
        case CONIC_FIT_NOT_CONVERGED:
            return "the iterative fit did not converge";
        default:
            return "unknown status " + std::to_string(status);
    }
}

}  // namespace omnilines
}  // namespace cv
