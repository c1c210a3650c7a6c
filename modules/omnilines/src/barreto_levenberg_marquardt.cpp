// SPDX-License-Identifier: Apache-2.0
// Levenberg-Marquardt with Marquardt scaling (see barreto_levenberg_marquardt.hpp).
#include "barreto_levenberg_marquardt.hpp"

#include <cmath>

namespace cv {
namespace omnilines {
namespace lm {

static Eigen::VectorXd applyPlus(const Problem& p, const Eigen::VectorXd& x,
                                 const Eigen::VectorXd& d) {
    return p.plus ? p.plus(x, d) : Eigen::VectorXd(x + d);
}

static bool numericJacobian(const Problem& p, const Eigen::VectorXd& x, const Eigen::VectorXd& r,
                            double step, Eigen::MatrixXd* J) {
    J->resize(r.size(), p.dof);
    const double h = step * (1 + x.norm());
    for (int k = 0; k < p.dof; ++k) {
        Eigen::VectorXd d = Eigen::VectorXd::Zero(p.dof);
        d(k) = h;
        Eigen::VectorXd rk;
        if (!p.residual(applyPlus(p, x, d), &rk) || rk.size() != r.size()) {
            d(k) = -h;
            if (!p.residual(applyPlus(p, x, d), &rk) || rk.size() != r.size()) return false;
            J->col(k) = (r - rk) / h;
            continue;
        }
        J->col(k) = (rk - r) / h;
    }
    return J->allFinite();
}

Result minimize(const Problem& problem, const Eigen::VectorXd& x0, const Options& options) {
    Result res;
    res.x = x0;
    Eigen::VectorXd r;
    if (!problem.residual(x0, &r) || !r.allFinite()) return res;
    res.ok = true;
    res.cost = res.initialCost = 0.5 * r.squaredNorm();
    double mu = 1e-3;
    for (int it = 0; it < options.maxIterations; ++it) {
        res.iterations = it + 1;
        Eigen::MatrixXd J;
        const bool haveJ = problem.jacobian
                               ? problem.jacobian(res.x, &J)
                               : numericJacobian(problem, res.x, r, options.numericStep, &J);
        if (!haveJ || !J.allFinite()) break;
        const Eigen::MatrixXd A = J.transpose() * J;
        const Eigen::VectorXd g = J.transpose() * r;
        if (g.lpNorm<Eigen::Infinity>() <= 1e-15 * (1 + res.cost)) {
            res.converged = true;
            break;
        }
        Eigen::VectorXd diag = A.diagonal().cwiseMax(1e-12 * (1 + A.diagonal().maxCoeff()));
        bool accepted = false;
        for (int tries = 0; tries < 30 && !accepted; ++tries) {
            Eigen::MatrixXd Ad = A;
            Ad.diagonal() += mu * diag;
            const Eigen::VectorXd delta = Ad.ldlt().solve(-g);
            if (!delta.allFinite()) {
                mu *= 10;
                continue;
            }
            const Eigen::VectorXd xn = applyPlus(problem, res.x, delta);
            Eigen::VectorXd rn;
            if (problem.residual(xn, &rn) && rn.allFinite() && rn.size() == r.size() &&
                0.5 * rn.squaredNorm() < res.cost) {
                const double newCost = 0.5 * rn.squaredNorm();
                const double decrease = res.cost - newCost;
                const bool small = decrease <= options.tolerance * res.cost ||
                                   delta.norm() <= options.tolerance * (1 + res.x.norm());
                res.x = xn;
                r = rn;
                res.cost = newCost;
                mu = std::max(mu / 10, 1e-12);
                accepted = true;
                if (small) res.converged = true;
            } else {
                mu *= 10;
            }
        }
        if (!accepted) {
            // No decrease along any damped step: a (local) minimum to working precision.
            res.converged = true;
            break;
        }
        if (res.converged) break;
    }
    return res;
}

}  // namespace lm
}  // namespace omnilines
}  // namespace cv
