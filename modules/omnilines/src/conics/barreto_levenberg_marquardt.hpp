// SPDX-License-Identifier: Apache-2.0
// A small dense Levenberg-Marquardt solver on a manifold (x_new = plus(x, delta)), used by the
// iterative conic fitters (GRAD, ORTHO [BA §2.2]) and the constrained multi-conic fits of
// [BA eq 17, 20]. Marquardt's diagonal scaling; the Jacobian is analytic when given, else
// forward differences in delta.
#ifndef OMNILINES_SRC_BARRETO_LEVENBERG_MARQUARDT_HPP
#define OMNILINES_SRC_BARRETO_LEVENBERG_MARQUARDT_HPP

#include <Eigen/Dense>
#include <functional>

namespace cv {
namespace omnilines {
namespace lm {

struct Problem {
    int dof = 0;  //!< dimension of delta
    //! Residuals at x; false when x is outside the domain (the step is then rejected).
    std::function<bool(const Eigen::VectorXd& x, Eigen::VectorXd* r)> residual;
    //! d r / d delta at delta = 0; empty for forward differences.
    std::function<bool(const Eigen::VectorXd& x, Eigen::MatrixXd* J)> jacobian;
    //! x (+) delta; empty for x + delta.
    std::function<Eigen::VectorXd(const Eigen::VectorXd& x, const Eigen::VectorXd& delta)> plus;
    /** d delta' / d delta at delta: the local coordinates at plus(x, delta) of a step in delta,
        so that jacobian() at plus(x, delta) times it is d r(plus(x, delta)) / d delta. Only
        BACKEND_EIGEN uses it (in a chart at the start); empty: forward differences there. */
    std::function<Eigen::MatrixXd(const Eigen::VectorXd& x, const Eigen::VectorXd& delta)>
        plusJacobian;
};

struct Options {
    int maxIterations = 100;
    double tolerance = 1e-10;   //!< relative cost decrease / step size that ends the search
    double numericStep = 1e-7;  //!< forward-difference step (relative to 1 + |x|)
};

struct Result {
    Eigen::VectorXd x;
    double cost = 0;  //!< 0.5 |r|^2 at x
    double initialCost = 0;
    int iterations = 0;
    bool converged = false;  //!< stopped by the tolerance, not by maxIterations
    bool ok = false;         //!< the residual could be evaluated at the start
};

Result minimize(const Problem& problem, const Eigen::VectorXd& x0, const Options& options);

/** Which implementation minimize() runs: this file's (the library's, always), or Eigen's
    LevenbergMarquardt (unsupported module, MINPACK's lmder) in the chart x = plus(x0, delta) at
    the start, for bench/bench_levenberg_marquardt.cpp, which measures the two at their call
    sites. Process-wide; the library never changes it. */
enum Backend { BACKEND_OWN = 0, BACKEND_EIGEN = 1 };
void setBackend(Backend backend);

}  // namespace lm
}  // namespace omnilines
}  // namespace cv

#endif
