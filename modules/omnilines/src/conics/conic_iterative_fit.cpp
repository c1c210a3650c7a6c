// SPDX-License-Identifier: Apache-2.0
// The iterative conic fitters of [BA §2.2]: GRAD (items 4: the algebraic distance divided by
// the gradient norm, i.e. the Sampson distance) and ORTHO (item 5: the orthogonal distance),
// both by Levenberg-Marquardt over the unit coefficient vector, with analytic Jacobians.
#include <cmath>

#include "conics/barreto_levenberg_marquardt.hpp"
#include "conics/conic_fitting_internal.hpp"

namespace cv {
namespace omnilines {
namespace conic_detail {

Eigen::MatrixXd sphereTangentBasis(const Eigen::VectorXd& w) {
    // The last columns of a Householder reflection that maps e_1 to w span w's complement.
    const Eigen::Index n = w.size();
    Eigen::HouseholderQR<Eigen::MatrixXd> qr(w.normalized());
    const Eigen::MatrixXd Q = qr.householderQ() * Eigen::MatrixXd::Identity(n, n);
    return Q.rightCols(n - 1);
}

Eigen::VectorXd spherePlus(const Eigen::VectorXd& w, const Eigen::VectorXd& delta) {
    return (w + sphereTangentBasis(w) * delta).normalized();
}

namespace {

// Sampson residual r_i = F(p_i) / |grad F(p_i)| and its derivative in w:
// dr/dw = m / |g| - F (g_x m_x + g_y m_y) / |g|^3 with m, m_x, m_y the rows of eq. 8.
bool sampsonResiduals(const std::vector<Point2d>& pts, const Vector6& w, Eigen::VectorXd* r,
                      Eigen::MatrixXd* dw) {
    const int n = static_cast<int>(pts.size());
    r->resize(n);
    if (dw) dw->resize(n, 6);
    for (int i = 0; i < n; ++i) {
        const double x = pts[i].x, y = pts[i].y;
        const Vector6 m = designRow(x, y), mx = designRowDx(x, y), my = designRowDy(x, y);
        const double F = m.dot(w), gx = mx.dot(w), gy = my.dot(w);
        const double g = std::hypot(gx, gy);
        if (!(g > 1e-300)) return false;
        (*r)(i) = F / g;
        if (dw) dw->row(i) = (m / g - F * (gx * mx + gy * my) / (g * g * g)).transpose();
    }
    return true;
}

// Signed orthogonal distance delta_i = (p_i - x_i) . grad F(x_i) / |grad F(x_i)| with x_i the
// foot point; a change dw moves the curve by -m(x_i) dw / |grad F(x_i)| along the normal, so
// d delta_i / dw = m(x_i) / |grad F(x_i)|.
bool orthogonalResiduals(const std::vector<Point2d>& pts, const Vector6& w, Eigen::VectorXd* r,
                         Eigen::MatrixXd* dw) {
    const Conic conic(toCv(w));
    const int n = static_cast<int>(pts.size());
    r->resize(n);
    if (dw) dw->resize(n, 6);
    for (int i = 0; i < n; ++i) {
        Point2d foot;
        if (!conic.closestPoint(pts[i], foot)) return false;
        const Vec2d g = conic.gradient(foot);
        const double gn = norm(g);
        if (!(gn > 1e-300)) return false;
        (*r)(i) = ((pts[i].x - foot.x) * g[0] + (pts[i].y - foot.y) * g[1]) / gn;
        if (dw) dw->row(i) = designRow(foot.x, foot.y).transpose() / gn;
    }
    return true;
}

typedef bool (*ResidualFn)(const std::vector<Point2d>&, const Vector6&, Eigen::VectorXd*,
                           Eigen::MatrixXd*);

int refine(const std::vector<Point2d>& pts, ResidualFn fn, const ConicFitOptions& options,
           Vector6* w) {
    lm::Problem prob;
    prob.dof = 5;
    prob.residual = [&](const Eigen::VectorXd& x, Eigen::VectorXd* r) {
        return fn(pts, Vector6(x), r, nullptr);
    };
    prob.jacobian = [&](const Eigen::VectorXd& x, Eigen::MatrixXd* J) {
        Eigen::VectorXd r;
        Eigen::MatrixXd dw;
        if (!fn(pts, Vector6(x), &r, &dw)) return false;
        *J = dw * sphereTangentBasis(x);
        return true;
    };
    prob.plus = spherePlus;
    // x = (w + B(w) d) / |w + B(w) d|: dx/dd = (I - x x^T) B(w) / |w + B(w) d|, whose local
    // coordinates at x are B(x)^T dx/dd = B(x)^T B(w) / |w + B(w) d|.
    prob.plusJacobian = [](const Eigen::VectorXd& x0, const Eigen::VectorXd& d) {
        const Eigen::MatrixXd B = sphereTangentBasis(x0);
        const Eigen::VectorXd v = x0 + B * d;
        return Eigen::MatrixXd(sphereTangentBasis(v.normalized()).transpose() * B / v.norm());
    };
    lm::Options lo;
    lo.maxIterations = options.maxIterations;
    lo.tolerance = options.tolerance;
    const lm::Result res = lm::minimize(prob, Eigen::VectorXd(*w), lo);
    if (!res.ok) return CONIC_FIT_DEGENERATE;
    *w = res.x;
    return res.converged ? CONIC_FIT_OK : CONIC_FIT_NOT_CONVERGED;
}

}  // namespace

int fitGradientWeighted(const std::vector<Point2d>& pts, const ConicFitOptions& options,
                        Vector6* w) {
    // Taubin's AMS is the first-order approximation of the same cost: a good start.
    const int s = fitAms(pts, w);
    if (s != CONIC_FIT_OK) return s;
    return refine(pts, sampsonResiduals, options, w);
}

int fitOrthogonal(const std::vector<Point2d>& pts, const ConicFitOptions& options, Vector6* w) {
    Vector6 start;
    int s = fitGradientWeighted(pts, options, &start);
    if ((s != CONIC_FIT_OK && s != CONIC_FIT_NOT_CONVERGED) || !Conic(toCv(start)).isEllipse()) {
        s = fitFitzgibbon(pts, &start);
        if (s != CONIC_FIT_OK) return s;
    }
    *w = start;
    return refine(pts, orthogonalResiduals, options, w);
}

}  // namespace conic_detail
}  // namespace omnilines
}  // namespace cv
