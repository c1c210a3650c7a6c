// SPDX-License-Identifier: Apache-2.0
// Why fitLineRvl() (line_image_geometry.cpp) has its own one-dimensional search: Brent's
// minimisation of the plane residual over log r_vl against NLopt's bounded derivative-free
// local optimisers (BOBYQA, which solver_equiangular_nlopt.cpp uses in one dimension, COBYLA
// and Sbplx) in the place it is used: the line-images of detections of rendered corridor images
// (every model, true principal point), each refitted as the detector refits a line's own r_vl
// (detector_impl.cpp: [R / 1.5, 1.5 R] about the detection's r_vl, the line's normal, 256
// points). Measured per optimiser: the r_vl it finds against Brent's (relative difference,
// median and maximum), the RMS first-order distance of the line's points at its r_vl and normal
// against Brent's (the lines it fits worse and better by more than 1e-6 relative), the cost
// evaluations and the time per call. Seeded; a benchmark, never a test.
// Usage: bench_line_rvl_search [--images N] [--repeats K]
#include <nlopt.hpp>

#include "exp_detect_common.hpp"
#include "geometry/line_image_geometry.hpp"

using namespace detect_exp;
using cv::omnilines::detection::brentMinimum;
using cv::omnilines::detection::fitLineRvl;
using cv::omnilines::detection::ModelEval;
using cv::omnilines::detection::ScalarMinimiser;

namespace {

struct Line {
    int model = 0;
    double hyperFocal = 0, R = 0;
    cv::Point2d pp;
    cv::Vec3d normal;
    std::vector<float> x, y;
};

//! The line-images of @p images renders per model, with the detection's r_vl.
std::vector<Line> collectLines(int images) {
    std::vector<Line> lines;
    const cv::Size size(1024, 768);
    const cv::Point2d pp(511.5, 383.5);
    const double rvl = 450;
    for (int model : detectionModels()) {
        const double hf = model == MODEL_HYPER ? experimentHyperFocal(rvl) : 0;
        const CameraModel camera(model, rvl, pp, hf);
        for (int i = 0; i < images; ++i) {
            const SyntheticImage img = perturbedCorridorImage(camera, size, model, i);
            double ms = 0;
            const DetectionResult res = detectTimed(img.image, model, pp, SOLVER_3PT, hf, &ms);
            if (!res.found()) continue;
            for (const DetectedLineImage& l : res.lines) {
                Line L;
                L.model = model;
                L.hyperFocal = hf;
                L.R = res.rvl;
                L.pp = pp;
                L.normal = l.normal;
                for (const cv::Point2f& p : l.inliers) {
                    L.x.push_back(p.x);
                    L.y.push_back(p.y);
                }
                lines.push_back(std::move(L));
            }
        }
    }
    return lines;
}

struct NloptData {
    const std::function<double(double)>* f;
};

double nloptObjective(unsigned, const double* x, double*, void* data) {
    const double v = (*static_cast<NloptData*>(data)->f)(x[0]);
    return std::isfinite(v) ? v : HUGE_VAL;
}

//! NLopt's @p algorithm as a ScalarMinimiser: bounded, from the middle, xtol_rel = tol.
ScalarMinimiser nloptMinimiser(nlopt::algorithm algorithm) {
    return [algorithm](const std::function<double(double)>& f, double a, double b, double tol) {
        nlopt::opt opt(algorithm, 1);
        opt.set_lower_bounds(std::vector<double>{a});
        opt.set_upper_bounds(std::vector<double>{b});
        opt.set_xtol_rel(tol);
        opt.set_maxeval(500);
        opt.set_initial_step(std::vector<double>{0.25 * (b - a)});
        NloptData data{&f};
        opt.set_min_objective(nloptObjective, &data);
        std::vector<double> x{0.5 * (a + b)};
        double fx = 0;
        try {
            opt.optimize(x, fx);
        } catch (const std::exception&) {
            // roundoff_limited and the like: x holds the best point found
        }
        return x[0];
    };
}

//! RMS first-order distance of all points of @p L at (R, n).
double rmsDistance(const Line& L, double R, const cv::Vec3d& n) {
    const ModelEval m(L.model, L.hyperFocal);
    std::vector<int> idx(L.x.size());
    for (size_t i = 0; i < idx.size(); ++i) idx[i] = static_cast<int>(i);
    cv::omnilines::detection::PointRays rays;
    cv::omnilines::detection::computeRays(m, R, L.x.data(), L.y.data(), idx, L.pp, rays);
    double s = 0;
    int c = 0;
    for (size_t i = 0; i < idx.size(); ++i)
        if (rays.valid[i]) {
            const double e = cv::omnilines::detection::approximateDistance(rays, i, n);
            s += e * e;
            ++c;
        }
    return c ? std::sqrt(s / c) : std::nan("");
}

//! fitLineRvl() on all points of @p L as detector_impl.cpp calls it; @p n receives the normal.
double refit(const Line& L, const ScalarMinimiser* minimiser, cv::Vec3d& n) {
    const ModelEval m(L.model, L.hyperFocal);
    std::vector<int> idx(L.x.size());
    for (size_t i = 0; i < idx.size(); ++i) idx[i] = static_cast<int>(i);
    n = L.normal;
    return fitLineRvl(m, L.x.data(), L.y.data(), idx, L.pp, L.R / 1.5, L.R * 1.5, n, 256,
                      minimiser);
}

struct Method {
    const char* name;
    ScalarMinimiser minimiser;  // empty: the detector's own call (nullptr)
};

}  // namespace

int main(int argc, char** argv) {
    const Args args(argc, argv);
    const int images = args.getInt("images", 2);
    const int repeats = std::max(1, args.getInt("repeats", 5));
    const std::vector<Line> lines = collectLines(images);
    std::printf("%zu line-images from %d renders per model\n\n", lines.size(), images);
    if (lines.empty()) return 1;
    static int evaluations = 0;
    // Brent's search counted: the detector's template around a counting cost.
    const ScalarMinimiser countedBrent = [](const std::function<double(double)>& f, double a,
                                            double b, double tol) {
        return brentMinimum(
            [&f](double x) {
                ++evaluations;
                return f(x);
            },
            a, b, tol);
    };
    auto counted = [](const ScalarMinimiser& inner) -> ScalarMinimiser {
        return [inner](const std::function<double(double)>& f, double a, double b, double tol) {
            return inner(
                [&f](double x) {
                    ++evaluations;
                    return f(x);
                },
                a, b, tol);
        };
    };
    const std::vector<Method> methods = {
        {"Brent (own)", ScalarMinimiser()},
        {"NLopt BOBYQA", nloptMinimiser(nlopt::LN_BOBYQA)},
        {"NLopt COBYLA", nloptMinimiser(nlopt::LN_COBYLA)},
        {"NLopt Sbplx", nloptMinimiser(nlopt::LN_SBPLX)},
    };
    // Brent's results, the reference.
    std::vector<double> refR(lines.size()), refRms(lines.size());
    for (size_t j = 0; j < lines.size(); ++j) {
        cv::Vec3d n;
        refR[j] = refit(lines[j], nullptr, n);
        refRms[j] = rmsDistance(lines[j], refR[j], n);
    }
    std::printf(
        "| search | median / max abs relative r_vl difference to Brent | lines fitted worse / "
        "better than by Brent (RMS, 1e-6 relative) | cost evaluations per call | us per call "
        "|\n|---|---|---|---|---|\n");
    for (const Method& method : methods) {
        std::vector<double> diff;
        int worse = 0, better = 0;
        evaluations = 0;
        const ScalarMinimiser countedM =
            method.minimiser ? counted(method.minimiser) : countedBrent;
        for (size_t j = 0; j < lines.size(); ++j) {
            cv::Vec3d n;
            const double R = refit(lines[j], &countedM, n);
            diff.push_back(std::abs(R / refR[j] - 1));
            const double rms = rmsDistance(lines[j], R, n);
            worse += rms > refRms[j] * (1 + 1e-6);
            better += rms < refRms[j] * (1 - 1e-6);
        }
        const double perCall = double(evaluations) / lines.size();
        // Timed without counting, as the detector calls it.
        std::vector<double> us;
        for (int rep = 0; rep < repeats; ++rep) {
            const double t0 = nowMs();
            cv::Vec3d n;
            for (const Line& L : lines) refit(L, method.minimiser ? &method.minimiser : nullptr, n);
            us.push_back((nowMs() - t0) * 1000 / lines.size());
        }
        std::printf("| %s | %.2g / %.2g | %d / %d of %zu | %.1f | %.1f |\n", method.name,
                    median(diff), *std::max_element(diff.begin(), diff.end()), worse, better,
                    lines.size(), perCall, median(us));
    }
    return 0;
}
