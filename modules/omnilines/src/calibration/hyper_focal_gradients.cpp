// SPDX-License-Identifier: Apache-2.0
// hyperFocalFromGradients(): the hyper focal f from three edge points and their gradients
// [BC App. B, eq 41-45] (doc/derivations/hyper-focal.md).
#include <cmath>
#include <opencv2/omnilines/hyper_focal.hpp>

namespace cv {
namespace omnilines {

namespace {

//! Grid points of the bracketing scan over log f.
const int kScanPoints = 96;
//! Bisection steps per bracket: 2^-60 of a grid cell.
const int kBisections = 60;

//! g(f) = sum_i w_i / sqrt(r_i^2 + f^2) [BC eq 45].
double focalCondition(const double w[3], const double r2[3], double f) {
    double g = 0;
    for (int i = 0; i < 3; ++i) g += w[i] / std::sqrt(r2[i] + f * f);
    return g;
}

}  // namespace

int hyperFocalFromGradients(const std::vector<Point2d>& centred,
                            const std::vector<Point2d>& gradients, double fMin, double fMax,
                            std::vector<double>& roots) {
    if (centred.size() != 3 || gradients.size() != 3)
        CV_Error(Error::StsBadArg, "hyperFocalFromGradients: three points and three gradients");
    if (!(fMin > 0 && fMax > fMin && std::isfinite(fMax)))
        CV_Error(Error::StsBadArg, "hyperFocalFromGradients: needs 0 < fMin < fMax");
    roots.clear();
    // w_i = (cross product of the other two gradients, in cyclic order) times
    // (x_i grad_y_i - y_i grad_x_i) [BC eq 42-44]: the cofactors of the third column of the
    // 3x3 system [BC eq 40] in n.
    const Point2d* g = gradients.data();
    const Point2d* p = centred.data();
    double w[3], r2[3];
    for (int i = 0; i < 3; ++i) {
        const Point2d& a = g[(i + 1) % 3];
        const Point2d& b = g[(i + 2) % 3];
        w[i] = (a.x * b.y - b.x * a.y) * (p[i].x * g[i].y - p[i].y * g[i].x);
        r2[i] = p[i].x * p[i].x + p[i].y * p[i].y;
        if (!std::isfinite(w[i]) || !std::isfinite(r2[i])) return 0;
    }
    // Parallel gradients (or points on a ray through the centre) make every w_i zero: the
    // condition holds for any f and tells nothing.
    if (w[0] == 0 && w[1] == 0 && w[2] == 0) return 0;
    const double step = std::log(fMax / fMin) / (kScanPoints - 1);
    double f0 = fMin, g0 = focalCondition(w, r2, f0);
    for (int k = 1; k < kScanPoints; ++k) {
        const double f1 = fMin * std::exp(step * k), g1 = focalCondition(w, r2, f1);
        if (g0 == 0) {
            roots.push_back(f0);
        } else if (g0 * g1 < 0) {
            double lo = f0, hi = f1, glo = g0;
            for (int it = 0; it < kBisections; ++it) {
                const double mid = std::sqrt(lo * hi), gm = focalCondition(w, r2, mid);
                if ((gm < 0) == (glo < 0)) {
                    lo = mid;
                    glo = gm;
                } else {
                    hi = mid;
                }
            }
            roots.push_back(std::sqrt(lo * hi));
        }
        f0 = f1;
        g0 = g1;
    }
    if (g0 == 0) roots.push_back(f0);
    return static_cast<int>(roots.size());
}

}  // namespace omnilines
}  // namespace cv
