// SPDX-License-Identifier: Apache-2.0
// Options shared by the omnicalib simulate subcommands: the camera (model, r_vl, size,
// principal point), the rendering settings and the scene/view choice.
#ifndef OMNICALIB_CMD_SIMULATE_CAMERA_HPP
#define OMNICALIB_CMD_SIMULATE_CAMERA_HPP

#include <CLI/CLI.hpp>
#include <functional>
#include <opencv2/omnilines.hpp>
#include <opencv2/omnilines/simulation.hpp>
#include <string>

namespace omnicalib {

//! --model, --rvl, --hyper-focal, --focal, --size, --principal-point, --distortion.
struct SimCameraOptions {
    std::string model;
    double rvl = 0;
    double hyperFocal = 0;
    double focal = 0;
    std::string size = "1024x768";
    std::string principalPoint;
    std::string distortion;  //!< "d1,d2,..." (empty: the ideal model)
    CLI::Option* rvlOption = nullptr;
    CLI::Option* hyperFocalOption = nullptr;
    CLI::Option* focalOption = nullptr;
};

void addSimCameraOptions(CLI::App* sub, SimCameraOptions& o);

//! The camera and image size the options describe; CliError(EXIT_BAD_INPUT) on bad values.
struct SimCamera {
    cv::omnilines::CameraModel camera;
    cv::Size size;
};
SimCamera resolveSimCamera(const SimCameraOptions& o);

//! --view, --seed, --perturb-deg, --perturb-m, and the rendering settings.
struct SimRenderOptions {
    std::string view = "corridor";
    long long seed = 0;
    double perturbDegrees = 3;
    double perturbMetres = 0.1;
    double noise = 2;
    int supersample = 4;
    std::string sampling = "full";
    double blur = 0;
    double maxElevation = 0;
    double circle = 0;
    double distractors = 0;  //!< curved distractors per square metre (0: none)
    long long distractorSeed = 1;
    bool rimBand = false;
    double rimWidth = 0.04;  //!< fraction of the field-of-view radius
    bool reflection = false;
    double reflectionRadius = 0.15;  //!< fraction of r_vl
};

/** @p withPerturbation adds --perturb-deg/--perturb-m (single images, not sequences); the
    default of --sampling is o.sampling. */
void addSimRenderOptions(CLI::App* sub, SimRenderOptions& o, bool withPerturbation);
//! The render settings; CliError(EXIT_BAD_INPUT) on bad values.
cv::omnilines::RenderParams resolveRenderParams(const SimRenderOptions& o);
//! VIEW_CORRIDOR or VIEW_VERTICAL from "corridor" / "vertical".
int parseView(const std::string& name);
//! The corridor of --seed (0: canonical), with the curved distractors of --distractors.
cv::omnilines::Scene simulatedCorridor(const SimRenderOptions& o);
/** CliError(EXIT_BAD_INPUT) when the optics do not fit the camera: --reflection on a model that
    is not catadioptric, --rim-band without a bounded field of view. */
void checkOpticsForCamera(const cv::omnilines::CameraModel& camera,
                          const cv::omnilines::RenderParams& params);

//! Checks that a truth file name ends in .yaml, .yml, .json or .xml (cv::FileStorage formats).
void requireTruthExtension(const std::string& path, const std::string& what);
/** Writes a FileStorage file to @p tmpPath with @p body (a FileStorage map body writer);
    CliError(EXIT_FAILED) when it cannot be written. */
void writeStorage(const std::string& tmpPath, const std::function<void(cv::FileStorage&)>& body);

}  // namespace omnicalib

#endif
