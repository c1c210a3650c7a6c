// SPDX-License-Identifier: Apache-2.0
// Speed of the minimal solvers [BC §4]: calls and solutions per second of every solver on every
// model, and heap allocations per call (the detector calls the dispatchers thousands of times
// per image; they must not allocate beyond the output vector they reuse).
//
// Samples: noisy (sigma = 1 px) points of simulated line-images, r_vl = 400 px (hyper f = 700),
// half field of view 100 deg (orthographic 89 deg), arcs of 30 deg, three points (ends and
// middle) or two (ends). Each solver runs over the same 2000 samples for 0.3 s of thread CPU
// time (the machine may be shared).
// Usage: bench_solvers            prints a markdown table (doc/solvers.md, "Speed")
#include <time.h>

#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <new>
#include <opencv2/omnilines.hpp>
#include <opencv2/omnilines/simulation.hpp>
#include <string>
#include <vector>

static std::atomic<long> gAllocations{0};

void* operator new(std::size_t n) {
    ++gAllocations;
    if (void* p = std::malloc(n ? n : 1)) return p;
    throw std::bad_alloc();
}
void operator delete(void* p) noexcept {
    std::free(p);
}
void operator delete(void* p, std::size_t) noexcept {
    std::free(p);
}

using namespace cv::omnilines;

namespace {

struct Sample {
    std::vector<cv::Point2d> points;  // three centred points
    std::vector<cv::Point2d> pair;    // the two ends
    std::vector<cv::Vec2d> gradients, pairGradients;
};

std::vector<Sample> makeSamples(const CameraModel& cam, int count) {
    SyntheticLineParams p;
    p.lines = count;
    p.pointsPerLine = 31;
    p.arcDegrees = 30;
    p.maxElevationDegrees = cam.type() == MODEL_ORTHOGRAPHIC ? 89 : 100;
    p.sigma = 1.0;
    p.gradientSigmaDegrees = 3.0;
    p.minNormalZ = 0.1;
    p.seed = 12345;
    std::vector<Sample> out;
    for (const SyntheticLine& l : simulateLineImages(cam, p)) {
        Sample s;
        const cv::Point2d pp = cam.principalPoint();
        for (int k : {0, 15, 30}) {
            s.points.push_back(l.points[k] - pp);
            s.gradients.push_back(l.gradients[k]);
        }
        s.pair = {s.points[0], s.points[2]};
        s.pairGradients = {s.gradients[0], s.gradients[2]};
        out.push_back(s);
    }
    return out;
}

struct Rate {
    double callsPerSecond, solutionsPerSecond, allocationsPerCall;
};

//! CPU time of this thread in seconds: the machine is shared, wall time would count the others.
double threadSeconds() {
    timespec t;
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
    return t.tv_sec + 1e-9 * t.tv_nsec;
}

//! Runs @p solve over the samples for 0.3 s of CPU time; @p solve returns #solutions.
Rate measure(const std::vector<Sample>& samples, const std::function<int(const Sample&)>& solve) {
    for (const Sample& s : samples) solve(s);  // warm up (and size the output vectors)
    const double start = threadSeconds();
    long calls = 0, solutions = 0;
    const long allocBefore = gAllocations.load();
    double elapsed = 0;
    do {
        for (const Sample& s : samples) solutions += solve(s);
        calls += static_cast<long>(samples.size());
        elapsed = threadSeconds() - start;
    } while (elapsed < 0.3);
    const long allocations = gAllocations.load() - allocBefore;
    return {calls / elapsed, solutions / elapsed, double(allocations) / calls};
}

void printRow(const std::string& model, const std::string& solver, const Rate& r) {
    std::printf("| %-13s | %-36s | %10.0f | %11.0f | %11.2f |\n", model.c_str(), solver.c_str(),
                r.callsPerSecond, r.solutionsPerSecond, r.allocationsPerCall);
}

}  // namespace

int main() {
    const int models[] = {MODEL_PARA,          MODEL_HYPER,        MODEL_EQUIANGULAR,
                          MODEL_STEREOGRAPHIC, MODEL_ORTHOGRAPHIC, MODEL_EQUISOLID};
    std::printf("| %-13s | %-36s | %10s | %11s | %11s |\n", "model", "solver", "calls/s",
                "solutions/s", "allocs/call");
    std::printf(
        "|---------------|--------------------------------------|-----------:|------------:"
        "|------------:|\n");
    std::vector<LineImageCandidate> out;
    out.reserve(16);
    for (int model : models) {
        const CameraModel cam(model, 400, cv::Point2d(512, 384), 700);
        const std::vector<Sample> samples = makeSamples(cam, 2000);
        const double f = cam.hyperFocal();
        const std::string name = cam.name();
        printRow(name, "3 points (solveLineImageThreePoints)",
                 measure(samples, [&](const Sample& s) {
                     return solveLineImageThreePoints(model, f, s.points, &out);
                 }));
        if (model == MODEL_EQUIANGULAR)
            printRow(name, "3 points, NLopt from eq 14", measure(samples, [&](const Sample& s) {
                         out.clear();
                         return solveThreePointsEquiangularNlopt(s.points, &out);
                     }));
        for (int order : {1, 2})
            printRow(name, order == 1 ? "2 points, first order" : "2 points, second order",
                     measure(samples, [&](const Sample& s) {
                         return solveLineImageTwoPointsGradients(model, f, order, s.pair,
                                                                 s.pairGradients, &out);
                     }));
        if (model != MODEL_EQUIANGULAR)
            printRow(name, "2 points, eq 32 (equiangular K)",
                     measure(samples, [&](const Sample& s) {
                         out.clear();
                         return solveTwoPointsSecondOrderEquiangular(s.pair, s.pairGradients, &out);
                     }));
        if (model == MODEL_HYPER) {
            std::vector<double> focals;
            focals.reserve(8);
            printRow(name, "hyper focal, 3 points + gradients",
                     measure(samples, [&](const Sample& s) {
                         focals.clear();
                         return solveHyperFocalThreePointsGradients(s.points, s.gradients, &focals);
                     }));
        }
        printRow(name, "1 point + gradient, normal (eq 25)", measure(samples, [&](const Sample& s) {
                     cv::Vec3d n;
                     return solveOnePointGradientNormal(cam, s.points[0], s.gradients[0], &n);
                 }));
        printRow(name, "2-point normal (eq 12)", measure(samples, [&](const Sample& s) {
                     cv::Vec3d n;
                     return lineImageNormalFromTwoPoints(model, 400, f, s.pair[0], s.pair[1], &n)
                                ? 1
                                : 0;
                 }));
    }
    return 0;
}
