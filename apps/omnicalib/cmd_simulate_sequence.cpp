// SPDX-License-Identifier: Apache-2.0
// omnicalib simulate sequence: frames of a camera walking down the synthetic corridor with a
// fixed lens, and the per-frame poses (YAML and CSV) and, optionally, per-frame ground truth.
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <opencv2/core/utility.hpp>
#include <opencv2/imgcodecs.hpp>

#include "cli_common.hpp"
#include "cmd_simulate_camera.hpp"
#include "command_registry.hpp"
#include "output_files.hpp"
#include "progress.hpp"

namespace omnicalib {
namespace {

using namespace cv::omnilines;

struct SequenceOptions {
    SimCameraOptions camera;
    SimRenderOptions render;
    int frames = 100;
    double start = 0.15;
    double step = 0.04;
    double yaw = 4, pitch = 2, roll = 1.5, sway = 0.08, period = 90;
    bool frameTruth = false;
    std::string output;
};

std::string frameName(int i, const char* ext) {
    char name[32];
    std::snprintf(name, sizeof name, "%04d.%s", i, ext);
    return name;
}

void writeMatrixRow(std::ostream& os, const CameraPose& p) {
    char buf[64];
    for (int k = 0; k < 3; ++k) {
        std::snprintf(buf, sizeof buf, ",%.12g", p.position[k]);
        os << buf;
    }
    for (int k = 0; k < 9; ++k) {
        std::snprintf(buf, sizeof buf, ",%.15g", p.rotation.val[k]);
        os << buf;
    }
}

void run(SequenceOptions o) {
    o.output = folderPath(o.output);
    const SimCamera sc = resolveSimCamera(o.camera);
    const RenderParams base = resolveRenderParams(o.render);
    checkOpticsForCamera(sc.camera, base);
    const int view = parseView(o.render.view);
    requireRange(o.frames, 1, 100000, "--frames");
    requireRange(o.start, 0.01, 0.99, "--start");
    requireRange(o.step, 0, 10, "--step");
    requireRange(o.yaw, 0, 45, "--yaw-deg");
    requireRange(o.pitch, 0, 45, "--pitch-deg");
    requireRange(o.roll, 0, 45, "--roll-deg");
    requireRange(o.sway, 0, 1, "--sway-m");
    requireRange(o.period, 1, 1e6, "--period");
    if (o.output.empty()) badInput("-o must name a folder");

    const Scene scene = simulatedCorridor(o.render);
    const CameraPose start = view == VIEW_CORRIDOR ? CameraPose::alongCorridor(scene, o.start)
                                                   : CameraPose::vertical(scene, o.start);
    CorridorMotion motion;
    motion.stepMetres = o.step;
    motion.yawDegrees = o.yaw;
    motion.pitchDegrees = o.pitch;
    motion.rollDegrees = o.roll;
    motion.swayMetres = o.sway;
    motion.periodFrames = o.period;
    motion.seed = o.render.seed > 0 ? static_cast<uint64>(o.render.seed) : 1;
    const std::vector<CameraPose> poses = corridorTrajectory(scene, start, o.frames, motion);

    // Every file goes to a temporary and is published at the end, only if the run succeeds.
    OutputFiles outputs;
    {
        outputs.createFolder(o.output);
        const std::string framesDir = o.output + "/frames";
        outputs.createFolder(framesDir);
        requireWritable(framesDir + "/" + frameName(0, "png"));
        requireWritable(o.output + "/sequence.yaml");

        Progress progress("rendering", o.frames);
        const double t0 = static_cast<double>(cv::getTickCount());
        for (int i = 0; i < o.frames; ++i) {
            RenderParams p = base;
            p.noiseSeed = base.noiseSeed + static_cast<uint64>(i);  // fresh noise per frame
            const SyntheticImage img = renderSyntheticImage(sc.camera, sc.size, scene, poses[i], p);
            const std::string png = framesDir + "/" + frameName(i, "png");
            outputs.writeImage(png, img.image);
            if (o.frameTruth) {
                const std::string yaml = framesDir + "/" + frameName(i, "yaml");
                outputs.writeStorage(yaml,
                                     [&](cv::FileStorage& fs) { writeSyntheticTruth(fs, img); });
            }
            progress.update(i + 1);
        }
        progress.finish();
        const double seconds =
            (static_cast<double>(cv::getTickCount()) - t0) / cv::getTickFrequency();

        const std::string csvPath = o.output + "/poses.csv";
        outputs.write(csvPath, [&](const std::string& tmp) {
            std::ofstream csv(tmp);
            csv << "frame,file,x,y,z,r00,r01,r02,r10,r11,r12,r20,r21,r22\n";
            for (int i = 0; i < o.frames; ++i) {
                csv << i << ",frames/" << frameName(i, "png");
                writeMatrixRow(csv, poses[i]);
                csv << "\n";
            }
            csv.close();
            if (!csv) couldNotDo("could not write '" + csvPath + "'");
        });

        const std::string yamlPath = o.output + "/sequence.yaml";
        outputs.writeStorage(yamlPath, [&](cv::FileStorage& fs) {
            sc.camera.write(fs);
            fs << "image_size" << std::vector<int>{sc.size.width, sc.size.height};
            fs << "view" << o.render.view << "corridor_seed" << static_cast<double>(o.render.seed);
            fs << "render"
               << "{";
            base.write(fs);
            fs << "}";
            fs << "motion"
               << "{"
               << "step_m" << o.step << "yaw_deg" << o.yaw << "pitch_deg" << o.pitch << "roll_deg"
               << o.roll << "sway_m" << o.sway << "bob_m" << motion.bobMetres << "period_frames"
               << o.period << "seed" << static_cast<double>(motion.seed) << "}";
            fs << "pose_convention"
               << "rotation (row-major) is world-from-camera: camera = rotation^T (world - "
                  "position); world x across, y along the corridor, z up; metres";
            fs << "frames"
               << "[";
            for (int i = 0; i < o.frames; ++i) {
                std::vector<double> R(poses[i].rotation.val, poses[i].rotation.val + 9);
                fs << "{"
                   << "file"
                   << "frames/" + frameName(i, "png") << "rotation" << R << "position"
                   << std::vector<double>{poses[i].position[0], poses[i].position[1],
                                          poses[i].position[2]}
                   << "}";
            }
            fs << "]";
        });
        outputs.commit();
        std::printf(
            "%s: %d frames %dx%d %s, %.1f frames/s; poses in %s/poses.csv and "
            "%s/sequence.yaml\n",
            framesDir.c_str(), o.frames, sc.size.width, sc.size.height, sc.camera.name().c_str(),
            o.frames / std::max(seconds, 1e-9), o.output.c_str(), o.output.c_str());
    }
}

void setup(CLI::App& parent) {
    auto o = std::make_shared<SequenceOptions>();
    CLI::App* sub = parent.add_subcommand(
        "sequence", "Frames of a camera moving down the synthetic corridor, with per-frame poses");
    sub->footer(
        "A fixed lens moving forward --step metres per frame with small oscillating rotations "
        "and sway. Writes DIR/frames/0000.png..., DIR/poses.csv and DIR/sequence.yaml "
        "(per-frame poses) and, with --frame-truth, the ground truth of every frame "
        "(DIR/frames/0000.yaml...). Progress goes to stderr (a bar on a terminal, a line every few "
        "seconds otherwise). A run that fails leaves every existing file as it was.");
    addSimCameraOptions(sub, o->camera);
    o->render.sampling = "adaptive";  // hundreds of frames: fast by default
    addSimRenderOptions(sub, o->render, false);
    sub->add_option("--frames", o->frames, "number of frames")->capture_default_str();
    sub->add_option("--start", o->start, "start position, fraction of the corridor length")
        ->capture_default_str();
    sub->add_option("--step", o->step, "forward motion per frame, metres")->capture_default_str();
    sub->add_option("--yaw-deg", o->yaw, "amplitude of the yaw oscillation, degrees")
        ->capture_default_str();
    sub->add_option("--pitch-deg", o->pitch, "amplitude of the pitch oscillation, degrees")
        ->capture_default_str();
    sub->add_option("--roll-deg", o->roll, "amplitude of the roll oscillation, degrees")
        ->capture_default_str();
    sub->add_option("--sway-m", o->sway, "amplitude of the sideways sway, metres")
        ->capture_default_str();
    sub->add_option("--period", o->period, "period of the oscillations, frames")
        ->capture_default_str();
    sub->add_flag("--frame-truth", o->frameTruth, "also write the ground truth of every frame");
    sub->add_option("-o,--output", o->output, "output folder (created if missing)")->required();
    sub->callback([o]() { run(*o); });
}

const CommandRegistration registration{"sequence", &setup, "simulate"};

}  // namespace
}  // namespace omnicalib
