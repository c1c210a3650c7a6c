// SPDX-License-Identifier: Apache-2.0
// Internals shared by the synthetic-scene files: face coordinates, the box ray caster and the
// radial back-projection table.
#ifndef OMNILINES_SRC_SYNTHETIC_SCENE_INTERNAL_HPP
#define OMNILINES_SRC_SYNTHETIC_SCENE_INTERNAL_HPP

#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "opencv2/omnilines/synthetic_scene.hpp"

namespace cv {
namespace omnilines {
namespace scene_detail {

//! World axes of the face coordinates (a, b) of a face normal to @p axis (see SceneFace).
inline void faceAxes(int axis, int& axisA, int& axisB) {
    axisA = axis == 0 ? 1 : 0;
    axisB = axis == 2 ? 1 : 2;
}

inline double component(const Point3d& p, int axis) {
    return axis == 0 ? p.x : (axis == 1 ? p.y : p.z);
}

//! Face coordinates of a world point on a face normal to @p axis.
inline Point2d faceCoordinates(int axis, const Vec3d& p) {
    int ia, ib;
    faceAxes(axis, ia, ib);
    return Point2d(p[ia], p[ib]);
}

//! World point of face coordinates (a, b) on the face X[axis] = offset.
inline Point3d worldPoint(int axis, double offset, Point2d ab) {
    int ia, ib;
    faceAxes(axis, ia, ib);
    double w[3];
    w[axis] = offset;
    w[ia] = ab.x;
    w[ib] = ab.y;
    return Point3d(w[0], w[1], w[2]);
}

/** Exit point of the ray o + t d from the box [lo, hi] (o inside): the smallest positive t over
    the three slabs; face = 2 axis + (d[axis] > 0). Returns false for d = 0. */
inline bool exitBox(const Point3d& lo, const Point3d& hi, const Vec3d& o, const Vec3d& d, double& t,
                    int& face) {
    t = std::numeric_limits<double>::infinity();
    face = -1;
    const double los[3] = {lo.x, lo.y, lo.z}, his[3] = {hi.x, hi.y, hi.z};
    for (int k = 0; k < 3; ++k) {
        if (d[k] == 0) continue;
        const bool up = d[k] > 0;
        const double tk = ((up ? his[k] : los[k]) - o[k]) / d[k];
        if (tk < t) {
            t = tk;
            face = 2 * k + (up ? 1 : 0);
        }
    }
    return face >= 0;
}

//! Region id of an outside-the-field-of-view sample.
constexpr int64_t kOutsideRegion = -1;

/** Back-projection of a radius: the ray through a pixel at centred (x, y), radius r, is
    (k(r) x, s k(r) y, cos(phi(r))) with k = sin(phi) / r [BC eq 2-3 for every model]. The
    renderer samples k and cos(phi) from CameraModel::pixelToRay on a grid of radii 1/64 px
    apart (coarser only beyond 16384 px) and interpolates linearly, with an error of
    h^2/8 max|f''|. Where the ray turns fast with r (the elevation changes by more than 3e-4
    rad between nodes: next to the edge of the orthographic and equisolid domains) and outside
    the domain, pixelToRay is called directly. Test "the radial table matches pixelToRay"
    measures the error as the distance between the pixel and the projection of its ray. */
class RadialTable {
  public:
    RadialTable(const CameraModel& camera, double maxRadius)
        : camera_(&camera), step_(std::max(1.0 / 64, maxRadius / (1 << 20))) {
        const int n = static_cast<int>(std::ceil(maxRadius / step_)) + 2;
        k_.resize(n);
        cosPhi_.resize(n);
        std::vector<double> sinPhi(n);
        std::vector<uchar> valid(n);
        const Point2d pp = camera.principalPoint();
        for (int i = 0; i < n; ++i) {
            const double r = i == 0 ? 1e-6 : i * step_;
            Vec3d ray;
            valid[i] = camera.pixelToRay(Point2d(pp.x + r, pp.y), ray);
            k_[i] = valid[i] ? ray[0] / r : 0;
            sinPhi[i] = valid[i] ? ray[0] : 0;
            cosPhi_[i] = valid[i] ? ray[2] : 0;
        }
        smooth_.assign(n, 0);
        for (int i = 0; i + 1 < n; ++i)
            smooth_[i] = valid[i] && valid[i + 1] && std::abs(cosPhi_[i + 1] - cosPhi_[i]) < 3e-4 &&
                         std::abs(sinPhi[i + 1] - sinPhi[i]) < 3e-4;
    }

    //! The ray of centred pixel coordinates (x, y); false outside the model's domain.
    bool ray(double x, double y, Vec3d& out) const {
        const double r = std::sqrt(x * x + y * y);
        const double f = r / step_;
        const int i = static_cast<int>(f);
        if (i + 1 >= static_cast<int>(k_.size()) || !smooth_[i]) {
            const Point2d pp = camera_->principalPoint();
            return camera_->pixelToRay(Point2d(pp.x + x, pp.y + y), out);
        }
        const double w = f - i;
        const double k = k_[i] + w * (k_[i + 1] - k_[i]);
        out = Vec3d(k * x, camera_->mirrorSign() * k * y,
                    cosPhi_[i] + w * (cosPhi_[i + 1] - cosPhi_[i]));
        return true;
    }

  private:
    const CameraModel* camera_;
    double step_;
    std::vector<double> k_, cosPhi_;
    std::vector<uchar> smooth_;
};

}  // namespace scene_detail
}  // namespace omnilines
}  // namespace cv

#endif
