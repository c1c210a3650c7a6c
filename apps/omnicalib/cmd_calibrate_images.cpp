// SPDX-License-Identifier: Apache-2.0
// omnicalib calibrate-images: one calibration (r_vl and, unless given, the principal point)
// from several images of one camera, refined jointly over every image's line-images; images
// that disagree are rejected and listed (cv::omnilines::calibrateFromImages).
#include <sys/stat.h>

#include <cmath>
#include <cstdio>
#include <opencv2/core/utility.hpp>
#include <opencv2/omnilines/multi_image_calibration.hpp>
#include <opencv2/omnilines/principal_point.hpp>

#include "cli_common.hpp"
#include "command_registry.hpp"
#include "detect_batch.hpp"
#include "detect_choices.hpp"
#include "detection_yaml.hpp"
#include "distortion_option.hpp"
#include "hyper_focal_option.hpp"
#include "output_files.hpp"
#include "progress.hpp"

namespace omnicalib {
namespace {

using namespace cv::omnilines;

struct CalibrateImagesOptions {
    std::vector<std::string> inputs;
    std::string model;
    std::string principalPoint;
    std::string mask;
    bool invertMask = false;
    double hyperFocal = 0;
    bool hyperFocalGiven = false;
    int seed = 1;
    double rejectSigmas = 4;
    double rejectRelative = 0.03;
    int threads = 0;
    std::string output;
    std::string perImage;
    std::string distortion = "none";
};

//! One input as the output lists it.
struct InputEntry {
    std::string path;
    int slot = -1;  //!< index among the readable images, -1 if unreadable
};

bool endsWithOneOf(const std::string& path, std::initializer_list<const char*> exts) {
    for (const char* e : exts) {
        const std::string s = std::string(".") + e;
        if (path.size() > s.size() && path.compare(path.size() - s.size(), s.size(), s) == 0)
            return true;
    }
    return false;
}

/** The joint result as a detection file (the keys of `omnicalib detect`, so every command that
    reads a calibration takes it; lines: the used images' line-images in image order) plus the
    keys of doc/file-formats.md "Joint calibration". */
void writeCalibration(cv::FileStorage& fs, const MultiImageCalibration& c,
                      const PrincipalPointEstimate& pointChoice,
                      const std::vector<DetectionResult>& detections,
                      const std::vector<InputEntry>& entries, int seed) {
    DetectionResult joint;
    joint.model = c.model;
    joint.imageSize = c.imageSize;
    joint.principalPoint = c.principalPoint;
    joint.hyperFocal = c.hyperFocal;
    joint.rvl = c.rvl;
    joint.rvlMedian = c.rvlMedian;
    joint.refined = c.refined;
    const CameraModel camera = c.camera();
    joint.nativeParameter = camera.nativeParameter();
    joint.xi = camera.xi();
    for (const InputEntry& e : entries)
        if (e.slot >= 0 && c.images[e.slot].used) {
            const DetectionResult& d = detections[e.slot];
            joint.lines.insert(joint.lines.end(), d.lines.begin(), d.lines.end());
            joint.chainCount += d.chainCount;
            joint.selectedChainCount += d.selectedChainCount;
            joint.calibrationLineCount += d.calibrationLineCount;
        }
    DetectionProvenance prov;
    prov.solver = "3pt";
    prov.seed = seed;
    prov.jointResult = true;
    writeDetection(fs, joint, prov);
    fs << "images" << c.usedImages;
    fs << "input_images" << static_cast<int>(entries.size());
    fs << "joint_lines" << c.usedLines;
    fs << "r_vl_sigma" << std::max(c.rvlSigmaSpread, c.rvlSigmaCurvature);
    fs << "r_vl_sigma_spread" << c.rvlSigmaSpread;
    fs << "r_vl_sigma_curvature" << c.rvlSigmaCurvature;
    writePrincipalPointChoice(fs, pointChoice);
    fs << "principal_point_refined" << static_cast<int>(c.principalPointRefined);
    fs << "principal_point_sigma"
       << "[:" << c.principalPointSigma.x << c.principalPointSigma.y << "]";
    fs << "rms_residual" << c.rmsResidual;
    fs << "rejected"
       << "[";
    for (const InputEntry& e : entries) {
        if (e.slot >= 0 && c.images[e.slot].used) continue;
        fs << "{:"
           << "image" << e.path << "reason"
           << (e.slot < 0 ? std::string("not a readable image") : c.images[e.slot].reason) << "}";
    }
    fs << "]";
    fs << "per_image"
       << "[";
    for (const InputEntry& e : entries) {
        fs << "{:"
           << "image" << e.path;
        if (e.slot >= 0) {
            const ImageCalibrationEstimate& im = c.images[e.slot];
            fs << "r_vl" << im.rvl << "lines" << im.lines << "used" << static_cast<int>(im.used);
        } else {
            fs << "r_vl" << 0.0 << "lines" << 0 << "used" << 0;
        }
        fs << "}";
    }
    fs << "]";
}

/** The start of the joint refinement without --principal-point: estimatePrincipalPoint() in
    the first image (input order) where it finds line-images. */
PrincipalPointEstimate estimateStart(const std::vector<cv::Mat>& images,
                                     const std::vector<InputEntry>& entries, int model,
                                     const LineImageDetector::Params& dp, const cv::Mat& mask,
                                     std::string& fromImage) {
    const cv::Ptr<LineImageDetector> detector = LineImageDetector::create(dp);
    PrincipalPointEstimate first;
    for (const InputEntry& e : entries) {
        if (e.slot < 0) continue;
        DetectionResult result;
        PrincipalPointEstimate estimate;
        estimatePrincipalPoint(detector, images[e.slot], model, result, estimate, mask);
        if (fromImage.empty()) {
            first = estimate;
            fromImage = e.path;
        }
        if (result.found()) {
            fromImage = e.path;
            return estimate;
        }
    }
    return first;  // no image has line-images: the calibration fails below
}

void run(const CalibrateImagesOptions& o) {
    if (!endsWithOneOf(o.output, {"yaml", "yml", "json", "xml"}))
        badInput("-o '" + o.output + "' must end in .yaml, .yml, .json or .xml");
    requireWritable(o.output);
    const std::string perImage = folderPath(o.perImage);
    if (!perImage.empty()) {
        struct stat st;
        if (stat(perImage.c_str(), &st) == 0) {
            if (!S_ISDIR(st.st_mode)) badInput("--per-image '" + o.perImage + "' is not a folder");
        } else {
            requireWritable(perImage);
        }
    }
    const int model = parseModel(o.model, MODELS_WITH_RVL);
    const DistortionChoice distortion = parseDistortionOption(o.distortion);
    // The bound of omnicalib models: a focal beyond 1e7 px is a parabolic mirror (use para).
    if (o.hyperFocalGiven &&
        !(std::isfinite(o.hyperFocal) && o.hyperFocal > 0 && o.hyperFocal <= 1e7))
        badInput("--hyper-focal must be a number in (0, 1e7] pixels");
    // A hyper camera without its focal: f is estimated from all the images' line-images.
    const bool estimateFocal = model == MODEL_HYPER && !o.hyperFocalGiven;
    if (o.threads < 0) badInput("--threads must be >= 0");
    MultiImageCalibrationParams mp;
    mp.rejectSigmas = requireRange(o.rejectSigmas, 0.5, 100, "--reject-sigmas");
    mp.rejectRelative = requireRange(o.rejectRelative, 0, 1, "--reject-relative");
    mp.refinePrincipalPoint = o.principalPoint.empty();

    const std::vector<std::string> paths = expandInputs(o.inputs);
    if (paths.size() < 2)
        badInput("calibrate-images needs at least 2 images (" + std::to_string(paths.size()) +
                 " given); use detect for one");
    if (!perImage.empty()) {
        requireDistinctResultNames(paths);
        struct stat st;
        if (stat(perImage.c_str(), &st) == 0)
            for (const std::string& p : paths) requireWritable(perImage + "/" + resultName(p));
    }
    std::vector<InputEntry> entries;
    std::vector<cv::Mat> images;
    for (const std::string& p : paths) {
        InputEntry e;
        e.path = p;
        try {
            images.push_back(readGrayImage(p));
            e.slot = static_cast<int>(images.size()) - 1;
        } catch (const CliError&) {
            e.slot = -1;  // listed as rejected
        }
        entries.push_back(e);
    }
    if (images.empty())
        badInput("none of the " + std::to_string(paths.size()) + " inputs is a readable image");
    cv::Point2d pp;
    if (!o.principalPoint.empty()) {
        pp = parsePoint(o.principalPoint, "--principal-point");
        for (const InputEntry& e : entries) {
            if (e.slot < 0) continue;
            const cv::Mat& im = images[e.slot];
            if (pp.x < 0 || pp.y < 0 || pp.x > im.cols - 1 || pp.y > im.rows - 1)
                badInput("the principal point (" + std::to_string(pp.x) + ", " +
                         std::to_string(pp.y) + ") lies outside '" + e.path + "' (" +
                         std::to_string(im.cols) + "x" + std::to_string(im.rows) + ")");
        }
    }
    cv::Mat mask;
    if (!o.mask.empty()) {
        mask = readMaskFile(o.mask, cv::Size(), o.invertMask);
        for (const InputEntry& e : entries)
            if (e.slot >= 0 && images[e.slot].size() != mask.size())
                badInput("--mask '" + o.mask + "' is " + std::to_string(mask.cols) + "x" +
                         std::to_string(mask.rows) + ", '" + e.path + "' " +
                         std::to_string(images[e.slot].cols) + "x" +
                         std::to_string(images[e.slot].rows));
    }
    LineImageDetector::Params dp;
    dp.seed = o.seed;
    dp.maskPolarity = maskPolarityOption(o.invertMask);
    if (modelNeedsHyperFocal(model)) dp.hyperFocal = o.hyperFocal;
    if (o.threads > 0) setWorkerThreads(o.threads);
    HyperFocalFit focalFit;
    if (estimateFocal) {
        focalFit =
            estimateHyperFocalOfImages(dp, images, mask, o.principalPoint.empty() ? nullptr : &pp);
        dp.hyperFocal = focalFit.hyperFocal;
    }

    // The principal point: given, or estimated (as by detect) in the first image with
    // line-images, then refined jointly over all images.
    PrincipalPointEstimate choice;
    std::string startImage;
    if (o.principalPoint.empty()) {
        choice = estimateStart(images, entries, model, dp, mask, startImage);
        choice.start = choice.principalPoint;
        choice.startName = "estimate in " + startImage + " (" + choice.startName + ")";
        pp = choice.principalPoint;
    } else {
        choice.principalPoint = choice.start = pp;
        choice.status = PRINCIPAL_POINT_GIVEN;
    }

    MultiImageCalibration calib;
    std::vector<DetectionResult> detections;
    const auto calibrate = [&](const MultiImageCalibrationParams& params) {
        Progress progress("calibrate-images", static_cast<long>(2 * images.size()));
        try {
            calibrateFromImages(images, model, pp, dp, calib, params, &detections, mask,
                                [&](int done, int) { progress.update(done); });
        } catch (const cv::Exception& e) {
            couldNotDo("calibration failed: " + e.err);
        }
        progress.finish();
    };
    calibrate(mp);
    if (calib.found() && mp.refinePrincipalPoint) {
        // As detect: a point the line-images do not fix is not used; the start is kept.
        const double sd = std::max(calib.principalPointSigma.x, calib.principalPointSigma.y);
        const double limit = PrincipalPointParams().maxStandardDeviationPx;
        choice.standardDeviationPx = sd;
        if (std::isfinite(sd) && sd <= limit) {
            choice.status = PRINCIPAL_POINT_ESTIMATED;
            choice.reason.clear();
            choice.principalPoint = calib.principalPoint;
        } else {
            choice.status = PRINCIPAL_POINT_ILL_CONDITIONED;
            choice.reason = cv::format(
                "the joint refinement's standard deviation %.3g px exceeds %.3g px", sd, limit);
            MultiImageCalibrationParams fixed = mp;
            fixed.refinePrincipalPoint = false;
            calibrate(fixed);
        }
    }
    if (!calib.found()) {
        std::string why;
        for (const InputEntry& e : entries)
            if (e.slot >= 0 && why.empty()) why = calib.images[e.slot].reason;
        couldNotDo("no calibration from the " + std::to_string(paths.size()) +
                   " images (first reason: " + why + ")");
    }

    // The radial distortion on top of the joint ideal camera (issue 16): fitted to the used
    // images' line-images together, which carry it far better than one image's.
    DistortionFit fit;
    const double idealRvl = calib.rvl;
    if (distortion.fit) {
        std::vector<cv::Mat> used;
        std::vector<DetectionResult> usedDetections;
        std::vector<int> slots;
        for (const InputEntry& e : entries) {
            if (e.slot < 0 || !calib.images[e.slot].used) continue;
            used.push_back(images[e.slot]);
            usedDetections.push_back(detections[e.slot]);
            usedDetections.back().rvl = calib.rvl;  // the joint camera is the start
            usedDetections.back().principalPoint = calib.principalPoint;
            slots.push_back(e.slot);
        }
        std::fprintf(stderr, "calibrate-images: fitting the radial distortion to %zu images\n",
                     used.size());
        const bool refinePoint = choice.status == PRINCIPAL_POINT_ESTIMATED;
        fit = fitDistortionAndReextract(used, mask, dp, distortion, refinePoint, usedDetections);
        for (size_t i = 0; i < slots.size(); ++i) detections[slots[i]] = usedDetections[i];
        calib.rvl = fit.rvl;
        calib.rvlSigmaCurvature = fit.rvlSigma;
        calib.principalPoint = fit.principalPoint;
        if (refinePoint) {
            choice.principalPoint = fit.principalPoint;
            calib.principalPointSigma = fit.principalPointSigma;
        }
    }

    // Every output is published together, only now that the calibration succeeded.
    OutputFiles outputs;
    outputs.writeStorage(o.output, [&](cv::FileStorage& fs) {
        writeCalibration(fs, calib, choice, detections, entries, o.seed);
        if (distortion.fit) {
            if (fit.terms > 0) fs << "distortion" << fit.coefficients;
            writeDistortionFit(fs, fit, idealRvl);
        }
        if (estimateFocal) writeHyperFocalFit(fs, focalFit);
    });
    if (!perImage.empty()) {
        outputs.createFolder(perImage);
        for (const InputEntry& e : entries) {
            if (e.slot < 0 || !detections[e.slot].found()) continue;
            DetectionProvenance prov;
            prov.image = e.path;
            prov.seed = o.seed;
            prov.solver = "3pt";
            outputs.writeStorage(perImage + "/" + resultName(e.path), [&](cv::FileStorage& fs) {
                writeDetection(fs, detections[e.slot], prov);
                writePrincipalPointChoice(fs, choice);
            });
        }
    }
    outputs.commit();
    std::printf(
        "%s: r_vl %.2f px +- %.2f (spread) / %.2f (curvature), principal point %s, %d of %zu "
        "images used\n",
        o.output.c_str(), calib.rvl, calib.rvlSigmaSpread, calib.rvlSigmaCurvature,
        principalPointSummary(choice).c_str(), calib.usedImages, entries.size());
    if (estimateFocal) std::printf("%s\n", hyperFocalSummary(focalFit).c_str());
    if (distortion.fit) std::printf("%s\n", distortionSummary(fit, idealRvl).c_str());
}

void setup(CLI::App& app) {
    auto o = std::make_shared<CalibrateImagesOptions>();
    CLI::App* sub = app.add_subcommand(
        "calibrate-images",
        "One calibration (r_vl and the principal point) from several images of one camera: "
        "line-images in every image, one joint robust refinement, disagreeing images rejected");
    sub->add_option("IMAGE", o->inputs, "two or more images of one camera, or folders of them")
        ->required();
    sub->add_option("--model", o->model, modelHelp(MODELS_WITH_RVL))->required();
    sub->add_option("--principal-point", o->principalPoint,
                    "U,V in pixels, kept fixed (default: estimated as by detect in the first "
                    "image with line-images, then refined jointly over all images; "
                    "principal_point_status tells whether it is well determined)");
    sub->add_option("--mask", o->mask,
                    "the valid image area of every image (default: found automatically in each: "
                    "the lens circle or mirror rim and the camera's reflection are cut away); "
                    "which side is valid is decided from the image unless --invert-mask");
    sub->add_flag("--invert-mask", o->invertMask,
                  "the mask marks the valid area in black (zero), as the .pbm masks of the "
                  "authors' toolbox read by OpenCV do");
    CLI::Option* hyperFocal = sub->add_option(
        "--hyper-focal", o->hyperFocal,
        "the focal f of [BC Table 2], for --model hyper (default: estimated from the "
        "line-images of all the images, see hyper_focal_fit in the result)");
    sub->add_option("--seed", o->seed, "seed of the RANSAC")->capture_default_str();
    addDistortionOption(sub, o->distortion);
    sub->add_option("--reject-sigmas", o->rejectSigmas,
                    "reject an image whose own r_vl is this many robust sigmas (1.4826 MAD) ...")
        ->capture_default_str();
    sub->add_option("--reject-relative", o->rejectRelative,
                    "... and more than this share from the median of the images")
        ->capture_default_str();
    sub->add_option("--threads", o->threads, "worker threads (0: OpenCV's default)")
        ->capture_default_str();
    sub->add_option("-o,--output", o->output,
                    "the calibration (YAML: the keys of detect plus images, rejected, "
                    "r_vl_sigma..., see doc/file-formats.md)")
        ->required();
    sub->add_option("--per-image", o->perImage,
                    "also write each image's detection (second pass) as NAME.yaml in this folder");
    sub->footer(
        "Example: omnicalib calibrate-images shots/ --model equisolid -o calib.yaml\n"
        "Exit codes: 0 calibrated, 1 no calibration (no image with line-images), 2 bad input. "
        "Outputs are published together when the run succeeds; a run that fails leaves every "
        "existing file as it was.");
    sub->callback([o, hyperFocal]() {
        o->hyperFocalGiven = hyperFocal->count() > 0;
        run(*o);
    });
}

const CommandRegistration registration{"calibrate-images", &setup};

}  // namespace
}  // namespace omnicalib
