// SPDX-License-Identifier: Apache-2.0
// omnicalib rectify: perspective, cylindrical or equirectangular views of a calibrated image
// (cv::remap with the maps of computeRectificationMaps).

#include <cmath>
#include <cstdio>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/omnilines.hpp>

#include "calibration_yaml.hpp"
#include "cli_common.hpp"
#include "command_registry.hpp"
#include "output_files.hpp"

namespace omnicalib {
namespace {

struct RectifyOptions {
    std::string image;
    std::string calibration;
    std::string view = "perspective";
    std::string frame = "auto";
    std::string interpolation = "linear";
    std::string size;
    std::string output;
    double fov = 0;
    bool fovGiven = false;  // else the view's default
    double yaw = 0;
    double pitch = 0;
};

int parseInterpolation(const std::string& name) {
    if (name == "linear") return cv::INTER_LINEAR;
    if (name == "cubic") return cv::INTER_CUBIC;
    if (name == "nearest") return cv::INTER_NEAREST;
    badInput("unknown --interpolation '" + name + "' (valid: linear, cubic, nearest)");
}

//! Default output size: the input's for perspective; a 2:1 panorama of the input's height for
//! equirectangular; a 4:1 strip for cylindrical.
cv::Size defaultSize(int view, cv::Size input) {
    switch (view) {
        case cv::omnilines::RECTIFY_PERSPECTIVE:
            return input;
        case cv::omnilines::RECTIFY_CYLINDRICAL:
            return cv::Size(2 * input.height, std::max(1, input.height / 2));
        default:
            return cv::Size(2 * input.height, input.height);
    }
}

/** Moves the maps' square-pixel coordinates q of the camera to the pixels of a calibration with
    non-square pixels: pp + T (q - pp). Pixels without a ray (map value -1) stay without. */
void applyPixelTransform(const CalibrationFile& calib, cv::Mat& mapX, cv::Mat& mapY) {
    const cv::Point2d pp = calib.camera.principalPoint();
    const cv::Matx22d& t = calib.pixelTransform;
    for (int r = 0; r < mapX.rows; ++r) {
        float* mx = mapX.ptr<float>(r);
        float* my = mapY.ptr<float>(r);
        for (int c = 0; c < mapX.cols; ++c) {
            if (mx[c] == -1.f && my[c] == -1.f) continue;
            const double dx = mx[c] - pp.x, dy = my[c] - pp.y;
            mx[c] = static_cast<float>(pp.x + t(0, 0) * dx + t(0, 1) * dy);
            my[c] = static_cast<float>(pp.y + t(1, 1) * dy);
        }
    }
}

void run(const RectifyOptions& o) {
    using namespace cv::omnilines;
    int view = 0, frame = 0;
    try {
        view = rectificationViewFromName(o.view);
    } catch (const cv::Exception& e) {
        badInput("--view: " + e.err);
    }
    try {
        frame = rectificationFrameFromName(o.frame);
    } catch (const cv::Exception& e) {
        badInput("--frame: " + e.err);
    }
    const int interpolation = parseInterpolation(o.interpolation);
    const double fov = o.fovGiven ? o.fov : (view == RECTIFY_PERSPECTIVE ? 90.0 : 360.0);
    if (view == RECTIFY_PERSPECTIVE) {
        if (!(std::isfinite(fov) && fov > 0 && fov < 180))
            badInput(
                "--fov must be a finite number in (0, 180) degrees for a perspective view "
                "(got " +
                std::to_string(fov) + ")");
    } else {
        requireRange(fov, 1e-3, 360, "--fov");
    }
    requireRange(o.yaw, -360, 360, "--yaw");
    requireRange(o.pitch, -180, 180, "--pitch");
    const CalibrationFile calib = readCalibrationYaml(o.calibration);
    const cv::Mat image = readImageFile(o.image, cv::IMREAD_UNCHANGED);  // keeps colour and depth
    if (calib.imageSize.area() == 0)
        std::fprintf(stderr,
                     "omnicalib: note: '%s' does not record the size of its images; '%s' "
                     "(%dx%d) is taken to be of that camera\n",
                     o.calibration.c_str(), o.image.c_str(), image.cols, image.rows);
    else if (image.size() != calib.imageSize)
        badInput("'" + o.image + "' is " + std::to_string(image.cols) + "x" +
                 std::to_string(image.rows) + " but the calibration is for " +
                 std::to_string(calib.imageSize.width) + "x" +
                 std::to_string(calib.imageSize.height) + " images");
    const cv::Size size =
        o.size.empty() ? defaultSize(view, image.size()) : parseSize(o.size, "--size");
    requireWritable(o.output);
    const RectifiedView geometry(view, size, fov, o.yaw, o.pitch,
                                 RectifiedView::referenceRotation(calib.camera, frame));
    cv::Mat mapX, mapY, rectified;
    computeRectificationMaps(calib.camera, geometry, mapX, mapY);
    if (calib.hasPixelTransform()) applyPixelTransform(calib, mapX, mapY);
    cv::remap(image, rectified, mapX, mapY, interpolation, cv::BORDER_CONSTANT, cv::Scalar::all(0));
    OutputFiles outputs;
    outputs.writeImage(o.output, rectified);
    outputs.commit();
    std::printf("output: %s\nview: %s\nsize: [%d, %d]\nfov_deg: %.6g\nfocal_px: %.9g\n",
                o.output.c_str(), rectificationViewName(view).c_str(), size.width, size.height, fov,
                geometry.focal());
    const cv::Matx33d r = geometry.rotation();
    std::printf(
        "rotation_camera_from_view: [%.9f, %.9f, %.9f, %.9f, %.9f, %.9f, %.9f, %.9f, %.9f]\n",
        r(0, 0), r(0, 1), r(0, 2), r(1, 0), r(1, 1), r(1, 2), r(2, 0), r(2, 1), r(2, 2));
}

void setup(CLI::App& app) {
    auto o = std::make_shared<RectifyOptions>();
    CLI::App* sub = app.add_subcommand(
        "rectify", "Draw a perspective, cylindrical or equirectangular view of a calibrated image");
    sub->add_option("IMAGE", o->image, "the omnidirectional image")->required();
    sub->add_option("--calibration", o->calibration,
                    "calibration YAML (model, image_size, principal_point, r_vl, hyper_focal; "
                    "the H_c of a para calibration with its aspect ratio and skew), as "
                    "omnicalib detect or calibrate write it")
        ->required();
    sub->add_option("--view", o->view,
                    "perspective (a pinhole: straight lines stay straight), cylindrical (a "
                    "panorama whose vertical lines stay vertical) or equirectangular (longitude "
                    "and latitude)")
        ->capture_default_str();
    CLI::Option* fovOption = sub->add_option(
        "--fov", o->fov,
        "horizontal field of view in degrees: (0, 180) for perspective (default 90), "
        "up to 360 for the panoramas (default 360)");
    sub->add_option("--yaw", o->yaw, "turn the view right by this many degrees [-360, 360]");
    sub->add_option("--pitch", o->pitch, "turn the view up by this many degrees [-180, 180]");
    sub->add_option("--size", o->size,
                    "output WxH (default: the input size for perspective, 2H x H for "
                    "equirectangular, 2H x H/2 for cylindrical, H the input height)");
    sub->add_option("--frame", o->frame,
                    "what yaw = pitch = 0 looks at: forward (along the camera axis), axis-down "
                    "(horizontally, camera axis pointing down: a camera below its mirror), "
                    "axis-up (horizontally, axis pointing up), or auto (axis-down for para and "
                    "hyper, forward for the others)")
        ->capture_default_str();
    sub->add_option("--interpolation", o->interpolation, "linear, cubic or nearest")
        ->capture_default_str();
    sub->add_option("-o,--output", o->output, "output image (PNG, JPEG, TIFF, ...)")->required();
    sub->footer(
        "Pixels whose ray the camera does not see are black. The rotation printed on success\n"
        "maps view rays (x right, y down, z forward) to camera rays.");
    sub->callback([o, fovOption]() {
        o->fovGiven = fovOption->count() > 0;
        run(*o);
    });
}

const CommandRegistration registration{"rectify", &setup};

}  // namespace
}  // namespace omnicalib
