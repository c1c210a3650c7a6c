// SPDX-License-Identifier: Apache-2.0
// Robust statistics (robust_statistics.hpp).
#include "numerics/robust_statistics.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace cv {
namespace omnilines {
namespace robust {

double median(std::vector<double> v) {
    CV_Assert(!v.empty());
    const size_t h = v.size() / 2;
    std::nth_element(v.begin(), v.begin() + h, v.end());
    if (v.size() % 2) return v[h];
    return 0.5 * (v[h] + *std::max_element(v.begin(), v.begin() + h));
}

double weightedMedian(const std::vector<double>& values, const std::vector<double>& weights) {
    CV_Assert(!values.empty() && values.size() == weights.size());
    std::vector<int> order(values.size());
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(),
              [&](int a, int b) { return values[a] != values[b] ? values[a] < values[b] : a < b; });
    double total = 0;
    for (double w : weights) total += std::max(0.0, w);
    if (!(total > 0)) return values[order[(order.size() - 1) / 2]];
    double acc = 0;
    for (int i : order) {
        acc += std::max(0.0, weights[i]);
        if (acc >= 0.5 * total) return values[i];
    }
    return values[order.back()];
}

double medianAbsoluteDeviation(const std::vector<double>& values, double centre) {
    std::vector<double> dev;
    dev.reserve(values.size());
    for (double v : values) dev.push_back(std::abs(v - centre));
    return median(std::move(dev));
}

namespace {

//! The coefficients (D, E, F) of the fit of the @p count points (px(i), py(i)) about @p o.
template <class X, class Y>
bool kasaCoefficients(X px, Y py, int count, Point2d o, KasaSolve how, Vec3d& sol) {
    if (how == KASA_SVD) {
        Mat A(count, 3, CV_64F), b(count, 1, CV_64F), s;
        for (int i = 0; i < count; ++i) {
            const double x = px(i) - o.x, y = py(i) - o.y;
            A.at<double>(i, 0) = x;
            A.at<double>(i, 1) = y;
            A.at<double>(i, 2) = 1;
            b.at<double>(i) = -(x * x + y * y);
        }
        if (!solve(A, b, s, DECOMP_SVD)) return false;
        sol = Vec3d(s.at<double>(0), s.at<double>(1), s.at<double>(2));
        return true;
    }
    Matx33d A = Matx33d::zeros();
    Vec3d rhs(0, 0, 0);
    for (int i = 0; i < count; ++i) {
        const double x = px(i) - o.x, y = py(i) - o.y;
        const Vec3d row(x, y, 1);
        const double q = -(x * x + y * y);
        for (int r = 0; r < 3; ++r) {
            rhs[r] += row[r] * q;
            for (int k = 0; k < 3; ++k) A(r, k) += row[r] * row[k];
        }
    }
    return solve(A, rhs, sol, DECOMP_CHOLESKY);
}

//! The fit of the @p count points (px(i), py(i)) about @p o.
template <class X, class Y>
bool kasa(X px, Y py, int count, Point2d o, KasaSolve how, CircleFit& circle) {
    Vec3d sol;
    if (count < 3 || !kasaCoefficients(px, py, count, o, how, sol)) return false;
    const double cx = -sol[0] / 2, cy = -sol[1] / 2;
    const double rr = cx * cx + cy * cy - sol[2];
    if (!(rr > 0)) return false;
    const double radius = std::sqrt(rr);
    double sq = 0;
    for (int i = 0; i < count; ++i) {
        const double d = std::hypot(px(i) - o.x - cx, py(i) - o.y - cy) - radius;
        sq += d * d;
    }
    circle.centre = Point2d(cx, cy);
    circle.radius = radius;
    circle.rms = std::sqrt(sq / count);
    return std::isfinite(radius) && std::isfinite(circle.rms);
}

}  // namespace

bool fitCircleKasa(const float* x, const float* y, int count, Point2d origin, CircleFit& circle,
                   KasaSolve solve) {
    return kasa([x](int i) { return x[i]; }, [y](int i) { return y[i]; }, count, origin, solve,
                circle);
}

bool fitCircleKasa(const std::vector<Point2d>& points, Point2d origin, CircleFit& circle,
                   KasaSolve solve) {
    return kasa([&points](int i) { return points[i].x; }, [&points](int i) { return points[i].y; },
                static_cast<int>(points.size()), origin, solve, circle);
}

}  // namespace robust
}  // namespace omnilines
}  // namespace cv
