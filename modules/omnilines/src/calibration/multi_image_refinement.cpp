// SPDX-License-Identifier: Apache-2.0
// Joint refinement of one r_vl (and one principal point) over several images of one camera: the
// single-image refinement of the detector [BC §5, last step] summed over every image's
// line-images, with a Cauchy loss of the first-order geometric distance [BC eq 10, 21-22]
// (detection::residualAndGradient, whose derivatives a finite-difference test pins). The
// principal point enters through the centred coordinates (x - u0, y - v0), so its derivative is
// minus the derivative in the point, taken here by central differences.
#include "calibration/multi_image_refinement.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

#include "geometry/line_image_geometry.hpp"
#include "numerics/bounded_lbfgs.hpp"

namespace cv {
namespace omnilines {
namespace multi {

namespace {

using detection::ModelEval;
using detection::residualAndGradient;

//! Points must stay within this share of the domain radius (as in the detector's refinement).
//! The principal point moves at most this share of R0 from its start.
const double kPrincipalPointRange = 0.03;
/** Points farther than this share of the domain radius (at R0, from the start principal point)
    are left out, so that R and the principal point have room to move without any point leaving
    the domain (orthographic r <= R, equisolid r < sqrt2 R). */
const double kRimShare = 0.9;
//! Step of the central differences in the principal point, pixels.
const double kStep = 1e-3;

struct Line {
    Vec3d n0, e1, e2;
    std::vector<Point2d> pts;
};

struct Objective {
    const ModelEval* model = nullptr;
    double R0 = 0, c2 = 1;
    Point2d pp0;
    bool withPP = false;
    std::vector<Line> lines;

    int offset() const { return withPP ? 3 : 1; }
    Point2d pp(const double* x) const { return withPP ? pp0 + R0 * Point2d(x[1], x[2]) : pp0; }
    Vec3d normal(size_t j, const double* x, double* len) const {
        const Line& L = lines[j];
        const int o = offset() + 2 * static_cast<int>(j);
        const Vec3d m = L.n0 + x[o] * L.e1 + x[o + 1] * L.e2;
        *len = norm(m);
        return m / *len;
    }
};

//! e and its derivatives: de/dR, de/d(u0, v0) (by central differences), de/dn.
struct PointTerms {
    double e = 0, dR = 0, du0 = 0, dv0 = 0;
    Vec3d dn;
};

bool evaluatePoint(const Objective& P, double cx, double cy, double R, const Vec3d& n,
                   bool derivatives, PointTerms& t) {
    t.e = residualAndGradient(*P.model, cx, cy, R, n, derivatives ? &t.dn : nullptr,
                              derivatives ? &t.dR : nullptr);
    if (!std::isfinite(t.e)) return false;
    if (derivatives && P.withPP) {
        const double ex1 = residualAndGradient(*P.model, cx + kStep, cy, R, n, nullptr, nullptr);
        const double ex0 = residualAndGradient(*P.model, cx - kStep, cy, R, n, nullptr, nullptr);
        const double ey1 = residualAndGradient(*P.model, cx, cy + kStep, R, n, nullptr, nullptr);
        const double ey0 = residualAndGradient(*P.model, cx, cy - kStep, R, n, nullptr, nullptr);
        if (!std::isfinite(ex1 + ex0 + ey1 + ey0)) return false;
        // cx = x - u0: de/du0 = -de/dcx
        t.du0 = -(ex1 - ex0) / (2 * kStep);
        t.dv0 = -(ey1 - ey0) / (2 * kStep);
    }
    return true;
}

double objective(unsigned n, const double* x, double* grad, void* data) {
    const Objective& P = *static_cast<const Objective*>(data);
    const double R = P.R0 * std::exp(x[0]);
    const Point2d pp = P.pp(x);
    double f = 0;
    if (grad) std::fill(grad, grad + n, 0.0);
    for (size_t j = 0; j < P.lines.size(); ++j) {
        double len;
        const Vec3d nj = P.normal(j, x, &len);
        const int o = P.offset() + 2 * static_cast<int>(j);
        for (const Point2d& p : P.lines[j].pts) {
            PointTerms t;
            if (!evaluatePoint(P, p.x - pp.x, p.y - pp.y, R, nj, grad != nullptr, t))
                return HUGE_VAL;
            const double q = 1 + t.e * t.e / P.c2;
            f += P.c2 * std::log(q);
            if (!grad) continue;
            const double w = 2 * t.e / q;  // rho'(e)
            grad[0] += w * t.dR * R;
            if (P.withPP) {
                grad[1] += w * t.du0 * P.R0;
                grad[2] += w * t.dv0 * P.R0;
            }
            // e is homogeneous of degree 0 in n: de/dn is orthogonal to n, the
            // normalisation only divides by |m|.
            grad[o] += w * t.dn.dot(P.lines[j].e1) / len;
            grad[o + 1] += w * t.dn.dot(P.lines[j].e2) / len;
        }
    }
    return f;
}

using detection::basisOf;

/** Curvature-based uncertainty at x: the sandwich covariance H^-1 B H^-1 of an M-estimator, with
    H = sum psi'(e) J J^T the Gauss-Newton curvature of the Cauchy cost (psi = e / q,
    psi' = (1 - e^2 / c^2) / q^2 clamped at 0, q = 1 + e^2 / c^2) and B = sum psi(e)^2 J J^T,
    scaled by N / (N - parameters). The normals are eliminated by their Schur complement (each
    line's 2x2 block): the global rows of H^-1 J_i are S^-1 v_i with v_i = j_g - B_j^T A_j^-1 j_n,
    so the global block is S^-1 (sum psi^2 v v^T) S^-1. Fills sigmaR, sigmaPrincipalPoint, rms. */
void curvatureUncertainty(const Objective& P, const std::vector<double>& x, JointSolution& s) {
    const int G = P.offset();  // global parameters: R (and u0, v0), in pixels
    Eigen::MatrixXd S = Eigen::MatrixXd::Zero(G, G), M = Eigen::MatrixXd::Zero(G, G);
    double squares = 0;
    size_t count = 0, active = 0;
    struct Row {
        Eigen::Vector2d jn;
        Eigen::VectorXd jg;
        double psi;
    };
    std::vector<Row> rows;
    for (size_t j = 0; j < P.lines.size(); ++j) {
        double len;
        const Vec3d nj = P.normal(j, x.data(), &len);
        Vec3d e1, e2;
        basisOf(nj, e1, e2);
        Eigen::Matrix2d A = Eigen::Matrix2d::Zero();
        Eigen::MatrixXd B = Eigen::MatrixXd::Zero(2, G);
        rows.clear();
        for (const Point2d& p : P.lines[j].pts) {
            PointTerms t;
            if (!evaluatePoint(P, p.x - s.principalPoint.x, p.y - s.principalPoint.y, s.R, nj, true,
                               t))
                continue;
            const double u = t.e * t.e / P.c2, q = 1 + u;
            const double dpsi = std::max(0.0, (1 - u) / (q * q));
            Row r{Eigen::Vector2d(t.dn.dot(e1), t.dn.dot(e2)), Eigen::VectorXd(G), t.e / q};
            r.jg(0) = t.dR;
            if (P.withPP) {
                r.jg(1) = t.du0;
                r.jg(2) = t.dv0;
            }
            A += dpsi * r.jn * r.jn.transpose();
            B += dpsi * r.jn * r.jg.transpose();
            S += dpsi * r.jg * r.jg.transpose();
            squares += t.e * t.e;
            rows.push_back(r);
        }
        if (rows.empty()) continue;
        ++active;
        count += rows.size();
        const Eigen::FullPivLU<Eigen::Matrix2d> lu(A);
        const bool eliminate = lu.isInvertible();
        Eigen::MatrixXd AinvB = Eigen::MatrixXd::Zero(2, G);
        if (eliminate) {
            AinvB = lu.solve(B);
            S -= B.transpose() * AinvB;
        }
        for (const Row& r : rows) {
            const Eigen::VectorXd v = r.jg - AinvB.transpose() * r.jn;
            M += r.psi * r.psi * v * v.transpose();
        }
    }
    if (count == 0) return;
    s.rms = std::sqrt(squares / count);
    const double dof = static_cast<double>(count) - G - 2.0 * active;
    if (!(dof > 0)) return;
    const Eigen::FullPivLU<Eigen::MatrixXd> lu(S);
    if (!lu.isInvertible()) return;
    const Eigen::MatrixXd Sinv = lu.inverse();
    const Eigen::MatrixXd cov = (static_cast<double>(count) / dof) * Sinv * M * Sinv;
    s.sigmaR = std::sqrt(std::max(0.0, cov(0, 0)));
    if (P.withPP)
        s.sigmaPrincipalPoint =
            Point2d(std::sqrt(std::max(0.0, cov(1, 1))), std::sqrt(std::max(0.0, cov(2, 2))));
}

}  // namespace

JointSolution refineAcrossImages(const ModelEval& model, const JointProblem& problem) {
    JointSolution s;
    s.R = problem.R0;
    s.principalPoint = problem.principalPoint;
    for (const JointLine& l : problem.lines) s.normals.push_back(l.normal);
    if (problem.lines.empty() || !(problem.R0 > 0)) return s;

    Objective P;
    P.model = &model;
    P.R0 = problem.R0;
    P.c2 = problem.robustScalePx * problem.robustScalePx;
    P.pp0 = problem.principalPoint;
    P.withPP = problem.refinePrincipalPoint;
    const double perUnit = model.maxFitRadius(1.0);
    const bool bounded = std::isfinite(perUnit) && model.ops->scalesWithRvl;
    const double rim = bounded ? kRimShare * perUnit * P.R0 : HUGE_VAL;
    double maxR = 0;
    for (const JointLine& l : problem.lines) {
        Line L;
        L.n0 = l.normal / norm(l.normal);
        basisOf(L.n0, L.e1, L.e2);
        for (const Point2d& p : l.points)
            if (norm(p - P.pp0) <= rim) {
                L.pts.push_back(p);
                maxR = std::max(maxR, norm(p - P.pp0));
            }
        P.lines.push_back(std::move(L));
    }
    const unsigned n = static_cast<unsigned>(P.offset() + 2 * P.lines.size());
    std::vector<double> x(n, 0.0), lo(n, -0.5), hi(n, 0.5);
    lo[0] = std::log(1 / 1.5);
    hi[0] = std::log(1.5);
    if (P.withPP) {
        lo[1] = lo[2] = -kPrincipalPointRange;
        hi[1] = hi[2] = kPrincipalPointRange;
        maxR += std::sqrt(2.0) * kPrincipalPointRange * P.R0;
    }
    // Keep every point inside the model's domain (orthographic r <= R, equisolid r < sqrt2 R):
    // near its limit every first-order distance tends to 0 and a smaller R would win.
    if (bounded) lo[0] = std::max(lo[0], std::log(maxR / perUnit / P.R0));
    if (!(lo[0] < 0)) return s;
    if (!detection::minimiseBoundedLbfgs(objective, &P, x, lo, hi, problem.maxEvaluations, 1e-11,
                                         1e-10))
        return s;
    s.R = P.R0 * std::exp(x[0]);
    s.principalPoint = P.pp(x.data());
    for (size_t j = 0; j < P.lines.size(); ++j) {
        double len;
        const Vec3d nj = P.normal(j, x.data(), &len);
        s.normals[j] = nj[2] < 0 ? -nj : nj;
    }
    s.ok = true;
    curvatureUncertainty(P, x, s);
    return s;
}

}  // namespace multi
}  // namespace omnilines
}  // namespace cv
