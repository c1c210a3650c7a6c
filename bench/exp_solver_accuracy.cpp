// SPDX-License-Identifier: Apache-2.0
// Accuracy of the minimal solvers [BC §4] under pixel noise, in the manner of [BC Fig 16-18]
// but per minimal sample (before RANSAC): median r_vl error and normal error of the three-point
// solver, the two-point first- and second-order solvers, and the equiangular second-order
// solver [BC eq 32] applied to every model (what the authors' release did), per model and noise.
//
// Sampling, the way RANSAC samples an edge chain:
// - camera: r_vl = 400 px (hyper: f = 700 px, xi = 0.868), image circle of radius 600 px, rays
//   up to 100 deg of elevation (orthographic: 89 deg): fields of view 178-200 deg;
// - a line: a uniform random plane normal with |n_z| >= 0.1 (no near-radial line-images); its
//   visible part is sampled as an edge chain with one point per pixel of arc length;
// - a chain of S + 14 px at a random place on it; the sample points are 7 px in from its ends
//   (and its middle, for three points), so they are S px apart along the curve;
// - noise: every chain point moves by N(0, sigma^2) in x and y; the gradient direction at a
//   sample point is the normal of the total-least-squares line through the 15 noisy chain
//   points around it (so gradient noise follows from the pixel noise: about 3.4 deg per px);
// - when a solver returns several solutions the one closest to the true r_vl is kept (RANSAC
//   would score them all); a sample without an admissible solution counts as a failure.
// Spreads S = 60 and 200 px, sigma = 0 (the bias) and 0.5 to 3 px, `trials` samples each, seeded.
//
// Usage: exp_solver_accuracy OUT_DIR [trials]   writes OUT_DIR/solver_accuracy_<model>.csv
// (tools/solver_accuracy.sh runs it into doc/data/ and plots doc/figures/solver_accuracy_*.png).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <opencv2/omnilines.hpp>
#include <string>
#include <vector>

using namespace cv::omnilines;

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kImageRadius = 600;
constexpr int kHalfWindow = 7;  // gradient from 2 * 7 + 1 chain points

struct Chain {
    cv::Vec3d normal;
    std::vector<cv::Point2d> points;  // centred pixels, about 1 px apart, exactly on the curve
};

//! One edge chain of @p length px on a random line-image of @p cam, or false if that line's
//! visible part is too short.
bool randomChain(const CameraModel& cam, double maxElevation, double length, cv::RNG& rng,
                 Chain* chain) {
    cv::Vec3d n(rng.gaussian(1), rng.gaussian(1), rng.gaussian(1));
    n /= cv::norm(n);
    if (std::abs(n[2]) < 0.1) return false;
    // Great circle p(t) = cos t e1 + sin t e2 with e1 horizontal: elevation cos = e2_z sin t.
    cv::Vec3d e1 = cv::Vec3d(0, 0, 1).cross(n);
    e1 /= cv::norm(e1);
    cv::Vec3d e2 = n.cross(e1);
    if (e2[2] < 0) e2 = -e2;
    // Visible: elevation <= maxElevation and radius <= kImageRadius.
    double phiMax = maxElevation;
    while (phiMax > 0 && !(cam.radiusFromElevation(phiMax) <= kImageRadius)) phiMax -= 1e-3;
    const double c = std::cos(phiMax) / e2[2];
    if (c >= 1) return false;
    const double t0 = c <= -1 ? -kPi / 2 : std::asin(c), t1 = kPi - t0;
    const int steps = 4000;
    std::vector<double> ts(steps + 1), arc(steps + 1, 0.0);
    std::vector<cv::Point2d> px(steps + 1);
    for (int k = 0; k <= steps; ++k) {
        ts[k] = t0 + (t1 - t0) * (0.001 + 0.998 * k / steps);
        if (!cam.rayToPixel(std::cos(ts[k]) * e1 + std::sin(ts[k]) * e2, px[k])) return false;
        if (k > 0) arc[k] = arc[k - 1] + cv::norm(px[k] - px[k - 1]);
    }
    if (arc[steps] < length + 2) return false;
    const double s0 = rng.uniform(0.0, arc[steps] - length);
    chain->normal = n;
    chain->points.clear();
    int j = 0;
    for (int i = 0; i <= static_cast<int>(length); ++i) {
        const double s = s0 + i;
        while (j + 1 < steps && arc[j + 1] < s) ++j;
        const double w = (s - arc[j]) / (arc[j + 1] - arc[j]);
        const double t = ts[j] + w * (ts[j + 1] - ts[j]);
        cv::Point2d p;
        if (!cam.rayToPixel(std::cos(t) * e1 + std::sin(t) * e2, p)) return false;
        chain->points.push_back(p - cam.principalPoint());
    }
    return true;
}

//! Unit normal of the total-least-squares line through @p pts[from, to].
cv::Vec2d fittedNormal(const std::vector<cv::Point2d>& pts, int from, int to) {
    cv::Point2d mean(0, 0);
    for (int i = from; i <= to; ++i) mean += pts[i];
    mean *= 1.0 / (to - from + 1);
    double sxx = 0, sxy = 0, syy = 0;
    for (int i = from; i <= to; ++i) {
        const cv::Point2d d = pts[i] - mean;
        sxx += d.x * d.x;
        sxy += d.x * d.y;
        syy += d.y * d.y;
    }
    // Direction of the line: the major axis; the normal is perpendicular to it.
    const double angle = 0.5 * std::atan2(2 * sxy, sxx - syy);
    return cv::Vec2d(-std::sin(angle), std::cos(angle));
}

struct SolverError {
    bool ok;
    double rvl, normal;  // relative r_vl error, normal angle (deg)
};

SolverError compare(const std::vector<LineImageCandidate>& sols, double rvl,
                    const cv::Vec3d& normal) {
    SolverError best{false, INFINITY, INFINITY};
    for (const LineImageCandidate& s : sols) {
        const double e = std::abs(s.rvl - rvl) / rvl;
        if (e < best.rvl) {
            const double c = std::min(1.0, std::abs(s.normal.dot(normal)));
            best = {true, e, std::acos(c) * 180 / kPi};
        }
    }
    return best;
}

double median(std::vector<double> v) {
    if (v.empty()) return NAN;
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
}

// The last one, hyper only: f unknown, from three points and gradients [BC Appendix B], then
// r_vl and n by [BC eq 20] (the dashed curves of [BC Fig 17]).
const char* const kSolverNames[] = {"3pt", "2pt_first", "2pt_second", "2pt_eq32", "3pt_f_unknown"};
constexpr int kSolvers = 5;

}  // namespace

int main(int argc, char** argv) {
    if (argc < 2) {
        std::fprintf(stderr, "usage: %s OUT_DIR [trials]\n", argv[0]);
        return 2;
    }
    const std::string outDir = argv[1];
    const int trials = argc > 2 ? std::max(1, std::atoi(argv[2])) : 400;
    const int models[] = {MODEL_PARA,          MODEL_HYPER,        MODEL_EQUIANGULAR,
                          MODEL_STEREOGRAPHIC, MODEL_ORTHOGRAPHIC, MODEL_EQUISOLID};
    const double sigmas[] = {0, 0.5, 1, 1.5, 2, 2.5, 3};
    const double spreads[] = {60, 200};
    for (int model : models) {
        const CameraModel cam(model, 400, cv::Point2d(0, 0), 700);
        const double maxElevation = (model == MODEL_ORTHOGRAPHIC ? 89.0 : 100.0) * kPi / 180;
        const std::string path = outDir + "/solver_accuracy_" + cam.name() + ".csv";
        std::ofstream csv(path);
        if (!csv) {
            std::fprintf(stderr, "cannot write %s\n", path.c_str());
            return 1;
        }
        csv << "spread_px,sigma_px,solver,rvl_error_median_pct,normal_error_median_deg,"
               "failure_rate,trials\n";
        for (double spread : spreads) {
            // The same chains for every sigma and solver: only the noise differs.
            cv::RNG rng(1000 + 10 * model + static_cast<int>(spread));
            std::vector<Chain> chains;
            while (static_cast<int>(chains.size()) < trials) {
                Chain c;
                if (randomChain(cam, maxElevation, spread + 2 * kHalfWindow, rng, &c))
                    chains.push_back(c);
            }
            for (double sigma : sigmas) {
                std::vector<double> er[kSolvers], en[kSolvers];
                int failures[kSolvers] = {0, 0, 0, 0, 0};
                const int solvers = model == MODEL_HYPER ? kSolvers : kSolvers - 1;
                cv::RNG noise(77 + static_cast<int>(100 * sigma) + 1000 * model);
                std::vector<LineImageCandidate> sols;
                for (const Chain& chain : chains) {
                    std::vector<cv::Point2d> noisy = chain.points;
                    for (cv::Point2d& p : noisy)
                        p += cv::Point2d(noise.gaussian(sigma), noise.gaussian(sigma));
                    const int last = static_cast<int>(noisy.size()) - 1;
                    const int idx[3] = {kHalfWindow, last / 2, last - kHalfWindow};
                    std::vector<cv::Point2d> three, two;
                    std::vector<cv::Vec2d> grads, grads3;
                    for (int k : idx) {
                        three.push_back(noisy[k]);
                        grads3.push_back(fittedNormal(noisy, k - kHalfWindow, k + kHalfWindow));
                    }
                    for (int k : {idx[0], idx[2]}) {
                        two.push_back(noisy[k]);
                        grads.push_back(fittedNormal(noisy, k - kHalfWindow, k + kHalfWindow));
                    }
                    for (int s = 0; s < solvers; ++s) {
                        sols.clear();
                        if (s == 4) {
                            std::vector<double> focals;
                            solveHyperFocalThreePointsGradients(three, grads3, &focals);
                            for (double f : focals) solveThreePointsHyper(f, three, &sols);
                        } else if (s == 0) {
                            solveLineImageThreePoints(model, cam.hyperFocal(), three, &sols);
                        } else if (s < 3) {
                            solveLineImageTwoPointsGradients(model, cam.hyperFocal(), s, two, grads,
                                                             &sols);
                        } else {
                            // eq 32 is dioptric: give it mirrored coordinates for para, hyper.
                            std::vector<cv::Point2d> m = two;
                            std::vector<cv::Vec2d> g = grads;
                            for (auto& p : m) p.y *= cam.mirrorSign();
                            for (auto& v : g) v[1] *= cam.mirrorSign();
                            std::vector<LineImageCandidate> eq32;
                            solveTwoPointsSecondOrderEquiangular(m, g, &eq32);
                            // Its r_vl with the camera's own model: the exact normal [BC eq 12].
                            for (LineImageCandidate c : eq32)
                                if (lineImageNormalFromTwoPoints(model, c.rvl, cam.hyperFocal(),
                                                                 two[0], two[1], &c.normal))
                                    sols.push_back(c);
                        }
                        const SolverError e = compare(sols, cam.rvl(), chain.normal);
                        if (!e.ok) {
                            ++failures[s];
                            continue;
                        }
                        er[s].push_back(100 * e.rvl);
                        en[s].push_back(e.normal);
                    }
                }
                for (int s = 0; s < solvers; ++s) {
                    csv << spread << "," << sigma << "," << kSolverNames[s] << "," << median(er[s])
                        << "," << median(en[s]) << "," << double(failures[s]) / trials << ","
                        << trials << "\n";
                }
            }
        }
        std::printf("wrote %s\n", path.c_str());
    }
    return 0;
}
