// SPDX-License-Identifier: Apache-2.0
// omnicalib export: a calibration in other tools' camera models (cv::omnidir, cv::fisheye,
// Kalibr, COLMAP), fitted over the field of view the image covers.
#include <cmath>
#include <cstdio>
#include <fstream>
#include <opencv2/omnilines.hpp>

#include "calibration_yaml.hpp"
#include "cli_common.hpp"
#include "command_registry.hpp"
#include "output_files.hpp"

namespace omnicalib {
namespace {

struct ExportOptions {
    std::string calibration;
    std::string to;
    std::string output;
    std::string kalibrModel = "omni";
    std::string frame = "positive-focal";
    double fov = 0;
    bool fovGiven = false;  // else the image's field of view
    double tolerance = 0.1;
    std::string imageSize;  //!< --image-size, for a calibration that does not record it
};

enum Target { TO_OMNIDIR, TO_FISHEYE, TO_KALIBR, TO_COLMAP };

int parseTarget(const std::string& name) {
    if (name == "opencv-omnidir") return TO_OMNIDIR;
    if (name == "opencv-fisheye") return TO_FISHEYE;
    if (name == "kalibr") return TO_KALIBR;
    if (name == "colmap") return TO_COLMAP;
    badInput("unknown --to '" + name + "' (valid: opencv-omnidir, opencv-fisheye, kalibr, colmap)");
}

int parseFrame(const std::string& name) {
    if (name == "positive-focal") return cv::omnilines::EXPORT_FRAME_POSITIVE_FOCAL;
    if (name == "omnilines") return cv::omnilines::EXPORT_FRAME_OMNILINES;
    badInput("unknown --frame '" + name + "' (valid: positive-focal, omnilines)");
}

void report(const std::string& what, double requested, double covered, double maxError, bool exact,
            double droppedSkew, const char* why) {
    std::printf("format: %s\nrequested_fov_deg: %.3f\ncovered_fov_deg: %.3f\n", what.c_str(),
                2 * requested * 180 / CV_PI, 2 * covered * 180 / CV_PI);
    std::printf("max_error_px: %.6g\nexact: %s\n", maxError, exact ? "true" : "false");
    if (droppedSkew != 0) {
        std::printf("dropped_skew_px: %.6g\n", droppedSkew);
        std::fprintf(stderr,
                     "omnicalib: warning: %s cannot hold the camera's skew (%.4g px): written "
                     "without it, largest error %.3g px over the covered field of view\n",
                     what.c_str(), droppedSkew, maxError);
    }
    if (covered < requested - 1e-4 * CV_PI / 180)
        std::fprintf(stderr,
                     "omnicalib: warning: %s covers %.2f of the requested %.2f degrees (%s)\n",
                     what.c_str(), 2 * covered * 180 / CV_PI, 2 * requested * 180 / CV_PI, why);
}

/** The elevation of the rays at the image's farthest corner: imageMaxElevation() in the
    square-pixel image of the camera, whose corners are T^-1 (c - pp) from the principal point. */
double imageElevation(const CalibrationFile& calib, cv::Size size) {
    using namespace cv::omnilines;
    if (!calib.hasPixelTransform()) return imageMaxElevation(calib.camera, size);
    const cv::Point2d pp = calib.camera.principalPoint();
    const cv::Matx22d inv = calib.pixelTransform.inv();
    double phi = 0;
    for (double u : {-0.5, size.width - 0.5})
        for (double v : {-0.5, size.height - 0.5}) {
            const cv::Vec2d q = inv * cv::Vec2d(u - pp.x, v - pp.y);
            const double e = calib.camera.elevationFromRadius(cv::norm(q));
            phi = std::max(phi, std::isfinite(e) ? e : calib.camera.maxElevation());
        }
    return phi;
}

//! The image size of the export: the calibration's, or --image-size when it records none.
cv::Size exportImageSize(const CalibrationFile& calib, const ExportOptions& o) {
    if (o.imageSize.empty()) {
        if (calib.imageSize.area() == 0)
            badInput("'" + o.calibration +
                     "' does not record the size of its images (image_size: unknown); give "
                     "--image-size WxH");
        return calib.imageSize;
    }
    const cv::Size given = parseSize(o.imageSize, "--image-size");
    if (calib.imageSize.area() > 0 && given != calib.imageSize)
        badInput("--image-size " + o.imageSize + " disagrees with the " +
                 std::to_string(calib.imageSize.width) + "x" +
                 std::to_string(calib.imageSize.height) + " of '" + o.calibration + "'");
    return given;
}

void run(const ExportOptions& o) {
    using namespace cv::omnilines;
    const int target = parseTarget(o.to);
    const int frame = parseFrame(o.frame);
    if (o.kalibrModel != "omni" && o.kalibrModel != "equidistant")
        badInput("unknown --kalibr-model '" + o.kalibrModel + "' (valid: omni, equidistant)");
    if (o.fovGiven) requireRange(o.fov, 1e-3, 360, "--fov");
    requireRange(o.tolerance, 0, 1e3, "--tolerance");
    const CalibrationFile calib = readCalibrationYaml(o.calibration);
    const cv::Size imageSize = exportImageSize(calib, o);
    const CameraModel& cam = calib.camera;
    const double imagePhi = imageElevation(calib, imageSize);
    const double requested =
        o.fov > 0 ? std::min(0.5 * o.fov * CV_PI / 180, cam.maxElevation()) : imagePhi;
    requireWritable(o.output);
    const std::string lower = cv::toLowerCase(o.output);
    if (lower.size() > 3 && lower.compare(lower.size() - 3, 3, ".gz") == 0)
        badInput("-o '" + o.output + "': compressed output is not supported");
    const bool useMei = target == TO_OMNIDIR || (target == TO_KALIBR && o.kalibrModel == "omni");
    // cv::omnidir's K has a skew, cv::fisheye an alpha; Kalibr and COLMAP hold no skew.
    const bool keepSkew = target == TO_OMNIDIR || target == TO_FISHEYE;
    const char* kbWhy =
        "cv::fisheye and its equidistant relatives image only rays in front of "
        "the camera, at most 89.5 degrees from the axis, or the tolerance";
    const char* meiWhy =
        "the unified model cannot follow this camera further within the "
        "tolerance";
    const std::string source = cam.name();
    OutputFiles outputs;
    try {
        if (useMei) {
            const MeiModel mei =
                fitMeiModel(cam, requested, o.tolerance, frame, calib.pixelTransform, keepSkew);
            if (target == TO_OMNIDIR)
                outputs.writeStorage(o.output, [&](cv::FileStorage& fs) {
                    writeOpenCVOmnidir(fs, mei, imageSize, source);
                });
            else
                outputs.writeText(o.output, kalibrOmniCamchain(mei, imageSize, source));
            outputs.commit();
            report(target == TO_OMNIDIR ? "opencv-omnidir" : "kalibr omni-radtan", requested,
                   mei.maxElevation, mei.maxError, mei.exact, mei.droppedSkew, meiWhy);
        } else {
            const KannalaBrandtModel kb = fitKannalaBrandt(cam, requested, o.tolerance, frame,
                                                           calib.pixelTransform, keepSkew);
            if (target == TO_FISHEYE)
                outputs.writeStorage(o.output, [&](cv::FileStorage& fs) {
                    writeOpenCVFisheye(fs, kb, imageSize, source);
                });
            else if (target == TO_COLMAP)
                outputs.writeText(o.output, colmapCamerasTxt(kb, imageSize, source));
            else
                outputs.writeText(o.output, kalibrEquidistantCamchain(kb, imageSize, source));
            outputs.commit();
            const char* name = target == TO_FISHEYE  ? "opencv-fisheye"
                               : target == TO_COLMAP ? "colmap OPENCV_FISHEYE"
                                                     : "kalibr pinhole-equi";
            report(name, requested, kb.maxElevation, kb.maxError, kb.exact, kb.droppedSkew, kbWhy);
        }
    } catch (const cv::Exception& e) {
        couldNotDo(e.err);
    }
}

void setup(CLI::App& app) {
    auto o = std::make_shared<ExportOptions>();
    CLI::App* sub = app.add_subcommand(
        "export",
        "Write a calibration in the camera model of another tool (OpenCV, Kalibr, COLMAP)");
    sub->add_option("CALIB", o->calibration, "calibration YAML written by omnicalib")->required();
    sub->add_option("--to", o->to,
                    "opencv-omnidir (Mei unified model: xi, K, D = k1 k2 p1 p2), opencv-fisheye "
                    "(Kannala-Brandt: K, D = k1..k4), kalibr (camchain YAML), colmap "
                    "(cameras.txt, OPENCV_FISHEYE)")
        ->required();
    sub->add_option("-o,--output", o->output,
                    "output file (opencv-*: YAML, or JSON / XML by the extension)")
        ->required();
    CLI::Option* fovOption =
        sub->add_option("--fov", o->fov,
                        "full field of view to cover, degrees (default: the image's, from its "
                        "corners)");
    sub->add_option("--image-size", o->imageSize,
                    "WxH of the images, for a calibration whose image_size is unknown (calibrate "
                    "without --image-size); must agree with a known one");
    sub->add_option("--tolerance", o->tolerance,
                    "largest image error of a fitted model, pixels; the covered field of view "
                    "shrinks to keep it (0: cover everything asked)")
        ->capture_default_str();
    sub->add_option("--kalibr-model", o->kalibrModel,
                    "omni (omni-radtan, any field of view) or equidistant (pinhole-equi, rays "
                    "up to 89.5 degrees from the axis)")
        ->capture_default_str();
    sub->add_option("--frame", o->frame,
                    "positive-focal (catadioptric cameras in the mirrored frame (x, -y, z) that "
                    "other tools' calibrations use) or omnilines (the omnilines frame; fy < 0 "
                    "for catadioptric cameras)")
        ->capture_default_str();
    sub->footer(
        "The covered field of view and the largest error are printed and written into the\n"
        "output; a warning says when the covered field is smaller than requested.\n"
        "COLMAP's cx, cy are shifted by +0.5 (its top-left pixel centre is at 0.5, 0.5).\n"
        "Non-square pixels and skew (a para H_c from calibrate) go into K for opencv-omnidir "
        "(its s) and opencv-fisheye (its alpha); Kalibr and COLMAP have no skew: it is left out "
        "with a warning, and max_error_px measures what that costs (exact is then false).");
    sub->callback([o, fovOption]() {
        o->fovGiven = fovOption->count() > 0;
        run(*o);
    });
}

const CommandRegistration registration{"export", &setup};

}  // namespace
}  // namespace omnicalib
