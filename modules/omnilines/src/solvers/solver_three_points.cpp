// SPDX-License-Identifier: Apache-2.0
// Location-based three-point solvers of [BC §4.1]: the plumb-line constraint
// l1 alpha(r1) + l2 alpha(r2) + l3 alpha(r3) = 0 [BC eq 13] solved for r_vl per model
// [BC Table 3], then the normal from [BC eq 11].
#include <atomic>
#include <cmath>
#include <nlopt.hpp>
#include <opencv2/omnilines/minimal_solvers.hpp>

#include "solvers/solver_common.hpp"
#include "solvers/solver_polynomial.hpp"

namespace cv {
namespace omnilines {

using namespace solvers;
using models::kPi;

namespace {

//! Points and cofactors of one three-point sample in the working frame.
struct ThreePointSample {
    WorkPoint p[3];
    double l[3];
    double scale;
};

bool prepareSample(const std::vector<Point2d>& centred, int mirrorSign, ThreePointSample* s) {
    return prepareWorkPoints(centred, 3, mirrorSign, s->p, &s->scale) &&
           threePointCofactors(s->p, s->l);
}

//! [BC Table 3(b), (e)]: R^2 = sum l_i r_i^2 / sum l_i (alpha = r^2 / (2R) - R / 2).
int solveParabolicRvl(int model, int mirrorSign, const std::vector<Point2d>& centred,
                      std::vector<LineImageCandidate>* out) {
    ThreePointSample s;
    if (!prepareSample(centred, mirrorSign, &s)) return 0;
    const double L = s.l[0] + s.l[1] + s.l[2];
    double num = 0;
    for (int i = 0; i < 3; ++i) num += s.l[i] * s.p[i].rho * s.p[i].rho;
    const double r2 = num / L;
    if (!(r2 > 0) || !std::isfinite(r2)) return 0;
    return pushThreePointCandidate(model, std::sqrt(r2), 0.0, s.scale, s.p, out);
}

//! G(u) of doc/derivations/equiangular-three-point.md: the plumb-line function of
//! [BC Table 3(d)] times sin(u)/u, with u = pi r_max / (2 r_vl); continuous on [0, pi].
struct EquiangularFunction {
    const ThreePointSample& s;
    double operator()(double u) const {
        const double su = std::sin(u);
        double g = 0;
        for (int i = 0; i < 3; ++i) {
            const double rho = s.p[i].rho;
            // (sin u / u) psi(u rho), psi(z) = z cot z: = rho cos(u rho) sin(u) / sin(u rho)
            const double t = rho > 0 ? rho * std::cos(u * rho) * su / std::sin(u * rho) : su / u;
            g += s.l[i] * t;
        }
        return g;
    }
};

std::atomic<int> hiddenPairSearch{HIDDEN_PAIR_GOLDEN};

//! NLopt's BOBYQA in place of the golden section: sign * G minimised on [a, b] from @p start,
//! stopped once it is negative (a hidden pair), to the golden section's resolution.
void nloptHiddenPair(const EquiangularFunction& g, double sign, double a, double start, double b,
                     double& xm, double& fm) {
    struct Data {
        const EquiangularFunction* g;
        double sign;
    } data{&g, sign};
    nlopt::opt opt(nlopt::LN_BOBYQA, 1);
    opt.set_lower_bounds(std::vector<double>{a});
    opt.set_upper_bounds(std::vector<double>{b});
    opt.set_stopval(0);
    opt.set_xtol_abs(std::vector<double>{(b - a) * std::pow(0.5 * (std::sqrt(5.0) - 1), 60)});
    opt.set_maxeval(122);
    opt.set_min_objective(
        [](unsigned, const double* x, double*, void* d) {
            const Data& D = *static_cast<Data*>(d);
            return D.sign * (*D.g)(x[0]);
        },
        &data);
    std::vector<double> x{start};
    fm = sign * g(start);
    try {
        opt.optimize(x, fm);
    } catch (const std::exception&) {
        // x and fm hold the best point found
    }
    xm = x[0];
}

//! Brackets of G(u) roots over [lo, hi]: sign changes of a uniform scan, plus the pairs of
//! close roots hidden between two samples of equal sign (found by minimising |G| where the
//! scan dips). Writes at most kMaxBrackets brackets.
constexpr int kEquiangularScan = 48;
constexpr int kMaxBrackets = 8;

int equiangularBrackets(const EquiangularFunction& g, double lo, double hi, double (*br)[4]) {
    double u[kEquiangularScan + 1], v[kEquiangularScan + 1];
    double vmax = 0;
    for (int k = 0; k <= kEquiangularScan; ++k) {
        u[k] = lo + (hi - lo) * k / kEquiangularScan;
        v[k] = g(u[k]);
        vmax = std::max(vmax, std::abs(v[k]));
    }
    int n = 0;
    auto add = [&](double a, double b, double fa, double fb) {
        if (n < kMaxBrackets) {
            br[n][0] = a;
            br[n][1] = b;
            br[n][2] = fa;
            br[n][3] = fb;
            ++n;
        }
    };
    for (int k = 0; k < kEquiangularScan; ++k) {
        if ((v[k] < 0) != (v[k + 1] < 0)) add(u[k], u[k + 1], v[k], v[k + 1]);
        if (k == 0) continue;
        // A dip of |G| at sample k towards zero without a sign change: look for a hidden pair.
        const double sign = v[k] < 0 ? -1 : 1;
        const double a = sign * v[k - 1], b = sign * v[k], c = sign * v[k + 1];
        if (!(a > 0 && c > 0 && b < a && b < c && b < 0.05 * vmax)) continue;
        // Golden-section minimisation of sign * G on [u_{k-1}, u_{k+1}] until it crosses zero.
        // Why not NLopt's (already a dependency): measured by
        // `build/bench/bench_equiangular_pairs --triples 1000000` in this solver, NLopt's BOBYQA
        // (bounded, from u_k, stopped at zero) finds exactly the same roots on 1e6 random triples
        // (699207 roots, 44117 triples with two or more) but makes a call 3 % slower (4.50 against
        // 4.39 us, 4.58 against 4.42 in a second run) and allocates (nlopt::opt) in a solver
        // that is otherwise allocation-free (doc/solvers.md, allocs/call).
        double xm, fm;
        if (hiddenPairSearch == HIDDEN_PAIR_NLOPT) {
            nloptHiddenPair(g, sign, u[k - 1], u[k], u[k + 1], xm, fm);
        } else {
            const double phi = 0.5 * (std::sqrt(5.0) - 1);
            double x0 = u[k - 1], x3 = u[k + 1];
            double x1 = x3 - phi * (x3 - x0), x2 = x0 + phi * (x3 - x0);
            double f1 = sign * g(x1), f2 = sign * g(x2);
            for (int it = 0; it < 60 && f1 > 0 && f2 > 0; ++it) {
                if (f1 < f2) {
                    x3 = x2;
                    x2 = x1;
                    f2 = f1;
                    x1 = x3 - phi * (x3 - x0);
                    f1 = sign * g(x1);
                } else {
                    x0 = x1;
                    x1 = x2;
                    f1 = f2;
                    x2 = x0 + phi * (x3 - x0);
                    f2 = sign * g(x2);
                }
            }
            xm = f1 <= f2 ? x1 : x2;
            fm = std::min(f1, f2);
        }
        if (fm < 0) {  // two roots: [u_{k-1}, xm] and [xm, u_{k+1}]
            add(u[k - 1], xm, v[k - 1], sign * fm);
            add(xm, u[k + 1], sign * fm, v[k + 1]);
        }
    }
    return n;
}

}  // namespace

namespace solvers {
void setHiddenPairSearch(HiddenPairSearch search) {
    hiddenPairSearch = search;
}
}  // namespace solvers

int solveThreePointsPara(const std::vector<Point2d>& centred,
                         std::vector<LineImageCandidate>* out) {
    CV_Assert(out);
    return solveParabolicRvl(MODEL_PARA, -1, centred, out);
}

int solveThreePointsStereographic(const std::vector<Point2d>& centred,
                                  std::vector<LineImageCandidate>* out) {
    CV_Assert(out);
    return solveParabolicRvl(MODEL_STEREOGRAPHIC, 1, centred, out);
}

int solveThreePointsHyper(double hyperFocal, const std::vector<Point2d>& centred,
                          std::vector<LineImageCandidate>* out) {
    CV_Assert(out);
    if (!(hyperFocal > 0) || !std::isfinite(hyperFocal))
        CV_Error(Error::StsBadArg, "solveThreePointsHyper: the hyper focal f must be finite > 0");
    ThreePointSample s;
    if (!prepareSample(centred, -1, &s)) return 0;
    const double f = hyperFocal / s.scale;
    // [BC Table 3(c)]: sqrt(R^2 + f^2) = sum l_i sqrt(r_i^2 + f^2) / sum l_i =: q;
    // cos(chi) = f / q [BC eq 20].
    const double L = s.l[0] + s.l[1] + s.l[2];
    double S = 0;
    for (int i = 0; i < 3; ++i) S += s.l[i] * std::hypot(s.p[i].rho, f);
    const double q = S / L;
    if (!(q > f) || !std::isfinite(q)) return 0;
    return pushThreePointCandidate(MODEL_HYPER, std::sqrt((q - f) * (q + f)), f, s.scale, s.p, out);
}

int solveThreePointsOrthographic(const std::vector<Point2d>& centred,
                                 std::vector<LineImageCandidate>* out) {
    CV_Assert(out);
    ThreePointSample s;
    if (!prepareSample(centred, 1, &s)) return 0;
    // [BC Table 3(f)]: sum l_i sqrt(w - rho_i^2) = 0, w = R~^2 >= 1. Squared twice (Heron form,
    // X_i = l_i^2 (w - rho_i^2)) it is the quadratic c1 w^2 + 2 c2 w + c3 of [BC eq 15-18].
    Polynomial x[3];
    for (int i = 0; i < 3; ++i) {
        const double l2 = s.l[i] * s.l[i];
        x[i] = Polynomial::linear(-l2 * s.p[i].rho * s.p[i].rho, l2);
    }
    const Polynomial h = heronProduct(x[0], x[1], x[2]);
    auto original = [&](double w) {
        double f = 0;
        for (int i = 0; i < 3; ++i)
            f += s.l[i] * std::sqrt(std::max(0.0, w - s.p[i].rho * s.p[i].rho));
        return f;
    };
    double w[kMaxPolyDegree];
    // rho_max = 1: the rim w = 1 belongs to the domain.
    const int n = radicalEquationRoots(h, 1.0, kMaxRvlOverRadius * kMaxRvlOverRadius, original, w);
    int added = 0;
    for (int k = 0; k < n; ++k)
        added +=
            pushThreePointCandidate(MODEL_ORTHOGRAPHIC, std::sqrt(w[k]), 0.0, s.scale, s.p, out);
    return added;
}

int solveThreePointsEquisolid(const std::vector<Point2d>& centred,
                              std::vector<LineImageCandidate>* out) {
    CV_Assert(out);
    ThreePointSample s;
    if (!prepareSample(centred, 1, &s)) return 0;
    // [BC Table 3(g)]: sum A_i / sqrt(B_i) = 0 with A_i = l_i (rho_i^2 - w), B_i = 2 w - rho_i^2,
    // w = R~^2 > 1/2. Times sqrt(B1 B2 B3): sum sign(A_i) sqrt(X_i) = 0, X_i = A_i^2 B_j B_k;
    // the Heron product is the degree-8 polynomial of [BC eq 19, 52]
    // (doc/derivations/equisolid-three-point.md).
    Polynomial a[3], b[3];
    for (int i = 0; i < 3; ++i) {
        const double r2 = s.p[i].rho * s.p[i].rho;
        a[i] = Polynomial::linear(s.l[i] * r2, -s.l[i]);
        b[i] = Polynomial::linear(-r2, 2.0);
    }
    const Polynomial x1 = a[0] * a[0] * b[1] * b[2];
    const Polynomial x2 = a[1] * a[1] * b[0] * b[2];
    const Polynomial x3 = a[2] * a[2] * b[0] * b[1];
    const Polynomial h = heronProduct(x1, x2, x3);
    auto original = [&](double w) {
        double f = 0;
        for (int i = 0; i < 3; ++i) {
            const double r2 = s.p[i].rho * s.p[i].rho;
            f += s.l[i] * (r2 - w) / std::sqrt(2 * w - r2);
        }
        return f;
    };
    double w[kMaxPolyDegree];
    // The open domain w > 1/2 (rho_max = 1), where the equation has a pole.
    const double lo = 0.5 * (1 + 1e-12);
    const int n = radicalEquationRoots(h, lo, kMaxRvlOverRadius * kMaxRvlOverRadius, original, w);
    int added = 0;
    for (int k = 0; k < n; ++k)
        added += pushThreePointCandidate(MODEL_EQUISOLID, std::sqrt(w[k]), 0.0, s.scale, s.p, out);
    return added;
}

int solveThreePointsEquiangular(const std::vector<Point2d>& centred,
                                std::vector<LineImageCandidate>* out) {
    CV_Assert(out);
    ThreePointSample s;
    if (!prepareSample(centred, 1, &s)) return 0;
    // [BC Table 3(d)] in u = pi / (2 R~) on (0, pi): the admissible interval r_vl > r_max / 2
    // is u < pi; r_vl <= kMaxRvlOverRadius r_max is u >= pi / (2 kMaxRvlOverRadius).
    const EquiangularFunction g{s};
    const double lo = kPi / (2 * kMaxRvlOverRadius), hi = kPi * (1 - 1e-9);
    double br[kMaxBrackets][4];
    const int nb = equiangularBrackets(g, lo, hi, br);
    int added = 0;
    double found[kMaxBrackets];
    int nf = 0;
    for (int k = 0; k < nb; ++k) {
        const double u = brentRoot(g, br[k][0], br[k][1], br[k][2], br[k][3]);
        bool duplicate = false;
        for (int j = 0; j < nf; ++j)
            if (std::abs(found[j] - u) <= 1e-12 * u) duplicate = true;
        if (duplicate) continue;
        found[nf++] = u;
        added += pushThreePointCandidate(MODEL_EQUIANGULAR, kPi / (2 * u), 0.0, s.scale, s.p, out);
    }
    return added;
}

namespace models {

int solveThreePointsByScan(int model, double hyperFocal, const std::vector<Point2d>& centred,
                           std::vector<LineImageCandidate>* out) {
    CV_Assert(out);
    const ModelOps& ops = modelOps(model);
    ThreePointSample s;
    if (!prepareSample(centred, ops.mirrorSign, &s)) return 0;
    const double f = hyperFocal / s.scale;
    // [BC eq 13]: sum l_i alpha(rho_i; R) = 0. In the working frame rho_max = 1, so the domain
    // starts where maxRadius(R) passes 1: for alpha homogeneous in (r, R), maxRadius(R) =
    // R maxRadius(1), hence R > 1 / maxRadius(1) (any R > 0 where the domain is unbounded).
    const double perUnit = ops.maxRadius(ModelParams{1.0, f});
    const double lo = std::isfinite(perUnit) && perUnit > 0 ? (1 / perUnit) * (1 + 1e-12) : 1e-3;
    const double hi = kMaxRvlOverRadius;
    auto g = [&](double R) {
        const ModelParams p{R, f};
        double v = 0;
        for (int i = 0; i < 3; ++i) v += s.l[i] * ops.alpha(s.p[i].rho, p);
        return v;
    };
    // A logarithmic grid: the plumb-line function varies on the scale of R itself. 400 steps
    // of 2.6 % separate the roots of every built-in model's samples that the closed forms find
    // (test_model_registry.cpp checks the scan against them).
    const int steps = 400;
    const double ratio = std::pow(hi / lo, 1.0 / steps);
    int added = 0;
    double a = lo, ga = g(a);
    for (int k = 1; k <= steps; ++k) {
        const double b = k == steps ? hi : a * ratio, gb = g(b);
        if (std::isfinite(ga) && std::isfinite(gb) && (ga < 0) != (gb < 0))
            added +=
                pushThreePointCandidate(model, brentRoot(g, a, b, ga, gb), f, s.scale, s.p, out);
        a = b;
        ga = gb;
    }
    return added;
}

}  // namespace models

}  // namespace omnilines
}  // namespace cv
