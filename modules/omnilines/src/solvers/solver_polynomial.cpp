// SPDX-License-Identifier: Apache-2.0
// Stack polynomials and the real-root finder of solver_polynomial.hpp.
#include "solvers/solver_polynomial.hpp"

#include <algorithm>
#include <cmath>

#include "solvers/solver_common.hpp"

namespace cv {
namespace omnilines {
namespace solvers {

Polynomial Polynomial::constant(double a) {
    Polynomial p;
    p.c[0] = a;
    return p;
}

Polynomial Polynomial::linear(double a, double b) {
    Polynomial p;
    p.degree = 1;
    p.c[0] = a;
    p.c[1] = b;
    return p;
}

double Polynomial::operator()(double v) const {
    double s = c[degree];
    for (int k = degree - 1; k >= 0; --k) s = s * v + c[k];
    return s;
}

Polynomial Polynomial::derivative() const {
    Polynomial d;
    d.degree = std::max(0, degree - 1);
    for (int k = 1; k <= degree; ++k) d.c[k - 1] = k * c[k];
    return d;
}

Polynomial operator*(const Polynomial& a, const Polynomial& b) {
    Polynomial p;
    p.degree = std::min(kMaxPolyDegree, a.degree + b.degree);
    for (int i = 0; i <= a.degree; ++i)
        for (int j = 0; j <= b.degree && i + j <= kMaxPolyDegree; ++j)
            p.c[i + j] += a.c[i] * b.c[j];
    return p;
}

Polynomial operator+(const Polynomial& a, const Polynomial& b) {
    Polynomial p;
    p.degree = std::max(a.degree, b.degree);
    for (int k = 0; k <= p.degree; ++k) p.c[k] = a.c[k] + b.c[k];
    return p;
}

Polynomial operator-(const Polynomial& a, const Polynomial& b) {
    return a + (-1.0) * b;
}

Polynomial operator*(double k, const Polynomial& a) {
    Polynomial p = a;
    for (int i = 0; i <= p.degree; ++i) p.c[i] *= k;
    return p;
}

Polynomial heronProduct(const Polynomial& x1, const Polynomial& x2, const Polynomial& x3) {
    return 2.0 * (x1 * x2 + x2 * x3 + x3 * x1) - (x1 * x1 + x2 * x2 + x3 * x3);
}

//! Degree with exactly-zero leading coefficients dropped.
static int effectiveDegree(const Polynomial& p) {
    int d = p.degree;
    while (d > 0 && p.c[d] == 0) --d;
    return d;
}

//! Sum of |c_k| |v|^k: the size of the terms that cancel in p(v), for rounding-level tests.
static double termMagnitude(const Polynomial& p, double v) {
    double s = 0, pw = 1;
    for (int k = 0; k <= p.degree; ++k) {
        s += std::abs(p.c[k]) * pw;
        pw *= std::abs(v);
    }
    return s;
}

static int addRoot(double r, double* roots, int n) {
    if (n > 0 && std::abs(roots[n - 1] - r) <= 1e-14 * std::max(1.0, std::abs(r))) return n;
    roots[n] = r;
    return n + 1;
}

/** The root of p in [a, b], where p is monotone and p(a) = fa, p(b) = fb differ in sign:
    Newton steps on p / p' while they stay inside the bracket, bisection otherwise; the bracket
    shrinks at every step, so it terminates. Quadratic convergence near the root. */
static double monotoneRoot(const Polynomial& p, const Polynomial& dp, double a, double b, double fa,
                           double fb) {
    double x = a - fa * (b - a) / (fb - fa);  // secant start
    if (!(x > a && x < b)) x = 0.5 * (a + b);
    for (int it = 0; it < 200; ++it) {
        const double fx = p(x);
        if (fx == 0) return x;
        if ((fx < 0) == (fa < 0)) {
            a = x;
            fa = fx;
        } else {
            b = x;
        }
        double next = x - fx / dp(x);
        if (!(next > a && next < b)) next = 0.5 * (a + b);
        const double tol = 2e-16 * std::max(std::abs(a), std::abs(b));
        if (std::abs(next - x) <= tol || b - a <= tol) return next;
        x = next;
    }
    return x;
}

// Why not Eigen's PolynomialSolver (companion-matrix eigenvalues, already a dependency):
// measured by bench/bench_polynomial_roots on 19725 exact samples of the equisolid three-point
// polynomial (degree 8 in w = r_vl^2, 16 in r_vl), both find the true root to 1e-6 about as
// often (this finder in 99.75 % of the samples, Eigen in 99.76 %), and this finder is 3x faster
// (8.4 us a call against 25.5 us, and 19 against 59 in a more loaded run, on a shared 2-core
// machine) with no allocation, where the solvers run thousands of times per image in RANSAC.
int realRootsInInterval(const Polynomial& pIn, double lo, double hi, double* roots) {
    Polynomial p = pIn;
    p.degree = effectiveDegree(pIn);
    if (!(lo < hi)) return 0;
    const int d = p.degree;
    if (d == 0) return 0;
    if (d == 1) {
        const double r = -p.c[0] / p.c[1];
        if (r >= lo && r <= hi) {
            roots[0] = r;
            return 1;
        }
        return 0;
    }
    if (d == 2) {
        // Stable quadratic formula: q = -(b + sign(b) sqrt(disc)) / 2, roots q / a and c / q.
        const double a = p.c[2], b = p.c[1], c = p.c[0];
        const double disc = b * b - 4 * a * c;
        if (disc < 0) {
            // Rounding can push a double root below zero: keep the vertex if p vanishes there.
            const double v = -b / (2 * a);
            if (v >= lo && v <= hi && std::abs(p(v)) <= 1e-12 * termMagnitude(p, v)) {
                roots[0] = v;
                return 1;
            }
            return 0;
        }
        const double q = -0.5 * (b + (b >= 0 ? 1 : -1) * std::sqrt(disc));
        double r[2] = {q / a, q != 0 ? c / q : -b / (2 * a)};
        if (r[0] > r[1]) std::swap(r[0], r[1]);
        int n = 0;
        for (double x : r)
            if (x >= lo && x <= hi) n = addRoot(x, roots, n);
        return n;
    }
    // Monotone pieces between the critical points.
    const Polynomial dp = p.derivative();
    double crit[kMaxPolyDegree + 2];
    int nc = realRootsInInterval(dp, lo, hi, crit + 1);
    crit[0] = lo;
    crit[nc + 1] = hi;
    const int nodes = nc + 2;
    double values[kMaxPolyDegree + 2];
    for (int k = 0; k < nodes; ++k) values[k] = p(crit[k]);
    int n = 0;
    for (int k = 0; k < nodes; ++k) {
        const double x = crit[k], fx = values[k];
        // A node where p vanishes to rounding level is a root (a double root at a critical
        // point has no sign change to bracket).
        if (std::abs(fx) <= 1e-13 * termMagnitude(p, x)) {
            n = addRoot(x, roots, n);
            continue;
        }
        if (k + 1 < nodes) {
            const double y = crit[k + 1], fy = values[k + 1];
            if (std::abs(fy) <= 1e-13 * termMagnitude(p, y)) continue;  // handled at node k+1
            if ((fx < 0) != (fy < 0)) n = addRoot(monotoneRoot(p, dp, x, y, fx, fy), roots, n);
        }
    }
    return n;
}

int realRootsOnHalfLine(const Polynomial& p, double lo, double hi, double* roots) {
    int n = 0;
    if (lo < 1) n = realRootsInInterval(p, lo, std::min(1.0, hi), roots);
    if (hi > 1) {
        // w = 1 / z: z^d p(1 / z) has the coefficients of p reversed.
        Polynomial q;
        q.degree = effectiveDegree(p);
        for (int k = 0; k <= q.degree; ++k) q.c[k] = p.c[q.degree - k];
        double z[kMaxPolyDegree];
        const int m = realRootsInInterval(q, 1 / hi, 1 / std::max(1.0, lo), z);
        for (int k = m - 1; k >= 0; --k)  // ascending in w
            if (z[k] > 0) n = addRoot(1 / z[k], roots, n);
    }
    return n;
}

}  // namespace solvers
}  // namespace omnilines
}  // namespace cv
