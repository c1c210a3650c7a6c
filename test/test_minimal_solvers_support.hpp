// SPDX-License-Identifier: Apache-2.0
// Helpers shared by the minimal-solver tests: noise-free samples of simulated line-images and
// the comparison of a solution with the ground truth.
#ifndef OMNILINES_TEST_MINIMAL_SOLVERS_SUPPORT_HPP
#define OMNILINES_TEST_MINIMAL_SOLVERS_SUPPORT_HPP

#include <cmath>
#include <cstdint>
#include <opencv2/omnilines.hpp>
#include <opencv2/omnilines/simulation.hpp>
#include <string>
#include <vector>

namespace omnilines_test {

//! A camera of the solver tests and the largest elevation its simulated lines reach.
struct SolverCase {
    cv::omnilines::CameraModel camera;
    double maxElevationDegrees;
};

/** Every model except perspective with r_vl of 300, 600 and 1000 px and fields of view from
    150 to 220 deg (orthographic: up to its 180 deg; hyper: up to its own limit), several hyper
    focals. */
inline std::vector<SolverCase> solverCases() {
    using namespace cv::omnilines;
    const cv::Point2d pp(640.5, 480.25);
    std::vector<SolverCase> cases;
    for (int type = 1; type < CAMERA_MODEL_COUNT; ++type) {
        for (double rvl : {300.0, 600.0, 1000.0}) {
            for (double halfFov : {75.0, 95.0, 110.0}) {
                if (type == MODEL_ORTHOGRAPHIC && halfFov > 90) halfFov = 89.5;
                if (type == MODEL_HYPER) {
                    for (double f : {150.0, 700.0, 3000.0}) {
                        const CameraModel cam(type, rvl, pp, f);
                        const double limit = cam.maxElevation() * 180 / CV_PI - 0.5;
                        cases.push_back({cam, std::min(halfFov, limit)});
                    }
                } else {
                    cases.push_back({CameraModel(type, rvl, pp), halfFov});
                }
            }
        }
    }
    return cases;
}

inline std::string describeCase(const SolverCase& c) {
    return c.camera.name() + " r_vl=" + std::to_string(c.camera.rvl()) +
           " f=" + std::to_string(c.camera.hyperFocal()) +
           " half-fov=" + std::to_string(c.maxElevationDegrees);
}

//! Noise-free simulated lines (with gradients) seen by @p c, arcs of @p arcDegrees.
inline std::vector<cv::omnilines::SyntheticLine> noiseFreeLines(const SolverCase& c, int lines,
                                                                int points, double arcDegrees,
                                                                uint64_t seed) {
    cv::omnilines::SyntheticLineParams p;
    p.lines = lines;
    p.pointsPerLine = points;
    p.arcDegrees = arcDegrees;
    p.maxElevationDegrees = c.maxElevationDegrees;
    p.minNormalZ = 0.15;  // keep away from radial line-images, which carry no calibration
    p.seed = seed;
    return cv::omnilines::simulateLineImages(c.camera, p);
}

inline cv::Point2d centred(const cv::omnilines::CameraModel& cam, const cv::Point2d& px) {
    return px - cam.principalPoint();
}

//! Angle in radians between two plane normals, up to sign.
inline double normalAngle(const cv::Vec3d& a, const cv::Vec3d& b) {
    const double c = std::abs(a.dot(b)) / (cv::norm(a) * cv::norm(b));
    const double s = cv::norm(a.cross(b)) / (cv::norm(a) * cv::norm(b));
    return std::atan2(s, c);
}

//! The solution closest to the truth: relative r_vl error and normal angle (radians).
struct SolutionError {
    double rvl = INFINITY, normal = INFINITY;
};

inline SolutionError closestSolution(const std::vector<cv::omnilines::LineImageCandidate>& sols,
                                     double rvl, const cv::Vec3d& normal) {
    SolutionError best;
    for (const auto& s : sols) {
        const double e = std::abs(s.rvl - rvl) / rvl;
        if (e < best.rvl) {
            best.rvl = e;
            best.normal = normalAngle(s.normal, normal);
        }
    }
    return best;
}

}  // namespace omnilines_test

#endif
