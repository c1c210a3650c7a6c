// SPDX-License-Identifier: Apache-2.0
// The simulation scheme of [BA §5.1] with a full H_c (r_c, f_c, s_k, c_x, c_y).
#include <cmath>

#include "opencv2/omnilines/paracatadioptric_simulation.hpp"

namespace cv {
namespace omnilines {

namespace {

void planeBasis(const Vec3d& n, Vec3d& e1, Vec3d& e2) {
    Vec3d a = Vec3d(0, 0, 1).cross(n);
    if (norm(a) < 1e-12) a = Vec3d(1, 0, 0);
    e1 = a / norm(a);
    e2 = n.cross(e1);
}

//! Half-width of the visible part of the great circle around its highest point t0.
bool visibleHalfWidth(const Vec3d& e1, const Vec3d& e2, double cosMax, double* t0, double* hw) {
    const double A = std::hypot(e1[2], e2[2]);  // z(t) = A cos(t - t0)
    *t0 = std::atan2(e2[2], e1[2]);
    if (cosMax <= -A) {
        *hw = CV_PI;
        return true;
    }
    if (cosMax >= A) return false;
    *hw = std::acos(cosMax / A);
    return true;
}

void validate(const ParacatadioptricSimulationParams& p) {
    auto bad = [](const char* what) {
        CV_Error(Error::StsBadArg, std::string("simulateParacatadioptricLines: ") + what);
    };
    if (p.lines < 1) bad("lines must be >= 1");
    if (p.pointsPerLine < 2) bad("pointsPerLine must be >= 2");
    if (!(p.fovDegrees > 0 && p.fovDegrees < 360)) bad("fovDegrees must be in (0, 360)");
    if (!(p.arcDegrees > 0 && p.arcDegrees <= 360)) bad("arcDegrees must be in (0, 360]");
    if (!(p.sigma >= 0 && std::isfinite(p.sigma))) bad("sigma must be finite and >= 0");
    if (!(p.minNormalZ >= 0 && p.minNormalZ < 1)) bad("minNormalZ must be in [0, 1)");
}

}  // namespace

std::vector<SimulatedParacatadioptricLine> simulateParacatadioptricLines(
    const ParacatadioptricIntrinsics& intr, const ParacatadioptricSimulationParams& params) {
    intr.validate();
    validate(params);
    const double cosMax = std::cos(params.fovDegrees * CV_PI / 360);
    const double arc = params.arcDegrees * CV_PI / 180;
    RNG rng(params.seed);
    std::vector<SimulatedParacatadioptricLine> out;
    int attempts = 0;
    while (static_cast<int>(out.size()) < params.lines) {
        if (++attempts > 1000 * params.lines)
            CV_Error(Error::StsBadArg,
                     "simulateParacatadioptricLines: no great circle has a visible part as long "
                     "as the arc; lower arcDegrees or raise fovDegrees");
        Vec3d n(rng.gaussian(1), rng.gaussian(1), rng.gaussian(1));
        if (norm(n) < 1e-9) continue;
        n /= norm(n);
        if (std::abs(n[2]) < params.minNormalZ) continue;
        Vec3d e1, e2;
        planeBasis(n, e1, e2);
        double t0, hw;
        if (!visibleHalfWidth(e1, e2, cosMax, &t0, &hw) || arc > 2 * hw + 1e-12) continue;
        SimulatedParacatadioptricLine line;
        line.normal = n;
        line.conic = paracatadioptricLineImage(intr, n);
        line.arcStart = t0 - hw + rng.uniform(0.0, 1.0) * (2 * hw - arc);
        bool ok = true;
        for (int i = 0; i < params.pointsPerLine && ok; ++i) {
            const double t = line.arcStart + arc * i / (params.pointsPerLine - 1);
            Point2d px;
            ok = paracatadioptricProject(intr, std::cos(t) * e1 + std::sin(t) * e2, px);
            line.truePoints.push_back(px);
        }
        if (!ok) continue;
        for (const Point2d& p : line.truePoints)
            line.points.push_back(
                p + Point2d(rng.gaussian(1) * params.sigma, rng.gaussian(1) * params.sigma));
        out.push_back(line);
    }
    return out;
}

std::vector<Point2d> paracatadioptricLineImageSamples(const ParacatadioptricIntrinsics& intr,
                                                      const Vec3d& normal, int samples,
                                                      double fovDegrees) {
    intr.validate();
    if (samples < 2) CV_Error(Error::StsBadArg, "paracatadioptricLineImageSamples: samples < 2");
    if (!(fovDegrees > 0 && fovDegrees < 360))
        CV_Error(Error::StsBadArg, "paracatadioptricLineImageSamples: fovDegrees in (0, 360)");
    const double len = norm(normal);
    if (!(len > 0) || !std::isfinite(len))
        CV_Error(Error::StsBadArg, "paracatadioptricLineImageSamples: bad normal");
    Vec3d e1, e2;
    planeBasis(normal / len, e1, e2);
    double t0, hw;
    std::vector<Point2d> out;
    if (!visibleHalfWidth(e1, e2, std::cos(fovDegrees * CV_PI / 360), &t0, &hw)) return out;
    for (int i = 0; i < samples; ++i) {
        const double t = t0 - hw + 2 * hw * i / (samples - 1);
        Point2d px;
        if (paracatadioptricProject(intr, std::cos(t) * e1 + std::sin(t) * e2, px))
            out.push_back(px);
    }
    return out;
}

}  // namespace omnilines
}  // namespace cv
