// SPDX-License-Identifier: Apache-2.0
// Joint refinement of r_vl, the principal point (u0, v0) and the normals of the line-images of a
// detection: the refinement of detector_refinement.cpp with two more unknowns. The residual is
// the first-order geometric distance e = d / |grad d| [BC eq 10, 21-22] of the centred point
// (u - u0, v - v0); its derivative with respect to the centred point is derived in
// doc/principal-point-and-model.md and pinned by a finite-difference test.
#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <opencv2/omnilines/principal_point.hpp>

#include "geometry/line_image_geometry.hpp"
#include "numerics/bounded_lbfgs.hpp"

namespace cv {
namespace omnilines {
namespace detection {

namespace {

const size_t kPointsPerLine = 160;
const double kCauchyScale = 1.0;  // px, as LineImageDetector::Params::robustScalePx
const double kCapPx = 3.0;        // a point outside the domain costs as much as e = 3 px

struct PPLine {
    Vec3d n0, e1, e2;
    std::vector<double> u, v;
};

struct PPProblem {
    ModelEval model;
    double R0 = 0;
    Point2d pp0;
    std::vector<PPLine> lines;
};

Vec3d normalOf(const PPLine& L, double a, double b, double* len) {
    const Vec3d m = L.n0 + a * L.e1 + b * L.e2;
    *len = norm(m);
    return m / *len;
}

//! Residual of one point at the parameters x, with its gradient row (or NaN outside the domain).
double pointResidual(const PPProblem& P, const double* x, size_t j, size_t i, double* row) {
    const PPLine& L = P.lines[j];
    const double R = P.R0 * std::exp(x[0]);
    const double cx = L.u[i] - (P.pp0.x + x[1]), cy = L.v[i] - (P.pp0.y + x[2]);
    const double rMax = P.model.maxFitRadius(R);
    if (std::isfinite(rMax) && std::hypot(cx, cy) > rMax) return std::nan("");
    double len;
    const Vec3d n = normalOf(L, x[3 + 2 * j], x[4 + 2 * j], &len);
    Vec3d dn;
    double dR;
    Vec2d dc;
    const double e = residualWithPointGradient(P.model, cx, cy, R, n, row ? &dn : nullptr,
                                               row ? &dR : nullptr, row ? &dc : nullptr);
    if (row && std::isfinite(e)) {
        row[0] = dR * R;
        row[1] = -dc[0];
        row[2] = -dc[1];
        // e is homogeneous of degree 0 in n: de/dn is orthogonal to n.
        row[3] = dn.dot(L.e1) / len;
        row[4] = dn.dot(L.e2) / len;
    }
    return e;
}

double objective(unsigned n, const double* x, double* grad, void* data) {
    const PPProblem& P = *static_cast<const PPProblem*>(data);
    const double c2 = kCauchyScale * kCauchyScale;
    const double cap = c2 * std::log(1 + kCapPx * kCapPx / c2);
    if (grad) std::fill(grad, grad + n, 0.0);
    double f = 0, row[5];
    for (size_t j = 0; j < P.lines.size(); ++j)
        for (size_t i = 0; i < P.lines[j].u.size(); ++i) {
            const double e = pointResidual(P, x, j, i, grad ? row : nullptr);
            if (!std::isfinite(e)) {
                f += cap;
                continue;
            }
            const double q = 1 + e * e / c2;
            f += c2 * std::log(q);
            if (!grad) continue;
            const double w = 2 * e / q;
            for (int t = 0; t < 3; ++t) grad[t] += w * row[t];
            grad[3 + 2 * j] += w * row[3];
            grad[4 + 2 * j] += w * row[4];
        }
    return f;
}

/** Gauss-Newton covariance of (u0, v0) at x: the Cauchy (IRLS) weighted normal matrix with r_vl
    and the normals eliminated (Schur complement), scaled by the weighted residual variance. */
Matx22d pointCovariance(const PPProblem& P, const std::vector<double>& x) {
    const int n = static_cast<int>(x.size());
    Eigen::MatrixXd H = Eigen::MatrixXd::Zero(n, n);
    double sq = 0;
    int count = 0;
    double row[5];
    for (size_t j = 0; j < P.lines.size(); ++j)
        for (size_t i = 0; i < P.lines[j].u.size(); ++i) {
            const double e = pointResidual(P, x.data(), j, i, row);
            if (!std::isfinite(e)) continue;
            const double w = 1 / (1 + e * e / (kCauchyScale * kCauchyScale));
            Eigen::VectorXd J = Eigen::VectorXd::Zero(n);
            for (int t = 0; t < 3; ++t) J[t] = row[t];
            J[3 + 2 * j] = row[3];
            J[4 + 2 * j] = row[4];
            H.selfadjointView<Eigen::Lower>().rankUpdate(J, w);
            sq += w * e * e;
            ++count;
        }
    H = H.selfadjointView<Eigen::Lower>();
    const double inf = std::numeric_limits<double>::infinity();
    if (count <= n) return Matx22d(inf, 0, 0, inf);
    const double sigma2 = sq / (count - n);
    // Order: (u0, v0) | (R, normals).
    std::vector<int> others = {0};
    for (int t = 3; t < n; ++t) others.push_back(t);
    const int m = static_cast<int>(others.size());
    Eigen::Matrix2d App;
    App << H(1, 1), H(1, 2), H(2, 1), H(2, 2);
    Eigen::MatrixXd Apo(2, m), Aoo(m, m);
    for (int a = 0; a < m; ++a) {
        Apo(0, a) = H(1, others[a]);
        Apo(1, a) = H(2, others[a]);
        for (int b = 0; b < m; ++b) Aoo(a, b) = H(others[a], others[b]);
    }
    const Eigen::MatrixXd pinv = Aoo.completeOrthogonalDecomposition().pseudoInverse();
    const Eigen::Matrix2d S = App - Apo * pinv * Apo.transpose();
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> es(S);
    const double scale = std::max(App.trace(), 1e-300);
    if (!(es.eigenvalues()[0] > 1e-9 * scale)) return Matx22d(inf, 0, 0, inf);
    const Eigen::Matrix2d C = sigma2 * S.inverse();
    return Matx22d(C(0, 0), C(0, 1), C(1, 0), C(1, 1));
}

}  // namespace
}  // namespace detection

bool refinePrincipalPoint(const DetectionResult& det, double stepPx, int maxLines, Point2d& pp,
                          double& rvl, Matx22d& covariance) {
    using namespace detection;
    const double inf = std::numeric_limits<double>::infinity();
    pp = det.principalPoint;
    rvl = det.rvl;
    covariance = Matx22d(inf, 0, 0, inf);
    if (!det.found()) CV_Error(Error::StsBadArg, "refinePrincipalPoint: an empty detection");
    if (!(stepPx > 0) || !std::isfinite(stepPx) || maxLines < 1)
        CV_Error(Error::StsBadArg, "refinePrincipalPoint: stepPx must be > 0 and maxLines >= 1");
    PPProblem P;
    P.model = ModelEval(det.model, det.hyperFocal);
    P.R0 = det.rvl;
    P.pp0 = det.principalPoint;
    // The longest line-images (result.lines is sorted longest first).
    for (const DetectedLineImage& l : det.lines) {
        if (static_cast<int>(P.lines.size()) >= maxLines) break;
        if (l.inliers.size() < 3) continue;
        PPLine L;
        L.n0 = l.normal / norm(l.normal);
        basisOf(L.n0, L.e1, L.e2);
        const size_t stride = std::max<size_t>(1, l.inliers.size() / kPointsPerLine);
        for (size_t i = 0; i < l.inliers.size(); i += stride) {
            L.u.push_back(l.inliers[i].x);
            L.v.push_back(l.inliers[i].y);
        }
        P.lines.push_back(std::move(L));
    }
    if (P.lines.empty()) return false;
    const unsigned n = static_cast<unsigned>(3 + 2 * P.lines.size());
    std::vector<double> x(n, 0.0), lo(n, -0.5), hi(n, 0.5);
    lo[0] = std::log(1 / 1.5);
    hi[0] = std::log(1.5);
    // As refineJointly: every point inside the fitted part of the domain at the start (near its
    // limit every first-order distance tends to 0).
    double maxR = 0;
    for (const PPLine& L : P.lines)
        for (size_t i = 0; i < L.u.size(); ++i)
            maxR = std::max(maxR, std::hypot(L.u[i] - P.pp0.x, L.v[i] - P.pp0.y));
    const double perUnit = P.model.maxFitRadius(1.0);
    if (std::isfinite(perUnit) && P.model.ops->scalesWithRvl)
        lo[0] = std::max(lo[0], std::log(maxR / perUnit / P.R0));
    if (!(lo[0] < hi[0])) return false;
    x[0] = std::max(0.0, lo[0]);
    lo[1] = lo[2] = -stepPx;
    hi[1] = hi[2] = stepPx;
    if (!detection::minimiseBoundedLbfgs(objective, &P, x, lo, hi, 400, 1e-12, 1e-10)) return false;
    pp = Point2d(P.pp0.x + x[1], P.pp0.y + x[2]);
    rvl = P.R0 * std::exp(x[0]);
    covariance = pointCovariance(P, x);
    return true;
}

}  // namespace omnilines
}  // namespace cv
