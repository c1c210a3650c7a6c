// SPDX-License-Identifier: Apache-2.0
// [BA Fig 5]: calibration of a skewless camera with known aspect ratio from K = 3 lines, by
// the closed form of [BA eq 19] and the construction of Table 1. RMS (and median) error of f_c
// and of the image centre over the runs, for several theta and N, sigma = 0.5 .. 6 px.
// Camera of [BA §5.2]: aspect ratio 1.21 (r_c = 1.1), f_c = 245, (c_x, c_y) = (330, 238).
// Usage: exp_ba_fig5 [OUTDIR=doc/data] [RUNS=100]
#include "exp_ba_common.hpp"

using namespace cv;
using namespace cv::omnilines;

int main(int argc, char** argv) {
    const std::string dir = exp_ba::outputDir(argc, argv);
    const int R = exp_ba::runs(argc, argv);
    const ParacatadioptricIntrinsics t(1.1, 245, 0, 330, 238);
    ParacatadioptricCalibrator::Params cp;
    cp.zeroSkew = true;
    cp.aspectRatio = t.rc * t.rc;
    const auto cal = ParacatadioptricCalibrator::create(cp);
    FILE* f = exp_ba::openCsv(dir, "ba_fig5.csv",
                              "theta,N,sigma,rms_fc,rms_centre,median_fc_rel,median_centre_rel,"
                              "failures,runs");
    const int settings[][2] = {{170, 300}, {170, 80}, {90, 140}, {70, 20}};
    uint64 seed = 1;
    for (const auto& s : settings) {
        for (double sigma = 0.5; sigma <= 6.01; sigma += 0.5) {
            std::vector<double> ef, ec;
            int failures = 0;
            for (int run = 0; run < R; ++run) {
                ParacatadioptricSimulationParams sp;
                sp.lines = 3;
                sp.pointsPerLine = s[1];
                sp.arcDegrees = s[0];
                sp.sigma = sigma;
                sp.seed = seed++;
                std::vector<std::vector<Point2d> > pts;
                for (const auto& l : simulateParacatadioptricLines(t, sp)) pts.push_back(l.points);
                ParacatadioptricCalibration res;
                if (cal->calibrate(pts, res) != PARA_CALIB_OK) {
                    ++failures;
                    continue;
                }
                ef.push_back(res.intrinsics.fc - t.fc);
                ec.push_back(std::hypot(res.intrinsics.cx - t.cx, res.intrinsics.cy - t.cy));
            }
            std::vector<double> afc;
            for (double e : ef) afc.push_back(std::abs(e) / t.fc);
            std::vector<double> ac;
            for (double e : ec) ac.push_back(e / t.fc);
            std::fprintf(f, "%d,%d,%g,%.6g,%.6g,%.6g,%.6g,%d,%d\n", s[0], s[1], sigma,
                         exp_ba::rms(ef), exp_ba::rms(ec), exp_ba::median(afc), exp_ba::median(ac),
                         failures, R);
            std::fflush(f);
        }
    }
    std::fclose(f);
    return 0;
}
