// SPDX-License-Identifier: Apache-2.0
// The residual of the joint refinement of LineImageDetector and its derivatives, exposed for
// the finite-difference test.
#ifndef OMNILINES_SRC_DETECTOR_REFINEMENT_HPP
#define OMNILINES_SRC_DETECTOR_REFINEMENT_HPP

#include "detector_internal.hpp"

namespace cv {
namespace omnilines {
namespace detection {

//! alpha(r; R), k = alpha'(r) / r and their derivatives with respect to R.
struct AlphaTerms {
    double alpha = 0, k = 0, dAlphaDR = 0, dkDR = 0;
};

void alphaAndRDerivatives(const ModelEval& m, double r, double R, AlphaTerms& t);

/** The signed first-order geometric distance e = d / |grad d| of the centred point (cx, cy) to
    the line-image (R, n) [BC eq 10, 21-22], with de/dn (optional) and de/dR (optional). */
double residualAndGradient(const ModelEval& m, double cx, double cy, double R, const Vec3d& n,
                           Vec3d* dn, double* dR);

//! An orthonormal basis (e1, e2) of the plane orthogonal to the unit vector @p n: the local
//! coordinates of a normal in the refinements.
void basisOf(const Vec3d& n, Vec3d& e1, Vec3d& e2);

}  // namespace detection
}  // namespace omnilines
}  // namespace cv

#endif
