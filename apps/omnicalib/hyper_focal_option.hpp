// SPDX-License-Identifier: Apache-2.0
// omnicalib detect --model hyper without --hyper-focal: the hyper focal estimated from the
// line-images (estimateHyperFocal(), [BC App. B] then the joint refinement), and how the
// detection file and the summary line say so (doc/file-formats.md, hyper_focal_fit).
#ifndef OMNICALIB_HYPER_FOCAL_OPTION_HPP
#define OMNICALIB_HYPER_FOCAL_OPTION_HPP

#include <opencv2/core.hpp>
#include <opencv2/omnilines/hyper_focal.hpp>
#include <opencv2/omnilines/line_image_detector.hpp>
#include <string>
#include <vector>

namespace omnicalib {

/** @brief The hyper focal of @p image: a parabolic detection (the hyper model as f grows) seeds
    estimateHyperFocal(), whose f gives a hyper detection, on whose line-images f is estimated
    again. The principal point is refined with f unless @p givenPoint is given. Exits 1 (no
    line-image, or no f) with the reason. */
cv::omnilines::HyperFocalFit estimateHyperFocalOfImage(
    const cv::omnilines::LineImageDetector::Params& params, const cv::Mat& image,
    const cv::Mat& mask, const cv::Point2d* givenPoint);

/** @brief The same for several images of one camera (calibrate-images): the parabolic and
    then the hyper detections of every image (each at @p givenPoint, or estimating its own), f
    fitted to all their line-images together. */
cv::omnilines::HyperFocalFit estimateHyperFocalOfImages(
    const cv::omnilines::LineImageDetector::Params& params, const std::vector<cv::Mat>& images,
    const cv::Mat& mask, const cv::Point2d* givenPoint);

//! Appends the map hyper_focal_fit to the top-level map of @p fs.
void writeHyperFocalFit(cv::FileStorage& fs, const cv::omnilines::HyperFocalFit& fit);

//! "hyper focal estimated: 812.3 px (sd 4.1, xi 0.8762; ...)" for the summary line.
std::string hyperFocalSummary(const cv::omnilines::HyperFocalFit& fit);

}  // namespace omnicalib

#endif
