// SPDX-License-Identifier: Apache-2.0
// Internals of the principal-point estimate: the refinement's residual
// (detector_principal_point.cpp, exposed for the finite-difference test) and the start
// (principal_point_estimate.cpp, shared with model selection).
#ifndef OMNILINES_SRC_PRINCIPAL_POINT_INTERNAL_HPP
#define OMNILINES_SRC_PRINCIPAL_POINT_INTERNAL_HPP

#include <opencv2/omnilines/principal_point.hpp>

#include "detector_internal.hpp"

namespace cv {
namespace omnilines {
namespace detection {

/** The signed first-order geometric distance e = d / |grad d| of residualAndGradient() for the
    centred point (cx, cy) = (u - u0, v - v0), with de/dn, de/dR and de/d(cx, cy) (each
    optional). The principal point enters only through (cx, cy): de/du0 = -de/dcx and
    de/dv0 = -de/dcy. Derivation: doc/principal-point-and-model.md. */
double residualWithPointGradient(const ModelEval& m, double cx, double cy, double R, const Vec3d& n,
                                 Vec3d* dn, double* dR, Vec2d* dc);

/** The start of a principal-point estimate: the centre of the outer border (the lens circle or
    mirror rim from LineImageDetector::findValidArea(), or a circle fitted to the user mask's
    border) when it lies inside the image, the image centre otherwise. Fills the valid-area
    fields of @p estimate and its start and startName. The detector keeps the image's edges for
    the detections that follow. */
Point2d principalPointStart(LineImageDetector& detector, const Mat& image, const Mat& mask,
                            PrincipalPointEstimate& estimate);

}  // namespace detection
}  // namespace omnilines
}  // namespace cv

#endif
