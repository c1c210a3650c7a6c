// SPDX-License-Identifier: Apache-2.0
// Bounded L-BFGS minimisation with NLopt, shared by the joint robust refinements of r_vl, the
// normals and the principal point (detector, principal point, several images).
#ifndef OMNILINES_SRC_BOUNDED_LBFGS_HPP
#define OMNILINES_SRC_BOUNDED_LBFGS_HPP

#include <vector>

namespace cv {
namespace omnilines {
namespace detection {

//! An objective in NLopt's C form: the value at x, and the gradient into grad when it is not null.
using LbfgsObjective = double (*)(unsigned n, const double* x, double* grad, void* data);

/** @brief Minimises @p objective over the box [lo, hi] from @p x (updated in place) with NLopt's
    L-BFGS, to the relative tolerances @p ftolRel (value) and @p xtolRel (point).

A roundoff-limited or budget stop keeps NLopt's best point. The result is accepted only when
every coordinate is finite and the objective, evaluated again there, is finite and no larger
than at the start.
@return true when accepted (x holds the minimiser); false otherwise (x is then unspecified). */
bool minimiseBoundedLbfgs(LbfgsObjective objective, void* data, std::vector<double>& x,
                          const std::vector<double>& lo, const std::vector<double>& hi,
                          int maxEvaluations, double ftolRel, double xtolRel);

}  // namespace detection
}  // namespace omnilines
}  // namespace cv

#endif
