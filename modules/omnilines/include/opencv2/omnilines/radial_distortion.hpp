// SPDX-License-Identifier: Apache-2.0
// This file is part of the omnilines module (cv::omnilines).
#ifndef OPENCV_OMNILINES_RADIAL_DISTORTION_HPP
#define OPENCV_OMNILINES_RADIAL_DISTORTION_HPP

#include <opencv2/core.hpp>
#include <opencv2/omnilines/camera_model.hpp>
#include <opencv2/omnilines/line_image_detector.hpp>
#include <string>
#include <vector>

namespace cv {
namespace omnilines {

//! @addtogroup omnilines
//! @{

//! What fitRadialDistortion() estimated, and how far the data carry it.
struct CV_EXPORTS_W_SIMPLE DistortionFit {
    CV_PROP_RW int model = MODEL_EQUIANGULAR;  //!< CameraModelType (of the detections)
    CV_PROP_RW double hyperFocal = 0;          //!< the hyper focal (MODEL_HYPER), else 0
    //! Number of terms fitted (0: the ideal model explains the line-images best).
    CV_PROP_RW int terms = 0;
    CV_PROP_RW std::vector<double> coefficients;  //!< d_1..d_N (CameraModel::withDistortion())
    CV_PROP_RW std::vector<double> sigmas;        //!< their standard deviations
    //! Correlation of each term with r_vl at the minimum (inverse Gauss-Newton Hessian).
    CV_PROP_RW std::vector<double> rvlCorrelation;
    CV_PROP_RW double rvl = 0;               //!< r_vl refined with the terms, pixels
    CV_PROP_RW double rvlSigma = 0;          //!< its standard deviation, pixels
    CV_PROP_RW Point2d principalPoint;       //!< refined (or kept, see principalPointRefined)
    CV_PROP_RW Point2d principalPointSigma;  //!< standard deviations (0 when kept)
    CV_PROP_RW bool principalPointRefined = false;
    //! RMS of the first-order distance of the line-images' pixels (pixels): the ideal model
    //! refined on the same pixels (r_vl and principal point), and the chosen fit.
    CV_PROP_RW double rmsIdeal = 0;
    CV_PROP_RW double rmsFitted = 0;
    /** With terms = -1: the mean squared first-order distance (pixels^2) of held-out
        line-images (5 folds of the line-images; the camera fitted to the others, each held-out
        line-image's normal to its own pixels) for 0, 1, ... terms, the criterion of the number
        of terms. With a given number: the same of every fifth pixel of each line-image, left out
        of the fit. */
    CV_PROP_RW std::vector<double> heldOutCost;
    //! The elevation (degrees) below which 99 % of the line-images' pixels lie: the fitted
    //! profile holds up to it (beyond, it rests on a handful of pixels or none).
    CV_PROP_RW double coveredElevationDegrees = 0;
    CV_PROP_RW int lineCount = 0;   //!< line-images used
    CV_PROP_RW int pointCount = 0;  //!< their pixels used (training and held out)
    //! One line on the outcome: what was chosen and why, or why nothing could be fitted.
    CV_PROP_RW std::string status;

    //! The fitted camera: model, rvl, principal point, hyper focal and the terms.
    CV_WRAP CameraModel camera() const;
};

/** @brief Fits the radial distortion of doc/derivations/radial-distortion.md to the line-images
of one or several detections of one camera: r_vl, the principal point (with
@p refinePrincipalPoint), the terms d_1..d_N and every line-image's plane normal jointly, on the
line-images' pixels (NLopt BOBYQA over the camera, the normals as the exact minimisers of the
first-order distances at each camera, [BC eq 11] with geometric weights).

@param detections detections of one camera (same model, image size, hyper focal), each with its
       line-images' inliers, as LineImageDetector::detect() returns them.
@param terms the number of terms, 0..3, or -1: chosen by held-out line-images (5 folds; every
       number of terms is fitted and the one with the lowest mean squared distance of the
       held-out line-images, each term charged 2 % of it, is taken, but not one whose terms
       correlate with r_vl beyond 0.95).
@param refinePrincipalPoint refine the principal point too (else it stays the detection's).
@param[out] fit the result. With fewer than 4 line-images, or when the ideal model is chosen, fit
       holds the ideal camera refined on the same pixels and terms = 0; fit.status says which.
@throws cv::Exception (StsBadArg) for no detections, detections of different cameras, a
       detection with nothing found, or terms outside -1..3. */
CV_EXPORTS_W void fitRadialDistortion(const std::vector<DetectionResult>& detections, int terms,
                                      bool refinePrincipalPoint, CV_OUT DistortionFit& fit);

//! @}

}  // namespace omnilines
}  // namespace cv

#endif
