// SPDX-License-Identifier: Apache-2.0
// [BA Fig 2]: the five standard conic fitters (LMS, AMS, FF, GRAD, ORTHO) against noise (whole
// ellipse, 100 points) and against occlusion (sigma = 2 px, 100 points on a partial arc).
// Error: RMS distance from the whole true ellipse to the fitted conic (px), median and mean
// over the runs. Usage: exp_ba_fig2 [OUTDIR=doc/data] [RUNS=100]
#include "exp_ba_common.hpp"

using namespace cv;
using namespace cv::omnilines;

int main(int argc, char** argv) {
    const std::string dir = exp_ba::outputDir(argc, argv);
    const int R = exp_ba::runs(argc, argv);
    const RotatedRect box(Point2f(320, 240), Size2f(400, 200), 30);
    const Conic truth = Conic::fromRotatedRect(box);
    const std::vector<Point2d> whole = truth.sampleEllipse(360);
    const int methods[] = {CONIC_FIT_LMS, CONIC_FIT_AMS, CONIC_FIT_FF, CONIC_FIT_GRAD,
                           CONIC_FIT_ORTHO};
    RNG rng(2006);
    auto sweep = [&](FILE* f, double x, double sigma, double amp) {
        std::vector<double> err[5];
        int failures[5] = {0, 0, 0, 0, 0};
        for (int run = 0; run < R; ++run) {
            const double t0 = rng.uniform(0.0, 2 * CV_PI);
            const std::vector<Point2d> pts = exp_ba::ellipseArc(box, t0, amp, 100, sigma, rng);
            for (int m : methods) {
                Conic c;
                const int s = fitConic(pts, m, c);
                const double e = (s == CONIC_FIT_OK || s == CONIC_FIT_NOT_CONVERGED)
                                     ? exp_ba::curveRms(whole, c)
                                     : std::numeric_limits<double>::infinity();
                if (std::isfinite(e))
                    err[m].push_back(e);
                else
                    ++failures[m];
            }
        }
        std::fprintf(f, "%g", x);
        for (int m : methods) {
            // A failed fit counts as an infinite error in the median.
            std::vector<double> all = err[m];
            all.insert(all.end(), failures[m], 1e30);
            std::fprintf(f, ",%.6g,%.6g,%d", exp_ba::median(all), exp_ba::mean(err[m]),
                         failures[m]);
        }
        std::fprintf(f, "\n");
        std::fflush(f);
    };
    const char* header =
        "%s,lms_median,lms_mean,lms_fail,ams_median,ams_mean,ams_fail,ff_median,ff_mean,ff_fail,"
        "grad_median,grad_mean,grad_fail,ortho_median,ortho_mean,ortho_fail";
    char h[512];
    std::snprintf(h, sizeof h, header, "sigma");
    FILE* noise = exp_ba::openCsv(dir, "ba_fig2_noise.csv", h);
    for (double sigma = 0.5; sigma <= 6.01; sigma += 0.5) sweep(noise, sigma, sigma, 2 * CV_PI);
    std::fclose(noise);
    std::snprintf(h, sizeof h, header, "occlusion_deg");
    FILE* occl = exp_ba::openCsv(dir, "ba_fig2_occlusion.csv", h);
    for (double occ = 0; occ <= 300.01; occ += 20) sweep(occl, occ, 2.0, (360 - occ) * CV_PI / 180);
    std::fclose(occl);
    return 0;
}
