// SPDX-License-Identifier: Apache-2.0
// Why barreto_levenberg_marquardt.cpp has its own Levenberg-Marquardt: it against Eigen's
// LevenbergMarquardt (unsupported module, MINPACK's lmder; lm::BACKEND_EIGEN, in a chart at the
// start with the chain rule of the analytic Jacobian) at its two call sites, in the settings of
// doc/barreto.md: the iterative conic fits GRAD and ORTHO on arcs of the [BA Fig 2] ellipse
// (100 points, sigma 2 px, arcs of 90, 180 and 360 deg) and the joint calibration of [BA eq 17]
// (ParacatadioptricCalibrator, the [BA Fig 7] camera, K = 3 lines of 140 points over 140 deg,
// sigma 2 px). Measured per call site: how often the two differ in the digits the figures print
// (%.6g: the RMS distance to the true ellipse, f_c), the median and largest relative difference,
// which one reaches the lower cost (conic fits: the sum of squared Sampson or orthogonal
// distances), the fits that fail or do not converge with each, and the time per fit. Seeded; a
// benchmark, never a test. Usage: bench_levenberg_marquardt [--runs N]
#include <chrono>
#include <cstring>

#include "conics/barreto_levenberg_marquardt.hpp"
#include "exp_ba_common.hpp"

using namespace cv;
using namespace cv::omnilines;

namespace {

double seconds() {
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch())
        .count();
}

//! Results of one backend on every case: the figure's number (NaN: failed), not converged.
struct Run {
    std::vector<double> value;
    std::vector<double> cost;  //!< the minimised cost (conic fits), NaN: failed
    int failed = 0, notConverged = 0;
    double us = 0;
};

bool samePrinted(double a, double b) {
    char x[64], y[64];
    std::snprintf(x, sizeof x, "%.6g", a);
    std::snprintf(y, sizeof y, "%.6g", b);
    return std::strcmp(x, y) == 0;
}

void report(const char* site, const Run& own, const Run& eigen) {
    std::vector<double> rel;
    int differ = 0;
    for (size_t i = 0; i < own.value.size(); ++i) {
        const double a = own.value[i], b = eigen.value[i];
        if (std::isnan(a) || std::isnan(b)) {
            differ += std::isnan(a) != std::isnan(b);
            continue;
        }
        rel.push_back(std::abs(b / a - 1));
        differ += !samePrinted(a, b);
    }
    const double mx = rel.empty() ? 0 : *std::max_element(rel.begin(), rel.end());
    // Which one minimised its cost further (by more than 1e-9 relative).
    int ownLower = 0, eigenLower = 0;
    for (size_t i = 0; i < own.cost.size(); ++i) {
        ownLower += own.cost[i] < eigen.cost[i] * (1 - 1e-9);
        eigenLower += eigen.cost[i] < own.cost[i] * (1 - 1e-9);
    }
    char lower[64] = "-";
    if (!own.cost.empty()) std::snprintf(lower, sizeof lower, "%d / %d", ownLower, eigenLower);
    std::printf("| %s | %zu | %d | %.2g / %.2g | %s | %d / %d | %d / %d | %.1f / %.1f |\n", site,
                own.value.size(), differ, exp_ba::median(rel), mx, lower, own.failed, eigen.failed,
                own.notConverged, eigen.notConverged, own.us, eigen.us);
}

//! Each case fitted with both backends in turn (out[BACKEND_OWN], out[BACKEND_EIGEN]), so that
//! the load of a shared machine falls on both alike.
void conicFits(int method, int runs, Run out[2]) {
    const RotatedRect box(Point2f(320, 240), Size2f(400, 200), 30);
    const Conic truth = Conic::fromRotatedRect(box);
    const std::vector<Point2d> whole = truth.sampleEllipse(360);
    RNG rng(2006);
    const double amps[] = {CV_PI / 2, CV_PI, 2 * CV_PI};
    for (int run = 0; run < runs; ++run)
        for (double amp : amps) {
            const std::vector<Point2d> pts =
                exp_ba::ellipseArc(box, rng.uniform(0.0, 2 * CV_PI), amp, 100, 2, rng);
            for (int b = 0; b < 2; ++b) {
                lm::setBackend(static_cast<lm::Backend>(b));
                Conic c;
                const double t0 = seconds();
                const int s = fitConic(pts, method, c);
                out[b].us += 1e6 * (seconds() - t0);
                const bool ok = s == CONIC_FIT_OK || s == CONIC_FIT_NOT_CONVERGED;
                out[b].failed += !ok;
                out[b].notConverged += s == CONIC_FIT_NOT_CONVERGED;
                out[b].value.push_back(ok ? exp_ba::curveRms(whole, c) : std::nan(""));
                // What the fit minimises: the Sampson (GRAD) or orthogonal (ORTHO) distances.
                double cost = 0;
                for (const Point2d& p : pts) {
                    const double e =
                        method == CONIC_FIT_GRAD ? c.sampsonDistance(p) : c.distance(p);
                    cost += e * e;
                }
                out[b].cost.push_back(ok ? cost : std::nan(""));
            }
        }
    for (int b = 0; b < 2; ++b) out[b].us /= out[b].value.size();
}

void calibrations(int runs, Run out[2]) {
    const ParacatadioptricIntrinsics t(1.1, 245, 5, 330, 238);
    const auto cal = ParacatadioptricCalibrator::create();
    for (int run = 0; run < runs; ++run) {
        ParacatadioptricSimulationParams sp;
        sp.lines = 3;
        sp.pointsPerLine = 140;
        sp.arcDegrees = 140;
        sp.sigma = 2;
        sp.seed = 5000 + run;
        std::vector<std::vector<Point2d> > pts;
        for (const auto& l : simulateParacatadioptricLines(t, sp)) pts.push_back(l.points);
        for (int b = 0; b < 2; ++b) {
            lm::setBackend(static_cast<lm::Backend>(b));
            ParacatadioptricCalibration res;
            const double t0 = seconds();
            const int s = cal->calibrate(pts, res);
            out[b].us += 1e6 * (seconds() - t0);
            out[b].failed += s != PARA_CALIB_OK;
            out[b].value.push_back(s == PARA_CALIB_OK ? res.intrinsics.fc : std::nan(""));
        }
    }
    for (int b = 0; b < 2; ++b) out[b].us /= runs;
}

}  // namespace

int main(int argc, char** argv) {
    int runs = 200;
    for (int i = 1; i + 1 < argc; ++i)
        if (std::strcmp(argv[i], "--runs") == 0) runs = std::max(1, std::atoi(argv[i + 1]));
    std::printf(
        "| call site | fits | printed value differs | median / max relative difference | "
        "lower cost reached (own / Eigen) | failed (own / Eigen) | not converged (own / Eigen) | "
        "us per fit (own / Eigen) |\n|---|---|---|---|---|---|---|---|\n");
    const struct {
        const char* name;
        int method;
    } fits[] = {{"GRAD conic fit (RMS to the truth)", CONIC_FIT_GRAD},
                {"ORTHO conic fit (RMS to the truth)", CONIC_FIT_ORTHO}};
    for (const auto& f : fits) {
        Run out[2];
        conicFits(f.method, runs, out);
        report(f.name, out[0], out[1]);
    }
    Run out[2];
    calibrations(runs, out);
    lm::setBackend(lm::BACKEND_OWN);
    report("[BA eq 17] calibration (f_c)", out[0], out[1]);
    return 0;
}
