// SPDX-License-Identifier: Apache-2.0
// Point sets on random line-images with ground truth [BA §5.1], for any camera model.
#include "opencv2/omnilines/synthetic_lines.hpp"

#include <cmath>

#include "models/camera_models.hpp"

namespace cv {
namespace omnilines {

using models::kPi;

static void validate(const SyntheticLineParams& p) {
    if (p.lines < 1) CV_Error(Error::StsBadArg, "simulateLineImages: lines must be >= 1");
    if (p.pointsPerLine < 2)
        CV_Error(Error::StsBadArg, "simulateLineImages: pointsPerLine must be >= 2");
    if (!(p.arcDegrees > 0 && p.arcDegrees <= 360))
        CV_Error(Error::StsBadArg, "simulateLineImages: arcDegrees must be in (0, 360]");
    if (!(p.maxElevationDegrees > 0 && p.maxElevationDegrees <= 180))
        CV_Error(Error::StsBadArg, "simulateLineImages: maxElevationDegrees must be in (0, 180]");
    if (!(p.sigma >= 0 && std::isfinite(p.sigma)))
        CV_Error(Error::StsBadArg, "simulateLineImages: sigma must be finite and >= 0");
    if (!(p.gradientSigmaDegrees >= 0 && std::isfinite(p.gradientSigmaDegrees)))
        CV_Error(Error::StsBadArg,
                 "simulateLineImages: gradientSigmaDegrees must be finite and >= 0");
    if (!(p.minNormalZ >= 0 && p.minNormalZ < 1))
        CV_Error(Error::StsBadArg, "simulateLineImages: minNormalZ must be in [0, 1)");
}

std::vector<SyntheticLine> simulateLineImages(const CameraModel& camera,
                                              const SyntheticLineParams& params) {
    validate(params);
    // The visible elevation cannot exceed what the model images.
    const double phiMax =
        std::min(params.maxElevationDegrees * kPi / 180, camera.maxElevation() - 1e-9);
    const double arc = params.arcDegrees * kPi / 180;
    const double cosMax = std::cos(phiMax);
    RNG rng(params.seed);
    std::vector<SyntheticLine> out;
    out.reserve(params.lines);
    int attempts = 0;
    while (static_cast<int>(out.size()) < params.lines) {
        if (++attempts > 1000 * params.lines)
            CV_Error(Error::StsBadArg,
                     "simulateLineImages: no great circle has a visible part as long "
                     "as the requested arc; lower arcDegrees or raise maxElevationDegrees");
        // Uniform on the sphere: normalised Gaussian vector.
        Vec3d n(rng.gaussian(1), rng.gaussian(1), rng.gaussian(1));
        if (norm(n) < 1e-9) continue;
        n /= norm(n);
        if (std::abs(n[2]) < params.minNormalZ) continue;
        // Great circle p(t) = cos t e1 + sin t e2; z(t) = A cos(t - t0), A = sqrt(1 - n_z^2).
        Vec3d e1 = Vec3d(0, 0, 1).cross(n);
        if (norm(e1) < 1e-12) e1 = Vec3d(1, 0, 0);
        e1 /= norm(e1);
        const Vec3d e2 = n.cross(e1);
        const double A = std::hypot(e1[2], e2[2]);
        const double t0 = std::atan2(e2[2], e1[2]);
        double halfWidth;  // visible: z >= cosMax  <=>  |t - t0| <= halfWidth
        if (cosMax <= -A)
            halfWidth = kPi;
        else if (cosMax >= A)
            continue;
        else
            halfWidth = std::acos(cosMax / A);
        if (arc > 2 * halfWidth + 1e-12) continue;
        const double start = t0 - halfWidth + rng.uniform(0.0, 1.0) * (2 * halfWidth - arc);
        SyntheticLine line;
        line.normal = n;
        const LineImage li(camera, n);
        bool ok = true;
        for (int i = 0; i < params.pointsPerLine && ok; ++i) {
            const double t = start + arc * i / (params.pointsPerLine - 1);
            Point2d px;
            if (!camera.rayToPixel(std::cos(t) * e1 + std::sin(t) * e2, px)) {
                ok = false;
                break;
            }
            Vec2d g = li.distanceGradient(px);
            const double gn = norm(g);
            if (!(gn > 0) || !std::isfinite(gn)) {
                ok = false;
                break;
            }
            g /= gn;
            if (params.gradientSigmaDegrees > 0) {
                const double a = rng.gaussian(params.gradientSigmaDegrees * kPi / 180);
                g = Vec2d(std::cos(a) * g[0] - std::sin(a) * g[1],
                          std::sin(a) * g[0] + std::cos(a) * g[1]);
            }
            line.truePoints.push_back(px);
            line.points.push_back(
                px + Point2d(rng.gaussian(1) * params.sigma, rng.gaussian(1) * params.sigma));
            line.gradients.push_back(g);
        }
        if (ok) out.push_back(line);
    }
    return out;
}

}  // namespace omnilines
}  // namespace cv
