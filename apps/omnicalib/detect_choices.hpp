// SPDX-License-Identifier: Apache-2.0
// How omnicalib detect chooses what it is not given: the principal point (estimated from the
// line-images without --principal-point) and the model (--model auto), and how it records the
// choice in the detection file (doc/file-formats.md).
#ifndef OMNICALIB_DETECT_CHOICES_HPP
#define OMNICALIB_DETECT_CHOICES_HPP

#include <opencv2/core.hpp>
#include <opencv2/omnilines/line_image_detector.hpp>
#include <opencv2/omnilines/model_selection.hpp>
#include <opencv2/omnilines/principal_point.hpp>
#include <string>

#include "cli_common.hpp"

namespace omnicalib {

//! What detectWithChoices() chose, for writeDetectionChoices().
struct DetectionChoices {
    cv::omnilines::PrincipalPointEstimate principalPoint;
    bool modelSelected = false;  //!< --model auto
    cv::omnilines::ModelSelection selection;
};

/** @brief The detection of omnicalib detect: with @p model kAutoModel, selectCameraModel() over
    the default candidates (hyper only when params.hyperFocal > 0); without @p givenPoint, the
    principal point is estimated (estimatePrincipalPoint(), per candidate under auto). */
void detectWithChoices(const cv::omnilines::LineImageDetector::Params& params, const cv::Mat& image,
                       const cv::Mat& mask, int model, const cv::Point2d* givenPoint,
                       cv::omnilines::DetectionResult& result, DetectionChoices& choices);

/** @brief Appends to the top-level map of @p fs: principal_point_status, principal_point_start,
    principal_point_start_name, principal_point_sd (estimated points), principal_point_note
    (ill-conditioned), and model_selection (--model auto). */
void writeDetectionChoices(cv::FileStorage& fs, const DetectionChoices& choices);

//! The principal-point keys of writeDetectionChoices() alone (every command writes them).
void writePrincipalPointChoice(cv::FileStorage& fs,
                               const cv::omnilines::PrincipalPointEstimate& estimate);

/** @brief The principal point for a command's summary line: "(511.8, 382.1) estimated (sd 0.19
    px)", "(512.0, 384.0) given", or "(511.5, 383.5) ill-conditioned (the start, image_centre:
    REASON)". */
std::string principalPointSummary(const cv::omnilines::PrincipalPointEstimate& estimate);

}  // namespace omnicalib

#endif
