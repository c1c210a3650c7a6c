// SPDX-License-Identifier: Apache-2.0
// This file is part of the omnilines module (cv::omnilines).
#ifndef OPENCV_OMNILINES_PRINCIPAL_POINT_HPP
#define OPENCV_OMNILINES_PRINCIPAL_POINT_HPP

#include <opencv2/core.hpp>
#include <opencv2/omnilines/line_image_detector.hpp>
#include <string>

namespace cv {
namespace omnilines {

//! @addtogroup omnilines
//! @{

//! Where the principal point of a detection came from.
enum PrincipalPointStatus {
    PRINCIPAL_POINT_GIVEN = 0,           //!< given by the caller, not estimated
    PRINCIPAL_POINT_ESTIMATED = 1,       //!< estimated from the line-images
    PRINCIPAL_POINT_ILL_CONDITIONED = 2  //!< the line-images do not fix it: the start is kept
};

//! "given", "estimated" or "ill_conditioned".
CV_EXPORTS_W std::string principalPointStatusName(int status);

//! Settings of estimatePrincipalPoint().
struct CV_EXPORTS_W_SIMPLE PrincipalPointParams {
    CV_WRAP PrincipalPointParams() {}
    //! Detection + refinement rounds per start at most (each re-detects at the new point).
    CV_PROP_RW int rounds = 6;
    //! One round moves the point by at most this many pixels per axis.
    CV_PROP_RW double stepPx = 20;
    /** The estimate must stay within this share of the image's shorter side of its start;
        farther, it is not plausible and the status is ill-conditioned. */
    CV_PROP_RW double searchFraction = 0.12;
    /** Largest standard deviation (pixels, along the worst direction) of the Gauss-Newton
        covariance of the estimate that still counts as estimated. */
    CV_PROP_RW double maxStandardDeviationPx = 1.0;
    //! Line-images used by the refinement at most (the longest).
    CV_PROP_RW int maxLines = 32;
    /** The rounds stop when the refinement moves the point by less than this (pixels): a
        further detection would change the line-images by a fraction of a pixel. */
    CV_PROP_RW double convergencePx = 0.3;
    /** Standard deviation of the outer border's centre (the lens circle, the mirror rim) about
        the principal point, as a share of the image's shorter side; the centre is fused with
        the line-images' estimate as a prior. 0 = no prior. The default, 0.3 % (1.4 px at 480
        rows), is the decentring seen between the image circle and chessboard calibrations. */
    CV_PROP_RW double borderCentreFraction = 0.003;
    /** Floor of the standard deviation of the line-images' estimate, as a share of the
        shorter side: an ideal model fitted to a real lens moves the point by a few pixels
        that the Gauss-Newton covariance does not see. Used only when fusing with the border. */
    CV_PROP_RW double modelMismatchFraction = 0.004;
    //! Start from the centre of a circle fitted to the valid-area border (when one fits).
    CV_PROP_RW bool startFromValidArea = true;
    /** Start from the image centre ((w - 1) / 2, (h - 1) / 2) when there is no border (or
        startFromValidArea is false); the only start then, whatever this says. */
    CV_PROP_RW bool startFromImageCentre = true;
};

//! What estimatePrincipalPoint() found.
struct CV_EXPORTS_W_SIMPLE PrincipalPointEstimate {
    //! The principal point of the returned detection (the start when ill-conditioned).
    CV_PROP_RW Point2d principalPoint;
    CV_PROP_RW int status = PRINCIPAL_POINT_GIVEN;  //!< a PrincipalPointStatus
    /** The point the rounds reached from the chosen start, also when it was rejected as
        ill-conditioned (for diagnostics; equal to principalPoint when estimated). */
    CV_PROP_RW Point2d refinedPoint;
    CV_PROP_RW Point2d start;          //!< the start the result came from
    CV_PROP_RW std::string startName;  //!< "valid_area_circle", "image_centre", "given_start"
    //! True when a circle fitted the valid-area border; its centre and radius (pixels).
    CV_PROP_RW bool validAreaCircleFound = false;
    CV_PROP_RW Point2d validAreaCentre;
    CV_PROP_RW double validAreaRadius = 0;
    /** Standard deviation (pixels) of the estimate along its worst direction: the square root
        of the largest eigenvalue of the Gauss-Newton covariance of (u0, v0) with r_vl and the
        normals eliminated; infinity when singular. */
    CV_PROP_RW double standardDeviationPx = 0;
    CV_PROP_RW int rounds = 0;  //!< rounds run for the chosen start
    //! Score of the chosen start's detection (mean truncated squared distance, px^2).
    CV_PROP_RW double score = 0;
    CV_PROP_RW std::string reason;  //!< why it is ill-conditioned ("" otherwise)
    //! The outer border's centre was fused with the line-images' estimate (they agreed).
    CV_PROP_RW bool borderPriorUsed = false;
};

/** @brief The centre and radius of a circle fitted to the border of a valid-area mask
(the lens or mirror rim), ignoring the border within 10 px of the image frame.
@param mask 8-bit, non-zero = valid.
@return false when no circle fits (no border inside the frame, less than 60 deg of it, or an
RMS above 2 px). */
CV_EXPORTS_W bool fitValidAreaCircle(InputArray mask, CV_OUT Point2d& centre,
                                     CV_OUT double& radius);

/** @brief One joint robust refinement of r_vl, the principal point and the normals of the
longest line-images of @p detection (NLopt L-BFGS on the Cauchy loss of the first-order
geometric distance @cite BermudezCameo2015 eq. 10, 21-22; the derivative with respect to the
principal point is derived in doc/principal-point-and-model.md).
@param detection a detection with found() true; its inliers, normals, r_vl and principal point
       are the start.
@param stepPx the point moves by at most this much per axis.
@param maxLines the longest line-images used at most.
@param[out] principalPoint the refined point.
@param[out] rvl the refined r_vl.
@param[out] covariance the 2x2 Gauss-Newton covariance of the point (pixels^2).
@return false (outputs set to the start, covariance infinite) when the optimiser fails. */
CV_EXPORTS_W bool refinePrincipalPoint(const DetectionResult& detection, double stepPx,
                                       int maxLines, CV_OUT Point2d& principalPoint,
                                       CV_OUT double& rvl, CV_OUT Matx22d& covariance);

/** @brief Detects line-images and estimates the principal point with them: from the centre of
the outer border (LineImageDetector::findValidArea(), or a circle fitted to the user mask's
border) and, when that run fails or there is no border, from the image centre, rounds of
detect() and refinePrincipalPoint() until the point moves by less than
PrincipalPointParams::convergencePx; of two runs the lower score (scoreDetections()) wins. When the
covariance is too wide, the point leaves the plausible range or nothing is found, the status is
PRINCIPAL_POINT_ILL_CONDITIONED and the detection at the start is returned.
@param detector the detector (its Params apply; hyper needs Params::hyperFocal).
@param image, model, mask as LineImageDetector::detect().
@param[out] result the detection at the returned principal point.
@param[out] estimate where the point came from and how well it is determined.
@param params the settings. */
CV_EXPORTS_W void estimatePrincipalPoint(
    const Ptr<LineImageDetector>& detector, InputArray image, int model,
    CV_OUT DetectionResult& result, CV_OUT PrincipalPointEstimate& estimate,
    InputArray mask = noArray(), const PrincipalPointParams& params = PrincipalPointParams());

/** @brief estimatePrincipalPoint() for the camera @p camera: its model and hyper focal; a known
principal point is not estimated (the detection there, status given); a start
(CameraDescription::principalPoint set but not known) replaces the border's or image centre as
the start, with the border's centre still fused as a prior when there is a border.
@throws cv::Exception (StsBadArg) for an invalid description or as estimatePrincipalPoint(). */
CV_EXPORTS_W void estimatePrincipalPoint(
    const Ptr<LineImageDetector>& detector, InputArray image, const CameraDescription& camera,
    CV_OUT DetectionResult& result, CV_OUT PrincipalPointEstimate& estimate,
    InputArray mask = noArray(), const PrincipalPointParams& params = PrincipalPointParams());

/** @brief Scores detections of one image on a common set of points: the union of their inlier
pixels. For each detection, the mean over the union of min(e^2, tau^2), e the first-order
geometric distance (pixels) to its nearest line-image (tau^2 outside the model's domain), plus a
penalty tau^2 (1 + 2 L + D) / N for its L line-images (two parameters each), r_vl and its D
distortion terms (a detection with DetectionResult::distortion is scored under them). Lower is
better; a detection that found nothing scores tau^2 (2 for an empty union).
@param detections detections of the same image (any models, principal points).
@param tauPx the truncation, pixels. */
CV_EXPORTS_W std::vector<double> scoreDetections(const std::vector<DetectionResult>& detections,
                                                 double tauPx = 1.5);

//! @}

}  // namespace omnilines
}  // namespace cv

#endif
