// SPDX-License-Identifier: Apache-2.0
// Joint refinement of r_vl and the normals of all calibration line-images [BC §5, last step]:
// NLopt L-BFGS over R = R0 exp(u) and two local coordinates per normal, minimising a Cauchy
// loss of the first-order geometric distance e = d / |grad d| [BC eq 10, 21-22], with the
// analytic gradient (derivation: doc/detector.md, pinned by a finite-difference test).
#include <algorithm>
#include <cmath>

#include "detector/detector_internal.hpp"
#include "geometry/line_image_geometry.hpp"
#include "numerics/bounded_lbfgs.hpp"

namespace cv {
namespace omnilines {
namespace detection {

namespace {

//! Points per line-image in the refinement: the normal needs few, r_vl gets all lines'.
const size_t kPointsPerLine = 32;

struct RefineLine {
    Vec3d n0, e1, e2;
    std::vector<double> cx, cy;
};

struct Problem {
    const ModelEval* model;
    double R0;
    double c2;  // squared Cauchy scale
    std::vector<RefineLine> lines;
    int evaluations = 0;
};

Vec3d lineNormal(const RefineLine& L, double a, double b, double* len) {
    const Vec3d m = L.n0 + a * L.e1 + b * L.e2;
    *len = norm(m);
    return m / *len;
}

double objective(unsigned n, const double* x, double* grad, void* data) {
    Problem& P = *static_cast<Problem*>(data);
    ++P.evaluations;
    const double R = P.R0 * std::exp(x[0]);
    double f = 0;
    if (grad) std::fill(grad, grad + n, 0.0);
    for (size_t j = 0; j < P.lines.size(); ++j) {
        const RefineLine& L = P.lines[j];
        double len;
        const Vec3d nj = lineNormal(L, x[1 + 2 * j], x[2 + 2 * j], &len);
        double gu = 0, ga = 0, gb = 0;
        for (size_t i = 0; i < L.cx.size(); ++i) {
            Vec3d dn;
            double dR;
            const double e = residualAndGradient(*P.model, L.cx[i], L.cy[i], R, nj,
                                                 grad ? &dn : nullptr, grad ? &dR : nullptr);
            if (!std::isfinite(e)) return HUGE_VAL;
            const double q = 1 + e * e / P.c2;
            f += P.c2 * std::log(q);
            if (grad) {
                const double w = 2 * e / q;  // rho'(e)
                gu += w * dR * R;
                // e is homogeneous of degree 0 in n, so de/dn is orthogonal to n and the
                // normalisation only divides by |m|.
                ga += w * dn.dot(L.e1) / len;
                gb += w * dn.dot(L.e2) / len;
            }
        }
        if (grad) {
            grad[0] += gu;
            grad[1 + 2 * j] = ga;
            grad[2 + 2 * j] = gb;
        }
    }
    return f;
}

}  // namespace

double refineJointly(const ModelEval& model, double R0, double rvlLo, double rvlHi,
                     const EdgeChains& chains, std::vector<ChainLine>& lines, Point2d pp,
                     const LineImageDetector::Params& params, bool& ok) {
    ok = false;
    if (lines.empty() || !(R0 > 0)) return R0;
    Problem P;
    P.model = &model;
    P.R0 = R0;
    P.c2 = params.robustScalePx * params.robustScalePx;
    double maxR = 0;
    for (const ChainLine& l : lines) {
        RefineLine L;
        L.n0 = l.normal / norm(l.normal);
        basisOf(L.n0, L.e1, L.e2);
        const size_t stride = std::max<size_t>(1, l.inliers.size() / kPointsPerLine);
        for (size_t i = 0; i < l.inliers.size(); i += stride) {
            const int g = l.inliers[i];
            L.cx.push_back(chains.x[g] - pp.x);
            L.cy.push_back(chains.y[g] - pp.y);
            maxR = std::max(maxR, std::hypot(L.cx.back(), L.cy.back()));
        }
        P.lines.push_back(std::move(L));
    }
    const unsigned n = static_cast<unsigned>(1 + 2 * P.lines.size());
    std::vector<double> x(n, 0.0), lo(n, -0.5), hi(n, 0.5);
    // Within [R0 / 1.5, 1.5 R0] and the r_vl range of the RANSAC (a prior when given).
    lo[0] = std::max(std::log(1 / 1.5), std::log(rvlLo / R0));
    hi[0] = std::min(std::log(1.5), std::log(rvlHi / R0));
    // Keep every point inside the fitted part of the domain (ModelEval::maxFitRadius()): near
    // its limit every first-order distance tends to 0 and a smaller R would win for no reason.
    const double perUnit = model.maxFitRadius(1.0);
    if (std::isfinite(perUnit) && model.ops->scalesWithRvl)
        lo[0] = std::max(lo[0], std::log(maxR / perUnit / R0));
    if (!(lo[0] < 0) || !(hi[0] > 0)) return R0;
    if (!minimiseBoundedLbfgs(objective, &P, x, lo, hi, params.refineMaxEvaluations, 1e-10, 1e-9))
        return R0;
    const double R = R0 * std::exp(x[0]);
    if (!(R > 0) || !std::isfinite(R)) return R0;
    for (size_t j = 0; j < P.lines.size(); ++j) {
        double len;
        Vec3d nj = lineNormal(P.lines[j], x[1 + 2 * j], x[2 + 2 * j], &len);
        lines[j].normal = nj[2] < 0 ? -nj : nj;
    }
    ok = true;
    return R;
}

}  // namespace detection
}  // namespace omnilines
}  // namespace cv
