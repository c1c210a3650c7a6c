// SPDX-License-Identifier: Apache-2.0
// Orthogonal distance from a point to a conic: the foot point x minimises |x - p| on F(x) = 0,
// so x - p = -t grad F(x) / 2 (Lagrange). In the eigenframe of the quadratic part, with the
// point at the origin, F = sum_j l_j z_j^2 + 2 k_j z_j + F0 and z_j = -t k_j / (1 + t l_j);
// substituting gives a quartic in t. Its real roots (plus the axis cases 1 + t l_j = 0) are the
// candidate feet, polished by Newton's method on (F(x), (x - p) x grad F(x)) = 0.
#include <Eigen/Eigenvalues>
#include <cmath>
#include <limits>

#include "conics/conic_internal.hpp"

namespace cv {
namespace omnilines {

namespace {

typedef std::vector<double> Poly;  // coefficients, lowest degree first

Poly mul(const Poly& a, const Poly& b) {
    Poly r(a.size() + b.size() - 1, 0.0);
    for (size_t i = 0; i < a.size(); ++i)
        for (size_t j = 0; j < b.size(); ++j) r[i + j] += a[i] * b[j];
    return r;
}
void addTo(Poly& acc, const Poly& p, double s) {
    if (acc.size() < p.size()) acc.resize(p.size(), 0.0);
    for (size_t i = 0; i < p.size(); ++i) acc[i] += s * p[i];
}

struct Quadric2 {
    Eigen::Matrix2d Q;
    Eigen::Vector2d g;
    double f;
    double F(const Eigen::Vector2d& x) const { return x.dot(Q * x) + 2 * g.dot(x) + f; }
    Eigen::Vector2d grad(const Eigen::Vector2d& x) const { return 2 * (Q * x + g); }
};

//! Newton on (F(x), (x - p) x grad F) = 0; returns the polished foot (or the input).
Eigen::Vector2d polish(const Quadric2& q, const Eigen::Vector2d& p, Eigen::Vector2d x) {
    for (int it = 0; it < 30; ++it) {
        const Eigen::Vector2d u = x - p, v = q.grad(x);
        Eigen::Vector2d G(q.F(x), u(0) * v(1) - u(1) * v(0));
        Eigen::Matrix2d J;
        J.row(0) = v.transpose();
        J(1, 0) = v(1) + u(0) * 2 * q.Q(1, 0) - u(1) * 2 * q.Q(0, 0);
        J(1, 1) = u(0) * 2 * q.Q(1, 1) - v(0) - u(1) * 2 * q.Q(0, 1);
        const Eigen::FullPivLU<Eigen::Matrix2d> lu(J);
        if (!lu.isInvertible()) break;
        const Eigen::Vector2d step = lu.solve(G);
        if (!step.allFinite()) break;
        x -= step;
        if (step.norm() <= 1e-15 * (1 + x.norm())) break;
    }
    return x;
}

}  // namespace

bool Conic::closestPoint(Point2d pt, Point2d& foot) const {
    if (!isValid() || !std::isfinite(pt.x) || !std::isfinite(pt.y)) return false;
    const Conic nc = normalized();
    const Vec6d w = nc.coefficients();
    Quadric2 q;
    q.Q << w[0], w[1], w[1], w[2];
    q.g << w[3], w[4];
    q.f = w[5];
    const Eigen::Vector2d p(pt.x, pt.y);
    // The point at the origin: F(p + y) = y^T Q y + 2 (Q p + g)^T y + F(p).
    const double F0 = q.F(p);
    if (F0 == 0) {
        foot = pt;
        return true;
    }
    const Eigen::Vector2d gp = q.Q * p + q.g;
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> es(q.Q);
    const Eigen::Matrix2d R = es.eigenvectors();
    Eigen::Vector2d lam = es.eigenvalues(), k = R.transpose() * gp;
    const double lmax = lam.cwiseAbs().maxCoeff();
    // Length scale of the curve (unit coefficient vector): ~ its size for a bounded conic.
    const double Lc = lmax > 0 ? 1 / std::sqrt(lmax) : 1.0;
    double L = lmax > 0 ? std::sqrt(std::abs(F0) / lmax) : 0;
    if (k.norm() > 0) L = std::max(L, std::abs(F0) / (2 * k.norm()));
    if (!(L > 0) || !std::isfinite(L)) return false;
    // Scaled problem z = L zh: lh = lam L^2, kh = k L, F0.
    Eigen::Vector2d lh = lam * L * L, kh = k * L;
    double F0h = F0;
    const double m = std::max({lh.cwiseAbs().maxCoeff(), kh.cwiseAbs().maxCoeff(), std::abs(F0h)});
    lh /= m;
    kh /= m;
    F0h /= m;

    std::vector<Eigen::Vector2d> cands;
    // Quartic: sum_j (l_j t^2 k_j^2 D_o^2 - 2 t k_j^2 D_j D_o^2) + F0 D_1^2 D_2^2 = 0.
    const Poly D1{1, lh(0)}, D2{1, lh(1)};
    const Poly D1s = mul(D1, D1), D2s = mul(D2, D2);
    Poly P = mul(Poly{F0h}, mul(D1s, D2s));
    addTo(P, mul(Poly{0, 0, lh(0) * kh(0) * kh(0)}, D2s), 1);
    addTo(P, mul(Poly{0, -2 * kh(0) * kh(0)}, mul(D1, D2s)), 1);
    addTo(P, mul(Poly{0, 0, lh(1) * kh(1) * kh(1)}, D1s), 1);
    addTo(P, mul(Poly{0, -2 * kh(1) * kh(1)}, mul(D2, D1s)), 1);
    for (double t : conic_detail::realPolynomialRoots(P)) {
        const double d1 = 1 + t * lh(0), d2 = 1 + t * lh(1);
        if (std::abs(d1) < 1e-12 || std::abs(d2) < 1e-12) continue;
        cands.emplace_back(-t * kh(0) / d1, -t * kh(1) / d2);
    }
    // Axis cases: 1 + t l_j = 0 leaves z_j free, fixed by F = 0.
    for (int j = 0; j < 2; ++j) {
        if (lh(j) == 0) continue;
        const int o = 1 - j;
        const double t = -1 / lh(j), dO = 1 + t * lh(o);
        double zo = 0;
        if (std::abs(dO) > 1e-12)
            zo = -t * kh(o) / dO;
        else if (std::abs(kh(o)) > 1e-12)
            continue;
        // l_j z_j^2 + 2 k_j z_j + rest = 0
        const double rest = lh(o) * zo * zo + 2 * kh(o) * zo + F0h;
        const double disc = kh(j) * kh(j) - lh(j) * rest;
        if (disc < 0) continue;
        for (double s : {-1.0, 1.0}) {
            Eigen::Vector2d z;
            z(j) = (-kh(j) + s * std::sqrt(disc)) / lh(j);
            z(o) = zo;
            cands.push_back(z);
        }
    }
    double best = std::numeric_limits<double>::infinity();
    Eigen::Vector2d bestX;
    for (const Eigen::Vector2d& zh : cands) {
        Eigen::Vector2d x = p + L * (R * zh);
        x = polish(q, p, x);
        if (!x.allFinite()) continue;
        const Eigen::Vector2d gx = q.grad(x), u = x - p;
        const double gn = gx.norm();
        const double resid = gn > 0 ? std::abs(q.F(x)) / gn : std::abs(q.F(x));
        const double dist = u.norm();
        // A foot is on the curve and sees p along the curve normal.
        if (resid > 1e-10 * (L + dist) + 1e-13 * Lc) continue;
        if (gn > 0 && std::abs(u(0) * gx(1) - u(1) * gx(0)) > (1e-7 * dist + 1e-11 * Lc) * gn)
            continue;
        if (dist < best) {
            best = dist;
            bestX = x;
        }
    }
    if (!std::isfinite(best)) return false;
    foot = Point2d(bestX(0), bestX(1));
    return true;
}

double Conic::distance(Point2d p) const {
    Point2d foot;
    if (!closestPoint(p, foot)) return std::numeric_limits<double>::infinity();
    return std::hypot(foot.x - p.x, foot.y - p.y);
}

}  // namespace omnilines
}  // namespace cv
