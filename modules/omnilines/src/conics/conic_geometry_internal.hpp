// SPDX-License-Identifier: Apache-2.0
// Complex projective helpers behind the conic geometry of conic.hpp, shared with the
// paracatadioptric calibrator [BA Table 1] and CATPARB [BA §4.1].
#ifndef OMNILINES_SRC_CONIC_GEOMETRY_INTERNAL_HPP
#define OMNILINES_SRC_CONIC_GEOMETRY_INTERNAL_HPP

#include <Eigen/Dense>
#include <vector>

#include "conics/conic_internal.hpp"

namespace cv {
namespace omnilines {
namespace conic_detail {

typedef Eigen::Vector3cd Vector3c;

//! Unit norm, and the largest component real and positive (so real points have im = 0).
Vector3c canonicalPhase(const Vector3c& x);
ComplexPoint toComplexPoint(const Vector3c& x);
Vector3c fromComplexPoint(const ComplexPoint& p);

//! Intersections of a complex line l^T x = 0 with a real conic: 0 (line in conic) or 2.
int intersectComplexLineConic(const Vector3c& l, const Eigen::Matrix3d& C,
                              std::vector<Vector3c>* out);
//! Splits a rank-2 symmetric matrix into two lines, D ~ l m^T + m l^T (complex conjugates
//! when the lines are not real).
bool splitDegenerateConic(const Eigen::Matrix3d& D, Vector3c* l, Vector3c* m);
//! The (up to 4) intersections of two conics, through a degenerate member of their pencil.
int intersectConicsEigen(const Eigen::Matrix3d& C1, const Eigen::Matrix3d& C2,
                         std::vector<Vector3c>* out);

}  // namespace conic_detail
}  // namespace omnilines
}  // namespace cv

#endif
