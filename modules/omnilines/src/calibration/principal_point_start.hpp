// SPDX-License-Identifier: Apache-2.0
// The start of a principal-point estimate (principal_point_estimate.cpp), shared with model
// selection (model_selection.cpp), which detects every candidate there first.
#ifndef OMNILINES_SRC_PRINCIPAL_POINT_START_HPP
#define OMNILINES_SRC_PRINCIPAL_POINT_START_HPP

#include <opencv2/omnilines/principal_point.hpp>

namespace cv {
namespace omnilines {
namespace detection {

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
