// SPDX-License-Identifier: Apache-2.0
// Internals of the principal-point refinement (detector_principal_point.cpp), exposed for the
// finite-difference test.
#ifndef OMNILINES_SRC_PRINCIPAL_POINT_INTERNAL_HPP
#define OMNILINES_SRC_PRINCIPAL_POINT_INTERNAL_HPP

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

}  // namespace detection
}  // namespace omnilines
}  // namespace cv

#endif
