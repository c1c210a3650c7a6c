// SPDX-License-Identifier: Apache-2.0
// CameraDescription: the one description of a camera that detection, the principal-point
// estimate, model selection and joint calibration take (camera_description.hpp).
#include <cmath>
#include <opencv2/omnilines/camera_description.hpp>

#include "models/radial_distortion.hpp"

namespace cv {
namespace omnilines {

CameraDescription::CameraDescription(int model_, double hyperFocal_)
    : model(model_), hyperFocal(hyperFocal_) {}

CameraDescription::CameraDescription(int model_, Point2d principalPoint_, bool known,
                                     double hyperFocal_)
    : model(model_),
      principalPoint(principalPoint_),
      principalPointKnown(known),
      hyperFocal(hyperFocal_) {}

void CameraDescription::validate() const {
    if (model < 0 || model >= cameraModelCount())
        CV_Error_(Error::StsBadArg, ("CameraDescription: unknown model %d", model));
    if (!cameraModelHasRvl(model))
        CV_Error(Error::StsBadArg,
                 "CameraDescription: the perspective model has no r_vl and cannot be detected");
    if (!std::isfinite(principalPoint.x) || !std::isfinite(principalPoint.y))
        CV_Error(Error::StsBadArg, "CameraDescription: the principal point is not finite");
    if (principalPointKnown && !hasPrincipalPoint())
        CV_Error(Error::StsBadArg,
                 "CameraDescription: principalPointKnown but no principal point is set");
    if (!std::isfinite(hyperFocal) || hyperFocal < 0)
        CV_Error(Error::StsBadArg, "CameraDescription: hyperFocal must be finite and >= 0");
    try {
        const models::RadialDistortion radial(distortion);
    } catch (const cv::Exception& e) {
        CV_Error(Error::StsBadArg, "CameraDescription: " + e.err);
    }
}

}  // namespace omnilines
}  // namespace cv
