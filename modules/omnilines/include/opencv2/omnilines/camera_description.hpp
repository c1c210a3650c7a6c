// SPDX-License-Identifier: Apache-2.0
// This file is part of the omnilines module (cv::omnilines).
#ifndef OPENCV_OMNILINES_CAMERA_DESCRIPTION_HPP
#define OPENCV_OMNILINES_CAMERA_DESCRIPTION_HPP

#include <opencv2/core.hpp>
#include <opencv2/omnilines/camera_model.hpp>

namespace cv {
namespace omnilines {

//! @addtogroup omnilines
//! @{

/** @brief What is known of a camera before its line-images are found: the one input of
LineImageDetector::detect(), estimatePrincipalPoint(), selectCameraModel() and
calibrateFromImages().

The model, the principal point (known, or only a start for its estimate, or nothing) and the
parameters that are fixed rather than estimated (the hyper focal f of @cite BermudezCameo2015
Table 2, which the line-images of one image do not fix). r_vl is what detection estimates, so it
is not here: CameraModel is the calibrated camera that comes out. */
struct CV_EXPORTS_W_SIMPLE CameraDescription {
    CV_WRAP CameraDescription() {}
    //! A camera of model @p model whose principal point is not known (no start either).
    CV_WRAP explicit CameraDescription(int model, double hyperFocal = 0);
    /** A camera of model @p model with principal point @p principalPoint: known (fixed) when
        @p known, otherwise the start of its estimate. */
    CV_WRAP CameraDescription(int model, Point2d principalPoint, bool known = true,
                              double hyperFocal = 0);

    CV_PROP_RW int model = MODEL_EQUIANGULAR;  //!< CameraModelType (not MODEL_PERSPECTIVE)
    /** The principal point (pixels) when principalPointKnown; otherwise the start of its
        estimate when both coordinates are >= 0, and no start when negative (the estimate then
        starts from the outer border's centre, else the image centre). */
    CV_PROP_RW Point2d principalPoint = Point2d(-1, -1);
    //! The principal point is known: it is used as it is, never estimated.
    CV_PROP_RW bool principalPointKnown = false;
    /** MODEL_HYPER: the focal f of @cite BermudezCameo2015 Table 2, pixels (> 0). 0 for the
        other models, and for hyper to fall back on LineImageDetector::Params::hyperFocal. */
    CV_PROP_RW double hyperFocal = 0;
    /** Radial distortion terms d_1..d_N of the camera (CameraModel::withDistortion(); at most
        3), known from an earlier fit (fitRadialDistortion()): detect() then finds line-images
        of the distorted camera. Empty: the ideal model. */
    CV_PROP_RW std::vector<double> distortion;

    //! A principal point start (or known point) is set: both coordinates >= 0.
    CV_WRAP bool hasPrincipalPoint() const {
        return principalPoint.x >= 0 && principalPoint.y >= 0;
    }
    /** @brief Throws cv::Exception (StsBadArg) naming the problem: an unknown or perspective
        model, a known principal point that is not set or not finite, a hyper focal that is
        negative or not finite, invalid distortion terms. */
    CV_WRAP void validate() const;
};

//! @}

}  // namespace omnilines
}  // namespace cv

#endif
