// SPDX-License-Identifier: Apache-2.0
// omnicalib calibrate: paracatadioptric calibration from the points of >= 3 line-images
// [BA §3]: joint conic fit under [BA eq 12-14], then the construction of [BA Table 1].
#include <cmath>
#include <cstdio>
#include <opencv2/omnilines/paracatadioptric_calibrator.hpp>

#include "calibration_yaml.hpp"
#include "cli_common.hpp"
#include "command_registry.hpp"
#include "output_files.hpp"
#include "points_csv.hpp"

namespace omnicalib {
namespace {

using namespace cv::omnilines;

struct CalibrateOptions {
    std::string points;
    std::string output;
    bool zeroSkew = false;
    double aspectRatio = 0;
    bool aspectGiven = false;
    std::string imageSize;
};

//! Checks every line of a POINTS.csv for the fits: >= 5 distinct points, not collinear.
void requireFittableLines(const PointsCsv& csv, const std::string& path) {
    for (size_t k = 0; k < csv.lines.size(); ++k) {
        const std::string id = std::to_string(csv.ids[k]);
        std::vector<cv::Point2d> s = csv.lines[k];
        std::sort(s.begin(), s.end(), [](const cv::Point2d& a, const cv::Point2d& b) {
            return a.x < b.x || (a.x == b.x && a.y < b.y);
        });
        s.erase(std::unique(s.begin(), s.end()), s.end());
        if (s.size() < 5)
            badInput(path + ": line " + id + " has " + std::to_string(s.size()) +
                     " distinct points (at least 5 are needed)");
        cv::Point2d m;
        for (const cv::Point2d& p : s) m += p;
        m *= 1.0 / s.size();
        double sxx = 0, sxy = 0, syy = 0;
        for (const cv::Point2d& p : s) {
            sxx += (p.x - m.x) * (p.x - m.x);
            sxy += (p.x - m.x) * (p.y - m.y);
            syy += (p.y - m.y) * (p.y - m.y);
        }
        const double tr = sxx + syy, det = sxx * syy - sxy * sxy;
        const double small = tr / 2 - std::sqrt(std::max(0.0, tr * tr / 4 - det));
        if (!(small > 1e-18 * tr))
            badInput(path + ": the points of line " + id + " are collinear (no conic fits them)");
    }
}

//! Checks that every point lies on an image of @p size (pixel centres 0 .. w - 1, 0 .. h - 1).
void requirePointsInside(const PointsCsv& csv, cv::Size size, const std::string& path) {
    for (size_t k = 0; k < csv.lines.size(); ++k)
        for (const cv::Point2d& q : csv.lines[k])
            if (!(q.x >= -0.5 && q.y >= -0.5 && q.x <= size.width - 0.5 &&
                  q.y <= size.height - 0.5))
                badInput(
                    cv::format("%s: the point (%g, %g) of line %lld lies outside the "
                               "--image-size %dx%d",
                               path.c_str(), q.x, q.y, csv.ids[k], size.width, size.height));
}

void run(const CalibrateOptions& o) {
    // r_c^2 of a real camera is near 1; far outside [1e-4, 1e4] the conic fits cannot succeed.
    if (o.aspectGiven && !(o.aspectRatio >= 1e-4 && o.aspectRatio <= 1e4))
        badInput("--aspect-ratio must be a finite number in [0.0001, 10000] (got " +
                 std::to_string(o.aspectRatio) + ")");
    cv::Size size;
    if (!o.imageSize.empty()) size = parseSize(o.imageSize, "--image-size");
    requireWritable(o.output);
    const PointsCsv csv = readPointsCsv(o.points);
    if (size.area() > 0) requirePointsInside(csv, size, o.points);
    if (csv.lines.size() < 3)
        badInput(o.points + ": " + std::to_string(csv.lines.size()) +
                 " line(s); calibrate needs at least 3 line-images");
    requireFittableLines(csv, o.points);

    ParacatadioptricCalibrator::Params p;
    p.zeroSkew = o.zeroSkew;
    p.aspectRatio = o.aspectGiven ? o.aspectRatio : 0;
    ParacatadioptricCalibration res;
    const int status = ParacatadioptricCalibrator::create(p)->calibrate(csv.lines, res);
    if (status != PARA_CALIB_OK)
        couldNotDo("calibration from '" + o.points +
                   "' failed: " + paracatadioptricCalibrationStatusMessage(status));
    const ParacatadioptricIntrinsics& in = res.intrinsics;
    OutputFiles outputs;
    outputs.writeStorage(o.output, [&](cv::FileStorage& fs) {
        fs << "model"
           << "para";
        fs << "r_c" << in.rc << "f_c" << in.fc << "s_k" << in.sk << "c_x" << in.cx << "c_y"
           << in.cy;
        fs << "aspect_ratio" << in.rc * in.rc;
        fs << "H_c" << cv::Mat(in.matrix());
        fs << "principal_point" << std::vector<double>{in.cx, in.cy};
        fs << "r_vl" << in.fc;
        if (size.area() > 0)
            fs << "image_size" << std::vector<int>{size.width, size.height};
        else
            fs << "image_size" << kUnknownImageSize;
        fs << "method"
           << (p.zeroSkew && p.aspectRatio > 0 ? "closed-form (BA eq. 19-20)"
                                               : "general (BA eq. 17)");
        fs << "iterations" << res.iterations << "converged" << static_cast<int>(res.converged);
        fs << "rms_distance" << res.rmsDistance;
        fs << "image_center_construction"
           << std::vector<double>{res.imageCenter.x, res.imageCenter.y};
        fs << "conics"
           << "[";
        for (size_t k = 0; k < res.conics.size(); ++k) {
            const cv::Vec6d w = res.conics[k].coefficients();
            fs << "{"
               << "line" << static_cast<int>(csv.ids[k]) << "points"
               << static_cast<int>(csv.lines[k].size()) << "conic"
               << std::vector<double>(w.val, w.val + 6) << "}";
        }
        fs << "]";
    });
    outputs.commit();
    if (size.area() == 0)
        std::fprintf(stderr,
                     "omnicalib: note: the image size is unknown (give --image-size WxH): '%s' "
                     "records it as unknown, and rectify and export ask for it\n",
                     o.output.c_str());
    std::printf(
        "%s: f_c %.2f px, r_c %.4f, s_k %.2f px, centre (%.1f, %.1f) from %zu line-images, rms "
        "%.3f px%s\n",
        o.output.c_str(), in.fc, in.rc, in.sk, in.cx, in.cy, csv.lines.size(), res.rmsDistance,
        res.converged ? "" : " (not converged)");
}

void setup(CLI::App& app) {
    auto o = std::make_shared<CalibrateOptions>();
    CLI::App* sub = app.add_subcommand(
        "calibrate",
        "Calibrate a paracatadioptric camera (r_c, f_c, s_k, c_x, c_y, H_c of Barreto & Araujo "
        "2006, eq. 5) from the points of 3 or more line-images.");
    sub->add_option("POINTS.csv", o->points,
                    "points: header 'line,u,v' (or 'line,u,v,gu,gv'), one row per point; 'line' "
                    "is an integer id grouping the points of one line-image, u, v in pixels; at "
                    "least 3 lines of at least 5 points")
        ->required();
    sub->add_option("-o,--output", o->output,
                    "CALIB.yaml: model: para, r_c, f_c, s_k, c_x, c_y, H_c, principal_point, "
                    "r_vl (= f_c), image_size and the fitted conics [a, b, c, d, e, f]")
        ->required();
    sub->add_flag("--zero-skew", o->zeroSkew, "the camera has no skew (s_k = 0)");
    sub->add_option("--aspect-ratio", o->aspectRatio,
                    "the known aspect ratio r_c^2 (ratio of the two focal lengths, > 0); with "
                    "--zero-skew the closed-form path (eq. 19-20), else the general path with "
                    "r_c fixed")
        ->each([o](const std::string&) { o->aspectGiven = true; });
    sub->add_option("--image-size", o->imageSize,
                    "WxH of the images the points come from, written as image_size (rectify "
                    "checks it, export writes it); without it image_size is written as "
                    "\"unknown\" and export asks for it");
    sub->footer(
        "Without options all five parameters are estimated (Levenberg-Marquardt on BA eq. 17 "
        "from AMS fits and from the skewless closed form). Exit codes: 0 success, 1 the "
        "calibration failed (inconsistent "
        "line-images), 2 bad input (fewer than 3 lines, fewer than 5 points in a line, "
        "collinear points, malformed CSV, bad option).");
    sub->callback([o]() { run(*o); });
}

const CommandRegistration reg{"calibrate", &setup};

}  // namespace
}  // namespace omnicalib
