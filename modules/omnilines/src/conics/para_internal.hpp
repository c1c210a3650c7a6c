// SPDX-License-Identifier: Apache-2.0
// Internals of the paracatadioptric calibration [BA §3]: the construction of Table 1 and the
// joint estimation of K line-images under [BA eq 12-14] (with the corrected eq. 10).
#ifndef OMNILINES_SRC_PARA_INTERNAL_HPP
#define OMNILINES_SRC_PARA_INTERNAL_HPP

#include <Eigen/Dense>
#include <vector>

#include "conics/conic_internal.hpp"

namespace cv {
namespace omnilines {
namespace para_detail {

/** Table 1 steps 2-7 on conics in conditioned coordinates. Returns a
    ParacatadioptricCalibrationStatus; H is upper triangular with H(2,2) = 1. */
int constructCalibrationConditioned(const std::vector<Eigen::Matrix3d>& C, Eigen::Matrix3d* H,
                                    Eigen::Vector3d* centre, Eigen::Matrix3d* omega);

/** The admissible line-images of one camera [BA eq 10, corrected]: every conic is
    (a, beta a, gamma a, d, e, -(kappa a + 2 c_x d + 2 c_y e)) with the same
        beta = -r_c s_k / f_c,  gamma = r_c^4 + beta^2,
        kappa = r_c^2 f_c^2 + c_x^2 + 2 beta c_x c_y + gamma c_y^2
    (doc/derivations/barreto-eq10.md). The globals are g = (beta, log r_c, kappa, 2 c_x, 2 c_y). */
struct Globals {
    double beta = 0;
    double logRc = 0;
    Eigen::Vector3d w = Eigen::Vector3d::Zero();  //!< (kappa, 2 c_x, 2 c_y)
    double gamma() const { return std::exp(4 * logRc) + beta * beta; }
};

//! The 6x3 basis of the admissible conics for given globals (columns for a, d, e).
Eigen::Matrix<double, 6, 3> admissibleBasis(const Globals& g);

/** H_c (conditioned coordinates) of the globals, by the closed form of the corrected eq. 10;
    false when r_c^2 f_c^2 = kappa - c^T [1 beta; beta gamma] c is not positive. */
bool intrinsicsFromGlobals(const Globals& g, Eigen::Matrix3d* H);

//! What the joint fit needs of each line's (conditioned) points.
struct LineData {
    conic_detail::Matrix6 S;     //!< A^T A (eq. 9)
    conic_detail::Matrix6 root;  //!< R with R^T R = S, for residual vectors
    conic_detail::Matrix6 N;     //!< the normalisation of the conic: |w| = 1 (eq. 16, 19)
};
LineData makeLineData(const std::vector<Point2d>& conditionedPoints);

struct JointFitResult {
    std::vector<conic_detail::Vector6> conics;  //!< conditioned coordinates, unit norm
    Globals globals;
    int iterations = 0;
    bool converged = true;
    double cost = 0;  //!< sum over the lines of the restricted algebraic cost
};

/** Skewless, known r_c [BA §3.3.2]: the eigen solution of eq. 19 (one 4-parameter fit per
    line with b = 0, c = r_c^4 a), then for K > 3 Levenberg-Marquardt on eq. 20 over kappa,
    c_x, c_y. Returns false when a fit is degenerate. */
bool fitSkewlessKnownAspect(const std::vector<LineData>& lines, double rc, int maxIterations,
                            double tolerance, JointFitResult* out);

/** General case [BA §3.3.1]: Levenberg-Marquardt on eq. 17 over the globals (beta fixed at 0
    when @p zeroSkew, log r_c fixed when @p rc > 0), started from the AMS conics @p start (as in
    [BA §5.3]) and, when @p closedFormStart, also from the skewless closed form with r_c = 1 (or the
   given r_c); the admissible result (positive definite absolute conic) with the lower cost is kept.
 */
bool fitGeneral(const std::vector<LineData>& lines, const std::vector<conic_detail::Vector6>& start,
                bool zeroSkew, double rc, bool closedFormStart, int maxIterations, double tolerance,
                JointFitResult* out);

}  // namespace para_detail
}  // namespace omnilines
}  // namespace cv

#endif
