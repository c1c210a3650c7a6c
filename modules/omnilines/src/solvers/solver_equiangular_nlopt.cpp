// SPDX-License-Identifier: Apache-2.0
// The equiangular three-point solver the way [BC §4.1] describes it: minimisation of the
// plumb-line residual started from the linear approximation [BC eq 14], with NLopt. Kept as
// the reference that solveThreePointsEquiangular() (bracketing, all roots, no allocation) is
// tested and benchmarked against; see doc/derivations/equiangular-three-point.md.
#include <cmath>
#include <nlopt.hpp>
#include <opencv2/omnilines/minimal_solvers.hpp>

#include "solvers/solver_common.hpp"

namespace cv {
namespace omnilines {

using namespace solvers;
using models::kPi;

namespace {

struct NloptData {
    WorkPoint p[3];
    double l[3];
    double lsum;  // sum |l_i|, to make the residual scale free
};

//! G(u) / sum |l_i| (the function of solver_three_points.cpp), u = pi r_max / (2 r_vl).
double residual(const NloptData& d, double u) {
    const double su = std::sin(u);
    double g = 0;
    for (int i = 0; i < 3; ++i) {
        const double rho = d.p[i].rho;
        g += d.l[i] * (rho > 0 ? rho * std::cos(u * rho) * su / std::sin(u * rho) : su / u);
    }
    return g / d.lsum;
}

double objective(const std::vector<double>& x, std::vector<double>& grad, void* data) {
    const double g = residual(*static_cast<const NloptData*>(data), x[0]);
    if (!grad.empty()) grad[0] = 0;  // derivative-free algorithm
    return g * g;
}

}  // namespace

int solveThreePointsEquiangularNlopt(const std::vector<Point2d>& centred,
                                     std::vector<LineImageCandidate>* out) {
    CV_Assert(out);
    NloptData d;
    double scale;
    if (!prepareWorkPoints(centred, 3, 1, d.p, &scale) || !threePointCofactors(d.p, d.l)) return 0;
    d.lsum = std::abs(d.l[0]) + std::abs(d.l[1]) + std::abs(d.l[2]);
    const double lo = kPi / (2 * kMaxRvlOverRadius), hi = kPi * (1 - 1e-9);
    // [BC eq 14]: R ~ (pi/2) sqrt(sum l r^2 / (3 sum l)), i.e. u0 = sqrt(3 sum l / sum l rho^2).
    double L = 0, M = 0;
    for (int i = 0; i < 3; ++i) {
        L += d.l[i];
        M += d.l[i] * d.p[i].rho * d.p[i].rho;
    }
    double u0 = std::sqrt(3 * L / M);
    if (!std::isfinite(u0) || u0 < lo || u0 > hi) u0 = 0.5 * kPi;  // no linear estimate
    nlopt::opt opt(nlopt::LN_BOBYQA, 1);
    opt.set_lower_bounds(std::vector<double>{lo});
    opt.set_upper_bounds(std::vector<double>{hi});
    opt.set_min_objective(objective, &d);
    opt.set_xtol_rel(1e-15);
    opt.set_maxeval(400);
    opt.set_initial_step(std::vector<double>{0.05 * std::min(u0 - lo, hi - u0) + 1e-6});
    std::vector<double> x{u0};
    double f = 0;
    try {
        opt.optimize(x, f);
    } catch (const nlopt::roundoff_limited&) {
        // x holds the best point found: the residual test below decides
    } catch (const std::exception&) {
        return 0;  // NLopt failed: no solution from this method
    }
    if (!(std::abs(residual(d, x[0])) <= 1e-9)) return 0;  // a minimum that is not a root
    return pushThreePointCandidate(MODEL_EQUIANGULAR, kPi / (2 * x[0]), 0.0, scale, d.p, out);
}

}  // namespace omnilines
}  // namespace cv
