// SPDX-License-Identifier: Apache-2.0
// omnicalib detect --model auto --distortion auto|N (issue 16): the model families compared with
// their distortion terms. Every candidate family of the ideal selection gets its own distortion
// fit and re-extraction, and the distorted candidates are compared on the same points
// (scoreDetections(): the union of their inliers, each scored under its own terms, with a
// penalty per parameter). Measured, that comparison picks the family closest to the reference
// less often than the ideal one, so it is reported (model_selection_distortion,
// doc/file-formats.md) and the ideal selection's family is kept.
#ifndef OMNICALIB_DISTORTED_MODEL_CHOICE_HPP
#define OMNICALIB_DISTORTED_MODEL_CHOICE_HPP

#include <opencv2/core.hpp>
#include <opencv2/omnilines/line_image_detector.hpp>
#include <opencv2/omnilines/model_selection.hpp>
#include <opencv2/omnilines/radial_distortion.hpp>
#include <string>
#include <vector>

#include "distortion_option.hpp"

namespace omnicalib {

//! What chooseDistortedModel() compared.
struct DistortedModelChoice {
    std::vector<std::string> families;  //!< the candidates compared, in the selection's order
    std::vector<double> scores;         //!< their scores (px^2, lower is better)
    std::vector<int> terms;             //!< their numbers of terms
    std::vector<double> rvls;           //!< their r_vl
    int chosen = -1;   //!< index of the family kept: the ideal comparison's (-1: none)
    int bestFit = -1;  //!< index of the lowest score with terms
};

/** @brief Every family of @p selection (an ideal --model auto run on @p image) with its own
    distortion fit: each candidate that found line-images is detected at its own principal
    point, fitted with @p choice (fitDistortionAndReextract()), its normals refitted under the
    fitted camera, and the results are scored together. The family kept is the ideal
    selection's (see the top of this file); the lowest score with terms is
    reported next to it. @p result, @p fit and @p written become the kept family's detection,
    fit and fitted-camera detection (withFittedCamera()). Progress goes to stderr. */
DistortedModelChoice chooseDistortedModel(const cv::Mat& image, const cv::Mat& mask,
                                          const cv::omnilines::LineImageDetector::Params& params,
                                          const DistortionChoice& choice, bool refinePoint,
                                          const cv::omnilines::ModelSelection& selection,
                                          cv::omnilines::DetectionResult& result,
                                          cv::omnilines::DistortionFit& fit,
                                          cv::omnilines::DetectionResult& written);

//! Appends the map model_selection_distortion to the top-level map of @p fs.
void writeDistortedModelChoice(cv::FileStorage& fs, const DistortedModelChoice& choice);

//! "model with distortion: equiangular kept (...); with its terms equisolid fits better (...)".
std::string distortedModelSummary(const DistortedModelChoice& choice);

}  // namespace omnicalib

#endif
