// SPDX-License-Identifier: Apache-2.0
// Internals shared by the conic fitters [BA §2.2], the paracatadioptric calibrator [BA §3] and
// CATPARB [BA §4]: data conditioning, the design matrix of [BA eq 8] and Eigen conversions.
#ifndef OMNILINES_SRC_CONIC_INTERNAL_HPP
#define OMNILINES_SRC_CONIC_INTERNAL_HPP

#include <Eigen/Dense>
#include <opencv2/omnilines/conic.hpp>
#include <vector>

namespace cv {
namespace omnilines {
namespace conic_detail {

typedef Eigen::Matrix<double, 6, 1> Vector6;
typedef Eigen::Matrix<double, 6, 6> Matrix6;

/** Hartley conditioning [Hartley1997]: x' = T x with T = [s 0 -s mx; 0 s -s my; 0 0 1], the
    centroid at the origin and the mean distance to it sqrt(2). Isotropic and without rotation,
    so it keeps the structure b = beta a, c = gamma a of paracatadioptric line-images. */
struct Conditioning {
    double scale = 1;
    Point2d mean;
    Matx33d T() const {
        return Matx33d(scale, 0, -scale * mean.x, 0, scale, -scale * mean.y, 0, 0, 1);
    }
    Matx33d Tinv() const { return Matx33d(1 / scale, 0, mean.x, 0, 1 / scale, mean.y, 0, 0, 1); }
    Point2d apply(Point2d p) const { return (p - mean) * scale; }
    //! A conic C' fitted to conditioned points, in the original coordinates: T^T C' T.
    Conic unapply(const Conic& c) const;
};

//! Conditioning of a point set; scale 1 when all points coincide.
Conditioning conditioningOf(const std::vector<Point2d>& points);
//! Conditioning of several point sets together (the K line-images of one image).
Conditioning conditioningOf(const std::vector<std::vector<Point2d> >& sets);

//! The row (x^2, 2xy, y^2, 2x, 2y, 1) of [BA eq 8].
inline Vector6 designRow(double x, double y) {
    Vector6 r;
    r << x * x, 2 * x * y, y * y, 2 * x, 2 * y, 1;
    return r;
}
//! d/dx and d/dy of designRow [BA §2.2 item 2].
inline Vector6 designRowDx(double x, double y) {
    Vector6 r;
    r << 2 * x, 2 * y, 0, 2, 0, 0;
    return r;
}
inline Vector6 designRowDy(double x, double y) {
    Vector6 r;
    r << 0, 2 * x, 2 * y, 0, 2, 0;
    return r;
}

//! A^T A of [BA eq 9] for the points.
Matrix6 scatterMatrix(const std::vector<Point2d>& points);
//! A_x^T A_x + A_y^T A_y, the constraint of Taubin's AMS [BA §2.2 item 2].
Matrix6 taubinMatrix(const std::vector<Point2d>& points);

inline Vector6 toEigen(const Vec6d& v) {
    Vector6 r;
    for (int i = 0; i < 6; ++i) r(i) = v[i];
    return r;
}
inline Vec6d toCv(const Vector6& v) {
    return Vec6d(v(0), v(1), v(2), v(3), v(4), v(5));
}
inline Eigen::Matrix3d toEigen(const Matx33d& m) {
    Eigen::Matrix3d r;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) r(i, j) = m(i, j);
    return r;
}
inline Matx33d toCv(const Eigen::Matrix3d& m) {
    Matx33d r;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) r(i, j) = m(i, j);
    return r;
}

/** Reads points from an InputArray (Nx2 / Nx1 2-channel / vector of points, 32F or 64F).
    @throws cv::Exception for another layout or a non-finite coordinate. */
std::vector<Point2d> readPoints(InputArray points, const char* who);

/** Number of distinct points (exact comparison) and whether they span only a line, relative
    to their spread. */
bool pointsAreCollinear(const std::vector<Point2d>& points);
int countDistinct(const std::vector<Point2d>& points);

/** Minimises w^T M w / w^T N w over w in the column space of P (6 x m): the generalised
    eigenvector of (P^T M P, P^T N P) with the smallest eigenvalue; N restricted to P must be
    positive definite. Returns false when it is not. @p value receives the minimum. */
//! Real roots of sum_i p[i] t^i (companion matrix; near-zero leading coefficients trimmed).
std::vector<double> realPolynomialRoots(std::vector<double> p);

bool smallestGeneralizedEigenvector(const Eigen::MatrixXd& M, const Eigen::MatrixXd& N,
                                    Eigen::VectorXd* x, double* value);

}  // namespace conic_detail
}  // namespace omnilines
}  // namespace cv

#endif
