// SPDX-License-Identifier: Apache-2.0
// Speed of [BA]: CATPARB fits per second next to cv::fitEllipseDirect (and our FF, AMS) on the
// same points (theta = 80 deg, N = 40 and N = 300), and the paracatadioptric calibration time
// for K = 3, 6 and 12 lines (both paths). A benchmark, never a test.
// Usage: bench_catparb
#include <chrono>
#include <cstdio>
#include <opencv2/imgproc.hpp>
#include <opencv2/omnilines.hpp>
#include <opencv2/omnilines/catparb_fitter.hpp>
#include <opencv2/omnilines/paracatadioptric_simulation.hpp>

using namespace cv;
using namespace cv::omnilines;

template <class F>
static double perSecond(F&& fn, double minSeconds = 0.5) {
    using clock = std::chrono::steady_clock;
    long n = 0;
    const auto t0 = clock::now();
    double dt = 0;
    do {
        fn();
        ++n;
        dt = std::chrono::duration<double>(clock::now() - t0).count();
    } while (dt < minSeconds);
    return n / dt;
}

int main() {
    const ParacatadioptricIntrinsics intr(1, 245, 0, 330, 238);
    CatParbFitter::Params p;
    p.intrinsics = intr;
    const auto catparb = CatParbFitter::create(p);
    for (int N : {40, 300}) {
        ParacatadioptricSimulationParams sp;
        sp.lines = 64;
        sp.pointsPerLine = N;
        sp.arcDegrees = 80;
        sp.sigma = 1;
        const auto lines = simulateParacatadioptricLines(intr, sp);
        std::vector<std::vector<Point2f> > f32;
        for (const auto& l : lines) {
            std::vector<Point2f> v;
            for (const Point2d& q : l.points) v.emplace_back(float(q.x), float(q.y));
            f32.push_back(v);
        }
        size_t i = 0;
        Conic c;
        Vec3d n;
        const double rCat =
            perSecond([&] { catparb->fit(lines[i++ % lines.size()].points, c, n); });
        const double rDirect = perSecond([&] { (void)fitEllipseDirect(f32[i++ % f32.size()]); });
        const double rFF =
            perSecond([&] { fitConic(lines[i++ % lines.size()].points, CONIC_FIT_FF, c); });
        const double rAMS =
            perSecond([&] { fitConic(lines[i++ % lines.size()].points, CONIC_FIT_AMS, c); });
        std::printf(
            "N = %3d: CATPARB %8.0f fits/s, cv::fitEllipseDirect %8.0f fits/s, FF %8.0f, "
            "AMS %8.0f\n",
            N, rCat, rDirect, rFF, rAMS);
    }
    const ParacatadioptricIntrinsics gen(1.1, 245, 5, 330, 238);
    for (int K : {3, 6, 12}) {
        ParacatadioptricSimulationParams sp;
        sp.lines = K;
        sp.pointsPerLine = 140;
        sp.arcDegrees = 140;
        sp.sigma = 1;
        std::vector<std::vector<Point2d> > pts;
        for (const auto& l : simulateParacatadioptricLines(gen, sp)) pts.push_back(l.points);
        ParacatadioptricCalibrator::Params cp;
        cp.zeroSkew = true;
        cp.aspectRatio = 1.21;
        const auto closed = ParacatadioptricCalibrator::create(cp);
        const auto general = ParacatadioptricCalibrator::create();
        ParacatadioptricCalibration res;
        const double rc = perSecond([&] { closed->calibrate(pts, res); });
        const double rg = perSecond([&] { general->calibrate(pts, res); });
        std::printf(
            "K = %2d lines x 140 points: skewless/known aspect %8.3f ms, general %8.3f ms\n", K,
            1e3 / rc, 1e3 / rg);
    }
    return 0;
}
