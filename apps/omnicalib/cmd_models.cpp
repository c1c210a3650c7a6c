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

const char* describeModel(int type) {
    switch (type) {
        case cv::omnilines::MODEL_PERSPECTIVE:
            return "r = f tan(phi)            own parameter: f";
        case cv::omnilines::MODEL_PARA:
            return "parabolic mirror          own parameter: f p = r_vl / 2";
        case cv::omnilines::MODEL_HYPER:
            return "hyperbolic mirror         needs --hyper-focal f; xi = cos(chi)";
        case cv::omnilines::MODEL_EQUIANGULAR:
            return "r = f phi                 own parameter: f = 2 r_vl / pi";
        case cv::omnilines::MODEL_STEREOGRAPHIC:
            return "r = 2 f tan(phi/2)        own parameter: f = r_vl / 2";
        case cv::omnilines::MODEL_ORTHOGRAPHIC:
            return "r = f sin(phi)            own parameter: f = r_vl";
        case cv::omnilines::MODEL_EQUISOLID:
            return "r = 2 f sin(phi/2)        own parameter: f = r_vl / sqrt(2)";
        default:
            return "";
    }
}

void run(const ModelsOptions& o) {
    using namespace cv::omnilines;
    if (o.model.empty()) {
        std::printf("Camera models (names as --model takes them):\n");
        for (int t = 0; t < CAMERA_MODEL_COUNT; ++t)
            std::printf("  %-14s %s\n", cameraModelName(t).c_str(), describeModel(t));
        std::printf(
            "\nEvery model but perspective is parameterised by r_vl, the radius in pixels of the\n"
            "image of the vanishing line (the rays at 90 degrees from the axis).\n"
            "Convert with: omnicalib models --model NAME --rvl R  (or --native F)\n"
            "equidistant (the name of cv::fisheye, Kalibr and COLMAP for r = f phi) is "
            "equiangular.\n");
        return;
    }
    const int type = parseModel(o.model);
    if ((o.rvl > 0) == (o.native > 0)) badInput("give exactly one of --rvl and --native");
    if (type == MODEL_HYPER && !(o.hyperFocal > 0))
        badInput("the hyper model needs --hyper-focal F > 0");
    CameraModel cam;
    try {
        if (type == MODEL_PERSPECTIVE) {
            if (o.rvl > 0) badInput("a perspective camera has no finite r_vl: give --native F");
            cam = CameraModel::perspective(o.native, cv::Point2d(0, 0));
        } else if (o.rvl > 0) {
            cam = CameraModel(type, o.rvl, cv::Point2d(0, 0), o.hyperFocal);
        } else if (type == MODEL_HYPER) {
            badInput("for hyper give --rvl and --hyper-focal (its own parameters are f and xi)");
        } else {
            cam = CameraModel::fromNativeParameter(type, o.native, cv::Point2d(0, 0));
        }
    } catch (const cv::Exception& e) {
        badInput(e.err);
    }
    std::printf("model: %s\n", cam.name().c_str());
    if (type != MODEL_PERSPECTIVE) std::printf("r_vl: %.6f\n", cam.rvl());
    std::printf("own_parameter: %.6f\n", cam.nativeParameter());
    if (type == MODEL_HYPER)
        std::printf("hyper_focal: %.6f\nxi: %.9f\n", cam.hyperFocal(), cam.xi());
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
