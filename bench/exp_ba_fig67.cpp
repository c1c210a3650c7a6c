// SPDX-License-Identifier: Apache-2.0
// [BA Fig 6-7]: calibration of a general camera (r_c, f_c, s_k, c_x, c_y all unknown) by
// Levenberg-Marquardt on [BA eq 17] started from AMS and from the skewless closed form, then
// Table 1. A run fails when the absolute-conic image is not positive definite (or the fit breaks
// down); failure_rate_ams_start is the rate with the paper's single AMS start.
// Errors are medians over the successful runs of the two-start calibrator.
// Fig 6: K = 3, theta = 170, N = 300, 170, 80. Fig 7: K = 3, 5, 7, 9, theta = 140, N = 140.
// sigma = 0.5 .. 6 px. Camera: r_c = 1.1, f_c = 245, s_k = 5, (c_x, c_y) = (330, 238).
// Usage: exp_ba_fig67 [OUTDIR=doc/data] [RUNS=100]
#include "exp_ba_common.hpp"

using namespace cv;
using namespace cv::omnilines;

int main(int argc, char** argv) {
    const std::string dir = exp_ba::outputDir(argc, argv);
    const int R = exp_ba::runs(argc, argv);
    const ParacatadioptricIntrinsics t(1.1, 245, 5, 330, 238);
    const auto cal = ParacatadioptricCalibrator::create();
    ParacatadioptricCalibrator::Params paper;
    paper.closedFormStart = false;  // the single AMS start of [BA §5.3]
    const auto calPaper = ParacatadioptricCalibrator::create(paper);
    uint64 seed = 1000;
    auto experiment = [&](FILE* f, int K, int N, double theta) {
        for (double sigma = 0.5; sigma <= 6.01; sigma += 0.5) {
            std::vector<double> er, es, ef, ec;
            int failures = 0, paperFailures = 0;
            for (int run = 0; run < R; ++run) {
                ParacatadioptricSimulationParams sp;
                sp.lines = K;
                sp.pointsPerLine = N;
                sp.arcDegrees = theta;
                sp.sigma = sigma;
                sp.seed = seed++;
                std::vector<std::vector<Point2d> > pts;
                for (const auto& l : simulateParacatadioptricLines(t, sp)) pts.push_back(l.points);
                ParacatadioptricCalibration res;
                if (calPaper->calibrate(pts, res) != PARA_CALIB_OK) ++paperFailures;
                if (cal->calibrate(pts, res) != PARA_CALIB_OK) {
                    ++failures;
                    continue;
                }
                const ParacatadioptricIntrinsics& g = res.intrinsics;
                er.push_back(std::abs(g.rc * g.rc - t.rc * t.rc));
                es.push_back(std::abs(g.sk - t.sk));
                ef.push_back(std::abs(g.fc - t.fc));
                ec.push_back(std::hypot(g.cx - t.cx, g.cy - t.cy));
            }
            std::fprintf(f, "%d,%d,%g,%g,%.4f,%.4f,%.6g,%.6g,%.6g,%.6g\n", K, N, theta, sigma,
                         double(failures) / R, double(paperFailures) / R, exp_ba::median(er),
                         exp_ba::median(es), exp_ba::median(ef), exp_ba::median(ec));
            std::fflush(f);
        }
    };
    const char* header =
        "K,N,theta,sigma,failure_rate,failure_rate_ams_start,median_aspect_err,median_skew_err,"
        "median_fc_err,"
        "median_centre_err";
    FILE* f6 = exp_ba::openCsv(dir, "ba_fig6.csv", header);
    for (int N : {300, 170, 80}) experiment(f6, 3, N, 170);
    std::fclose(f6);
    FILE* f7 = exp_ba::openCsv(dir, "ba_fig7.csv", header);
    for (int K : {3, 5, 7, 9}) experiment(f7, K, 140, 140);
    std::fclose(f7);
    return 0;
}
