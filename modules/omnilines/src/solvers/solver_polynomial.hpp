// SPDX-License-Identifier: Apache-2.0
// Small dense polynomials on the stack and an all-real-roots-in-an-interval finder, for the
// squared plumb-line equations of [BC eq 15-19, 46] (degree <= 8 in the squared unknown).
//
// The "Heron" squaring. Every radical equation solved here has the form
//     sum_{i=1..3} sign_i sqrt(X_i(v)) = 0,     X_i >= 0 polynomials in v,
// and the product of its four sign patterns is the polynomial
//     H(X) = 2 (X1 X2 + X2 X3 + X3 X1) - (X1^2 + X2^2 + X3^2)
//          = (s1+s2+s3)(-s1+s2+s3)(s1-s2+s3)(s1+s2-s3),  s_i = sqrt(X_i),
// (the expression of Heron's formula). H(v) = 0 holds at every root of every sign pattern: the
// real roots of H locate every root of the original equation, and the original, unsquared
// equation decides which are genuine (the wrong sign patterns are the spurious roots
// introduced by squaring), see radicalEquationRoots(). Derivations:
// doc/derivations/equisolid-three-point.md and doc/derivations/orthographic-three-point.md.
#ifndef OMNILINES_SRC_SOLVER_POLYNOMIAL_HPP
#define OMNILINES_SRC_SOLVER_POLYNOMIAL_HPP

#include <cmath>

#include "solvers/solver_common.hpp"

namespace cv {
namespace omnilines {
namespace solvers {

constexpr int kMaxPolyDegree = 16;

//! p(v) = sum_k c[k] v^k, degree <= kMaxPolyDegree; unused coefficients are zero.
struct Polynomial {
    int degree = 0;
    double c[kMaxPolyDegree + 1] = {0};

    static Polynomial constant(double a);
    //! a + b v
    static Polynomial linear(double a, double b);
    double operator()(double v) const;
    Polynomial derivative() const;
};

Polynomial operator*(const Polynomial& a, const Polynomial& b);
Polynomial operator+(const Polynomial& a, const Polynomial& b);
Polynomial operator-(const Polynomial& a, const Polynomial& b);
Polynomial operator*(double k, const Polynomial& a);

//! H(X1, X2, X3) = 2 (X1 X2 + X2 X3 + X3 X1) - (X1^2 + X2^2 + X3^2) (see the file comment).
Polynomial heronProduct(const Polynomial& x1, const Polynomial& x2, const Polynomial& x3);

/** All real roots of @p p in [lo, hi], sorted, each to machine precision.

    Method: the real roots of p' split [lo, hi] into intervals on which p is monotone (found
    recursively, down to degree 2 in closed form); each interval with a sign change holds exactly
    one root, found by safeguarded Newton steps. A critical point where |p| is at rounding level is
    reported as a (double) root. No allocation: the recursion uses stack arrays.
    @return the number of roots written to @p roots (at most p.degree). */
int realRootsInInterval(const Polynomial& p, double lo, double hi, double* roots);

/** realRootsInInterval() for 0 < lo < hi spanning many decades: [lo, 1] directly and [1, hi]
    through w = 1 / z, so that both searches run on intervals of length <= 1. Sorted. */
int realRootsOnHalfLine(const Polynomial& p, double lo, double hi, double* roots);

/** The roots in [lo, hi] of a radical equation f(w) = 0 whose squared form is H(w) = 0.

    f is the unsquared equation, continuous on [lo, hi]; its roots are among the real roots of H.
    Those split [lo, hi] into pieces (boundaries at the midpoints between consecutive roots of
    H), each holding one root of H; a piece where f changes sign holds a root of f, which
    Brent's method finds on f itself (machine precision, no squaring). The wrong sign patterns
    of the squaring are the roots of H where f keeps its sign: they are dropped. Isolating on H
    and refining on f also survives a genuine and a spurious root of H so close together that
    the polynomial root finder merges them (which happens near a pole of f).
    @return the number of roots written to @p out (sorted). */
template <class F>
inline int radicalEquationRoots(const Polynomial& h, double lo, double hi, F&& f, double* out) {
    double roots[kMaxPolyDegree];
    const int n = realRootsOnHalfLine(h, lo, hi, roots);
    double nodes[kMaxPolyDegree + 2];
    int nn = 0;
    nodes[nn++] = lo;
    for (int k = 1; k < n; ++k) nodes[nn++] = 0.5 * (roots[k - 1] + roots[k]);
    nodes[nn++] = hi;
    double values[kMaxPolyDegree + 2];
    for (int k = 0; k < nn; ++k) values[k] = f(nodes[k]);
    int kept = 0;
    for (int k = 0; k < nn; ++k) {
        if (values[k] == 0) {
            out[kept++] = nodes[k];
            continue;
        }
        if (k + 1 < nn && values[k + 1] != 0 && (values[k] < 0) != (values[k + 1] < 0))
            out[kept++] = brentRoot(f, nodes[k], nodes[k + 1], values[k], values[k + 1]);
    }
    return kept;
}

}  // namespace solvers
}  // namespace omnilines
}  // namespace cv

#endif
