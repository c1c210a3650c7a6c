// SPDX-License-Identifier: Apache-2.0
// This file is part of the omnilines module (cv::omnilines).
#ifndef OPENCV_OMNILINES_MULTI_IMAGE_CALIBRATION_HPP
#define OPENCV_OMNILINES_MULTI_IMAGE_CALIBRATION_HPP

#include <functional>
#include <opencv2/core.hpp>
#include <opencv2/omnilines/camera_model.hpp>
#include <opencv2/omnilines/line_image_detector.hpp>
#include <string>
#include <vector>

namespace cv {
namespace omnilines {

//! @addtogroup omnilines
//! @{

//! Settings of calibrateFromDetections() and calibrateFromImages().
struct CV_EXPORTS_W_SIMPLE MultiImageCalibrationParams {
    CV_WRAP MultiImageCalibrationParams() {}
    /** Refine one principal point for all images together with r_vl (otherwise the principal
        point of the detections is kept). */
    CV_PROP_RW bool refinePrincipalPoint = false;
    /** An image is rejected when its own r_vl differs from the median over the images by more
        than rejectSigmas robust standard deviations (1.4826 MAD) ... */
    CV_PROP_RW double rejectSigmas = 4;
    //! ... and by more than this share of the median (the test never rejects below it).
    CV_PROP_RW double rejectRelative = 0.03;
    //! Scale of the Cauchy loss of the joint refinement, pixels.
    CV_PROP_RW double robustScalePx = 1.0;
    //! Line-images per image used in the joint refinement at most (the longest ones).
    CV_PROP_RW int maxLinesPerImage = 24;
    //! Points per line-image used in the joint refinement at most (evenly spread inliers).
    CV_PROP_RW int pointsPerLine = 48;
    //! NLopt evaluation budget of the joint refinement.
    CV_PROP_RW int maxEvaluations = 400;
    /** calibrateFromImages(): half width of the r_vl prior of the second detection pass, as a
        share of the joint r_vl (Params::rvlMin/rvlMax = r_vl (1 -+ share)). */
    CV_PROP_RW double reextractionPrior = 0.03;

    //! Throws cv::Exception (StsBadArg) naming the first invalid field.
    void validate() const;
};

//! What calibrateFromDetections() did with one image.
struct CV_EXPORTS_W_SIMPLE ImageCalibrationEstimate {
    CV_PROP_RW double rvl = 0;     //!< the image's own r_vl (its DetectionResult), 0 if none
    CV_PROP_RW int lines = 0;      //!< its line-images
    CV_PROP_RW bool used = false;  //!< took part in the joint refinement
    //! Why it was rejected ("" when used): no line-image, other image size, far from consensus.
    CV_PROP_RW std::string reason;
};

/** @brief One calibration of a camera from several of its images. */
struct CV_EXPORTS_W_SIMPLE MultiImageCalibration {
    CV_PROP_RW int model = MODEL_EQUIANGULAR;       //!< CameraModelType
    CV_PROP_RW Size imageSize;                      //!< the images' size
    CV_PROP_RW Point2d principalPoint;              //!< the principal point (refined or given)
    CV_PROP_RW bool principalPointRefined = false;  //!< it was refined jointly
    CV_PROP_RW double hyperFocal = 0;               //!< the hyper focal (MODEL_HYPER), else 0
    CV_PROP_RW double rvl = 0;                      //!< the joint r_vl, pixels (0: failed)
    CV_PROP_RW double rvlMedian = 0;                //!< median of the used images' own r_vl
    CV_PROP_RW bool refined = false;  //!< the joint refinement converged (else rvl = rvlMedian)
    /** Spread-based standard uncertainty of r_vl: 1.4826 MAD of the used images' own r_vl
        divided by sqrt(images) (0 with one image). */
    CV_PROP_RW double rvlSigmaSpread = 0;
    /** Curvature-based standard uncertainty of r_vl: sqrt of the r_vl entry of the sandwich
        covariance H^-1 B H^-1 of the robust cost at the optimum (H its Gauss-Newton curvature,
        B the sum of squared loss derivatives times J J^T, the normals marginalised). Matches the
        scatter under independent pixel noise; optimistic for edge pixels (neighbours are
        correlated). */
    CV_PROP_RW double rvlSigmaCurvature = 0;
    //! Curvature-based standard uncertainty of (u0, v0) when refined, else (0, 0).
    CV_PROP_RW Point2d principalPointSigma;
    CV_PROP_RW double rmsResidual = 0;  //!< RMS point-to-curve distance of the used points, px
    CV_PROP_RW int usedImages = 0;      //!< images that took part
    CV_PROP_RW int usedLines = 0;       //!< line-images that took part
    //! One entry per input, in input order.
    CV_PROP_RW std::vector<ImageCalibrationEstimate> images;

    //! True when rvl is valid.
    CV_WRAP bool found() const { return rvl > 0; }
    //! The camera: model, rvl, principal point, hyper focal; throws if nothing was found.
    CV_WRAP CameraModel camera() const;
};

/** @brief Joint calibration of one camera from the line-images of several of its images.

Every input is the DetectionResult of one image of the same camera (same model and hyper focal;
the image size of the majority is kept). Images without line-images, of another size, or whose
own r_vl is far from the robust consensus (median/MAD test of MultiImageCalibrationParams) are
rejected with a reason. Then one r_vl (and, with refinePrincipalPoint, one principal point) and
every used line-image's normal are refined together: NLopt L-BFGS on a Cauchy loss of the
first-order geometric distance of @cite BermudezCameo2015 eq. 10, 21-22, the residual of the
single-image refinement of LineImageDetector, summed over all images.
@throws cv::Exception (StsBadArg) for no input, mixed models or hyper focals, invalid params.
*/
CV_EXPORTS_W void calibrateFromDetections(
    const std::vector<DetectionResult>& detections, CV_OUT MultiImageCalibration& calibration,
    const MultiImageCalibrationParams& params = MultiImageCalibrationParams());

/** @brief Detector settings of the second detection pass of calibrateFromImages(): @p base
    with the r_vl prior narrowed to calibration.rvl (1 -+ params.reextractionPrior). */
CV_EXPORTS_W LineImageDetector::Params reextractionParams(
    const LineImageDetector::Params& base, const MultiImageCalibration& calibration,
    const MultiImageCalibrationParams& params = MultiImageCalibrationParams());

/** @brief Detection in every image, calibrateFromDetections(), then detection again in every
image with the joint principal point and a narrow r_vl prior (reextractionParams()) and a second
calibrateFromDetections().
@param images the images (8-bit grey or BGR), one camera.
@param model a CameraModelType other than MODEL_PERSPECTIVE.
@param principalPoint the start (or, without refinePrincipalPoint, the fixed) principal point.
@param detectorParams settings of LineImageDetector (hyperFocal for MODEL_HYPER).
@param[out] calibration the result.
@param[out] detections if not null, the second pass's detections, in input order.
@param mask optional valid-area mask for every image.
@param progress if set, called after each detection with (detections done, detections planned);
       the plan grows by the second pass once the first is done.
*/
CV_EXPORTS void calibrateFromImages(
    InputArrayOfArrays images, int model, Point2d principalPoint,
    const LineImageDetector::Params& detectorParams, CV_OUT MultiImageCalibration& calibration,
    const MultiImageCalibrationParams& params = MultiImageCalibrationParams(),
    std::vector<DetectionResult>* detections = nullptr, InputArray mask = noArray(),
    const std::function<void(int, int)>& progress = nullptr);

/** @brief calibrateFromImages() for the camera @p camera: a known principal point is kept fixed
(MultiImageCalibrationParams::refinePrincipalPoint is not used); otherwise it is refined jointly,
from the description's start or, without one, from estimatePrincipalPoint() in the first image
where line-images are found. The hyper focal is the description's (or detectorParams').
@throws cv::Exception as calibrateFromImages() and for an invalid description. */
CV_EXPORTS void calibrateFromImages(
    InputArrayOfArrays images, const CameraDescription& camera,
    const LineImageDetector::Params& detectorParams, CV_OUT MultiImageCalibration& calibration,
    const MultiImageCalibrationParams& params = MultiImageCalibrationParams(),
    std::vector<DetectionResult>* detections = nullptr, InputArray mask = noArray(),
    const std::function<void(int, int)>& progress = nullptr);

//! @}

}  // namespace omnilines
}  // namespace cv

#endif
