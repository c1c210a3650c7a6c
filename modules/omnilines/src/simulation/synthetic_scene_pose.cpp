// SPDX-License-Identifier: Apache-2.0
// CameraPose: the preset views of the synthetic corridor, the random perturbation of
// [BC §6.1] and the moving-camera trajectory of the video sequences.
#include <cmath>

#include "opencv2/omnilines/synthetic_scene.hpp"

namespace cv {
namespace omnilines {

namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

//! Rotation by the vector w (axis w / |w|, angle |w|): Rodrigues' formula.
Matx33d rotationFromVector(const Vec3d& w) {
    const double angle = norm(w);
    if (angle < 1e-15) return Matx33d::eye();
    const Vec3d k = w / angle;
    const Matx33d K(0, -k[2], k[1], k[2], 0, -k[0], -k[1], k[0], 0);
    return Matx33d::eye() + std::sin(angle) * K + (1 - std::cos(angle)) * (K * K);
}

//! A position inside the scene, at least @p margin from its faces.
Vec3d clampInside(const Scene& scene, const Vec3d& p, double margin) {
    const Point3d lo = scene.boxMin(), hi = scene.boxMax();
    const auto clamp = [&](double v, double a, double b) {
        const double m = std::min(margin, 0.25 * (b - a));
        return std::min(std::max(v, a + m), b - m);
    };
    return Vec3d(clamp(p[0], lo.x, hi.x), clamp(p[1], lo.y, hi.y), clamp(p[2], lo.z, hi.z));
}

Vec3d presetPosition(const Scene& scene, double alongFraction, double height, const char* who) {
    if (scene.faces().size() != 6) CV_Error(Error::StsBadArg, std::string(who) + ": empty scene");
    if (!(std::isfinite(alongFraction) && std::isfinite(height)))
        CV_Error(Error::StsBadArg, std::string(who) + ": the placement must be finite");
    const Point3d lo = scene.boxMin(), hi = scene.boxMax();
    const Vec3d p(0.5 * (lo.x + hi.x), lo.y + alongFraction * (hi.y - lo.y), lo.z + height);
    if (!scene.contains(Point3d(p[0], p[1], p[2])))
        CV_Error(Error::StsBadArg, std::string(who) + ": the viewpoint is outside the scene");
    return p;
}

}  // namespace

Vec3d CameraPose::toCamera(const Vec3d& worldPoint) const {
    return rotation.t() * (worldPoint - position);
}

Vec3d CameraPose::directionToWorld(const Vec3d& cameraDirection) const {
    return rotation * cameraDirection;
}

CameraPose CameraPose::alongCorridor(const Scene& scene, double alongFraction,
                                     double heightMetres) {
    // Columns: camera x = world +x, camera y (down) = world -z, camera z = world +y.
    const Matx33d R(1, 0, 0, 0, 0, 1, 0, -1, 0);
    return CameraPose(R, presetPosition(scene, alongFraction, heightMetres, "alongCorridor"));
}

CameraPose CameraPose::vertical(const Scene& scene, double alongFraction, double heightMetres,
                                bool up) {
    // Up: camera z = world +z, x = world +x, y = z x x = world +y. Down: z = -z, x = +x, y = -y.
    const Matx33d R =
        up ? Matx33d(1, 0, 0, 0, 1, 0, 0, 0, 1) : Matx33d(1, 0, 0, 0, -1, 0, 0, 0, -1);
    return CameraPose(R, presetPosition(scene, alongFraction, heightMetres, "vertical"));
}

CameraPose CameraPose::perturbed(const Scene& scene, double rotationSigmaDegrees,
                                 double positionSigma, uint64 seed) const {
    if (!(std::isfinite(rotationSigmaDegrees) && rotationSigmaDegrees >= 0 &&
          std::isfinite(positionSigma) && positionSigma >= 0))
        CV_Error(Error::StsBadArg, "CameraPose::perturbed: the sigmas must be finite and >= 0");
    RNG rng(seed ? seed : 1);
    const auto draw = [&](double sigma) {
        const double g = rng.gaussian(1.0);
        return sigma * std::max(-2.5, std::min(2.5, g));
    };
    Vec3d w, d;
    for (int k = 0; k < 3; ++k) w[k] = draw(rotationSigmaDegrees * kDeg);
    for (int k = 0; k < 3; ++k) d[k] = draw(positionSigma);
    return CameraPose(rotation * rotationFromVector(w), clampInside(scene, position + d, 0.1));
}

CameraPose presetPose(const Scene& scene, int view) {
    switch (view) {
        case VIEW_CORRIDOR:
            return CameraPose::alongCorridor(scene);
        case VIEW_VERTICAL:
            return CameraPose::vertical(scene);
        default:
            CV_Error_(Error::StsBadArg, ("presetPose: unknown view %d", view));
    }
}

std::vector<CameraPose> corridorTrajectory(const Scene& scene, const CameraPose& start, int frames,
                                           const CorridorMotion& m) {
    if (frames < 1) CV_Error(Error::StsBadArg, "corridorTrajectory: frames must be >= 1");
    const double v[] = {m.stepMetres, m.yawDegrees, m.pitchDegrees, m.rollDegrees,
                        m.swayMetres, m.bobMetres,  m.periodFrames};
    for (double x : v)
        if (!std::isfinite(x))
            CV_Error(Error::StsBadArg, "corridorTrajectory: the motion settings must be finite");
    if (!(m.periodFrames > 0))
        CV_Error(Error::StsBadArg, "corridorTrajectory: periodFrames must be > 0");
    if (!scene.contains(Point3d(start.position[0], start.position[1], start.position[2])))
        CV_Error(Error::StsBadArg, "corridorTrajectory: the start is outside the scene");
    RNG rng(m.seed ? m.seed : 1);
    const double twoPi = 2 * 3.14159265358979323846;
    double phase[5];
    for (double& ph : phase) ph = rng.uniform(0.0, twoPi);
    // Incommensurate frequency ratios so that the motion does not look periodic.
    const double ratio[5] = {1.0, 1.37, 0.71, 0.53, 2.0};
    const double endY = scene.boxMax().y - 0.5;
    std::vector<CameraPose> poses;
    for (int i = 0; i < frames; ++i) {
        const auto wave = [&](int k) {
            return std::sin(twoPi * ratio[k] * i / m.periodFrames + phase[k]);
        };
        // Rotations about the camera axes: pitch x, yaw y, roll z (small angles).
        const Vec3d w(m.pitchDegrees * kDeg * wave(1), m.yawDegrees * kDeg * wave(0),
                      m.rollDegrees * kDeg * wave(2));
        Vec3d p = start.position;
        p[1] = std::min(p[1] + m.stepMetres * i, std::max(endY, start.position[1]));
        p[0] += m.swayMetres * wave(3);
        p[2] += m.bobMetres * wave(4);
        poses.emplace_back(start.rotation * rotationFromVector(w), clampInside(scene, p, 0.1));
    }
    return poses;
}

}  // namespace omnilines
}  // namespace cv
