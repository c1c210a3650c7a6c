// SPDX-License-Identifier: Apache-2.0
// The geometric construction of [BA Table 1]: from K >= 3 paracatadioptric line-images to
// H_c. Runs on conditioned coordinates (an isotropic similarity T, which keeps H_c upper
// triangular: H_c = T^-1 H_c').
#include <algorithm>
#include <cmath>

#include "conics/conic_geometry_internal.hpp"
#include "conics/para_internal.hpp"
#include "opencv2/omnilines/paracatadioptric_calibrator.hpp"

namespace cv {
namespace omnilines {

using namespace conic_detail;
typedef std::complex<double> cplx;

namespace {

//! The line through two complex points, made real when it is (up to a complex factor).
bool realLineThrough(const Vector3c& p, const Vector3c& q, Eigen::Vector3d* line) {
    const Vector3c l = canonicalPhase(p.cross(q));
    if (!(l.norm() > 0)) return false;
    if (l.imag().norm() > 1e-6 * l.real().norm()) return false;
    *line = l.real();
    return line->norm() > 0;
}

//! Distance of a line from the origin (conditioned frame): large for the line at infinity.
double lineDistance(const Eigen::Vector3d& l) {
    const double h = std::hypot(l(0), l(1));
    return h > 0 ? std::abs(l(2)) / h : std::numeric_limits<double>::infinity();
}

/** [BA Table 1 step 2]: the line mu_ij = F_ij ^ B_ij. Of the four intersections, F and B are
    real and the other two (the images of the circular points, common to all line-images) span
    a line far away (the image of the line at infinity, exactly at infinity for conics that
    satisfy eq. 12-13). Of the three ways to pair the points into two real lines, the one with a
    line farthest from the origin is taken; mu is its other line. */
bool radicalLine(const Eigen::Matrix3d& Ci, const Eigen::Matrix3d& Cj, Eigen::Vector3d* mu) {
    std::vector<Vector3c> x;
    if (intersectConicsEigen(Ci, Cj, &x) != 4) return false;
    static const int pairs[3][4] = {{0, 1, 2, 3}, {0, 2, 1, 3}, {0, 3, 1, 2}};
    double bestFar = -1;
    for (const auto& p : pairs) {
        Eigen::Vector3d l1, l2;
        if (!realLineThrough(x[p[0]], x[p[1]], &l1) || !realLineThrough(x[p[2]], x[p[3]], &l2))
            continue;
        const double d1 = lineDistance(l1), d2 = lineDistance(l2);
        const double far = std::max(d1, d2);
        if (far > bestFar) {
            bestFar = far;
            *mu = d1 >= d2 ? l2 : l1;
        }
    }
    return bestFar >= 0 && std::isfinite(lineDistance(*mu));
}

}  // namespace

namespace para_detail {

int constructCalibrationConditioned(const std::vector<Eigen::Matrix3d>& C, Eigen::Matrix3d* H,
                                    Eigen::Vector3d* centre, Eigen::Matrix3d* omega) {
    const int K = static_cast<int>(C.size());
    if (K < 3) return PARA_CALIB_TOO_FEW_LINES;
    std::vector<Eigen::Matrix3d> Cn;
    for (const Eigen::Matrix3d& c : C) Cn.push_back(c / c.norm());
    // Step 2: the lines mu_ij; step 3: their common point, by least squares on unit lines.
    std::vector<Eigen::Vector3d> mus;
    for (int i = 0; i < K; ++i)
        for (int j = i + 1; j < K; ++j) {
            // The same line-image twice (two pieces of one line, coplanar lines) has no F, B.
            if (std::min((Cn[i] - Cn[j]).norm(), (Cn[i] + Cn[j]).norm()) < 1e-6) continue;
            Eigen::Vector3d mu;
            if (radicalLine(Cn[i], Cn[j], &mu)) mus.push_back(mu / std::hypot(mu(0), mu(1)));
        }
    if (mus.size() < 2) return PARA_CALIB_CONSTRUCTION_FAILED;
    Eigen::MatrixXd M(mus.size(), 3);
    for (size_t k = 0; k < mus.size(); ++k) M.row(k) = mus[k].transpose();
    Eigen::JacobiSVD<Eigen::MatrixXd> svd(M, Eigen::ComputeFullV);
    // All mu_ij the same line (line-images through one common point): no centre.
    if (!(svd.singularValues()(1) > 1e-6 * svd.singularValues()(0)))
        return PARA_CALIB_CONSTRUCTION_FAILED;
    Eigen::Vector3d O = svd.matrixV().col(2);
    if (!(std::abs(O(2)) > 1e-9 * O.norm())) return PARA_CALIB_CONSTRUCTION_FAILED;
    O /= O(2);
    // Steps 4-5: the polar pi_i = C_i O and its intersections I_i, J_i with C_i.
    std::vector<ComplexPoint> ij;
    for (int i = 0; i < K; ++i) {
        const Eigen::Vector3d pi = Cn[i] * O;
        std::vector<Vector3c> pts;
        if (intersectComplexLineConic(pi.cast<cplx>(), Cn[i], &pts) != 2)
            return PARA_CALIB_CONSTRUCTION_FAILED;
        for (const Vector3c& p : pts) ij.push_back(toComplexPoint(p));
    }
    // Step 6: the conic through all I_i, J_i.
    Conic oc;
    if (!conicThroughPoints(ij, &oc)) return PARA_CALIB_CONSTRUCTION_FAILED;
    Eigen::Matrix3d W = toEigen(oc.matrix());
    if (W.trace() < 0) W = -W;
    // Step 7: W ~ H^-T H^-1 = L L^T with L = H^-T lower triangular (Cholesky).
    Eigen::LLT<Eigen::Matrix3d> llt(W);
    if (llt.info() != Eigen::Success) return PARA_CALIB_NOT_POSITIVE_DEFINITE;
    const Eigen::Matrix3d L = llt.matrixL();
    const double dmin = L.diagonal().minCoeff(), dmax = L.diagonal().cwiseAbs().maxCoeff();
    if (!(dmin > 1e-12 * dmax)) return PARA_CALIB_NOT_POSITIVE_DEFINITE;
    Eigen::Matrix3d Hc = L.transpose().inverse();
    Hc /= Hc(2, 2);
    Hc(1, 0) = Hc(2, 0) = Hc(2, 1) = 0;  // exactly: the inverse of an upper triangular matrix
    if (!Hc.allFinite() || !(Hc(0, 0) > 0 && Hc(1, 1) > 0)) return PARA_CALIB_NOT_POSITIVE_DEFINITE;
    *H = Hc;
    if (centre) *centre = O;
    if (omega) *omega = W;
    return PARA_CALIB_OK;
}

}  // namespace para_detail

int calibrateFromLineImages(const std::vector<Conic>& conics, ParacatadioptricIntrinsics* intr,
                            Point2d* imageCenter, Conic* absoluteConic) {
    CV_Assert(intr);
    if (conics.size() < 3) return PARA_CALIB_TOO_FEW_LINES;
    // Condition on the conics' centres (their scale is that of the image).
    std::vector<Point2d> centres;
    for (const Conic& c : conics) {
        if (!c.isValid()) CV_Error(Error::StsBadArg, "calibrateFromLineImages: invalid conic");
        Point2d p;
        if (c.center(p)) centres.push_back(p);
    }
    // Robust (median) conditioning: planes near the axis have far-away centres.
    Conditioning cond;
    if (!centres.empty()) {
        std::vector<double> xs, ys, ds;
        for (const Point2d& p : centres) {
            xs.push_back(p.x);
            ys.push_back(p.y);
        }
        const size_t mid = xs.size() / 2;
        std::nth_element(xs.begin(), xs.begin() + mid, xs.end());
        std::nth_element(ys.begin(), ys.begin() + mid, ys.end());
        cond.mean = Point2d(xs[mid], ys[mid]);
        for (const Point2d& p : centres) ds.push_back(norm(p - cond.mean));
        std::nth_element(ds.begin(), ds.begin() + mid, ds.end());
        if (ds[mid] > 0 && std::isfinite(ds[mid])) cond.scale = std::sqrt(2.0) / ds[mid];
    }
    const Matx33d Ti = cond.Tinv();
    std::vector<Eigen::Matrix3d> C;
    for (const Conic& c : conics) C.push_back(toEigen(Matx33d(Ti.t() * c.matrix() * Ti)));
    Eigen::Matrix3d H, W;
    Eigen::Vector3d O;
    const int status = para_detail::constructCalibrationConditioned(C, &H, &O, &W);
    if (status != PARA_CALIB_OK) return status;
    *intr = ParacatadioptricIntrinsics::fromMatrix(Ti * toCv(H));
    if (imageCenter) {
        const Vec3d o = Ti * Vec3d(O(0), O(1), O(2));
        *imageCenter = Point2d(o[0] / o[2], o[1] / o[2]);
    }
    if (absoluteConic) *absoluteConic = cond.unapply(Conic::fromMatrix(toCv(W))).normalized();
    return PARA_CALIB_OK;
}

}  // namespace omnilines
}  // namespace cv
