// SPDX-License-Identifier: Apache-2.0
// LineImage: the unified line-image description of [BC §3].
#include "opencv2/omnilines/line_image.hpp"

#include <Eigen/Dense>
#include <cmath>

#include "models/camera_models.hpp"

namespace cv {
namespace omnilines {

static Vec3d unitNormal(const Vec3d& n) {
    const double len = norm(n);
    if (!(std::isfinite(len) && len > 0))
        CV_Error(Error::StsBadArg, "LineImage: the plane normal must be finite and non-zero");
    return n / len;
}

LineImage::LineImage() : camera_(), normal_(0, 0, 1) {}

LineImage::LineImage(const CameraModel& camera, const Vec3d& normal)
    : camera_(camera), normal_(unitNormal(normal)) {}

double LineImage::algebraicDistance(Point2d pixel) const {
    const Point2d c = pixel - camera_.principalPoint();
    const double r = std::hypot(c.x, c.y);
    if (!std::isfinite(camera_.elevationFromRadius(r)))
        return std::numeric_limits<double>::quiet_NaN();
    // [BC eq 10]: d = n_x x + s n_y y - n_z alpha(r)
    return normal_[0] * c.x + camera_.mirrorSign() * normal_[1] * c.y -
           normal_[2] * camera_.alpha(r);
}

Vec2d LineImage::distanceGradient(Point2d pixel) const {
    const Point2d c = pixel - camera_.principalPoint();
    const double r = std::hypot(c.x, c.y);
    // [BC eq 21-22]; alpha'(r)/r has the finite limit alpha''(0) at the principal point.
    const double k = r > 1e-9 ? camera_.dAlpha(r) / r : camera_.d2Alpha(0.0);
    return Vec2d(normal_[0] - normal_[2] * k * c.x,
                 camera_.mirrorSign() * normal_[1] - normal_[2] * k * c.y);
}

double LineImage::approximateDistance(Point2d pixel) const {
    const double d = algebraicDistance(pixel);
    const double g = norm(distanceGradient(pixel));
    if (!std::isfinite(d) || !(g > 0)) return std::numeric_limits<double>::quiet_NaN();
    return std::abs(d) / g;
}

//! Orthonormal basis (e1, e2) of the plane with unit normal n, e1 horizontal when possible.
static void planeBasis(const Vec3d& n, Vec3d& e1, Vec3d& e2) {
    Vec3d a = Vec3d(0, 0, 1).cross(n);
    if (norm(a) < 1e-12) a = Vec3d(1, 0, 0);
    e1 = a / norm(a);
    e2 = n.cross(e1);
}

bool LineImage::pointAt(double t, Point2d& pixel) const {
    Vec3d e1, e2;
    planeBasis(normal_, e1, e2);
    return camera_.rayToPixel(std::cos(t) * e1 + std::sin(t) * e2, pixel);
}

std::vector<std::vector<Point2d> > LineImage::samplePolylines(double maxStep,
                                                              double maxRadius) const {
    CV_Assert(maxStep > 0 && std::isfinite(maxStep));
    Vec3d e1, e2;
    planeBasis(normal_, e1, e2);
    const Point2d pp = camera_.principalPoint();
    auto inside = [&](double t, Point2d& p) {
        if (!camera_.rayToPixel(std::cos(t) * e1 + std::sin(t) * e2, p)) return false;
        const Point2d c = p - pp;
        return std::hypot(c.x, c.y) < maxRadius;
    };
    // Walk the great circle with an adaptive angular step so consecutive pixels are at most
    // maxStep apart; start at an angle outside the visible set so each piece is contiguous.
    const double twoPi = 2 * models::kPi;
    const int coarse = 4096;
    double start = 0;
    Point2d p;
    for (int i = 0; i < coarse; ++i) {
        const double t = twoPi * i / coarse;
        if (!inside(t, p)) {
            start = t;
            break;
        }
    }
    std::vector<std::vector<Point2d> > pieces;
    std::vector<Point2d> current;
    double t = start, dt = twoPi / coarse;
    const double end = start + twoPi;
    Point2d last;
    bool haveLast = false;
    while (t < end) {
        Point2d q;
        const bool in = inside(t, q);
        if (in && haveLast && norm(q - last) > maxStep && dt > 1e-7) {
            dt *= 0.5;  // refine the step and retry this increment
            t -= dt;
            continue;
        }
        if (in) {
            current.push_back(q);
            last = q;
            haveLast = true;
        } else {
            if (current.size() >= 2) pieces.push_back(current);
            current.clear();
            haveLast = false;
        }
        if (in && haveLast && current.size() > 1 &&
            norm(q - current[current.size() - 2]) < 0.25 * maxStep)
            dt = std::min(dt * 2, twoPi / coarse);
        t += dt;
    }
    if (current.size() >= 2) pieces.push_back(current);
    return pieces;
}

static models::ModelParams paramsOf(const CameraModel& camera) {
    return models::ModelParams{camera.rvl(), camera.hyperFocal()};
}

bool LineImage::hasConic() const {
    Matx33d Q;
    return models::modelOps(camera_.type()).centredConic(0, 0, 1, paramsOf(camera_), &Q);
}

Matx33d LineImage::conic() const {
    const double nx = normal_[0], ny = camera_.mirrorSign() * normal_[1], nz = normal_[2];
    // Centred conic (x, y, 1) Q (x, y, 1)^T = 0 with the mirror sign folded into ny.
    Matx33d Q;
    if (!models::modelOps(camera_.type()).centredConic(nx, ny, nz, paramsOf(camera_), &Q))
        CV_Error(Error::StsBadArg,
                 "LineImage::conic: the " + camera_.name() +
                     " model has no conic line-images (equisolid: use equisolidQuartic)");
    // Move to pixel coordinates: x = T p with T = [1 0 -u0; 0 1 -v0; 0 0 1], C = T^T Q T.
    const Point2d pp = camera_.principalPoint();
    const Matx33d T(1, 0, -pp.x, 0, 1, -pp.y, 0, 0, 1);
    Matx33d C = T.t() * Q * T;
    const double fro = norm(C);
    if (fro > 0) C *= 1.0 / fro;
    return C;
}

std::vector<double> LineImage::equisolidQuartic() const {
    std::vector<double> q(9);
    if (!models::modelOps(camera_.type())
             .quartic(normal_[0], normal_[1], normal_[2], paramsOf(camera_), q.data()))
        CV_Error(Error::StsBadArg, "LineImage::equisolidQuartic: only for the equisolid model");
    return q;
}

double LineImage::polynomialResidual(Point2d pixel) const {
    if (!hasConic()) {
        const std::vector<double> q = equisolidQuartic();
        const Point2d c = pixel - camera_.principalPoint();
        const double x = c.x, y = c.y;
        const double mono[9] = {x * x * x * x, x * x * x * y, x * x * y * y, x * x, x * y * y * y,
                                x * y,         y * y * y * y, y * y,         1.0};
        double v = 0;
        for (int i = 0; i < 9; ++i) v += q[i] * mono[i];
        // Scale by the F^3 so that the residual is in pixel-like units near the curve.
        const double F = std::sqrt(2.0) * camera_.rvl();
        return v / (F * F * F);
    }
    const Matx33d C = conic();
    const Vec3d p(pixel.x, pixel.y, 1.0);
    return p.dot(C * p);
}

bool LineImage::normalFromPixels(const CameraModel& camera, const std::vector<Point2d>& pixels,
                                 Vec3d& normal) {
    // [BC eq 11]: rows (x, s y, -alpha(r)) are the (unnormalised) rays; n spans their null space.
    // Rows are normalised so that every point weighs the same.
    std::vector<Eigen::Vector3d> rows;
    rows.reserve(pixels.size());
    for (const Point2d& p : pixels) {
        Vec3d ray;
        if (!std::isfinite(p.x) || !std::isfinite(p.y) || !camera.pixelToRay(p, ray)) continue;
        rows.emplace_back(ray[0], ray[1], ray[2]);
    }
    if (rows.size() < 2) return false;
    Eigen::Matrix3d M = Eigen::Matrix3d::Zero();
    for (const auto& r : rows) M += r * r.transpose();
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(M);
    const Eigen::Vector3d ev = es.eigenvalues();
    // Degenerate when the rays do not span a plane: the second eigenvalue is ~0 too.
    if (!(ev(1) > 1e-12 * std::max(1.0, ev(2)))) return false;
    Eigen::Vector3d n = es.eigenvectors().col(0);
    if (!n.allFinite()) return false;
    normal = Vec3d(n(0), n(1), n(2));
    return true;
}

}  // namespace omnilines
}  // namespace cv
