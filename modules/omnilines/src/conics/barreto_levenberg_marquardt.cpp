// SPDX-License-Identifier: Apache-2.0
// Levenberg-Marquardt with Marquardt scaling (see barreto_levenberg_marquardt.hpp), and the
// same problem given to Eigen's LevenbergMarquardt for the benchmark that measures the two.
#include "conics/barreto_levenberg_marquardt.hpp"

#include <atomic>
#include <cmath>
#include <unsupported/Eigen/LevenbergMarquardt>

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

namespace {

std::atomic<int> backendInUse{BACKEND_OWN};

//! The problem in the chart x = plus(x0, delta), as Eigen's LevenbergMarquardt wants it: the
//! residuals here, the Jacobian by the chain rule (ChartJacobian) or Eigen's forward differences.
struct ChartFunctor : Eigen::DenseFunctor<double> {
    const Problem* p = nullptr;
    Eigen::VectorXd x0;
    ChartFunctor() {}
    ChartFunctor(const Problem& problem, const Eigen::VectorXd& start, int values)
        : Eigen::DenseFunctor<double>(problem.dof, values), p(&problem), x0(start) {}
    int operator()(const Eigen::VectorXd& d, Eigen::VectorXd& f) const {
        Eigen::VectorXd r;
        // Outside the domain: a residual so large that the step is rejected.
        if (!p->residual(applyPlus(*p, x0, d), &r) || r.size() != values() || !r.allFinite())
            f = Eigen::VectorXd::Constant(values(), 1e150);
        else
            f = r;
        return 0;
    }
};

//! The analytic Jacobian in the chart: jacobian() at x times plusJacobian().
struct ChartJacobian : ChartFunctor {
    using ChartFunctor::ChartFunctor;
    int df(const Eigen::VectorXd& d, Eigen::MatrixXd& J) const {
        Eigen::MatrixXd local;
        if (!p->jacobian(applyPlus(*p, x0, d), &local)) return -1;
        J = p->plus ? Eigen::MatrixXd(local * p->plusJacobian(x0, d)) : local;
        return 0;
    }
};

template <class Functor>
Eigen::LevenbergMarquardtSpace::Status runEigen(Functor f, const Options& options, int dof,
                                                Eigen::VectorXd& d, int& evaluations) {
    Eigen::LevenbergMarquardt<Functor> lm(f);
    lm.setXtol(options.tolerance);
    lm.setFtol(options.tolerance);
    lm.setMaxfev(options.maxIterations * (dof + 1));
    const Eigen::LevenbergMarquardtSpace::Status s = lm.minimize(d);
    // Eigen counts its iterations in a member it may leave unset: its evaluations instead.
    evaluations = static_cast<int>(lm.nfev());
    return s;
}

//! Eigen's run from res.x, where the residuals (@p m of them) and res.cost were evaluated.
void minimizeEigen(const Problem& problem, const Options& options, int m, Result& res) {
    if (m < problem.dof) return;
    const Eigen::VectorXd x0 = res.x;
    Eigen::VectorXd d = Eigen::VectorXd::Zero(problem.dof);
    const bool analytic = problem.jacobian && (!problem.plus || problem.plusJacobian);
    const Eigen::LevenbergMarquardtSpace::Status s =
        analytic ? runEigen(ChartJacobian(problem, x0, m), options, problem.dof, d, res.iterations)
                 : runEigen(Eigen::NumericalDiff<ChartFunctor>(ChartFunctor(problem, x0, m)),
                            options, problem.dof, d, res.iterations);
    res.converged = s != Eigen::LevenbergMarquardtSpace::TooManyFunctionEvaluation &&
                    s != Eigen::LevenbergMarquardtSpace::ImproperInputParameters &&
                    s != Eigen::LevenbergMarquardtSpace::UserAsked;
    const Eigen::VectorXd x = applyPlus(problem, x0, d);
    Eigen::VectorXd rx;
    if (problem.residual(x, &rx) && rx.allFinite() && 0.5 * rx.squaredNorm() <= res.cost) {
        res.x = x;
        res.cost = 0.5 * rx.squaredNorm();
    }
}

}  // namespace

void setBackend(Backend backend) {
    backendInUse = backend;
}

// Why this solver and not Eigen's LevenbergMarquardt (BACKEND_EIGEN, already a dependency):
// measured by `build/bench/bench_levenberg_marquardt --runs 200` at both call sites, each case
// fitted by both in turn. The conic fits (600 GRAD and 600 ORTHO fits of [BA Fig 2] arcs) reach
// the same cost with both (neither lower by more than 1e-9 relative), but the figure's number
// (RMS distance to the true ellipse, printed %.6g) changes in 159 and 119 of the 600 fits
// (median 1e-7 relative, at most 5e-5), and Eigen's is slower: 144 against 105 us a GRAD fit,
// 5.5 against 4.7 ms an ORTHO fit. On the [BA eq 17] calibration (200 runs of the Fig 7 camera,
// K = 3, 140 points over 140 deg, sigma 2 px; numeric Jacobian, Eigen's forward differences)
// Eigen's is 5 % faster (5.5 against 5.8 ms) but fails 37 times against 21, and f_c as printed
// changes in 101 of the 200. Eigen's works in R^n only: here it runs in one chart at the start,
// and a step out of the domain (|log r_c| >= 5) becomes a huge residual rather than a rejected
// step, which this solver's manifold steps and domain test avoid; the extra failures may owe to
// that adapter. More failures, moved figures and no lower cost keep this one.
Result minimize(const Problem& problem, const Eigen::VectorXd& x0, const Options& options) {
    Result res;
    res.x = x0;
    Eigen::VectorXd r;
    if (!problem.residual(x0, &r) || !r.allFinite()) return res;
    res.ok = true;
    res.cost = res.initialCost = 0.5 * r.squaredNorm();
    if (backendInUse == BACKEND_EIGEN) {
        minimizeEigen(problem, options, static_cast<int>(r.size()), res);
        return res;
    }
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
