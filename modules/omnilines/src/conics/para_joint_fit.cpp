// SPDX-License-Identifier: Apache-2.0
// Joint estimation of K paracatadioptric line-images [BA §3.3] under the conditions of
// [BA eq 12-14]. The conditions say that all K conics lie in the set
//   (a, beta a, gamma a, d, e, -(kappa a + 2 c_x d + 2 c_y e))
// for common globals (corrected eq. 10, see para_internal.hpp). Instead of a penalty with a
// finite lambda (eq. 17, 18, 20), the constraints are imposed exactly by fitting each conic
// inside that 3-dimensional set: for fixed globals every conic is a 3x3 generalised eigenvector
// (the restricted form of eq. 9 / 19), and Levenberg-Marquardt runs over the globals only
// (variable projection). This is the lambda -> infinity limit of eq. 17 and eq. 20.
#include <Eigen/Eigenvalues>
#include <cmath>

#include "conics/barreto_levenberg_marquardt.hpp"
#include "conics/para_internal.hpp"

namespace cv {
namespace omnilines {
namespace para_detail {

using conic_detail::Matrix6;
using conic_detail::Vector6;

Eigen::Matrix<double, 6, 3> admissibleBasis(const Globals& g) {
    Eigen::Matrix<double, 6, 3> P = Eigen::Matrix<double, 6, 3>::Zero();
    P.col(0) << 1, g.beta, g.gamma(), 0, 0, -g.w(0);
    P.col(1) << 0, 0, 0, 1, 0, -g.w(1);
    P.col(2) << 0, 0, 0, 0, 1, -g.w(2);
    return P;
}

bool intrinsicsFromGlobals(const Globals& g, Eigen::Matrix3d* H) {
    const double r = std::exp(g.logRc), gamma = g.gamma();
    const double cx = g.w(1) / 2, cy = g.w(2) / 2;
    const double rf2 = g.w(0) - (cx * cx + 2 * g.beta * cx * cy + gamma * cy * cy);
    if (!(rf2 > 0) || !std::isfinite(rf2)) return false;
    const double f = std::sqrt(rf2) / r, s = -g.beta * f / r;
    *H << r * f, s, cx, 0, f / r, cy, 0, 0, 1;
    return H->allFinite();
}

LineData makeLineData(const std::vector<Point2d>& pts) {
    LineData d;
    d.S = conic_detail::scatterMatrix(pts);
    Eigen::SelfAdjointEigenSolver<Matrix6> es(d.S);
    d.root = es.eigenvalues().cwiseMax(0).cwiseSqrt().asDiagonal() * es.eigenvectors().transpose();
    d.N = Matrix6::Identity();
    return d;
}

namespace {

//! The best conic of one line in the column space of P; false if degenerate.
bool fitInSubspace(const LineData& line, const Eigen::MatrixXd& P, Vector6* w) {
    Eigen::VectorXd x;
    if (!conic_detail::smallestGeneralizedEigenvector(P.transpose() * line.S * P,
                                                      P.transpose() * line.N * P, &x, nullptr))
        return false;
    *w = P * x;
    const double n = std::sqrt(w->dot(line.N * *w));
    if (!(n > 0)) return false;
    *w /= n;
    return w->allFinite();
}

//! Least-squares kappa, 2 c_x, 2 c_y from [a_i d_i e_i] w = -f_i (the system after eq. 13).
Eigen::Vector3d hyperplaneOf(const std::vector<Vector6>& conics) {
    Eigen::MatrixXd A(conics.size(), 3);
    Eigen::VectorXd b(conics.size());
    for (size_t i = 0; i < conics.size(); ++i) {
        const Vector6 c = conics[i].normalized();
        A.row(i) << c(0), c(3), c(4);
        b(i) = -c(5);
    }
    return A.colPivHouseholderQr().solve(b);
}

/** The variable-projection problem over the free globals. Conic signs follow @p refs so that
    the residual vector is continuous in the globals. */
struct VarPro {
    const std::vector<LineData>* lines;
    std::vector<Vector6> refs;
    Globals base;
    bool freeBeta, freeRc;

    int dof() const { return (freeBeta ? 1 : 0) + (freeRc ? 1 : 0) + 3; }
    Eigen::VectorXd pack(const Globals& g) const {
        Eigen::VectorXd x(dof());
        int k = 0;
        if (freeBeta) x(k++) = g.beta;
        if (freeRc) x(k++) = g.logRc;
        x.segment<3>(k) = g.w;
        return x;
    }
    Globals unpack(const Eigen::VectorXd& x) const {
        Globals g = base;
        int k = 0;
        if (freeBeta) g.beta = x(k++);
        if (freeRc) g.logRc = x(k++);
        g.w = x.segment<3>(k);
        return g;
    }
    bool conics(const Globals& g, std::vector<Vector6>* out, Eigen::VectorXd* r) const {
        const Eigen::MatrixXd P = admissibleBasis(g);
        const size_t K = lines->size();
        if (out) out->resize(K);
        if (r) r->resize(6 * K);
        for (size_t i = 0; i < K; ++i) {
            Vector6 w;
            if (!fitInSubspace((*lines)[i], P, &w)) return false;
            if (w.dot(refs[i]) < 0) w = -w;
            if (out) (*out)[i] = w;
            if (r) r->segment<6>(6 * i) = (*lines)[i].root * w;
        }
        return true;
    }
};

bool solveVarPro(VarPro& vp, const Globals& start, int maxIterations, double tolerance,
                 JointFitResult* out) {
    lm::Problem prob;
    prob.dof = vp.dof();
    prob.residual = [&](const Eigen::VectorXd& x, Eigen::VectorXd* r) {
        const Globals g = vp.unpack(x);
        if (!(std::abs(g.logRc) < 5)) return false;  // r_c within [e^-5, e^5]
        return vp.conics(g, nullptr, r);
    };
    lm::Options lo;
    lo.maxIterations = maxIterations;
    lo.tolerance = tolerance;
    lo.numericStep = 1e-7;
    const lm::Result res = lm::minimize(prob, vp.pack(start), lo);
    if (!res.ok) return false;
    out->globals = vp.unpack(res.x);
    out->iterations = res.iterations;
    out->converged = res.converged;
    out->cost = 2 * res.cost;
    return vp.conics(out->globals, &out->conics, nullptr);
}

}  // namespace

bool fitSkewlessKnownAspect(const std::vector<LineData>& lines, double rc, int maxIterations,
                            double tolerance, JointFitResult* out) {
    // Eq. 19: b = 0 and c = r_c^4 a leave (a, d, e, f) per conic; the block-diagonal
    // eigenproblem of B'^T B' splits into one 4x4 problem per line (its eigenvectors are the
    // per-block ones), each normalised on its own.
    const double r4 = std::pow(rc, 4);
    Eigen::Matrix<double, 6, 4> P = Eigen::Matrix<double, 6, 4>::Zero();
    P.col(0) << 1, 0, r4, 0, 0, 0;
    P(3, 1) = P(4, 2) = P(5, 3) = 1;
    std::vector<Vector6> conics(lines.size());
    for (size_t i = 0; i < lines.size(); ++i)
        if (!fitInSubspace(lines[i], P, &conics[i])) return false;
    Globals g;
    g.beta = 0;
    g.logRc = std::log(rc);
    g.w = hyperplaneOf(conics);
    out->globals = g;
    out->conics = conics;
    out->iterations = 0;
    out->converged = true;
    if (lines.size() == 3) return true;  // eq. 14 is empty: the closed form is the answer
    // K > 3: eq. 20 (nu_i = 0 for i >= 4), from the eigen solution.
    VarPro vp{&lines, conics, g, false, false};
    return solveVarPro(vp, g, maxIterations, tolerance, out);
}

bool fitGeneral(const std::vector<LineData>& lines, const std::vector<Vector6>& start,
                bool zeroSkew, double rc, bool closedFormStart, int maxIterations, double tolerance,
                JointFitResult* out) {
    // Start 1 [BA §5.3]: globals from the (unconstrained) AMS conics: beta and gamma by least
    // squares on b_i = beta a_i, c_i = gamma a_i (eq. 12-13), the hyperplane by the system
    // after eq. 13.
    double sab = 0, sac = 0, saa = 0;
    std::vector<Vector6> refs;
    for (const Vector6& c0 : start) {
        const Vector6 c = c0.normalized();
        refs.push_back(c);
        saa += c(0) * c(0);
        sab += c(0) * c(1);
        sac += c(0) * c(2);
    }
    if (!(saa > 0)) return false;
    Globals g;
    g.beta = zeroSkew ? 0.0 : sab / saa;
    const double r4 = sac / saa - g.beta * g.beta;
    g.logRc = rc > 0 ? std::log(rc) : (r4 > 0 ? 0.25 * std::log(r4) : 0.0);
    if (!(std::abs(g.logRc) < 5)) g.logRc = 0;
    g.w = hyperplaneOf(refs);
    std::vector<JointFitResult> results;
    {
        VarPro vp{&lines, refs, g, !zeroSkew, !(rc > 0)};
        JointFitResult r;
        if (solveVarPro(vp, g, maxIterations, tolerance, &r)) results.push_back(r);
    }
    // Start 2: the skewless closed form (eq. 19) with r_c = 1 or the given r_c.
    JointFitResult closed;
    if (closedFormStart &&
        fitSkewlessKnownAspect(lines, rc > 0 ? rc : 1.0, maxIterations, tolerance, &closed)) {
        VarPro vp{&lines, closed.conics, closed.globals, !zeroSkew, !(rc > 0)};
        JointFitResult r;
        if (solveVarPro(vp, closed.globals, maxIterations, tolerance, &r)) results.push_back(r);
    }
    int best = -1;
    for (size_t k = 0; k < results.size(); ++k) {
        Eigen::Matrix3d H;
        if (!intrinsicsFromGlobals(results[k].globals, &H)) continue;
        if (best < 0 || results[k].cost < results[best].cost) best = static_cast<int>(k);
    }
    if (best < 0) {
        if (results.empty()) return false;
        best = 0;  // inadmissible: Table 1 reports the non-definite absolute conic
    }
    *out = results[best];
    return true;
}

}  // namespace para_detail
}  // namespace omnilines
}  // namespace cv
