// SPDX-License-Identifier: Apache-2.0
// Bounded L-BFGS minimisation with NLopt (bounded_lbfgs.hpp).
#include "numerics/bounded_lbfgs.hpp"

#include <cmath>
#include <exception>
#include <nlopt.hpp>

namespace cv {
namespace omnilines {
namespace detection {

bool minimiseBoundedLbfgs(LbfgsObjective objective, void* data, std::vector<double>& x,
                          const std::vector<double>& lo, const std::vector<double>& hi,
                          int maxEvaluations, double ftolRel, double xtolRel) {
    const unsigned n = static_cast<unsigned>(x.size());
    const double f0 = objective(n, x.data(), nullptr, data);
    if (!std::isfinite(f0)) return false;
    try {
        nlopt::opt opt(nlopt::LD_LBFGS, n);
        opt.set_min_objective(objective, data);
        opt.set_lower_bounds(lo);
        opt.set_upper_bounds(hi);
        opt.set_maxeval(maxEvaluations);
        opt.set_ftol_rel(ftolRel);
        opt.set_xtol_rel(xtolRel);
        double fmin = f0;
        opt.optimize(x, fmin);
    } catch (const std::exception&) {
        // A roundoff-limited stop keeps the best point in x; anything else is checked below.
    }
    for (double v : x)
        if (!std::isfinite(v)) return false;
    const double f = objective(n, x.data(), nullptr, data);
    return std::isfinite(f) && f <= f0;
}

}  // namespace detection
}  // namespace omnilines
}  // namespace cv
