// SPDX-License-Identifier: Apache-2.0
// [BA Fig 9]: AMS, FF, DLE and CATPARB fitting one line-image in a calibrated camera, theta =
// 80 deg, N = 40, sigma = 0.5 .. 6 px. Error: RMS distance from the whole true line-image (the
// great circle inside the 180 deg field of view, 181 samples) to the fitted conic, px; median and
// RMS over the runs. Camera: r_c = 1, f_c = 245, (c_x, c_y) = (330, 238).
// Usage: exp_ba_fig9 [OUTDIR=doc/data] [RUNS=100]
#include <opencv2/omnilines/catparb_fitter.hpp>

#include "exp_ba_common.hpp"

using namespace cv;
using namespace cv::omnilines;

int main(int argc, char** argv) {
    const std::string dir = exp_ba::outputDir(argc, argv);
    const int R = exp_ba::runs(argc, argv);
    const ParacatadioptricIntrinsics t(1, 245, 0, 330, 238);
    CatParbFitter::Params p;
    p.intrinsics = t;
    const auto catparb = CatParbFitter::create(p);
    p.method = CATPARB_DLE;
    const auto dle = CatParbFitter::create(p);
    FILE* f = exp_ba::openCsv(dir, "ba_fig9.csv",
                              "sigma,ams_median,ff_median,dle_median,catparb_median,ams_rms,ff_rms,"
                              "dle_rms,catparb_rms");
    for (double sigma = 0.5; sigma <= 6.01; sigma += 0.5) {
        ParacatadioptricSimulationParams sp;
        sp.lines = R;
        sp.pointsPerLine = 40;
        sp.arcDegrees = 80;
        sp.sigma = sigma;
        sp.seed = static_cast<uint64>(9000 + 10 * sigma);
        std::vector<double> e[4];
        for (const auto& l : simulateParacatadioptricLines(t, sp)) {
            const std::vector<Point2d> whole = paracatadioptricLineImageSamples(t, l.normal, 181);
            Conic c;
            Vec3d n;
            const double inf = std::numeric_limits<double>::infinity();
            e[0].push_back(fitConic(l.points, CONIC_FIT_AMS, c) == CONIC_FIT_OK
                               ? exp_ba::curveRms(whole, c)
                               : inf);
            e[1].push_back(fitConic(l.points, CONIC_FIT_FF, c) == CONIC_FIT_OK
                               ? exp_ba::curveRms(whole, c)
                               : inf);
            e[2].push_back(dle->fit(l.points, c, n) == CONIC_FIT_OK ? exp_ba::curveRms(whole, c)
                                                                    : inf);
            e[3].push_back(catparb->fit(l.points, c, n) == CONIC_FIT_OK ? exp_ba::curveRms(whole, c)
                                                                        : inf);
        }
        std::fprintf(f, "%g", sigma);
        for (int k = 0; k < 4; ++k) std::fprintf(f, ",%.6g", exp_ba::median(e[k]));
        for (int k = 0; k < 4; ++k) {
            std::vector<double> finite;
            for (double x : e[k])
                if (std::isfinite(x)) finite.push_back(x);
            std::fprintf(f, ",%.6g", exp_ba::rms(finite));
        }
        std::fprintf(f, "\n");
        std::fflush(f);
    }
    std::fclose(f);
    return 0;
}
