// SPDX-License-Identifier: Apache-2.0
// Gradient-based solvers of [BC §4.2-4.3, Appendix B]. The line-image d = n_x x + n_y y -
// n_z alpha(r) (working frame, solver_common.hpp) and the gradient constraint [BC eq 23]
//     -g_y n_x + g_x n_y + n_z (alpha'(r) / r) c = 0,   c = x g_y - y g_x,
// with alpha replaced by its expansion about r_vl (first order [BC eq 26], second order
// [BC eq 29-30]) or about 0 (orthographic, [BC eq 33]), give four linear equations from two
// points. Derivations: doc/derivations/two-point-gradient-solvers.md.
#include <Eigen/Dense>
#include <cmath>
#include <opencv2/omnilines/minimal_solvers.hpp>

#include "solvers/solver_common.hpp"
#include "solvers/solver_polynomial.hpp"

namespace cv {
namespace omnilines {

using namespace solvers;
using models::kPi;

namespace {

struct TwoPointSample {
    WorkPoint p[2];
    WorkGradient g[2];
    double scale;
};

//! Both tangents along the chord: the sample fits a straight segment (no curvature, r_vl
//! infinite), [BC Table 3(a)].
constexpr double kStraightTolerance = 1e-9;

bool prepareTwoPointSample(int mirrorSign, const std::vector<Point2d>& centred,
                           const std::vector<Vec2d>& gradients, TwoPointSample* s) {
    if (!prepareWorkPoints(centred, 2, mirrorSign, s->p, &s->scale) ||
        !prepareWorkGradients(gradients, 2, mirrorSign, s->p, s->g))
        return false;
    const double dx = s->p[1].x - s->p[0].x, dy = s->p[1].y - s->p[0].y;
    const double len = std::hypot(dx, dy);
    const double along0 = std::abs(s->g[0].gx * dx + s->g[0].gy * dy) / len;
    const double along1 = std::abs(s->g[1].gx * dx + s->g[1].gy * dy) / len;
    return !(along0 < kStraightTolerance && along1 < kStraightTolerance);
}

//! Smallest right singular vector of a 4x4 system (least squares, the system being
//! overdetermined by one): the eigenvector of A^T A of the smallest eigenvalue (rows are O(1) in
//! the working frame, so squaring the condition number costs nothing that matters, and it is
//! several times faster than an SVD). False if the two smallest singular values are both
//! negligible (a two-dimensional null space: the sample does not determine the solution).
bool leastSquaresNullVector(const Eigen::Matrix4d& A, Eigen::Vector4d* m) {
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix4d> es(A.transpose() * A);
    const Eigen::Vector4d ev = es.eigenvalues();  // ascending: sigma_4^2, ..., sigma_1^2
    if (!(ev(1) > 1e-20 * ev(3))) return false;
    *m = es.eigenvectors().col(0);
    return m->allFinite();
}

//! The two smallest right singular vectors of a 4x5 system (v5: its null vector, v4: the next
//! best), from the eigenvectors of A^T A; false if even the third smallest singular value
//! vanishes (a 3-D null space).
bool twoSmallestRightSingularVectors(const Eigen::Matrix<double, 4, 5>& A,
                                     Eigen::Matrix<double, 5, 1>* v4,
                                     Eigen::Matrix<double, 5, 1>* v5) {
    typedef Eigen::Matrix<double, 5, 5> Matrix5d;
    const Eigen::SelfAdjointEigenSolver<Matrix5d> es(Matrix5d(A.transpose() * A));
    const Eigen::Matrix<double, 5, 1> ev = es.eigenvalues();  // ascending, ev(0) ~ 0
    if (!(ev(2) > 1e-20 * ev(4))) return false;
    *v5 = es.eigenvectors().col(0);
    *v4 = es.eigenvectors().col(1);
    return v4->allFinite() && v5->allFinite();
}

//! [BC eq 27]: rows (x, y, -r, 1), (-g_y, g_x, c / r, 0); m = (n_x, n_y, K1 n_z, K1 n_z R).
bool firstOrderNullVector(const TwoPointSample& s, Eigen::Vector4d* m) {
    Eigen::Matrix4d A;
    for (int i = 0; i < 2; ++i) {
        const WorkPoint& p = s.p[i];
        const WorkGradient& g = s.g[i];
        A.row(i) << p.x, p.y, -p.rho, 1.0;
        A.row(2 + i) << -g.gy, g.gx, g.cOverRho, 0.0;
    }
    if (!leastSquaresNullVector(A, m)) return false;
    // n_z = 0 (radial line-image) or a straight segment: m3 vanishes and R is undetermined.
    return std::abs((*m)(2)) > 1e-12 * m->norm();
}

/** Appends the candidate (R scaled) if admissible. Its normal is the exact two-point normal
    through both sample points for that R [BC eq 12] when @p normal is NORMAL_THROUGH_POINTS
    (what [BC §5] does after every solver), else the normal read off the null vector, @p n. */
int pushCandidate(int model, double R, double f, const Eigen::Vector3d& n, const TwoPointSample& s,
                  int normal, std::vector<LineImageCandidate>* out) {
    if (!rvlAdmissible(model, R, s.p, 2)) return 0;
    LineImageCandidate c;
    if (normal == NORMAL_THROUGH_POINTS) {
        if (!normalFromTwoWorkPoints(model, R, f, s.p[0], s.p[1], &c.normal)) return 0;
    } else if (!canonicalUnitNormal(n(0), n(1), n(2), &c.normal)) {
        return 0;
    }
    c.rvl = R * s.scale;
    if (!(c.rvl > 0) || !std::isfinite(c.rvl)) return 0;
    out->push_back(c);
    return 1;
}

void requireNormalChoice(int normal) {
    if (normal != NORMAL_THROUGH_POINTS && normal != NORMAL_FROM_SYSTEM)
        CV_Error_(Error::StsBadArg, ("unknown TwoPointNormal %d", normal));
}

/** [BC eq 31] for constants K1, K2: rows (x, y, -(K1-K2) r, K1 - K2/2, -K2 r^2 / 2) and
    (-g_y, g_x, (K1-K2) c / r, 0, K2 c), unknown m = (n_x R, n_y R, n_z R, n_z R^2, n_z).

    m has 3 degrees of freedom in 5 coordinates: it lies on the quadric m3^2 = m4 m5. Four
    equations leave a one-dimensional null space that only satisfies the quadric when the model
    is exact; otherwise the null vector absorbs the approximation error and its ratios m4/m3,
    m3/m5 disagree wildly (measured: r_vl off by more than 100% on equisolid). So the solution
    is sought in the span of the two smallest right singular vectors, m = v5 + t v4, with t the
    root of the quadric closest to 0 (the least residual |t| sigma_4): a closed-form
    approximation of the constrained least squares (doc/derivations/two-point-gradient-solvers.md).
    For K1 = K2 (para, stereographic) the column of m3 vanishes; then m' = (m1, m2, m4, m5) is
    the least-squares null vector of the remaining 4x4 system, exact for these models, and
    R^2 = m4 / m5. */
bool secondOrderSolve(const TwoPointSample& s, double K1, double K2, double* R,
                      Eigen::Vector3d* n) {
    if (std::abs(K1 - K2) <= 1e-12 * std::abs(K1)) {
        Eigen::Matrix4d A;
        for (int i = 0; i < 2; ++i) {
            const WorkPoint& p = s.p[i];
            const WorkGradient& g = s.g[i];
            A.row(i) << p.x, p.y, K1 - K2 / 2, -K2 * p.rho * p.rho / 2;
            A.row(2 + i) << -g.gy, g.gx, 0.0, K2 * g.c;
        }
        Eigen::Vector4d m;
        if (!leastSquaresNullVector(A, &m)) return false;
        if (!(std::abs(m(3)) > 1e-12 * m.norm())) return false;  // n_z = 0: radial
        const double R2 = m(2) / m(3);
        if (!(R2 > 0)) return false;
        *R = std::sqrt(R2);
        *n = Eigen::Vector3d(m(0), m(1), *R * m(3));
        return std::isfinite(*R);
    }
    Eigen::Matrix<double, 4, 5> A;
    for (int i = 0; i < 2; ++i) {
        const WorkPoint& p = s.p[i];
        const WorkGradient& g = s.g[i];
        A.row(i) << p.x, p.y, -(K1 - K2) * p.rho, K1 - K2 / 2, -K2 * p.rho * p.rho / 2;
        A.row(2 + i) << -g.gy, g.gx, (K1 - K2) * g.cOverRho, 0.0, K2 * g.c;
    }
    Eigen::Matrix<double, 5, 1> a, b;
    if (!twoSmallestRightSingularVectors(A, &b, &a)) return false;
    // (a3 + t b3)^2 - (a4 + t b4)(a5 + t b5) = q2 t^2 + q1 t + q0 = 0
    const double q2 = b(2) * b(2) - b(3) * b(4);
    const double q1 = 2 * a(2) * b(2) - a(3) * b(4) - a(4) * b(3);
    const double q0 = a(2) * a(2) - a(3) * a(4);
    double roots[2];
    int nroots = 0;
    if (std::abs(q2) <= 1e-14 * (std::abs(q1) + std::abs(q0))) {
        if (q1 != 0) roots[nroots++] = -q0 / q1;
    } else {
        const double disc = q1 * q1 - 4 * q2 * q0;
        if (disc >= 0) {  // else the span misses the quadric: no consistent solution
            const double q = -0.5 * (q1 + (q1 >= 0 ? 1 : -1) * std::sqrt(disc));
            roots[nroots++] = q / q2;
            if (q != 0) roots[nroots++] = q0 / q;
        }
    }
    // Of the points on the quadric, the one with the least residual (smallest |t|) and R > 0.
    bool found = false;
    double bestT = 0;
    for (int k = 0; k < nroots; ++k) {
        const Eigen::Matrix<double, 5, 1> m = a + roots[k] * b;
        const double den = m(2) * m(2) + m(4) * m(4);
        if (!(den > 1e-24 * m.squaredNorm())) continue;  // n_z = 0: radial line-image
        // On the quadric m4 / m3 = m3 / m5 = R; the least-squares combination is robust to
        // either m3 or m5 being small.
        const double r = (m(2) * m(3) + m(2) * m(4)) / den;
        if (!(r > 0) || !std::isfinite(r)) continue;
        if (found && std::abs(roots[k]) >= std::abs(bestT)) continue;
        found = true;
        bestT = roots[k];
        *R = r;
        *n = Eigen::Vector3d(m(0), m(1), m(2));
    }
    return found;
}

//! The reduced 4x4 systems of [BC eq 32, 33]: two point rows and two gradient rows filled by
//! `rows(point, gradient, pointRow, gradientRow)`, solved for the null vector m; false when
//! the sample is degenerate or m has n_z = 0 (m(3) is n_z in both parametrisations).
template <class Rows>
bool solveReducedSecondOrder(const std::vector<Point2d>& centred,
                             const std::vector<Vec2d>& gradients,
                             std::vector<LineImageCandidate>* out, int normal, Rows rows,
                             TwoPointSample* s, Eigen::Vector4d* m) {
    CV_Assert(out);
    requireNormalChoice(normal);
    if (!prepareTwoPointSample(1, centred, gradients, s)) return false;
    Eigen::Matrix4d A;
    for (int i = 0; i < 2; ++i) {
        Eigen::RowVector4d pointRow, gradientRow;
        rows(s->p[i], s->g[i], pointRow, gradientRow);
        A.row(i) = pointRow;
        A.row(2 + i) = gradientRow;
    }
    if (!leastSquaresNullVector(A, m)) return false;
    return std::abs((*m)(3)) > 1e-12 * m->norm();
}

}  // namespace

int solveTwoPointsFirstOrderRvl(int mirrorSign, const std::vector<Point2d>& centred,
                                const std::vector<Vec2d>& gradients, double* rvl) {
    CV_Assert(rvl);
    TwoPointSample s;
    if (!prepareTwoPointSample(mirrorSign < 0 ? -1 : 1, centred, gradients, &s)) return 0;
    Eigen::Vector4d m;
    if (!firstOrderNullVector(s, &m)) return 0;
    const double R = m(3) / m(2);  // [BC eq 27]: m4 / m3
    if (!(R > 0 && R <= kMaxRvlOverRadius)) return 0;
    *rvl = R * s.scale;
    return 1;
}

int solveTwoPointsFirstOrder(int model, double hyperFocal, const std::vector<Point2d>& centred,
                             const std::vector<Vec2d>& gradients,
                             std::vector<LineImageCandidate>* out, int normal) {
    CV_Assert(out);
    requireNormalChoice(normal);
    requireSolvableModel(model, hyperFocal, "solveTwoPointsFirstOrder");
    TwoPointSample s;
    if (!prepareTwoPointSample(mirrorSignOf(model), centred, gradients, &s)) return 0;
    Eigen::Vector4d m;
    if (!firstOrderNullVector(s, &m)) return 0;
    const double R = m(3) / m(2);
    const double f = hyperFocal / s.scale;
    // [BC eq 28]: m3 = K1 n_z, K1 = alpha'(R) of [BC Table 5] (the model's gradient quantity).
    const double K1 = models::modelOps(model).K1(models::ModelParams{R, f});
    if (!std::isfinite(K1))  // orthographic: K1 infinite, only the exact normal
        return pushCandidate(model, R, 0.0, Eigen::Vector3d::Zero(), s, NORMAL_THROUGH_POINTS, out);
    return pushCandidate(model, R, f, Eigen::Vector3d(m(0), m(1), m(2) / K1), s, normal, out);
}

int solveTwoPointsSecondOrderEquiangular(const std::vector<Point2d>& centred,
                                         const std::vector<Vec2d>& gradients,
                                         std::vector<LineImageCandidate>* out, int normal) {
    // [BC eq 32]: K1 = pi/2, K2 = pi; m = (n_x R, n_y R, n_z R, n_z).
    const auto rows = [](const WorkPoint& p, const WorkGradient& g, Eigen::RowVector4d& pr,
                         Eigen::RowVector4d& gr) {
        pr << p.x, p.y, kPi / 2 * p.rho, -kPi / 2 * p.rho * p.rho;
        gr << -g.gy, g.gx, -kPi / 2 * g.cOverRho, kPi * g.c;
    };
    TwoPointSample s;
    Eigen::Vector4d m;
    if (!solveReducedSecondOrder(centred, gradients, out, normal, rows, &s, &m)) return 0;
    const double R = m(2) / m(3);
    return pushCandidate(MODEL_EQUIANGULAR, R, 0.0, Eigen::Vector3d(m(0), m(1), m(2)), s, normal,
                         out);
}

int solveTwoPointsSecondOrderOrthographic(const std::vector<Point2d>& centred,
                                          const std::vector<Vec2d>& gradients,
                                          std::vector<LineImageCandidate>* out, int normal) {
    // [BC eq 33]: alpha ~ -R + r^2 / (2R); m = (n_x R, n_y R, n_z R^2, n_z).
    const auto rows = [](const WorkPoint& p, const WorkGradient& g, Eigen::RowVector4d& pr,
                         Eigen::RowVector4d& gr) {
        pr << p.x, p.y, 1.0, -p.rho * p.rho / 2;
        gr << -g.gy, g.gx, 0.0, g.c;
    };
    TwoPointSample s;
    Eigen::Vector4d m;
    if (!solveReducedSecondOrder(centred, gradients, out, normal, rows, &s, &m)) return 0;
    const double R2 = m(2) / m(3);
    if (!(R2 > 0)) return 0;
    const double R = std::sqrt(R2);
    return pushCandidate(MODEL_ORTHOGRAPHIC, R, 0.0, Eigen::Vector3d(m(0), m(1), R * m(3)), s,
                         normal, out);
}

int solveTwoPointsSecondOrder(int model, double hyperFocal, const std::vector<Point2d>& centred,
                              const std::vector<Vec2d>& gradients,
                              std::vector<LineImageCandidate>* out, int normal) {
    CV_Assert(out);
    requireNormalChoice(normal);
    requireSolvableModel(model, hyperFocal, "solveTwoPointsSecondOrder");
    return models::modelOps(model).solveSecondOrder(model, hyperFocal, centred, gradients, out,
                                                    normal);
}

namespace models {

int solveSecondOrderConstantK(int model, double hyperFocal, const std::vector<Point2d>& centred,
                              const std::vector<Vec2d>& gradients,
                              std::vector<LineImageCandidate>* out, int normal) {
    TwoPointSample s;
    if (!prepareTwoPointSample(mirrorSignOf(model), centred, gradients, &s)) return 0;
    // K1, K2 of [BC Table 5] are constants for a model whose alpha scales with R (para,
    // stereographic: 1, 1; equisolid: 2, 6), so R = 1 reads them.
    const ModelParams unit{1.0, hyperFocal / s.scale};
    const ModelOps& ops = modelOps(model);
    double R = 0;
    Eigen::Vector3d n;
    if (!secondOrderSolve(s, ops.K1(unit), ops.K2(unit), &R, &n)) return 0;
    return pushCandidate(model, R, unit.f, n, s, normal, out);
}

int solveSecondOrderHyper(double hyperFocal, const std::vector<Point2d>& centred,
                          const std::vector<Vec2d>& gradients, std::vector<LineImageCandidate>* out,
                          int normal) {
    TwoPointSample s;
    if (!prepareTwoPointSample(Hyper::mirrorSign, centred, gradients, &s)) return 0;
    // K1 = cos(chi), K2 = cos^3(chi) with cos(chi) = f / sqrt(R^2 + f^2) [BC Table 5]: the
    // fixed point R = Phi(R) of "solve eq 31 with K(R)", from the first-order R.
    const double f = hyperFocal / s.scale;
    Eigen::Vector4d m;
    if (!firstOrderNullVector(s, &m)) return 0;
    Eigen::Vector3d n;
    // Secant iterations on F(R) = Phi(R) - R, Phi = "solve eq 31 with K(R)"; a plain
    // fixed-point step R <- Phi(R) whenever the secant is undefined or leaves (0, cap].
    auto phi = [&](double r, double* solved, Eigen::Vector3d* nn) {
        const ModelParams p{r, f};
        return secondOrderSolve(s, Hyper::K1(p), Hyper::K2(p), solved, nn) && *solved > 0 &&
               *solved <= kMaxRvlOverRadius;
    };
    double r0 = m(3) / m(2);
    if (!(r0 > 0 && r0 <= kMaxRvlOverRadius)) return 0;
    double p0;
    if (!phi(r0, &p0, &n)) return 0;
    double f0 = p0 - r0, r1 = p0;
    bool converged = std::abs(f0) <= 1e-13 * r0;
    double R = p0;
    for (int it = 0; it < 60 && !converged; ++it) {
        double p1;
        if (!phi(r1, &p1, &n)) return 0;
        const double f1 = p1 - r1;
        if (std::abs(f1) <= 1e-13 * r1) {
            R = p1;
            converged = true;
            break;
        }
        double next = f1 != f0 ? r1 - f1 * (r1 - r0) / (f1 - f0) : p1;
        if (!(next > 0 && next <= kMaxRvlOverRadius)) next = p1;
        r0 = r1;
        f0 = f1;
        r1 = next;
    }
    if (!converged) return 0;
    // n from the converged K: evaluate Phi once more at R.
    double check;
    if (!phi(R, &check, &n)) return 0;
    return pushCandidate(MODEL_HYPER, R, f, n, s, normal, out);
}

}  // namespace models

int solveOnePointGradientNormal(const CameraModel& camera, Point2d centred, Vec2d gradient,
                                Vec3d* normal) {
    CV_Assert(normal);
    const double sgn = camera.mirrorSign();
    const double x = centred.x, y = sgn * centred.y;
    const double gx = gradient[0], gy = sgn * gradient[1];
    if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(gx) || !std::isfinite(gy))
        return 0;
    const double glen = std::hypot(gx, gy);
    if (!(glen > 0)) return 0;
    const double r = std::hypot(x, y);
    if (!std::isfinite(camera.elevationFromRadius(r))) return 0;
    const double a = camera.alpha(r);
    // alpha'(r) / r, whose limit at the principal point is alpha''(0).
    const double k =
        r > 1e-9 * std::max(1.0, std::abs(a)) ? camera.dAlpha(r) / r : camera.d2Alpha(0.0);
    const double ux = gx / glen, uy = gy / glen;
    const double c = x * uy - y * ux;
    // [BC eq 25]: the cross product of (x, y, -alpha) and (-g_y, g_x, (alpha'/r) c).
    const double nx = ux * a + k * y * c, ny = uy * a - k * x * c, nz = y * uy + x * ux;
    if (!std::isfinite(nx) || !std::isfinite(ny) || !std::isfinite(nz)) return 0;
    const double scale = std::hypot(r, a);
    if (!(std::sqrt(nx * nx + ny * ny + nz * nz) > 1e-12 * scale)) return 0;
    return canonicalUnitNormal(nx, ny, nz, normal) ? 1 : 0;
}

int solveHyperFocalThreePointsGradients(const std::vector<Point2d>& centred,
                                        const std::vector<Vec2d>& gradients,
                                        std::vector<double>* focals) {
    CV_Assert(focals);
    WorkPoint p[3];
    WorkGradient g[3];
    double scale;
    if (!prepareWorkPoints(centred, 3, -1, p, &scale) ||
        !prepareWorkGradients(gradients, 3, -1, p, g))
        return 0;
    // [BC eq 42-44]: w_i = (g_j x g_k) c_i over the cyclic (i, j, k); [BC eq 45]:
    // sum w_i / sqrt(r_i^2 + f^2) = 0, chi having cancelled.
    double w[3];
    for (int i = 0; i < 3; ++i) {
        const WorkGradient& gj = g[(i + 1) % 3];
        const WorkGradient& gk = g[(i + 2) % 3];
        w[i] = (gj.gx * gk.gy - gk.gx * gj.gy) * g[i].c;
    }
    if (!(std::max(std::abs(w[0]), std::max(std::abs(w[1]), std::abs(w[2]))) > 1e-12)) return 0;
    // Times sqrt(B1 B2 B3), B_i = r_i^2 + u, u = f^2: sum sign(w_i) sqrt(X_i) = 0 with
    // X_i = w_i^2 B_j B_k; the Heron product is the quartic in u of [BC eq 46].
    Polynomial b[3];
    for (int i = 0; i < 3; ++i) b[i] = Polynomial::linear(p[i].rho * p[i].rho, 1.0);
    const Polynomial x1 = (w[0] * w[0]) * (b[1] * b[2]);
    const Polynomial x2 = (w[1] * w[1]) * (b[0] * b[2]);
    const Polynomial x3 = (w[2] * w[2]) * (b[0] * b[1]);
    const Polynomial h = heronProduct(x1, x2, x3);
    auto original = [&](double u) {
        double f = 0;
        for (int i = 0; i < 3; ++i) f += w[i] / std::sqrt(p[i].rho * p[i].rho + u);
        return f;
    };
    double u[kMaxPolyDegree];
    const double hi = kMaxRvlOverRadius * kMaxRvlOverRadius;
    const int n = radicalEquationRoots(h, 1e-24, hi, original, u);
    int added = 0;
    for (int k = 0; k < n; ++k) {
        const double f = std::sqrt(u[k]) * scale;
        if (f > 0 && std::isfinite(f)) {
            focals->push_back(f);
            ++added;
        }
    }
    return added;
}

}  // namespace omnilines
}  // namespace cv
