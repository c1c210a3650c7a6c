// SPDX-License-Identifier: Apache-2.0
// Projective geometry of conics used by the construction of [BA Table 1]: line-conic and
// conic-conic intersections with complex points, and the conic through complex points.
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <limits>

#include "conics/conic_geometry_internal.hpp"

namespace cv {
namespace omnilines {

using conic_detail::Vector3c;
typedef std::complex<double> cplx;

namespace conic_detail {

Vector3c canonicalPhase(const Vector3c& x) {
    int k = 0;
    for (int i = 1; i < 3; ++i)
        if (std::abs(x(i)) > std::abs(x(k))) k = i;
    const double n = x.norm();
    if (!(n > 0)) return x;
    const cplx phase = std::conj(x(k)) / std::abs(x(k));
    return x * phase / n;
}

ComplexPoint toComplexPoint(const Vector3c& x) {
    const Vector3c y = canonicalPhase(x);
    ComplexPoint p;
    p.re = Vec3d(y(0).real(), y(1).real(), y(2).real());
    p.im = Vec3d(y(0).imag(), y(1).imag(), y(2).imag());
    return p;
}

Vector3c fromComplexPoint(const ComplexPoint& p) {
    Vector3c x;
    for (int i = 0; i < 3; ++i) x(i) = cplx(p.re[i], p.im[i]);
    return x;
}

int intersectComplexLineConic(const Vector3c& l, const Eigen::Matrix3d& C,
                              std::vector<Vector3c>* out) {
    out->clear();
    int m = 0;
    for (int i = 1; i < 3; ++i)
        if (std::abs(l(i)) > std::abs(l(m))) m = i;
    if (!(std::abs(l(m)) > 0)) return 0;
    const int i = (m + 1) % 3, j = (m + 2) % 3;
    // Two points spanning the line: l^T p = 0.
    Vector3c p1 = Vector3c::Zero(), p2 = Vector3c::Zero();
    p1(i) = l(m);
    p1(m) = -l(i);
    p2(j) = l(m);
    p2(m) = -l(j);
    p1.normalize();
    p2.normalize();
    const Eigen::Matrix3cd Cc = C.cast<cplx>();
    // (s p1 + t p2)^T C (s p1 + t p2) = A s^2 + 2 B s t + D t^2 (bilinear, no conjugation).
    const cplx A = (p1.transpose() * Cc * p1).value(), B = (p1.transpose() * Cc * p2).value(),
               D = (p2.transpose() * Cc * p2).value();
    const double scale = C.norm();
    if (std::abs(A) + std::abs(B) + std::abs(D) <= 1e-14 * scale) return 0;  // line in the conic
    const cplx sq = std::sqrt(B * B - A * D);
    // q = -(B + sign sqrt) with the sign that avoids cancellation; roots (q : A) and (D : q).
    const cplx q = std::abs(B + sq) >= std::abs(B - sq) ? -(B + sq) : -(B - sq);
    if (std::abs(q) == 0) {
        // B = 0 and A D = 0: a double root at p1 (A = 0) or p2 (D = 0).
        const Vector3c x = std::abs(A) <= std::abs(D) ? p1 : p2;
        out->push_back(canonicalPhase(x));
        out->push_back(canonicalPhase(x));
        return 2;
    }
    out->push_back(canonicalPhase(q * p1 + A * p2));
    out->push_back(canonicalPhase(D * p1 + q * p2));
    return 2;
}

bool splitDegenerateConic(const Eigen::Matrix3d& D, Vector3c* l, Vector3c* m) {
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(D);
    if (es.info() != Eigen::Success) return false;
    // Order the eigenvalues by magnitude: the smallest is (numerically) zero.
    int idx[3] = {0, 1, 2};
    std::sort(idx, idx + 3, [&](int a, int b) {
        return std::abs(es.eigenvalues()(a)) > std::abs(es.eigenvalues()(b));
    });
    const double la = es.eigenvalues()(idx[0]), lb = es.eigenvalues()(idx[1]);
    if (!(std::abs(la) > 0)) return false;
    const Eigen::Vector3d va = es.eigenvectors().col(idx[0]), vb = es.eigenvectors().col(idx[1]);
    const double sa = std::sqrt(std::abs(la)), sb = std::sqrt(std::abs(lb));
    if (la * lb < 0) {
        // D = |la| va va^T - |lb| vb vb^T (up to sign) = (l m^T + m l^T) / 2, real lines.
        *l = (sa * va + sb * vb).cast<cplx>();
        *m = (sa * va - sb * vb).cast<cplx>();
    } else {
        // D = |la| va va^T + |lb| vb vb^T: complex-conjugate lines meeting in a real point.
        *l = sa * va.cast<cplx>() + cplx(0, 1) * sb * vb.cast<cplx>();
        *m = l->conjugate();
    }
    return true;
}

//! Newton on x^T C1 x = 0, x^T C2 x = 0, u^T x = 1 (u = conj(x0) / |x0|^2) in complex P^2.
static Vector3c polishIntersection(const Eigen::Matrix3d& C1, const Eigen::Matrix3d& C2,
                                   Vector3c x) {
    const Eigen::Matrix3cd A = C1.cast<cplx>(), B = C2.cast<cplx>();
    const Vector3c u = x.conjugate() / x.squaredNorm();
    auto residual = [&](const Vector3c& y) {
        Vector3c r;
        r(0) = (y.transpose() * A * y).value();
        r(1) = (y.transpose() * B * y).value();
        r(2) = u.cwiseProduct(y).sum() - cplx(1, 0);
        return r;
    };
    Vector3c r = residual(x);
    for (int it = 0; it < 5; ++it) {
        Eigen::Matrix3cd J;
        J.row(0) = 2.0 * (A * x).transpose();
        J.row(1) = 2.0 * (B * x).transpose();
        J.row(2) = u.transpose();
        const Eigen::FullPivLU<Eigen::Matrix3cd> lu(J);
        if (!lu.isInvertible()) break;
        const Vector3c y = x - lu.solve(r);
        if (!y.allFinite()) break;
        const Vector3c ry = residual(y);
        if (ry.norm() >= r.norm()) break;
        x = y;
        r = ry;
    }
    return x;
}

}  // namespace conic_detail

using namespace conic_detail;

int intersectLineConic(const Vec3d& line, const Conic& conic, std::vector<ComplexPoint>* out) {
    CV_Assert(out);
    out->clear();
    if (!conic.isValid()) CV_Error(Error::StsBadArg, "intersectLineConic: invalid conic");
    const double ln = norm(line);
    if (!(ln > 0) || !std::isfinite(ln))
        CV_Error(Error::StsBadArg, "intersectLineConic: the line must be finite and non-zero");
    std::vector<Vector3c> pts;
    const Eigen::Vector3d l(line[0] / ln, line[1] / ln, line[2] / ln);
    intersectComplexLineConic(l.cast<cplx>(), toEigen(conic.normalized().matrix()), &pts);
    for (const Vector3c& x : pts) out->push_back(toComplexPoint(x));
    return static_cast<int>(out->size());
}

int intersectConics(const Conic& c1, const Conic& c2, std::vector<ComplexPoint>* out) {
    CV_Assert(out);
    out->clear();
    if (!c1.isValid() || !c2.isValid())
        CV_Error(Error::StsBadArg, "intersectConics: invalid conic");
    std::vector<Vector3c> pts;
    intersectConicsEigen(toEigen(c1.normalized().matrix()), toEigen(c2.normalized().matrix()),
                         &pts);
    for (const Vector3c& x : pts) out->push_back(toComplexPoint(x));
    return static_cast<int>(out->size());
}

namespace conic_detail {

int intersectConicsEigen(const Eigen::Matrix3d& C1in, const Eigen::Matrix3d& C2in,
                         std::vector<Vector3c>* out) {
    out->clear();
    const Eigen::Matrix3d C1 = C1in / C1in.norm(), C2 = C2in / C2in.norm();
    // det(C1 + t C2) = p0 + p1 t + p2 t^2 + p3 t^3, by interpolation at t = 0, 1, -1, 2.
    auto det = [&](double t) { return (C1 + t * C2).determinant(); };
    const double d0 = det(0), d1 = det(1), dm = det(-1), d2 = det(2);
    const double p0 = d0, p2 = (d1 + dm) / 2 - d0;
    // d1 - dm = 2 (p1 + p3), d2 = p0 + 2 p1 + 4 p2 + 8 p3
    const double s13 = (d1 - dm) / 2;  // p1 + p3
    const double p3 = (d2 - p0 - 4 * p2 - 2 * s13) / 6;
    const double p1 = s13 - p3;
    std::vector<double> ts = realPolynomialRoots({p0, p1, p2, p3});
    struct Cand {
        Eigen::Matrix3d D;
        double t;
        bool infinite;
    };
    std::vector<Cand> cands;
    for (double t : ts) cands.push_back({C1 + t * C2, t, false});
    const double big = std::max({std::abs(p0), std::abs(p1), std::abs(p2), std::abs(p3)});
    if (std::abs(p3) <= 1e-10 * big || cands.empty()) cands.push_back({C2, 0, true});
    // The best-conditioned degenerate member: smallest |lambda_min| / |lambda_mid|.
    int best = -1;
    double bestScore = std::numeric_limits<double>::infinity();
    for (size_t k = 0; k < cands.size(); ++k) {
        Eigen::Matrix3d D = cands[k].D / cands[k].D.norm();
        Eigen::Vector3d ev = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(D).eigenvalues();
        std::array<double, 3> a{std::abs(ev(0)), std::abs(ev(1)), std::abs(ev(2))};
        std::sort(a.begin(), a.end());
        const double score = a[0] / std::max(a[1], 1e-300);
        if (score < bestScore) {
            bestScore = score;
            best = static_cast<int>(k);
        }
    }
    if (best < 0) return 0;
    Vector3c l, m;
    if (!splitDegenerateConic(cands[best].D, &l, &m)) return 0;
    // Intersect with the conic the degenerate member is least like.
    const bool useC1 = cands[best].infinite || std::abs(cands[best].t) >= 1;
    const Eigen::Matrix3d& C = useC1 ? C1 : C2;
    for (const Vector3c& line : {l, m}) {
        std::vector<Vector3c> pts;
        intersectComplexLineConic(line, C, &pts);
        for (const Vector3c& x : pts) out->push_back(canonicalPhase(polishIntersection(C1, C2, x)));
    }
    return static_cast<int>(out->size());
}

}  // namespace conic_detail

bool conicThroughPoints(const std::vector<ComplexPoint>& points, Conic* conic) {
    CV_Assert(conic);
    // Conditioning from the real parts of the finite points' affine coordinates.
    std::vector<Vector3c> xs;
    for (const ComplexPoint& p : points) {
        const Vector3c x = fromComplexPoint(p);
        if (!x.allFinite() || !(x.norm() > 0))
            CV_Error(Error::StsBadArg, "conicThroughPoints: points must be finite and non-zero");
        xs.push_back(x / x.norm());
    }
    std::vector<Point2d> affine;
    for (const Vector3c& x : xs)
        if (std::abs(x(2)) > 1e-12) {
            const cplx u = x(0) / x(2), v = x(1) / x(2);
            affine.emplace_back(u.real(), v.real());
        }
    Conditioning cond;
    if (!affine.empty()) {
        cond.mean = Point2d(0, 0);
        for (const Point2d& p : affine) cond.mean += p;
        cond.mean *= 1.0 / affine.size();
        double dist = 0;
        int n = 0;
        for (const Vector3c& x : xs)
            if (std::abs(x(2)) > 1e-12) {
                const cplx u = x(0) / x(2) - cond.mean.x, v = x(1) / x(2) - cond.mean.y;
                dist += std::sqrt(std::norm(u) + std::norm(v));
                ++n;
            }
        dist /= n;
        cond.scale = dist > 0 ? std::sqrt(2.0) / dist : 1.0;
    }
    const Eigen::Matrix3cd T = toEigen(cond.T()).cast<cplx>();
    std::vector<Vector6> rows;
    for (const Vector3c& x0 : xs) {
        Vector3c x = T * x0;
        x /= x.norm();
        const Eigen::Vector3d r = x.real(), im = x.imag();
        // Re(X^T C X) = m(r) - m(im), Im(X^T C X) = 2 b(r, im) with m, b in the order of eq. 6.
        Vector6 re;
        re << r(0) * r(0) - im(0) * im(0), 2 * (r(0) * r(1) - im(0) * im(1)),
            r(1) * r(1) - im(1) * im(1), 2 * (r(0) * r(2) - im(0) * im(2)),
            2 * (r(1) * r(2) - im(1) * im(2)), r(2) * r(2) - im(2) * im(2);
        rows.push_back(re / std::max(re.norm(), 1e-300));
        if (im.norm() > 1e-12 * r.norm()) {
            Vector6 ii;
            ii << 2 * r(0) * im(0), 2 * (r(0) * im(1) + r(1) * im(0)), 2 * r(1) * im(1),
                2 * (r(0) * im(2) + r(2) * im(0)), 2 * (r(1) * im(2) + r(2) * im(1)),
                2 * r(2) * im(2);
            rows.push_back(ii / std::max(ii.norm(), 1e-300));
        }
    }
    if (rows.size() < 5) return false;
    Eigen::MatrixXd M(rows.size(), 6);
    for (size_t i = 0; i < rows.size(); ++i) M.row(i) = rows[i].transpose();
    Eigen::JacobiSVD<Eigen::MatrixXd> svd(M, Eigen::ComputeFullV);
    const Eigen::VectorXd sv = svd.singularValues();
    // Unique up to scale: the fifth singular value must not vanish.
    if (!(sv(4) > 1e-10 * sv(0))) return false;
    const Vector6 w = svd.matrixV().col(5);
    *conic = cond.unapply(Conic(toCv(w))).normalized();
    return conic->isValid();
}

}  // namespace omnilines
}  // namespace cv
