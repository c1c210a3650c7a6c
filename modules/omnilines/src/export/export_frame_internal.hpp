// SPDX-License-Identifier: Apache-2.0
// Argument checks and the frame convention (ExportFrame) shared by the model exports.
#ifndef OMNILINES_SRC_EXPORT_FRAME_INTERNAL_HPP
#define OMNILINES_SRC_EXPORT_FRAME_INTERNAL_HPP

#include <cmath>

#include "opencv2/omnilines/export_models.hpp"

namespace cv {
namespace omnilines {
namespace export_detail {

inline void checkExportArguments(double maxElevation, double tolerancePixels, int frame) {
    if (!(std::isfinite(maxElevation) && maxElevation > 0))
        CV_Error_(Error::StsBadArg,
                  ("the elevation to cover must be finite and > 0 (got %g)", maxElevation));
    if (!std::isfinite(tolerancePixels)) CV_Error(Error::StsBadArg, "the tolerance must be finite");
    if (frame != EXPORT_FRAME_POSITIVE_FOCAL && frame != EXPORT_FRAME_OMNILINES)
        CV_Error_(Error::StsBadArg, ("unknown export frame %d", frame));
}

//! True when the exported frame is the omnilines frame with y negated (see ExportFrame).
inline bool yNegated(const CameraModel& camera, int frame) {
    return camera.mirrorSign() < 0 && frame == EXPORT_FRAME_POSITIVE_FOCAL;
}

//! The sign of K(1,1): negative only for a mirrored camera kept in the omnilines frame.
inline double focalSignY(const CameraModel& camera, int frame) {
    return camera.mirrorSign() < 0 && frame == EXPORT_FRAME_OMNILINES ? -1.0 : 1.0;
}

}  // namespace export_detail
}  // namespace omnilines
}  // namespace cv

#endif
