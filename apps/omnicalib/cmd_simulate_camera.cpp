// SPDX-License-Identifier: Apache-2.0
// Options shared by the omnicalib simulate subcommands (see cmd_simulate_camera.hpp).
#include "cmd_simulate_camera.hpp"

#include <cmath>
#include <fstream>

#include "cli_common.hpp"
#include "storage_document.hpp"

namespace omnicalib {

using namespace cv::omnilines;

void addSimCameraOptions(CLI::App* sub, SimCameraOptions& o) {
    sub->add_option("--model", o.model, modelHelp(MODELS_ALL))->required();
    o.rvl = 0;
    o.rvlOption = sub->add_option(
        "--rvl", o.rvl,
        "radius of the vanishing-line image, pixels (default: 0.7 of the half-diagonal)");
    o.hyperFocalOption = sub->add_option(
        "--hyper-focal", o.hyperFocal,
        "hyper only: the focal f of [BC Table 2], pixels (default: f = r_vl, xi = 0.707)");
    o.focalOption = sub->add_option(
        "--focal", o.focal,
        "perspective only: the focal length, pixels (default: 0.5 of the half-diagonal)");
    sub->add_option("--size", o.size, "image size WxH")->capture_default_str();
    sub->add_option("--principal-point", o.principalPoint,
                    "principal point U,V in pixels (default: the image centre W/2,H/2)");
    sub->add_option(
        "--distortion", o.distortion,
        "radial distortion terms D1,D2,... (at most 3) on top of the model: the pixel "
        "at radius r sees what the ideal model sees at r (1 + sum Di (t^(2i+2) - t^2)), "
        "t = r/r_vl, doc/derivations/radial-distortion.md (default: none)");
}

SimCamera resolveSimCamera(const SimCameraOptions& o) {
    SimCamera s;
    const int type = parseModel(o.model);
    s.size = parseSize(o.size, "--size");
    const double halfDiagonal = 0.5 * std::hypot(s.size.width, s.size.height);
    cv::Point2d pp(s.size.width / 2.0, s.size.height / 2.0);
    if (!o.principalPoint.empty()) {
        pp = parsePoint(o.principalPoint, "--principal-point");
        if (pp.x < 0 || pp.y < 0 || pp.x > s.size.width - 1 || pp.y > s.size.height - 1)
            badInput("--principal-point must be inside the image (0..W-1, 0..H-1), got '" +
                     o.principalPoint + "'");
    }
    const bool haveRvl = o.rvlOption && o.rvlOption->count() > 0;
    const bool haveHyper = o.hyperFocalOption && o.hyperFocalOption->count() > 0;
    const bool haveFocal = o.focalOption && o.focalOption->count() > 0;
    if (haveRvl && !(std::isfinite(o.rvl) && o.rvl > 0 && o.rvl <= 1e6))
        badInput("--rvl must be a finite number in (0, 1e6] pixels");
    const bool hasRvl = cameraModelHasRvl(type), needsFocal = cameraModelNeedsHyperFocal(type);
    if (haveHyper && !needsFocal) badInput("--hyper-focal is only for the hyper model");
    if (haveHyper && !(std::isfinite(o.hyperFocal) && o.hyperFocal > 0 && o.hyperFocal <= 1e6))
        badInput("--hyper-focal must be a finite number in (0, 1e6] pixels");
    if (haveFocal && hasRvl)
        badInput("--focal is only for the perspective model (the others take --rvl)");
    if (haveFocal && !(std::isfinite(o.focal) && o.focal > 0 && o.focal <= 1e6))
        badInput("--focal must be a finite number in (0, 1e6] pixels");
    if (!hasRvl) {
        if (haveRvl) badInput("a perspective camera has no finite r_vl: give --focal F");
        if (!o.distortion.empty())
            badInput("--distortion keeps the circle r = r_vl, which a perspective camera has not");
        s.camera =
            CameraModel::fromNativeParameter(type, haveFocal ? o.focal : 0.5 * halfDiagonal, pp);
        return s;
    }
    const double rvl = haveRvl ? o.rvl : 0.7 * halfDiagonal;
    s.camera = CameraModel(type, rvl, pp, needsFocal ? (haveHyper ? o.hyperFocal : rvl) : 0);
    if (!o.distortion.empty()) {
        try {
            s.camera = s.camera.withDistortion(parseNumberList(o.distortion, "--distortion"));
        } catch (const cv::Exception& e) {
            badInput("--distortion: " + e.err);
        }
    }
    return s;
}

void addSimRenderOptions(CLI::App* sub, SimRenderOptions& o, bool withPerturbation) {
    sub->add_option("--view", o.view, "corridor: camera axis along the corridor; vertical: axis up")
        ->capture_default_str()
        ->check(CLI::IsMember({"corridor", "vertical"}));
    sub->add_option("--seed", o.seed,
                    withPerturbation
                        ? "0: the canonical corridor and view; N > 0 varies the corridor, "
                          "perturbs the pose and seeds the noise"
                        : "0: the canonical corridor; N > 0 varies the corridor and seeds the "
                          "motion and the noise")
        ->capture_default_str();
    if (withPerturbation) {
        sub->add_option("--perturb-deg", o.perturbDegrees,
                        "with --seed > 0: rotation sigma per axis, degrees")
            ->capture_default_str();
        sub->add_option("--perturb-m", o.perturbMetres,
                        "with --seed > 0: position sigma per axis, metres")
            ->capture_default_str();
    }
    sub->add_option("--noise", o.noise, "Gaussian noise sigma, grey levels")->capture_default_str();
    sub->add_option("--supersample", o.supersample, "K x K rays per pixel (1..16)")
        ->capture_default_str();
    sub->add_option("--sampling", o.sampling,
                    "full: supersample every pixel; adaptive: only pixels that see an edge "
                    "(about 8x faster, misses details thinner than a pixel)")
        ->check(CLI::IsMember({"full", "adaptive"}))
        ->capture_default_str();
    sub->add_option("--blur", o.blur, "Gaussian blur sigma before the noise, pixels")
        ->capture_default_str();
    sub->add_option("--max-elevation", o.maxElevation,
                    "black beyond this angle from the axis, degrees (default: the model's limit)");
    sub->add_option("--circle", o.circle,
                    "black beyond this radius from the principal point, pixels (default: none)");
    sub->add_option("--distractors", o.distractors,
                    "curved distractors per square metre of wall, floor and ceiling: filled "
                    "circles and ellipses of many sizes and contrasts, and cables (12 %); 0: none, "
                    "0.5 is a busy corridor")
        ->capture_default_str();
    sub->add_option("--distractor-seed", o.distractorSeed, "seed of the distractors")
        ->capture_default_str();
    sub->add_flag(
        "--rim-band", o.rimBand,
        "a bright ring (grey 235) just inside the field-of-view circle, with a soft inner "
        "edge");
    sub->add_option("--rim-width", o.rimWidth,
                    "width of the rim band, fraction of the field-of-view radius")
        ->capture_default_str();
    sub->add_flag("--reflection", o.reflection,
                  "para and hyper: the camera's own dark reflection (grey 30) about the principal "
                  "point, with a lighter halo (grey 190, 0.4 of its radius wide)");
    sub->add_option("--reflection-radius", o.reflectionRadius,
                    "radius of the reflection, fraction of r_vl")
        ->capture_default_str();
}

RenderParams resolveRenderParams(const SimRenderOptions& o) {
    if (o.seed < 0) badInput("--seed must be >= 0");
    requireRange(o.perturbDegrees, 0, 45, "--perturb-deg");
    requireRange(o.perturbMetres, 0, 10, "--perturb-m");
    requireRange(o.noise, 0, 255, "--noise");
    requireRange(o.supersample, 1, 16, "--supersample");
    requireRange(o.blur, 0, 50, "--blur");
    requireRange(o.maxElevation, 0, 180, "--max-elevation");
    requireRange(o.circle, 0, 1e6, "--circle");
    requireRange(o.distractors, 0, 100, "--distractors");
    if (o.distractorSeed < 0) badInput("--distractor-seed must be >= 0");
    if (!(std::isfinite(o.rimWidth) && o.rimWidth > 0 && o.rimWidth <= 1))
        badInput("--rim-width must be in (0, 1]");
    if (!(std::isfinite(o.reflectionRadius) && o.reflectionRadius > 0 && o.reflectionRadius <= 10))
        badInput("--reflection-radius must be in (0, 10]");
    RenderParams p;
    p.supersampling = o.supersample;
    p.adaptive = o.sampling == "adaptive";
    p.noiseSigma = o.noise;
    p.blurSigma = o.blur;
    p.maxElevationDegrees = o.maxElevation;
    p.imageCircleRadius = o.circle;
    p.noiseSeed = o.seed > 0 ? static_cast<uint64>(o.seed) : 1;
    p.rimBand = o.rimBand;
    p.rimBandWidth = o.rimWidth;
    p.reflection = o.reflection;
    p.reflectionRadius = o.reflectionRadius;
    return p;
}

//! The names of the catadioptric models of the registry, comma separated.
static std::string catadioptricModelNames() {
    std::string names;
    for (int m = 0; m < cv::omnilines::cameraModelCount(); ++m) {
        if (!cv::omnilines::cameraModelHasRvl(m)) continue;
        const double focal = cv::omnilines::cameraModelNeedsHyperFocal(m) ? 1000 : 0;
        if (!CameraModel(m, 100, cv::Point2d(0, 0), focal).isCatadioptric()) continue;
        names += (names.empty() ? "" : ", ") + cv::omnilines::cameraModelName(m);
    }
    return names;
}

void checkOpticsForCamera(const CameraModel& camera, const RenderParams& p) {
    if (p.reflection && !camera.isCatadioptric())
        badInput("--reflection is for catadioptric models (" + catadioptricModelNames() +
                 "), not " + camera.name());
    if (p.rimBand && !std::isfinite(renderFieldOfViewRadius(camera, p)))
        badInput("--rim-band needs a bounded field of view: give --max-elevation or --circle for " +
                 camera.name());
}

int parseView(const std::string& name) {
    if (name == "corridor") return VIEW_CORRIDOR;
    if (name == "vertical") return VIEW_VERTICAL;
    badInput("--view must be corridor or vertical (got '" + name + "')");
}

Scene simulatedCorridor(const SimRenderOptions& o) {
    CorridorParams c;
    c.seed = static_cast<uint64>(o.seed);
    Scene scene = Scene::corridor(c);
    if (o.distractors > 0) {
        CurvedDistractorParams d;
        d.density = o.distractors;
        d.seed = static_cast<uint64>(o.distractorSeed);
        scene.addCurvedDistractors(d);
    }
    return scene;
}

void requireTruthExtension(const std::string& path, const std::string& what) {
    for (const char* ext : {".yaml", ".yml", ".json", ".xml"}) {
        const std::string e(ext);
        if (path.size() > e.size() && path.compare(path.size() - e.size(), e.size(), e) == 0)
            return;
    }
    badInput(what + " must end in .yaml, .yml, .json or .xml (got '" + path + "')");
}

void writeStorage(const std::string& tmpPath, const std::function<void(cv::FileStorage&)>& body) {
    // storageDocument(): the format from the name (tmpPath keeps its extension), portable text.
    const std::string text = storageDocument(storageFormatFor(tmpPath), body);
    std::ofstream out(tmpPath, std::ios::binary);
    out << text;
    out.close();
    if (!out) couldNotDo("could not write '" + tmpPath + "'");
}

}  // namespace omnicalib
