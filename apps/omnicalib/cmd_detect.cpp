// SPDX-License-Identifier: Apache-2.0
// omnicalib detect: the line-images and r_vl of one uncalibrated fisheye or catadioptric image
// [BC §5], written as YAML (doc/file-formats.md), with an optional overlay image.
#include <cmath>
#include <cstdio>
#include <fstream>
#include <opencv2/core/utility.hpp>
#include <opencv2/imgcodecs.hpp>

#include "cli_common.hpp"
#include "command_registry.hpp"
#include "detect_batch.hpp"
#include "detect_choices.hpp"
#include "detection_yaml.hpp"
#include "distorted_model_choice.hpp"
#include "distortion_option.hpp"
#include "hyper_focal_option.hpp"
#include "output_files.hpp"
#include "yaml_guard.hpp"

namespace omnicalib {
namespace {

using namespace cv::omnilines;

struct DetectOptions {
    std::string image;
    std::vector<std::string> images;  //!< IMAGE...: one image, or a batch (detect_batch.hpp)
    int jobs = 1;
    std::string shard;
    std::string model;
    std::string principalPoint;
    std::string mask;
    bool invertMask = false;
    double hyperFocal = 0;
    bool hyperFocalGiven = false;
    std::string solver = "3pt";
    int seed = 1;
    std::string params;
    int threads = 0;
    std::string output;
    std::string overlay;
    bool inlierPoints = false;
    std::string distortion = "none";
};

bool hasExtension(const std::string& path, std::initializer_list<const char*> exts) {
    const size_t slash = path.find_last_of('/');
    const size_t dot = path.find_last_of('.');
    if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return false;
    std::string ext = path.substr(dot + 1);
    for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    for (const char* e : exts)
        if (ext == e) return true;
    return false;
}

LineImageDetector::Params readParamsFile(const std::string& path) {
    // FileStorage logs its own message on a missing file: check first.
    if (!std::ifstream(path).good()) badInput("cannot open --params file '" + path + "'");
    // OpenCV 4.6's parser can loop forever or throw std:: exceptions on malformed files.
    if (!fileStorageParsesInTime(path, cv::FileStorage::READ))
        badInput("cannot parse --params file '" + path + "'");
    cv::FileStorage fs;
    try {
        fs.open(path, cv::FileStorage::READ);
    } catch (const std::exception&) {
        badInput("cannot parse --params file '" + path + "'");
    }
    if (!fs.isOpened()) badInput("cannot open --params file '" + path + "'");
    LineImageDetector::Params p;
    try {
        p.read(fs.root());
    } catch (const cv::Exception& e) {
        badInput("--params '" + path + "': " + e.err);
    }
    return p;
}

void run(const DetectOptions& o) {
    // Output paths first: they are checked before any work.
    if (!hasExtension(o.output, {"yaml", "yml", "json", "xml"}))
        badInput("-o '" + o.output + "' must end in .yaml, .yml, .json or .xml");
    if (o.output == o.image || o.output == o.mask) badInput("-o would overwrite an input file");
    requireWritable(o.output);
    if (!o.overlay.empty()) {
        if (!cv::haveImageWriter(o.overlay))
            badInput("--overlay '" + o.overlay + "' has no known image extension (.png, .jpg)");
        if (o.overlay == o.image || o.overlay == o.mask || o.overlay == o.output)
            badInput("--overlay would overwrite another file of this command");
        requireWritable(o.overlay);
    }

    const int model = parseModel(o.model, MODELS_WITH_RVL_OR_AUTO);
    const DistortionChoice distortion = parseDistortionOption(o.distortion);
    // The bound of omnicalib models: a focal beyond 1e7 px is a parabolic mirror (use para).
    if (o.hyperFocalGiven &&
        !(std::isfinite(o.hyperFocal) && o.hyperFocal > 0 && o.hyperFocal <= 1e7))
        badInput("--hyper-focal must be a number in (0, 1e7] pixels");
    // One image of a hyper camera without its focal: f is estimated from the line-images.
    // A batch (detect_batch.cpp) still needs it: one camera, one f for every image.
    const bool estimateFocal = model == MODEL_HYPER && !o.hyperFocalGiven;
    LineImageDetector::Params params;
    if (!o.params.empty()) params = readParamsFile(o.params);
    params.solver = parseSolver(o.solver);
    params.seed = o.seed;
    if (modelNeedsHyperFocal(model) || (model == kAutoModel && o.hyperFocalGiven))
        params.hyperFocal = o.hyperFocal;
    if (o.threads < 0) badInput("--threads must be >= 0");

    const cv::Mat image = readGrayImage(o.image);
    cv::Point2d pp((image.cols - 1) / 2.0, (image.rows - 1) / 2.0);
    if (!o.principalPoint.empty()) {
        pp = parsePoint(o.principalPoint, "--principal-point");
        if (pp.x < 0 || pp.y < 0 || pp.x > image.cols - 1 || pp.y > image.rows - 1)
            badInput("--principal-point " + o.principalPoint + " lies outside the " +
                     std::to_string(image.cols) + "x" + std::to_string(image.rows) + " image");
    }
    cv::Mat mask;
    if (!o.mask.empty()) mask = readMaskFile(o.mask, image.size(), o.invertMask);
    params.maskPolarity = maskPolarityOption(o.invertMask);

    if (o.threads > 0) setWorkerThreads(o.threads);
    HyperFocalFit focalFit;
    if (estimateFocal) {
        focalFit = estimateHyperFocalOfImage(params, image, mask,
                                             o.principalPoint.empty() ? nullptr : &pp);
        params.hyperFocal = focalFit.hyperFocal;
    }
    DetectionResult result;
    DetectionChoices choices;
    detectWithChoices(params, image, mask, model, o.principalPoint.empty() ? nullptr : &pp, result,
                      choices);
    const std::string note = maskPolarityNote(o.mask, o.invertMask, result.validArea.source);
    if (!note.empty()) std::fprintf(stderr, "%s\n", note.c_str());
    if (!result.found()) couldNotDo("no line-image found in '" + o.image + "'");
    const std::string unreliable = unreliableReason(result);
    if (!unreliable.empty()) couldNotDo("no reliable r_vl in '" + o.image + "': " + unreliable);

    // The radial distortion on top of the detected ideal camera (issue 16); the principal point
    // is refined with it unless it was given.
    DistortionFit fit;
    DetectionResult written = result;
    double idealRvl = result.rvl;
    DistortedModelChoice distortedChoice;
    if (distortion.fit && choices.modelSelected) {
        // --model auto with terms: every family with its own terms, compared again (issue 16).
        distortedChoice =
            chooseDistortedModel(image, mask, params, distortion, o.principalPoint.empty(),
                                 choices.selection, result, fit, written);
        if (distortedChoice.chosen < 0) couldNotDo("no candidate model found line-images");
        idealRvl = result.rvl;
    } else if (distortion.fit) {
        fit = fitDistortionAndReextract(image, mask, params, distortion, o.principalPoint.empty(),
                                        result);
        written = withFittedCamera(result, fit);
    }

    DetectionProvenance prov;
    prov.image = o.image;
    prov.solver = o.solver;
    prov.seed = o.seed;
    prov.inlierPoints = o.inlierPoints;
    // Both files are published together, and only now that the detection succeeded.
    OutputFiles outputs;
    outputs.writeStorage(o.output, [&](cv::FileStorage& fs) {
        writeDetection(fs, written, prov);
        writeDetectionChoices(fs, choices);
        if (distortion.fit) writeDistortionFit(fs, fit, idealRvl);
        writeDistortedModelChoice(fs, distortedChoice);
        if (estimateFocal) writeHyperFocalFit(fs, focalFit);
    });
    if (!o.overlay.empty()) {
        cv::Mat canvas = image.clone();
        drawDetection(canvas, written, std::max(2, image.cols / 512));
        outputs.writeImage(o.overlay, canvas);
    }
    outputs.commit();
    const CameraModel camera = written.camera();
    std::printf(
        "%s: %zu line-images, r_vl %.2f px (%s, own parameter %.2f px), principal point %s\n",
        o.output.c_str(), written.lines.size(), written.rvl, camera.name().c_str(),
        written.nativeParameter, principalPointSummary(choices.principalPoint).c_str());
    if (estimateFocal) std::printf("%s\n", hyperFocalSummary(focalFit).c_str());
    if (distortedChoice.chosen >= 0)
        std::printf("%s\n", distortedModelSummary(distortedChoice).c_str());
    if (distortion.fit) std::printf("%s\n", distortionSummary(fit, idealRvl).c_str());
}

//! Several images or a folder: one result per image in the folder -o (detect_batch.hpp).
void runBatch(const DetectOptions& o) {
    DetectBatchOptions b;
    b.inputs = o.images;
    b.outputDir = o.output;
    b.model = o.model;
    b.principalPoint = o.principalPoint;
    b.mask = o.mask;
    b.invertMask = o.invertMask;
    b.hyperFocal = o.hyperFocal;
    b.hyperFocalGiven = o.hyperFocalGiven;
    b.solver = o.solver;
    b.seed = o.seed;
    b.inlierPoints = o.inlierPoints;
    if (!o.params.empty()) b.params = readParamsFile(o.params);
    b.threads = o.threads;
    b.jobs = o.jobs;
    b.shard = o.shard;
    b.overlay = o.overlay;
    runDetectBatch(b);
}

void setup(CLI::App& app) {
    auto o = std::make_shared<DetectOptions>();
    CLI::App* sub = app.add_subcommand(
        "detect",
        "Find the line-images (images of straight 3D lines) and r_vl, the radius of the image of "
        "the vanishing line, in one uncalibrated fisheye or catadioptric image [BC §5]");
    sub->add_option("IMAGE", o->images,
                    "the image (any format OpenCV reads; used in grey); several images or a "
                    "folder run a batch: -o is then a folder (see --jobs)")
        ->required();
    CLI::Option* jobs = sub->add_option("--jobs", o->jobs,
                                        "batch: images processed in parallel (one detector each)");
    CLI::Option* shard = sub->add_option(
        "--shard", o->shard,
        "batch: I/N, process only the sorted inputs k with k mod N = I (0 <= I < N), for job "
        "arrays; the summary is then summary-I-of-N.csv");
    sub->add_option("--model", o->model, modelHelp(MODELS_WITH_RVL_OR_AUTO))->required();
    sub->add_option("--principal-point", o->principalPoint,
                    "U,V in pixels (default: estimated from the line-images, started from the "
                    "valid-area circle and the image centre; principal_point_status tells "
                    "whether it is well determined)");
    sub->add_option("--mask", o->mask,
                    "the valid image area, same size as IMAGE, non-zero = valid (default: found "
                    "automatically: the dark surround and the camera's reflection are removed)");
    sub->add_flag("--invert-mask", o->invertMask,
                  "the mask marks the valid area in black (zero), as the .pbm masks of the "
                  "authors' toolbox read by OpenCV do");
    CLI::Option* hyperFocal =
        sub->add_option("--hyper-focal", o->hyperFocal,
                        "the focal f of [BC Table 2] in pixels, for --model hyper (one image: "
                        "estimated from the line-images when not given, [BC App. B] then a "
                        "joint refinement, see hyper_focal_fit in the result; a batch needs it)");
    sub->add_option("--solver", o->solver,
                    "minimal solver of the RANSAC: 3pt (three points [BC §4.1]), 2pt (two points "
                    "and gradients, first order [BC eq 28]), 2pt2 (second order [BC eq 31])")
        ->capture_default_str();
    sub->add_option("--seed", o->seed, "seed of the RANSAC; same seed, same result")
        ->capture_default_str();
    sub->add_option("--params", o->params,
                    "detector settings (YAML map of LineImageDetector::Params fields, see "
                    "doc/detector.md); --solver, --seed and --hyper-focal override it");
    sub->add_option("--threads", o->threads, "worker threads (0: OpenCV's default)")
        ->capture_default_str();
    sub->add_option("-o,--output", o->output,
                    "the result (YAML, see doc/file-formats.md); in batch mode the output folder: "
                    "one NAME.yaml per image and summary.csv (image,r_vl,lines,status)")
        ->required();
    sub->add_option("--overlay", o->overlay,
                    "also draw the line-images, the vanishing-line circle and the principal "
                    "point over the image (PNG or JPEG)");
    sub->add_flag("--inlier-points", o->inlierPoints,
                  "store every inlier pixel of every line-image in the result");
    addDistortionOption(sub, o->distortion);
    sub->footer(
        "Example: omnicalib detect fisheye.png --model equiangular -o lines.yaml --overlay "
        "lines.png\nExit codes: 0 found, 1 no line-image found (or a file could not be "
        "written), 2 bad input. A run that fails leaves every existing file as it was; one that "
        "succeeds replaces both outputs atomically.");
    sub->callback([o, hyperFocal, jobs, shard]() {
        o->hyperFocalGiven = hyperFocal->count() > 0;
        if (isDetectBatch(o->images, jobs->count() > 0, shard->count() > 0)) {
            if (o->distortion != "none")
                badInput(
                    "--distortion fits one camera to one image here; for several images of "
                    "one camera use calibrate-images --distortion");
            return runBatch(*o);
        }
        o->image = o->images.front();
        run(*o);
    });
}

const CommandRegistration registration{"detect", &setup};

}  // namespace
}  // namespace omnicalib
