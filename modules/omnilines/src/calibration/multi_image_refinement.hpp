// SPDX-License-Identifier: Apache-2.0
// The joint refinement of one r_vl (and optionally one principal point) over the line-images of
// several images of one camera, and its curvature-based uncertainty.
#ifndef OMNILINES_SRC_MULTI_IMAGE_REFINEMENT_HPP
#define OMNILINES_SRC_MULTI_IMAGE_REFINEMENT_HPP

#include <opencv2/core.hpp>
#include <vector>

#include "geometry/line_image_geometry.hpp"

namespace cv {
namespace omnilines {
namespace multi {

//! One line-image of one image: its normal (start) and its points in pixels.
struct JointLine {
    Vec3d normal;
    std::vector<Point2d> points;
};

//! Input and output of refineAcrossImages().
struct JointProblem {
    double R0 = 0;           //!< start r_vl
    Point2d principalPoint;  //!< start (or fixed) principal point
    bool refinePrincipalPoint = false;
    double robustScalePx = 1;  //!< Cauchy scale
    int maxEvaluations = 400;
    std::vector<JointLine> lines;  //!< every used line-image of every image
};

//! What refineAcrossImages() found.
struct JointSolution {
    bool ok = false;  //!< converged to a finite result no worse than the start
    double R = 0;
    Point2d principalPoint;
    std::vector<Vec3d> normals;  //!< refined normals, n_z >= 0
    double sigmaR = 0;           //!< curvature-based standard uncertainty of R
    Point2d sigmaPrincipalPoint;
    double rms = 0;  //!< RMS first-order distance over all points at the solution, px
};

/** Minimises sum over all points of rho(e), rho the Cauchy loss, e the first-order geometric
    distance of detection::residualAndGradient() [BC eq 10, 21-22], over log R, the principal
    point offset (when refined) and two local coordinates per normal: NLopt L-BFGS. R stays
    within [R0 / 1.5, 1.5 R0] and inside the model's domain for every point. */
JointSolution refineAcrossImages(const detection::ModelEval& model, const JointProblem& problem);

}  // namespace multi
}  // namespace omnilines
}  // namespace cv

#endif
