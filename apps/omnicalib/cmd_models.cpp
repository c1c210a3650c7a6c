// SPDX-License-Identifier: Apache-2.0
// omnicalib models: the camera models, and conversions between r_vl and each model's own
// parameters (with the field of view a given image radius covers).
#include <cmath>
#include <cstdio>
#include <opencv2/omnilines.hpp>

#include "cli_common.hpp"
#include "command_registry.hpp"

namespace omnicalib {
namespace {

struct ModelsOptions {
    std::string model;
    double rvl = 0;
    double native = 0;
    double hyperFocal = 0;
    double radius = 0;
};

void run(const ModelsOptions& o) {
    using namespace cv::omnilines;
    if (o.model.empty()) {
        std::printf("Camera models (names as --model takes them):\n");
        for (int t = 0; t < cameraModelCount(); ++t)
            std::printf("  %-14s %s\n", cameraModelName(t).c_str(),
                        cameraModelDescription(t).c_str());
        std::printf(
            "\nEvery model but perspective is parameterised by r_vl, the radius in pixels of the\n"
            "image of the vanishing line (the rays at 90 degrees from the axis).\n"
            "Convert with: omnicalib models --model NAME --rvl R  (or --native F)\n");
        // The aliases, e.g. equidistant: the name of cv::fisheye, Kalibr and COLMAP for r = f phi.
        for (int t = 0; t < cameraModelCount(); ++t)
            for (const std::string& a : cameraModelAliases(t))
                std::printf("%s is %s.\n", a.c_str(), cameraModelName(t).c_str());
        return;
    }
    const int type = parseModel(o.model);
    if ((o.rvl > 0) == (o.native > 0)) badInput("give exactly one of --rvl and --native");
    const bool hasRvl = cameraModelHasRvl(type), needsFocal = cameraModelNeedsHyperFocal(type);
    const std::string name = cameraModelName(type);
    if (needsFocal && !(o.hyperFocal > 0))
        badInput("the " + name + " model needs --hyper-focal F > 0");
    CameraModel cam;
    try {
        if (!hasRvl) {
            if (o.rvl > 0) badInput("a " + name + " camera has no finite r_vl: give --native F");
            cam = CameraModel::fromNativeParameter(type, o.native, cv::Point2d(0, 0));
        } else if (o.rvl > 0) {
            cam = CameraModel(type, o.rvl, cv::Point2d(0, 0), o.hyperFocal);
        } else if (needsFocal) {
            badInput("for " + name +
                     " give --rvl and --hyper-focal (its own parameters are f and xi)");
        } else {
            cam = CameraModel::fromNativeParameter(type, o.native, cv::Point2d(0, 0));
        }
    } catch (const cv::Exception& e) {
        badInput(e.err);
    }
    std::printf("model: %s\n", cam.name().c_str());
    if (hasRvl) std::printf("r_vl: %.6f\n", cam.rvl());
    std::printf("own_parameter: %.6f\n", cam.nativeParameter());
    if (needsFocal) std::printf("hyper_focal: %.6f\nxi: %.9f\n", cam.hyperFocal(), cam.xi());
    if (std::isfinite(cam.K1())) std::printf("K1: %.9f\nK2: %.9f\n", cam.K1(), cam.K2());
    std::printf("max_field_of_view_deg: %.3f\n", 2 * cam.maxElevation() * 180 / CV_PI);
    if (o.radius > 0) {
        const double phi = cam.elevationFromRadius(o.radius);
        if (std::isfinite(phi))
            std::printf("field_of_view_at_radius_deg: %.3f\n", 2 * phi * 180 / CV_PI);
        else
            std::printf("field_of_view_at_radius_deg: outside the model's domain\n");
    }
}

void setup(CLI::App& app) {
    auto opts = std::make_shared<ModelsOptions>();
    CLI::App* sub = app.add_subcommand("models",
                                       "List the camera models, or convert between r_vl and a "
                                       "model's own parameters");
    sub->add_option("--model", opts->model, "a model name (omit to list them all)");
    sub->add_option("--rvl", opts->rvl, "radius of the vanishing-line image, pixels");
    sub->add_option("--native", opts->native, "the model's own parameter (f of its formula)");
    sub->add_option("--hyper-focal", opts->hyperFocal, "hyper only: the focal f of [BC Table 2]");
    sub->add_option("--radius", opts->radius,
                    "also print the field of view of an image circle of this radius");
    sub->callback([opts]() {
        requireRange(opts->rvl, 0, 1e7, "--rvl");
        requireRange(opts->native, 0, 1e7, "--native");
        requireRange(opts->hyperFocal, 0, 1e7, "--hyper-focal");
        requireRange(opts->radius, 0, 1e7, "--radius");
        run(*opts);
    });
}

const CommandRegistration registration{"models", &setup};

}  // namespace
}  // namespace omnicalib
