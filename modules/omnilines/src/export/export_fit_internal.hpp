// SPDX-License-Identifier: Apache-2.0
// Shared pieces of the model exports (export_mei.cpp, export_kannala_brandt.cpp): radial
// samples of a camera, a minimax linear fit, and the search for the largest covered range.
#ifndef OMNILINES_SRC_EXPORT_FIT_INTERNAL_HPP
#define OMNILINES_SRC_EXPORT_FIT_INTERNAL_HPP

#include <Eigen/Dense>
#include <functional>
#include <vector>

#include "opencv2/omnilines/camera_model.hpp"

namespace cv {
namespace omnilines {
namespace export_detail {

//! Elevations phi_i = phiMax i / n (i = 1..n) and the camera's image radii r(phi_i).
struct RadialSamples {
    std::vector<double> phi;
    std::vector<double> radius;
};
RadialSamples radialSamples(const CameraModel& camera, double phiMax, int n);

/** Minimax linear fit min_x max_i |A_i x - b_i| by Lawson's iteratively reweighted least
    squares (C. L. Lawson, 1961): weighted least squares, then w_i <- w_i |e_i| normalised.
    Columns are scaled to unit max before solving. Returns the best x seen and its largest
    residual in *maxResidual. Starts from ordinary least squares (iteration 0). */
Eigen::VectorXd minimaxFit(const Eigen::MatrixXd& a, const Eigen::VectorXd& b, int iterations,
                           double* maxResidual);

//! Ordinary least squares with column scaling; *maxResidual is the largest |A x - b|.
Eigen::VectorXd leastSquaresFit(const Eigen::MatrixXd& a, const Eigen::VectorXd& b,
                                double* maxResidual);

/** The largest phi in (minPhi, phiMax] for which fitAt(phi) succeeds with an error within
    tolerance (fitAt returns the error, or +infinity if the model cannot cover phi). Assumes the
    error grows with the range; bisection to 0.01 degree. Returns phiMax when it fits and
    -1 when even minPhi does not. tolerance <= 0 accepts any finite error. */
double largestCoveredElevation(const std::function<double(double)>& fitAt, double minPhi,
                               double phiMax, double tolerance);

//! Checks a pixel transform (upper triangular, positive finite diagonal); its largest stretch
//! (the largest singular value).
double checkPixelTransform(const Matx22d& pixelTransform);

/** The K of an export whose square-pixel focal is @p focal (y scaled by @p ySign): T
    diag(focal, ySign focal) with the principal point. Without @p keepSkew, K(0,1) is set to 0
    and *droppedSkew receives what it was. */
Matx33d exportCameraMatrix(double focal, double ySign, const Point2d& principalPoint,
                           const Matx22d& pixelTransform, bool keepSkew, double* droppedSkew);

//! An exported model's projection: a ray in the exported frame to its pixel (false if none).
using ExportProjection = std::function<bool(const Vec3d&, Point2d&)>;

/** Largest (and, in *rms, RMS) image distance between @p project and the camera seen through
    @p pixelTransform, over rays of elevation (0, maxElevation]: 240 elevations x 72 azimuths.
    @p yNegated: the exported frame is (x, -y, z). Infinity if @p project fails on a ray. */
double measuredImageError(const CameraModel& camera, const Matx22d& pixelTransform, bool yNegated,
                          double maxElevation, const ExportProjection& project, double* rms);

}  // namespace export_detail
}  // namespace omnilines
}  // namespace cv

#endif
