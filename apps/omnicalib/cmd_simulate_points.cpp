// SPDX-License-Identifier: Apache-2.0
// omnicalib simulate points: the point sets of [BA §5.1] for any camera model (points on K
// line-images with pixel and gradient noise), as the CSV the calibrate command reads.
#include <cstdio>
#include <fstream>

#include "cli_common.hpp"
#include "cmd_simulate_camera.hpp"
#include "command_registry.hpp"

namespace omnicalib {
namespace {

using namespace cv::omnilines;

struct PointsOptions {
    SimCameraOptions camera;
    int lines = 3;
    int points = 100;
    double arc = 90;
    double sigma = 0;
    double gradientSigma = 0;
    double maxElevation = 90;
    double minNz = 0;
    long long seed = 1;
    std::string output;
    std::string truth;
};

void run(const PointsOptions& o) {
    const SimCamera sc = resolveSimCamera(o.camera);
    requireRange(o.lines, 1, 10000, "--lines");
    requireRange(o.points, 2, 1000000, "--points");
    requireRange(o.arc, 1e-3, 360, "--arc");
    requireRange(o.sigma, 0, 1e4, "--sigma");
    requireRange(o.gradientSigma, 0, 180, "--gradient-sigma");
    requireRange(o.maxElevation, 1e-3, 180, "--max-elevation");
    requireRange(o.minNz, 0, 1, "--min-nz");
    if (o.seed < 0) badInput("--seed must be >= 0");
    if (!o.truth.empty()) requireTruthExtension(o.truth, "--truth");
    requireWritable(o.output);
    if (!o.truth.empty()) requireWritable(o.truth);
    if (!o.truth.empty() && o.truth == o.output) badInput("--truth and -o name the same file");

    SyntheticLineParams p;
    p.lines = o.lines;
    p.pointsPerLine = o.points;
    p.arcDegrees = o.arc;
    p.sigma = o.sigma;
    p.gradientSigmaDegrees = o.gradientSigma;
    p.maxElevationDegrees = o.maxElevation;
    p.minNormalZ = o.minNz;
    p.seed = static_cast<uint64>(o.seed);
    std::vector<SyntheticLine> lines;
    try {
        lines = simulateLineImages(sc.camera, p);
    } catch (const cv::Exception& e) {
        badInput(e.err);
    }

    const std::string tmpCsv = temporaryPathFor(o.output);
    const std::string tmpTruth = o.truth.empty() ? "" : temporaryPathFor(o.truth);
    try {
        std::ofstream csv(tmpCsv);
        if (!csv) couldNotDo("could not write '" + o.output + "'");
        csv << "line,u,v,gu,gv\n";
        char row[160];
        for (size_t k = 0; k < lines.size(); ++k)
            for (size_t i = 0; i < lines[k].points.size(); ++i) {
                const cv::Point2d& q = lines[k].points[i];
                const cv::Vec2d& g = lines[k].gradients[i];
                std::snprintf(row, sizeof row, "%zu,%.12g,%.12g,%.12g,%.12g\n", k, q.x, q.y, g[0],
                              g[1]);
                csv << row;
            }
        csv.close();
        if (!csv) couldNotDo("could not write '" + o.output + "'");
        if (!tmpTruth.empty())
            writeStorage(tmpTruth, [&](cv::FileStorage& fs) {
                sc.camera.write(fs);
                fs << "image_size" << std::vector<int>{sc.size.width, sc.size.height};
                fs << "simulation"
                   << "{"
                   << "lines" << o.lines << "points_per_line" << o.points << "arc_deg" << o.arc
                   << "sigma" << o.sigma << "gradient_sigma_deg" << o.gradientSigma
                   << "max_elevation_deg" << o.maxElevation << "min_nz" << o.minNz << "seed"
                   << static_cast<double>(o.seed) << "}";
                fs << "lines"
                   << "[";
                for (const SyntheticLine& l : lines) {
                    std::vector<double> pts;
                    for (const cv::Point2d& q : l.truePoints) {
                        pts.push_back(q.x);
                        pts.push_back(q.y);
                    }
                    fs << "{"
                       << "normal" << std::vector<double>{l.normal[0], l.normal[1], l.normal[2]}
                       << "true_points" << pts << "}";
                }
                fs << "]";
            });
    } catch (...) {
        std::remove(tmpCsv.c_str());
        if (!tmpTruth.empty()) std::remove(tmpTruth.c_str());
        throw;
    }
    if (!tmpTruth.empty()) commitTemporary(tmpTruth, o.truth);
    try {
        commitTemporary(tmpCsv, o.output);
    } catch (...) {
        std::remove(o.truth.c_str());
        throw;
    }
    std::printf("%s: %d line-images x %d points, %s", o.output.c_str(), o.lines, o.points,
                sc.camera.name().c_str());
    if (cameraModelHasRvl(sc.camera.type())) std::printf(" r_vl %.2f px", sc.camera.rvl());
    std::printf("\n");
}

void setup(CLI::App& parent) {
    auto o = std::make_shared<PointsOptions>();
    CLI::App* sub = parent.add_subcommand(
        "points", "Points on K simulated line-images of any model, as a CSV calibrate reads");
    sub->footer(
        "The simulation of [BA §5.1]: random plane normals, an arc of --arc degrees of each "
        "visible line-image sampled by --points rays, Gaussian pixel noise. The CSV has the "
        "header 'line,u,v,gu,gv' (gu,gv: the unit gradient direction); --truth writes the "
        "camera, the true normals and the noise-free points.");
    addSimCameraOptions(sub, o->camera);
    sub->add_option("--lines", o->lines, "K, the number of line-images")->capture_default_str();
    sub->add_option("--points", o->points, "N, points per line-image")->capture_default_str();
    sub->add_option("--arc", o->arc, "amplitude of each arc on the sphere, degrees")
        ->capture_default_str();
    sub->add_option("--sigma", o->sigma, "pixel noise sigma")->capture_default_str();
    sub->add_option("--gradient-sigma", o->gradientSigma,
                    "noise on the gradient direction, degrees")
        ->capture_default_str();
    sub->add_option("--max-elevation", o->maxElevation,
                    "visible part of each line: rays up to this angle from the axis, degrees")
        ->capture_default_str();
    sub->add_option("--min-nz", o->minNz, "reject near-radial line-images with |n_z| below this")
        ->capture_default_str();
    sub->add_option("--seed", o->seed, "seed of the simulation")->capture_default_str();
    sub->add_option("-o,--output", o->output, "the CSV to write")->required();
    sub->add_option("--truth", o->truth, "also write the true normals and points (YAML)");
    sub->callback([o]() { run(*o); });
}

const CommandRegistration registration{"points", &setup, "simulate"};

}  // namespace
}  // namespace omnicalib
