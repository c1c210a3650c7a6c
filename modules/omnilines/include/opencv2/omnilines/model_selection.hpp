// SPDX-License-Identifier: Apache-2.0
// This file is part of the omnilines module (cv::omnilines).
#ifndef OPENCV_OMNILINES_MODEL_SELECTION_HPP
#define OPENCV_OMNILINES_MODEL_SELECTION_HPP

#include <opencv2/core.hpp>
#include <opencv2/omnilines/line_image_detector.hpp>
#include <opencv2/omnilines/principal_point.hpp>
#include <string>
#include <vector>

namespace cv {
namespace omnilines {

//! @addtogroup omnilines
//! @{

/** @brief The family of a model for model selection: models with the same line-images for the
same r_vl cannot be told apart from line-images. Para and stereographic are one family,
"para_stereographic" (both map elevation phi to r = r_vl tan(phi / 2) [BC Table 1]; only the
mirror sign of the azimuth differs, which a line-image normal absorbs); every other model is its
own family, named as cameraModelName(). */
CV_EXPORTS_W std::string cameraModelFamily(int model);

//! Settings of selectCameraModel().
struct CV_EXPORTS_W_SIMPLE ModelSelectionParams {
    CV_WRAP ModelSelectionParams() {}
    /** The candidate models (CameraModelType, not perspective). Empty: para, equiangular,
        orthographic, equisolid, and hyper when the detector's Params::hyperFocal is set
        (stereographic is para's family). One model per family is run: the first listed. */
    CV_PROP_RW std::vector<int> candidates;
    /** Estimate the principal point instead of using principalPoint: every candidate is
        detected at the estimate's start (the outer border's centre, else the image centre) and
        scored; the point is estimated (estimatePrincipalPoint) for the best one, the others
        are scored at that point, and when one of them wins there its point is estimated too
        and both are scored at their own points. */
    CV_PROP_RW bool estimatePrincipalPoint = false;
    //! The principal point when it is not estimated.
    CV_PROP_RW Point2d principalPoint;
    CV_PROP_RW double tauPx = 1.5;  //!< truncation of the squared distance, pixels
    CV_PROP_RW PrincipalPointParams principalPointParams;  //!< when estimated
};

//! One candidate model of a selection.
struct CV_EXPORTS_W_SIMPLE ModelCandidate {
    CV_PROP_RW int model = 0;           //!< CameraModelType
    CV_PROP_RW std::string family;      //!< cameraModelFamily(model)
    CV_PROP_RW double score = 0;        //!< mean truncated squared distance, px^2
    CV_PROP_RW double rvl = 0;          //!< its r_vl, 0 if nothing was found
    CV_PROP_RW int lines = 0;           //!< its line-images
    CV_PROP_RW Point2d principalPoint;  //!< the principal point it used
    CV_PROP_RW int principalPointStatus = PRINCIPAL_POINT_GIVEN;  //!< a PrincipalPointStatus
    /** With ModelSelectionParams::estimatePrincipalPoint: false when the candidate's own point
        was not estimated (it was scored at the best candidate's estimated point, which
        principalPoint then is; its status is given). */
    CV_PROP_RW bool ownPointEstimated = false;
};

//! What selectCameraModel() chose.
struct CV_EXPORTS_W_SIMPLE ModelSelection {
    CV_PROP_RW int model = -1;              //!< the chosen model (its family's candidate)
    CV_PROP_RW std::string family;          //!< its family
    CV_PROP_RW double score = 0;            //!< its score (lower is better)
    CV_PROP_RW std::string runnerUpFamily;  //!< the second best family ("" with one candidate)
    CV_PROP_RW double runnerUpScore = 0;    //!< its score
    CV_PROP_RW std::vector<ModelCandidate> candidates;  //!< every candidate, in order run
};

/** @brief Detects line-images with every candidate model and picks the model that fits best the
line-images all candidates found.

The inlier sets of every line-image of every candidate's detection are the common data. Each
candidate refits its r_vl and one normal per set (the detector's joint robust refinement, at
its own principal point) and scores the mean over all those points of min(e^2, tau^2), e the
first-order geometric distance @cite BermudezCameo2015 eq. 10, 21-22 (tau^2 outside the
model's domain): the truncation is the penalty of a point the model cannot put on the curve of
its set. The long arcs found by the right model cannot be followed by one curve of a wrong model,
whatever its r_vl. Lower is better.
@param detector the detector (its Params apply to every candidate).
@param image, mask as LineImageDetector::detect().
@param params candidates, principal point, truncation.
@param[out] result the chosen candidate's detection (result.found() false if no candidate found
       anything; then selection.model is -1).
@param[out] selection the choice, the runner-up and every score.
@param[out] estimate the chosen candidate's principal point estimate (status given when the
       point was not estimated).
@throws cv::Exception for a perspective or unknown candidate, hyper without
Params::hyperFocal, or the errors of LineImageDetector::detect(). */
CV_EXPORTS_W void selectCameraModel(const Ptr<LineImageDetector>& detector, InputArray image,
                                    const ModelSelectionParams& params,
                                    CV_OUT DetectionResult& result,
                                    CV_OUT ModelSelection& selection,
                                    CV_OUT PrincipalPointEstimate& estimate,
                                    InputArray mask = noArray());

/** @brief selectCameraModel() for the camera @p camera: its principal point (known, a start for
the estimate, or nothing: ModelSelectionParams::estimatePrincipalPoint and principalPoint are
then not used) and its hyper focal (the hyper candidate needs it, or Params::hyperFocal).
camera.model is not used: the model is what this chooses.
@throws cv::Exception as selectCameraModel() and for an invalid description. */
CV_EXPORTS_W void selectCameraModel(const Ptr<LineImageDetector>& detector, InputArray image,
                                    const CameraDescription& camera,
                                    const ModelSelectionParams& params,
                                    CV_OUT DetectionResult& result,
                                    CV_OUT ModelSelection& selection,
                                    CV_OUT PrincipalPointEstimate& estimate,
                                    InputArray mask = noArray());

//! @}

}  // namespace omnilines
}  // namespace cv

#endif
