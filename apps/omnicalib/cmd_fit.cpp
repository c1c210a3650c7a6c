// SPDX-License-Identifier: Apache-2.0
// omnicalib fit: the conic of one line-image, by CATPARB or DLE given a paracatadioptric
// calibration [BA §4, §5.4], or by a standard fitter (LMS, AMS, FF, GRAD, ORTHO) [BA §2.2].
#include <cmath>
#include <cstdio>
#include <opencv2/omnilines/catparb_fitter.hpp>

#include "cli_common.hpp"
#include "command_registry.hpp"
#include "output_files.hpp"
#include "para_calibration_file.hpp"
#include "points_csv.hpp"

namespace omnicalib {
namespace {

using namespace cv::omnilines;

struct FitOptions {
    std::string points;
    std::string calibration;
    std::string method = "catparb";
    std::string output;
    long long line = 0;
    bool lineGiven = false;
};

void run(const FitOptions& o) {
    const bool para = o.method == "catparb" || o.method == "dle";
    int standard = -1;
    if (!para) {
        try {
            standard = conicFitMethodFromName(o.method);
        } catch (const cv::Exception&) {
            badInput("--method must be one of catparb, dle, lms, ams, ff, grad, ortho (got '" +
                     o.method + "')");
        }
    }
    if (para && o.calibration.empty())
        badInput("--method " + o.method + " needs --calibration CALIB.yaml");
    requireWritable(o.output);
    ParacatadioptricIntrinsics intr;
    if (!o.calibration.empty()) intr = readParaCalibration(o.calibration);
    const PointsCsv csv = readPointsCsv(o.points);
    size_t k = 0;
    if (o.lineGiven) {
        k = csv.ids.size();
        for (size_t i = 0; i < csv.ids.size(); ++i)
            if (csv.ids[i] == o.line) k = i;
        if (k == csv.ids.size())
            badInput(o.points + ": there is no line " + std::to_string(o.line));
    } else if (csv.ids.size() != 1) {
        badInput(o.points + " holds " + std::to_string(csv.ids.size()) +
                 " lines; choose one with --line ID");
    }
    const std::vector<cv::Point2d>& pts = csv.lines[k];
    std::vector<cv::Point2d> distinct = pts;
    std::sort(distinct.begin(), distinct.end(), [](const cv::Point2d& a, const cv::Point2d& b) {
        return a.x < b.x || (a.x == b.x && a.y < b.y);
    });
    distinct.erase(std::unique(distinct.begin(), distinct.end()), distinct.end());
    if (distinct.size() < 5)
        badInput(o.points + ": line " + std::to_string(csv.ids[k]) + " has " +
                 std::to_string(distinct.size()) + " distinct points (at least 5 are needed)");

    Conic conic;
    cv::Vec3d normal;
    int status;
    if (para) {
        CatParbFitter::Params p;
        p.method = o.method == "dle" ? CATPARB_DLE : CATPARB_EIGEN;
        p.intrinsics = intr;
        status = CatParbFitter::create(p)->fit(pts, conic, normal);
    } else {
        status = fitConic(pts, standard, conic);
    }
    if (status == CONIC_FIT_DEGENERATE || status == CONIC_FIT_TOO_FEW_POINTS)
        badInput(o.points + ": line " + std::to_string(csv.ids[k]) + ": " +
                 conicFitStatusMessage(status));
    if (status != CONIC_FIT_OK && status != CONIC_FIT_NOT_CONVERGED)
        couldNotDo("fitting line " + std::to_string(csv.ids[k]) +
                   " failed: " + conicFitStatusMessage(status));
    double sum2 = 0;
    for (const cv::Point2d& q : pts) {
        const double d = conic.distance(q);
        sum2 += std::isfinite(d) ? d * d : std::pow(conic.sampsonDistance(q), 2);
    }
    const cv::Vec6d w = conic.coefficients();
    OutputFiles outputs;
    outputs.writeStorage(o.output, [&](cv::FileStorage& fs) {
        fs << "method" << o.method;
        fs << "line" << static_cast<int>(csv.ids[k]) << "points" << static_cast<int>(pts.size());
        fs << "conic" << std::vector<double>(w.val, w.val + 6);
        if (para) fs << "normal" << std::vector<double>{normal[0], normal[1], normal[2]};
        fs << "converged" << static_cast<int>(status == CONIC_FIT_OK);
        fs << "rms_distance" << std::sqrt(sum2 / pts.size());
    });
    outputs.commit();
    std::printf("%s: line %lld, %zu points, %s, rms distance %.3f px\n", o.output.c_str(),
                csv.ids[k], pts.size(), o.method.c_str(), std::sqrt(sum2 / pts.size()));
}

void setup(CLI::App& app) {
    auto o = std::make_shared<FitOptions>();
    CLI::App* sub = app.add_subcommand(
        "fit",
        "Fit the conic of one line-image: CATPARB or DLE in a calibrated paracatadioptric image "
        "(Barreto & Araujo 2006, sections 4 and 5.4), or a standard conic fitter.");
    sub->add_option("POINTS.csv", o->points,
                    "points in the format of 'calibrate' (header 'line,u,v'); one line, or "
                    "choose one with --line")
        ->required();
    sub->add_option("--calibration", o->calibration,
                    "CALIB.yaml from 'calibrate' (H_c or r_c, f_c, s_k, c_x, c_y), or a para "
                    "calibration from 'detect' (r_vl, principal_point); needed by catparb, dle");
    sub->add_option("--method", o->method,
                    "catparb (default), dle, lms, ams (Taubin), ff (Fitzgibbon), grad "
                    "(gradient-weighted), ortho (orthogonal distance)");
    sub->add_option("--line", o->line, "the line id to fit when POINTS.csv holds several")
        ->each([o](const std::string&) { o->lineGiven = true; });
    sub->add_option("-o,--output", o->output,
                    "OUT.yaml: method, line, conic [a, b, c, d, e, f] of a x^2 + 2bxy + c y^2 + "
                    "2dx + 2ey + f = 0, normal (catparb, dle: the plane normal, camera frame), "
                    "rms_distance of the points in pixels")
        ->required();
    sub->footer(
        "Exit codes: 0 success, 1 the fit failed, 2 bad input (fewer than 5 points, collinear "
        "points, malformed CSV or calibration, unknown method).");
    sub->callback([o]() { run(*o); });
}

const CommandRegistration reg{"fit", &setup};

}  // namespace
}  // namespace omnicalib
