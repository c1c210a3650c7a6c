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

//! FileStorage format from the output's extension; YAML when it names none.
int storageFormat(const std::string& path) {
    const auto endsWith = [&](const char* s) {
        const std::string e(s);
        return path.size() >= e.size() && path.compare(path.size() - e.size(), e.size(), e) == 0;
    };
    if (endsWith(".json") || endsWith(".json.gz")) return cv::FileStorage::FORMAT_JSON;
    if (endsWith(".xml") || endsWith(".xml.gz")) return cv::FileStorage::FORMAT_XML;
    return cv::FileStorage::FORMAT_YAML;
}

void writeText(const std::string& path, const std::string& text) {
    writeAtomically(path, [&](const std::string& tmp) {
        std::ofstream out(tmp, std::ios::binary);
        out << text;
        out.close();
        if (!out) couldNotDo("could not write '" + path + "'");
    });
}

void writeStorage(const std::string& path, const std::function<void(cv::FileStorage&)>& body) {
    writeAtomically(path, [&](const std::string& tmp) {
        cv::FileStorage fs(tmp, cv::FileStorage::WRITE | storageFormat(path));
        if (!fs.isOpened()) couldNotDo("could not write '" + path + "'");
        body(fs);
        fs.release();
    });
}

void report(const std::string& what, double requested, double covered, double maxError, bool exact,
            const char* why) {
    std::printf("format: %s\nrequested_fov_deg: %.3f\ncovered_fov_deg: %.3f\n", what.c_str(),
                2 * requested * 180 / CV_PI, 2 * covered * 180 / CV_PI);
    std::printf("max_error_px: %.6g\nexact: %s\n", maxError, exact ? "true" : "false");
    if (covered < requested - 1e-4 * CV_PI / 180)
        std::fprintf(stderr,
                     "omnicalib: warning: %s covers %.2f of the requested %.2f degrees (%s)\n",
                     what.c_str(), 2 * covered * 180 / CV_PI, 2 * requested * 180 / CV_PI, why);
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
    const CameraModel& cam = calib.camera;
    const double imagePhi = imageMaxElevation(cam, calib.imageSize);
    const double requested =
        o.fov > 0 ? std::min(0.5 * o.fov * CV_PI / 180, cam.maxElevation()) : imagePhi;
    requireWritable(o.output);
    const bool useMei = target == TO_OMNIDIR || (target == TO_KALIBR && o.kalibrModel == "omni");
    const char* kbWhy =
        "cv::fisheye and its equidistant relatives image only rays in front of "
        "the camera, at most 89.5 degrees from the axis, or the tolerance";
    const char* meiWhy =
        "the unified model cannot follow this camera further within the "
        "tolerance";
    const std::string source = cam.name();
    try {
        if (useMei) {
            const MeiModel mei = fitMeiModel(cam, requested, o.tolerance, frame);
            if (target == TO_OMNIDIR)
                writeStorage(o.output, [&](cv::FileStorage& fs) {
                    writeOpenCVOmnidir(fs, mei, calib.imageSize, source);
                });
            else
                writeText(o.output, kalibrOmniCamchain(mei, calib.imageSize, source));
            report(target == TO_OMNIDIR ? "opencv-omnidir" : "kalibr omni-radtan", requested,
                   mei.maxElevation, mei.maxError, mei.exact, meiWhy);
        } else {
            const KannalaBrandtModel kb = fitKannalaBrandt(cam, requested, o.tolerance, frame);
            if (target == TO_FISHEYE)
                writeStorage(o.output, [&](cv::FileStorage& fs) {
                    writeOpenCVFisheye(fs, kb, calib.imageSize, source);
                });
            else if (target == TO_COLMAP)
                writeText(o.output, colmapCamerasTxt(kb, calib.imageSize, source));
            else
                writeText(o.output, kalibrEquidistantCamchain(kb, calib.imageSize, source));
            const char* name = target == TO_FISHEYE  ? "opencv-fisheye"
                               : target == TO_COLMAP ? "colmap OPENCV_FISHEYE"
                                                     : "kalibr pinhole-equi";
            report(name, requested, kb.maxElevation, kb.maxError, kb.exact, kbWhy);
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
    sub->add_option("-o,--output", o->output, "output file")->required();
    CLI::Option* fovOption =
        sub->add_option("--fov", o->fov,
                        "full field of view to cover, degrees (default: the image's, from its "
                        "corners)");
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
        "COLMAP's cx, cy are shifted by +0.5 (its top-left pixel centre is at 0.5, 0.5).");
    sub->callback([o, fovOption]() {
        o->fovGiven = fovOption->count() > 0;
        run(*o);
    });
}

const CommandRegistration registration{"export", &setup};

}  // namespace
}  // namespace omnicalib
