// SPDX-License-Identifier: Apache-2.0
// omnicalib simulate render: one rendered image of the synthetic corridor for any camera model,
// with its ground truth (model, r_vl, principal point, pose and every visible 3D line).
#include <cstdio>
#include <opencv2/imgcodecs.hpp>

#include "cli_common.hpp"
#include "cmd_simulate_camera.hpp"
#include "command_registry.hpp"

namespace omnicalib {
namespace {

using namespace cv::omnilines;

struct RenderOptions {
    SimCameraOptions camera;
    SimRenderOptions render;
    std::string output;
    std::string truth;
};

void run(const RenderOptions& o) {
    const SimCamera sc = resolveSimCamera(o.camera);
    const RenderParams params = resolveRenderParams(o.render);
    const int view = parseView(o.render.view);
    checkOpticsForCamera(sc.camera, params);
    if (!o.truth.empty()) requireTruthExtension(o.truth, "--truth");
    requireWritable(o.output);
    if (!o.truth.empty()) requireWritable(o.truth);
    if (!o.truth.empty() && o.truth == o.output) badInput("--truth and -o name the same file");

    const Scene scene = simulatedCorridor(o.render);
    CameraPose pose = presetPose(scene, view);
    if (o.render.seed > 0)
        pose = pose.perturbed(scene, o.render.perturbDegrees, o.render.perturbMetres,
                              static_cast<uint64>(o.render.seed));
    const SyntheticImage img = renderSyntheticImage(sc.camera, sc.size, scene, pose, params);

    // Both files go to temporaries first and are published together.
    const std::string tmpImage = temporaryPathFor(o.output);
    const std::string tmpTruth = o.truth.empty() ? "" : temporaryPathFor(o.truth);
    try {
        bool ok = false;
        try {
            ok = cv::imwrite(tmpImage, img.image);
        } catch (const cv::Exception&) {
            ok = false;
        }
        if (!ok)
            badInput("cannot write image '" + o.output +
                     "' (unknown image extension or write error)");
        if (!tmpTruth.empty())
            writeStorage(tmpTruth, [&](cv::FileStorage& fs) { writeSyntheticTruth(fs, img); });
    } catch (...) {
        std::remove(tmpImage.c_str());
        if (!tmpTruth.empty()) std::remove(tmpTruth.c_str());
        throw;
    }
    if (!tmpTruth.empty()) commitTemporary(tmpTruth, o.truth);
    try {
        commitTemporary(tmpImage, o.output);
    } catch (...) {
        std::remove(o.truth.c_str());
        throw;
    }
    std::printf("%s: %dx%d %s", o.output.c_str(), sc.size.width, sc.size.height,
                sc.camera.name().c_str());
    if (!cameraModelHasRvl(sc.camera.type()))
        std::printf(" focal %.2f px", sc.camera.hyperFocal());
    else
        std::printf(" r_vl %.2f px", sc.camera.rvl());
    std::printf(", %zu visible lines, %zu long and curved (>= 100 px, >= 5 px from the chord)",
                img.lines.size(), img.longCurvedLines().size());
    if (!img.distractors.empty())
        std::printf(", %zu curved non-lines (distractors, optics)", img.distractors.size());
    std::printf("\n");
}

void setup(CLI::App& parent) {
    parent.description(
        "Synthetic data with ground truth: rendered corridor images and sequences, point sets");
    auto o = std::make_shared<RenderOptions>();
    CLI::App* sub = parent.add_subcommand(
        "render", "Render the synthetic corridor for a camera model, with ground truth");
    addSimCameraOptions(sub, o->camera);
    addSimRenderOptions(sub, o->render, true);
    sub->add_option("-o,--output", o->output, "the image to write (PNG)")->required();
    sub->add_option("--truth", o->truth, "also write the ground truth (YAML)");
    sub->footer(
        "The corridor of [BC Fig 11] (tiled floor, banded walls, doors, ceiling lights) as an "
        "8-bit grey image: step edges between surfaces, anti-aliased by supersampling, Gaussian "
        "noise, black outside the field of view. Harder cases: --distractors paints curved "
        "shapes and cables on the corridor, --rim-band and --reflection add what real optics "
        "show about the principal point. The ground truth holds the model, r_vl, the "
        "principal point, the pose, the plane normal and image length of every visible 3D "
        "line, and the curved non-lines (format: doc/simulation.md).\n"
        "Example: omnicalib simulate render --model equiangular --rvl 448 -o fisheye.png "
        "--truth fisheye.yaml");
    sub->callback([o]() { run(*o); });
}

const CommandRegistration registration{"render", &setup, "simulate"};

}  // namespace
}  // namespace omnicalib
