// SPDX-License-Identifier: Apache-2.0
// omnicalib simulate para-points: the simulation scheme of [BA §5.1] with a full H_c
// (r_c, f_c, s_k, c_x, c_y), written as the POINTS.csv that calibrate and fit read.
#include <cstdio>
#include <fstream>
#include <opencv2/omnilines/paracatadioptric_simulation.hpp>

#include "cli_common.hpp"
#include "command_registry.hpp"
#include "output_files.hpp"

namespace omnicalib {
namespace {

using namespace cv::omnilines;

struct ParaPointsOptions {
    double rc = 1, fc = 245, sk = 0, cx = 330, cy = 238;
    int lines = 3, points = 100;
    double arc = 90, fov = 180, sigma = 0, minNz = 0.1;
    long long seed = 1;
    bool gradients = false;
    std::string output, truth;
};

void run(const ParaPointsOptions& o) {
    requireRange(o.rc, 1e-3, 1e3, "--rc");
    requireRange(o.fc, 1e-3, 1e7, "--fc");
    requireRange(o.sk, -1e7, 1e7, "--sk");
    requireRange(o.cx, -1e7, 1e7, "--cx");
    requireRange(o.cy, -1e7, 1e7, "--cy");
    requireRange(o.lines, 1, 10000, "--lines");
    requireRange(o.points, 2, 1000000, "--points");
    requireRange(o.arc, 1e-3, 360, "--arc");
    requireRange(o.fov, 1e-3, 359.9, "--fov");
    requireRange(o.sigma, 0, 1e4, "--sigma");
    requireRange(o.minNz, 0, 0.999, "--min-nz");
    if (o.seed < 0) badInput("--seed must be >= 0");
    requireWritable(o.output);
    if (!o.truth.empty()) requireWritable(o.truth);
    if (!o.truth.empty() && o.truth == o.output) badInput("--truth and -o name the same file");
    const ParacatadioptricIntrinsics intr(o.rc, o.fc, o.sk, o.cx, o.cy);
    ParacatadioptricSimulationParams p;
    p.lines = o.lines;
    p.pointsPerLine = o.points;
    p.arcDegrees = o.arc;
    p.fovDegrees = o.fov;
    p.sigma = o.sigma;
    p.minNormalZ = o.minNz;
    p.seed = static_cast<uint64>(o.seed);
    std::vector<SimulatedParacatadioptricLine> lines;
    try {
        lines = simulateParacatadioptricLines(intr, p);
    } catch (const cv::Exception& e) {
        badInput(e.err);
    }
    auto writeCsv = [&](const std::string& tmp) {
        std::ofstream csv(tmp);
        if (!csv) couldNotDo("could not write '" + o.output + "'");
        csv << (o.gradients ? "line,u,v,gu,gv\n" : "line,u,v\n");
        char row[160];
        for (size_t k = 0; k < lines.size(); ++k)
            for (size_t i = 0; i < lines[k].points.size(); ++i) {
                const cv::Point2d& q = lines[k].points[i];
                if (o.gradients) {
                    // The unit normal of the true conic at the true point.
                    cv::Vec2d g = lines[k].conic.gradient(lines[k].truePoints[i]);
                    g *= 1.0 / cv::norm(g);
                    std::snprintf(row, sizeof row, "%zu,%.12g,%.12g,%.12g,%.12g\n", k, q.x, q.y,
                                  g[0], g[1]);
                } else {
                    std::snprintf(row, sizeof row, "%zu,%.12g,%.12g\n", k, q.x, q.y);
                }
                csv << row;
            }
        csv.close();
        if (!csv) couldNotDo("could not write '" + o.output + "'");
    };
    auto writeTruth = [&](cv::FileStorage& fs) {
        fs << "model"
           << "para";
        fs << "r_c" << o.rc << "f_c" << o.fc << "s_k" << o.sk << "c_x" << o.cx << "c_y" << o.cy;
        fs << "H_c" << cv::Mat(intr.matrix());
        fs << "principal_point" << std::vector<double>{o.cx, o.cy} << "r_vl" << o.fc;
        fs << "arc_degrees" << o.arc << "fov_degrees" << o.fov << "sigma" << o.sigma << "seed"
           << static_cast<double>(o.seed);
        fs << "lines"
           << "[";
        for (size_t k = 0; k < lines.size(); ++k) {
            const cv::Vec6d w = lines[k].conic.coefficients();
            const cv::Vec3d& n = lines[k].normal;
            fs << "{"
               << "line" << static_cast<int>(k) << "normal" << std::vector<double>{n[0], n[1], n[2]}
               << "conic" << std::vector<double>(w.val, w.val + 6) << "}";
        }
        fs << "]";
    };
    // Both files or neither: they are published together.
    OutputFiles outputs;
    outputs.write(o.output, writeCsv);
    if (!o.truth.empty()) outputs.writeStorage(o.truth, writeTruth);
    outputs.commit();
    std::printf("%s: %d line-images x %d points, H_c f_c %.2f px, r_c %.4f, s_k %.2f px\n",
                o.output.c_str(), o.lines, o.points, o.fc, o.rc, o.sk);
}

void setup(CLI::App& parent) {
    auto o = std::make_shared<ParaPointsOptions>();
    CLI::App* sub = parent.add_subcommand(
        "para-points",
        "Points of K paracatadioptric line-images with a full H_c (r_c, f_c, s_k, c_x, c_y), "
        "by the simulation scheme of Barreto & Araujo 2006, section 5.1.");
    sub->add_option("--rc", o->rc, "r_c, the square root of the aspect ratio (default 1)");
    sub->add_option("--fc", o->fc, "f_c, focal length in pixels (default 245)");
    sub->add_option("--sk", o->sk, "s_k, skew (default 0)");
    sub->add_option("--cx", o->cx, "c_x, image centre (default 330)");
    sub->add_option("--cy", o->cy, "c_y, image centre (default 238)");
    sub->add_option("--lines", o->lines, "K, number of line-images (default 3)");
    sub->add_option("--points", o->points, "N, points per line (default 100)");
    sub->add_option("--arc", o->arc, "theta, visible arc on the sphere in degrees (default 90)");
    sub->add_option("--fov", o->fov, "field of view in degrees (default 180)");
    sub->add_option("--sigma", o->sigma, "Gaussian pixel noise (default 0)");
    sub->add_option("--min-nz", o->minNz,
                    "reject planes with |n_z| below this (default 0.1: a plane through the "
                    "mirror axis images as a straight line through the centre, which no conic "
                    "fit or calibration can use; 0 samples every plane)");
    sub->add_option("--seed", o->seed, "random seed (default 1)");
    sub->add_flag("--with-gradients", o->gradients,
                  "add the columns gu, gv: the unit normal of the true conic at each point");
    sub->add_option("-o,--output", o->output, "POINTS.csv (header line,u,v)")->required();
    sub->add_option("--truth", o->truth,
                    "TRUTH.yaml: the intrinsics, H_c, and per line the normal and conic");
    sub->callback([o]() { run(*o); });
}

const CommandRegistration reg{"para-points", &setup, "simulate"};

}  // namespace
}  // namespace omnicalib
