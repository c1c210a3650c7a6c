// SPDX-License-Identifier: Apache-2.0
// The conic fitters of [BA §2.2] on conditioned points, shared by fitConic(), the
// paracatadioptric calibrator (AMS start of [BA §5.3]) and the experiments.
#ifndef OMNILINES_SRC_CONIC_FITTING_INTERNAL_HPP
#define OMNILINES_SRC_CONIC_FITTING_INTERNAL_HPP

#include "conics/conic_internal.hpp"

namespace cv {
namespace omnilines {
namespace conic_detail {

//! Each returns a ConicFitStatus and, on success, the unit coefficient vector in *w.
int fitLms(const std::vector<Point2d>& pts, Vector6* w);
int fitAms(const std::vector<Point2d>& pts, Vector6* w);
int fitFitzgibbon(const std::vector<Point2d>& pts, Vector6* w);
int fitGradientWeighted(const std::vector<Point2d>& pts, const ConicFitOptions& options,
                        Vector6* w);
int fitOrthogonal(const std::vector<Point2d>& pts, const ConicFitOptions& options, Vector6* w);
//! Dispatch on a ConicFitMethod (points already conditioned).
int fitConditioned(const std::vector<Point2d>& pts, int method, const ConicFitOptions& options,
                   Vector6* w);
//! CONIC_FIT_OK, CONIC_FIT_TOO_FEW_POINTS or CONIC_FIT_DEGENERATE for a raw point set.
int checkPointSet(const std::vector<Point2d>& pts);

//! normalize(w + B delta) with B an orthonormal basis of the complement of the unit vector w:
//! the retraction that keeps a conic's coefficient vector on the unit sphere.
Eigen::VectorXd spherePlus(const Eigen::VectorXd& w, const Eigen::VectorXd& delta);
//! The basis B of spherePlus().
Eigen::MatrixXd sphereTangentBasis(const Eigen::VectorXd& w);

}  // namespace conic_detail
}  // namespace omnilines
}  // namespace cv

#endif
