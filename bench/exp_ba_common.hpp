// SPDX-License-Identifier: Apache-2.0
// Shared pieces of the [BA] experiment programs (bench/exp_ba_*.cpp): output folder, the error
// measures and small statistics.
#ifndef OMNILINES_BENCH_EXP_BA_COMMON_HPP
#define OMNILINES_BENCH_EXP_BA_COMMON_HPP

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <opencv2/omnilines.hpp>
#include <opencv2/omnilines/paracatadioptric_simulation.hpp>
#include <string>
#include <vector>

namespace exp_ba {

//! The output folder: argv[1], or doc/data.
inline std::string outputDir(int argc, char** argv) {
    return argc > 1 ? argv[1] : "doc/data";
}
//! Runs per setting: argv[2], or 100 (the paper's count).
inline int runs(int argc, char** argv) {
    return argc > 2 ? std::max(1, std::atoi(argv[2])) : 100;
}

inline FILE* openCsv(const std::string& dir, const std::string& name, const char* header) {
    const std::string path = dir + "/" + name;
    FILE* f = std::fopen(path.c_str(), "w");
    if (!f) {
        std::fprintf(stderr, "cannot write %s\n", path.c_str());
        std::exit(1);
    }
    std::fprintf(f, "%s\n", header);
    std::fprintf(stderr, "writing %s\n", path.c_str());
    return f;
}

//! @p n points on the arc [t0, t0 + amp] of the ellipse @p box with Gaussian noise @p sigma (px),
//! the point sets of [BA Fig 2].
inline std::vector<cv::Point2d> ellipseArc(const cv::RotatedRect& box, double t0, double amp, int n,
                                           double sigma, cv::RNG& rng) {
    const double A = box.size.width / 2.0, B = box.size.height / 2.0;
    const double th = box.angle * CV_PI / 180, c = std::cos(th), s = std::sin(th);
    std::vector<cv::Point2d> out;
    for (int i = 0; i < n; ++i) {
        // A closed ellipse is sampled without repeating its first point.
        const double t = t0 + amp * i / (amp >= 2 * CV_PI - 1e-9 ? n : n - 1);
        const double x = A * std::cos(t), y = B * std::sin(t);
        out.emplace_back(box.center.x + c * x - s * y + rng.gaussian(sigma),
                         box.center.y + s * x + c * y + rng.gaussian(sigma));
    }
    return out;
}

inline double median(std::vector<double> v) {
    if (v.empty()) return std::numeric_limits<double>::quiet_NaN();
    const size_t m = v.size() / 2;
    std::nth_element(v.begin(), v.begin() + m, v.end());
    if (v.size() % 2) return v[m];
    const double hi = v[m];
    return 0.5 * (hi + *std::max_element(v.begin(), v.begin() + m));
}

inline double rms(const std::vector<double>& v) {
    if (v.empty()) return std::numeric_limits<double>::quiet_NaN();
    double s = 0;
    for (double x : v) s += x * x;
    return std::sqrt(s / v.size());
}

inline double mean(const std::vector<double>& v) {
    if (v.empty()) return std::numeric_limits<double>::quiet_NaN();
    double s = 0;
    for (double x : v) s += x;
    return s / v.size();
}

/** RMS distance from @p truth (points of the whole true curve) to the conic @p c, in pixels;
    +infinity when the conic has no real points. */
inline double curveRms(const std::vector<cv::Point2d>& truth, const cv::omnilines::Conic& c) {
    double s = 0;
    for (const cv::Point2d& p : truth) {
        const double d = c.distance(p);
        if (!std::isfinite(d)) return std::numeric_limits<double>::infinity();
        s += d * d;
    }
    return std::sqrt(s / truth.size());
}

}  // namespace exp_ba

#endif
