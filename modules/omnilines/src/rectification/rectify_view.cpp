// SPDX-License-Identifier: Apache-2.0
// RectifiedView: the output geometry of the rectification (perspective, cylindrical and
// equirectangular projections), see rectification.hpp for the formulas.
#include <cmath>

#include "opencv2/omnilines/rectification.hpp"

namespace cv {
namespace omnilines {

static const char* const kViewNames[] = {"perspective", "cylindrical", "equirectangular"};
static const char* const kFrameNames[] = {"auto", "forward", "axis-down", "axis-up"};

template <int N>
static int indexOfName(const char* const (&names)[N], const std::string& name, const char* what) {
    for (int i = 0; i < N; ++i)
        if (name == names[i]) return i;
    std::string valid;
    for (int i = 0; i < N; ++i) valid += (i ? ", " : "") + std::string(names[i]);
    CV_Error(Error::StsBadArg,
             std::string("unknown ") + what + " '" + name + "' (valid: " + valid + ")");
}

std::string rectificationViewName(int view) {
    if (view < RECTIFY_PERSPECTIVE || view > RECTIFY_EQUIRECTANGULAR)
        CV_Error_(Error::StsBadArg, ("unknown rectification view id %d", view));
    return kViewNames[view];
}

int rectificationViewFromName(const std::string& name) {
    return indexOfName(kViewNames, name, "view");
}

std::string rectificationFrameName(int frame) {
    if (frame < RECTIFY_FRAME_AUTO || frame > RECTIFY_FRAME_AXIS_UP)
        CV_Error_(Error::StsBadArg, ("unknown rectification frame id %d", frame));
    return kFrameNames[frame];
}

int rectificationFrameFromName(const std::string& name) {
    return indexOfName(kFrameNames, name, "frame");
}

//! Rotation about the view's y axis (down): positive turns forward (z) toward right (x).
static Matx33d rotationY(double a) {
    const double c = std::cos(a), s = std::sin(a);
    return Matx33d(c, 0, s, 0, 1, 0, -s, 0, c);
}

//! Rotation about the view's x axis (right): positive turns forward (z) toward up (-y).
static Matx33d rotationX(double a) {
    const double c = std::cos(a), s = std::sin(a);
    return Matx33d(1, 0, 0, 0, c, -s, 0, s, c);
}

static bool isRotation(const Matx33d& r) {
    for (int i = 0; i < 9; ++i)
        if (!std::isfinite(r.val[i])) return false;
    const Matx33d e = r.t() * r - Matx33d::eye();
    return norm(e, NORM_INF) < 1e-6 && determinant(r) > 0;
}

RectifiedView::RectifiedView() : RectifiedView(RECTIFY_PERSPECTIVE, Size(640, 480), 90.0) {}

RectifiedView::RectifiedView(int view, Size size, double fovDegrees, double yawDegrees,
                             double pitchDegrees, const Matx33d& reference)
    : view_(view), size_(size), fovDegrees_(fovDegrees), focal_(0) {
    rectificationViewName(view);  // validates the id
    if (size.width < 1 || size.height < 1 || size.width > 32768 || size.height > 32768)
        CV_Error_(Error::StsBadArg,
                  ("the rectified size must be 1..32768 pixels per side (got %dx%d)", size.width,
                   size.height));
    const double maxFov = view == RECTIFY_PERSPECTIVE ? 180.0 : 360.0;
    const bool fovOk = std::isfinite(fovDegrees) && fovDegrees > 0 &&
                       (view == RECTIFY_PERSPECTIVE ? fovDegrees < maxFov : fovDegrees <= maxFov);
    if (!fovOk)
        CV_Error_(Error::StsBadArg,
                  ("the %s field of view must be in (0, %g%s degrees (got %g)", kViewNames[view],
                   maxFov, view == RECTIFY_PERSPECTIVE ? ")" : "]", fovDegrees));
    if (!std::isfinite(yawDegrees) || !std::isfinite(pitchDegrees))
        CV_Error(Error::StsBadArg, "yaw and pitch must be finite");
    if (!isRotation(reference))
        CV_Error(Error::StsBadArg, "the reference orientation must be a rotation matrix");
    const double fov = fovDegrees * CV_PI / 180.0;
    focal_ =
        view == RECTIFY_PERSPECTIVE ? 0.5 * size.width / std::tan(0.5 * fov) : size.width / fov;
    rotation_ =
        reference * rotationY(yawDegrees * CV_PI / 180.0) * rotationX(pitchDegrees * CV_PI / 180.0);
}

Matx33d RectifiedView::referenceRotation(const CameraModel& camera, int frame) {
    rectificationFrameName(frame);  // validates the id
    if (frame == RECTIFY_FRAME_AUTO)
        frame = camera.isCatadioptric() ? RECTIFY_FRAME_AXIS_DOWN : RECTIFY_FRAME_FORWARD;
    // Columns: the reference's right, down and forward directions in the camera frame.
    switch (frame) {
        case RECTIFY_FRAME_AXIS_DOWN:
            return Matx33d(0, 0, 1, 1, 0, 0, 0, 1, 0);
        case RECTIFY_FRAME_AXIS_UP:
            return Matx33d(0, 0, 1, -1, 0, 0, 0, -1, 0);
        default:
            return Matx33d::eye();
    }
}

Matx33d RectifiedView::cameraMatrix() const {
    if (view_ != RECTIFY_PERSPECTIVE)
        CV_Error(Error::StsBadArg, "only a perspective view has a pinhole camera matrix");
    return Matx33d(focal_, 0, 0.5 * (size_.width - 1), 0, focal_, 0.5 * (size_.height - 1), 0, 0,
                   1);
}

bool RectifiedView::pixelToRay(Point2d pixel, Vec3d& ray) const {
    const double x = (pixel.x - 0.5 * (size_.width - 1)) / focal_;
    const double y = (pixel.y - 0.5 * (size_.height - 1)) / focal_;
    if (!std::isfinite(x) || !std::isfinite(y)) return false;
    Vec3d v;
    switch (view_) {
        case RECTIFY_PERSPECTIVE:
            v = Vec3d(x, y, 1.0);
            break;
        case RECTIFY_CYLINDRICAL:
            v = Vec3d(std::sin(x), y, std::cos(x));
            break;
        default: {
            if (std::abs(y) > 0.5 * CV_PI) return false;
            const double c = std::cos(y);
            v = Vec3d(c * std::sin(x), std::sin(y), c * std::cos(x));
        }
    }
    ray = normalize(rotation_ * v);
    return true;
}

bool RectifiedView::rayToPixel(const Vec3d& ray, Point2d& pixel) const {
    const Vec3d v = rotation_.t() * ray;
    const double n = norm(v);
    if (!(n > 0) || !std::isfinite(n)) return false;
    const double cx = 0.5 * (size_.width - 1), cy = 0.5 * (size_.height - 1);
    switch (view_) {
        case RECTIFY_PERSPECTIVE:
            if (!(v[2] > 1e-12 * n)) return false;
            pixel = Point2d(cx + focal_ * v[0] / v[2], cy + focal_ * v[1] / v[2]);
            return true;
        case RECTIFY_CYLINDRICAL: {
            const double rho = std::hypot(v[0], v[2]);
            if (!(rho > 1e-12 * n)) return false;
            pixel = Point2d(cx + focal_ * std::atan2(v[0], v[2]), cy + focal_ * v[1] / rho);
            return true;
        }
        default: {
            const double rho = std::hypot(v[0], v[2]);
            pixel =
                Point2d(cx + focal_ * std::atan2(v[0], v[2]), cy + focal_ * std::atan2(v[1], rho));
            return true;
        }
    }
}

Vec3d RectifiedView::planeNormalOfLine(const Vec3d& line) const {
    const Matx33d k = cameraMatrix();
    // A view pixel p = K r_V lies on the line l when l^T K r_V = 0: the plane normal in the
    // view frame is K^T l, in the camera frame R K^T l.
    const Vec3d n = rotation_ * (k.t() * line);
    const double len = norm(n);
    if (!(len > 0) || !std::isfinite(len))
        CV_Error(Error::StsBadArg, "the image line must be finite and not zero");
    return n / len;
}

}  // namespace omnilines
}  // namespace cv
