// SPDX-License-Identifier: Apache-2.0
// The closed-form conic fitters of [BA §2.2] (LMS, AMS, FF) and the fitConic() dispatcher.
// Every fit runs on Hartley-conditioned points and is mapped back.
#include <Eigen/Eigenvalues>
#include <cmath>

#include "conics/conic_fitting_internal.hpp"

namespace cv {
namespace omnilines {
namespace conic_detail {

int fitLms(const std::vector<Point2d>& pts, Vector6* w) {
    // [BA §2.2 item 1]: the eigenvector of A^T A with the smallest eigenvalue.
    Eigen::SelfAdjointEigenSolver<Matrix6> es(scatterMatrix(pts));
    const Vector6 ev = es.eigenvalues();
    if (!(ev(1) > 1e-14 * std::max(ev(5), 1e-300))) return CONIC_FIT_DEGENERATE;
    *w = es.eigenvectors().col(0);
    return CONIC_FIT_OK;
}

int fitAms(const std::vector<Point2d>& pts, Vector6* w) {
    // [BA §2.2 item 2]: A^T A w = lambda (Ax^T Ax + Ay^T Ay) w. The constraint matrix has a zero
    // row/column for f, so f is eliminated first (its optimum for fixed (a..e) is linear):
    // M_r = S_xx - S_xf S_ff^-1 S_fx; then the 5x5 pencil (M_r, N_xx) with N_xx definite.
    const Matrix6 S = scatterMatrix(pts), N = taubinMatrix(pts);
    const double sff = S(5, 5);
    if (!(sff > 0)) return CONIC_FIT_DEGENERATE;
    const Eigen::Matrix<double, 5, 1> sxf = S.block<5, 1>(0, 5);
    const Eigen::MatrixXd Mr = S.block<5, 5>(0, 0) - sxf * sxf.transpose() / sff;
    const Eigen::MatrixXd Nr = N.block<5, 5>(0, 0);
    Eigen::VectorXd x;
    double value = 0;
    if (!smallestGeneralizedEigenvector(Mr, Nr, &x, &value)) return CONIC_FIT_DEGENERATE;
    Vector6 r;
    r.head<5>() = x;
    r(5) = -sxf.dot(x) / sff;
    *w = r.normalized();
    return CONIC_FIT_OK;
}

int fitFitzgibbon(const std::vector<Point2d>& pts, Vector6* w) {
    // Direct least-squares ellipse [Fitzgibbon1999] in the numerically stable form of Halir and
    // Flusser: quadratic part q = (A, B, C) of A x^2 + B xy + C y^2 + D x + E y + F, linear part
    // l = -S3^-1 S2^T q, then (C1^-1 M) q = lambda q with 4 A C - B^2 = 1.
    Eigen::Matrix3d S1 = Eigen::Matrix3d::Zero(), S2 = Eigen::Matrix3d::Zero(),
                    S3 = Eigen::Matrix3d::Zero();
    for (const Point2d& p : pts) {
        const Eigen::Vector3d d1(p.x * p.x, p.x * p.y, p.y * p.y), d2(p.x, p.y, 1);
        S1 += d1 * d1.transpose();
        S2 += d1 * d2.transpose();
        S3 += d2 * d2.transpose();
    }
    const Eigen::FullPivLU<Eigen::Matrix3d> lu3(S3);
    if (!lu3.isInvertible()) return CONIC_FIT_DEGENERATE;
    const Eigen::Matrix3d T = -lu3.solve(S2.transpose());
    const Eigen::Matrix3d M = S1 + S2 * T;
    Eigen::Matrix3d Mc;  // C1^-1 M, C1 = [0 0 2; 0 -1 0; 2 0 0]
    Mc.row(0) = M.row(2) / 2;
    Mc.row(1) = -M.row(1);
    Mc.row(2) = M.row(0) / 2;
    Eigen::EigenSolver<Eigen::Matrix3d> es(Mc);
    if (es.info() != Eigen::Success) return CONIC_FIT_DEGENERATE;
    int best = -1;
    double bestCond = 0;
    for (int k = 0; k < 3; ++k) {
        const Eigen::Vector3cd v = es.eigenvectors().col(k);
        if (v.imag().norm() > 1e-9 * v.real().norm()) continue;
        const Eigen::Vector3d q = v.real();
        const double cond = (4 * q(0) * q(2) - q(1) * q(1)) / q.squaredNorm();
        if (cond > bestCond) {
            bestCond = cond;
            best = k;
        }
    }
    if (best < 0) return CONIC_FIT_NO_ELLIPSE;
    const Eigen::Vector3d q = es.eigenvectors().col(best).real();
    const Eigen::Vector3d l = T * q;
    Vector6 r;
    r << q(0), q(1) / 2, q(2), l(0) / 2, l(1) / 2, l(2);
    *w = r.normalized();
    return CONIC_FIT_OK;
}

int fitConditioned(const std::vector<Point2d>& pts, int method, const ConicFitOptions& options,
                   Vector6* w) {
    switch (method) {
        case CONIC_FIT_LMS:
            return fitLms(pts, w);
        case CONIC_FIT_AMS:
            return fitAms(pts, w);
        case CONIC_FIT_FF:
            return fitFitzgibbon(pts, w);
        case CONIC_FIT_GRAD:
            return fitGradientWeighted(pts, options, w);
        case CONIC_FIT_ORTHO:
            return fitOrthogonal(pts, options, w);
        default:
            break;
    }
    CV_Error(Error::StsBadArg,
             "fitConic: unknown method " + std::to_string(method) + " (use a ConicFitMethod)");
}

int checkPointSet(const std::vector<Point2d>& pts) {
    if (countDistinct(pts) < 5) return CONIC_FIT_TOO_FEW_POINTS;
    if (pointsAreCollinear(pts)) return CONIC_FIT_DEGENERATE;
    return CONIC_FIT_OK;
}

}  // namespace conic_detail

using namespace conic_detail;

int fitConic(InputArray points, int method, Conic& conic, const ConicFitOptions& options) {
    if (method < CONIC_FIT_LMS || method > CONIC_FIT_ORTHO)
        CV_Error(Error::StsBadArg,
                 "fitConic: unknown method " + std::to_string(method) + " (use a ConicFitMethod)");
    if (!(options.maxIterations >= 1) || !(options.tolerance > 0))
        CV_Error(Error::StsBadArg, "fitConic: maxIterations must be >= 1 and tolerance > 0");
    const std::vector<Point2d> raw = readPoints(points, "fitConic");
    const int check = checkPointSet(raw);
    if (check != CONIC_FIT_OK) return check;
    const Conditioning cond = conditioningOf(raw);
    std::vector<Point2d> pts;
    pts.reserve(raw.size());
    for (const Point2d& p : raw) pts.push_back(cond.apply(p));
    Vector6 w;
    const int status = fitConditioned(pts, method, options, &w);
    if (status != CONIC_FIT_OK && status != CONIC_FIT_NOT_CONVERGED) return status;
    if (!w.allFinite()) return CONIC_FIT_DEGENERATE;
    const Conic out = cond.unapply(Conic(toCv(w))).normalized();
    if (!out.isValid()) return CONIC_FIT_DEGENERATE;
    conic = out;
    return status;
}

}  // namespace omnilines
}  // namespace cv
