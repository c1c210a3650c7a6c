// SPDX-License-Identifier: Apache-2.0
// What real optics add about the principal point of a render: a bright rim band just inside the
// field-of-view circle and, for catadioptric cameras, the camera's own dark reflection with a
// lighter halo (RenderParams); and the radius where the field of view ends.
#include <cmath>
#include <limits>

#include "simulation/synthetic_scene_raycast.hpp"

namespace cv {
namespace omnilines {

using namespace scene_detail;

namespace {

constexpr double kPi = 3.14159265358979323846;

//! 3 x^2 - 2 x^3 on [0, 1]: a ramp with zero slope at both ends (a soft edge).
double smoothstep(double x) {
    x = std::min(1.0, std::max(0.0, x));
    return x * x * (3 - 2 * x);
}

}  // namespace

double renderFieldOfViewRadius(const CameraModel& camera, const RenderParams& p) {
    const double maxPhi = camera.maxElevation();
    const double phi = p.maxElevationDegrees > 0 ? p.maxElevationDegrees * kPi / 180 : maxPhi;
    double r = phi >= maxPhi ? camera.maxRadius() : camera.radiusFromElevation(phi);
    if (!std::isfinite(r)) r = std::numeric_limits<double>::infinity();
    if (p.imageCircleRadius > 0) r = std::min(r, p.imageCircleRadius);
    return r;
}

namespace scene_detail {

OpticsOverlay::OpticsOverlay(const CameraModel& camera, const RenderParams& p, double fovRadius) {
    rim_ = p.rimBand;
    if (rim_) {
        if (!std::isfinite(fovRadius))
            CV_Error(Error::StsBadArg,
                     "renderSyntheticImage: the rim band needs a bounded field of view (set "
                     "maxElevationDegrees or imageCircleRadius for " +
                         camera.name() + ")");
        rimOuter_ = fovRadius;
        rimInner_ = fovRadius * (1 - p.rimBandWidth);
        rimFull_ = rimInner_ + p.rimBandSoftness * p.rimBandWidth * fovRadius;
        rimLevel_ = p.rimBandIntensity;
    }
    reflection_ = p.reflection;
    if (reflection_) {
        disc_ = p.reflectionRadius * camera.rvl();
        halo_ = p.haloWidth > 0;
        haloOuter_ = disc_ * (1 + p.haloWidth);
        haloFade_ = disc_ * (1 + 0.5 * p.haloWidth);
        discLevel_ = p.reflectionIntensity;
        haloLevel_ = p.haloIntensity;
    }
}

double OpticsOverlay::rimWeight(double r) const {
    if (!rim_ || r <= rimInner_) return 0;
    if (r >= rimFull_) return 1;
    return smoothstep((r - rimInner_) / (rimFull_ - rimInner_));
}

double OpticsOverlay::reflectionWeight(double r, double& level) const {
    level = discLevel_;
    if (!reflection_) return 0;
    const double e = kDiscEdge;
    const double edge = smoothstep((r - (disc_ - e)) / (2 * e));  // 0 inside, 1 outside the disc
    if (!halo_) return 1 - edge;
    level = discLevel_ + (haloLevel_ - discLevel_) * edge;
    if (r <= haloFade_) return 1;
    return 1 - smoothstep((r - haloFade_) / (haloOuter_ - haloFade_));
}

double OpticsOverlay::apply(double scene, double r) const {
    double level;
    const double wr = reflectionWeight(r, level);
    double g = scene * (1 - wr) + level * wr;
    const double wm = rimWeight(r);
    return g * (1 - wm) + rimLevel_ * wm;
}

double OpticsOverlay::weight(double r) const {
    double level;
    return 1 - (1 - reflectionWeight(r, level)) * (1 - rimWeight(r));
}

std::vector<OpticsOverlay::Edge> OpticsOverlay::edges() const {
    std::vector<Edge> out;
    if (rim_) out.push_back({"rim", 0.5 * (rimInner_ + rimFull_)});
    if (reflection_) {
        out.push_back({"reflection", disc_});
        if (halo_) out.push_back({"halo", 0.5 * (haloFade_ + haloOuter_)});
    }
    return out;
}

}  // namespace scene_detail
}  // namespace omnilines
}  // namespace cv
