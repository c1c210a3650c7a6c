// SPDX-License-Identifier: Apache-2.0
// --distortion none|auto|N of detect and calibrate-images (issue 16): the radial distortion of
// doc/derivations/radial-distortion.md fitted to the line-images after the detection, and its
// record in the result file (doc/file-formats.md, "distortion").
#ifndef OMNICALIB_DISTORTION_OPTION_HPP
#define OMNICALIB_DISTORTION_OPTION_HPP

#include <CLI/CLI.hpp>
#include <opencv2/core.hpp>
#include <opencv2/omnilines/radial_distortion.hpp>
#include <string>

namespace omnicalib {

//! The parsed option: none (the ideal model, no fit), auto (-1: chosen), or N terms.
struct DistortionChoice {
    bool fit = false;
    int terms = -1;
};

//! Adds --distortion to @p sub, storing its text in @p text (default "none").
void addDistortionOption(CLI::App* sub, std::string& text);
//! "none", "auto" or 0..3; CliError(EXIT_BAD_INPUT) otherwise.
DistortionChoice parseDistortionOption(const std::string& text);

/** The distortion of the camera of @p detections (of @p images, one camera, with @p params,
    @p mask) fitted jointly with @p choice.terms (-1: automatic). A provisional fit (auto: 2
    terms) re-extracts every image with its camera (principal point fixed, r_vl within 3 %),
    whose line-images follow the lens farther; the terms are then fitted again (auto: their
    number chosen again) to those pixels, and @p detections become the re-extractions. When
    that fit keeps the ideal model, the detections stay and the ideal refit is returned. */
cv::omnilines::DistortionFit fitDistortionAndReextract(
    const std::vector<cv::Mat>& images, const cv::Mat& mask,
    const cv::omnilines::LineImageDetector::Params& params, const DistortionChoice& choice,
    bool refinePrincipalPoint, std::vector<cv::omnilines::DetectionResult>& detections);
//! The same for one image.
cv::omnilines::DistortionFit fitDistortionAndReextract(
    const cv::Mat& image, const cv::Mat& mask,
    const cv::omnilines::LineImageDetector::Params& params, const DistortionChoice& choice,
    bool refinePrincipalPoint, cv::omnilines::DetectionResult& result);

/** The detection with the fitted camera in place of the ideal one (r_vl, its sigma, the
    principal point, the model's own parameter and xi), so that the result file's camera keys
    are the camera the terms belong to. */
cv::omnilines::DetectionResult withFittedCamera(const cv::omnilines::DetectionResult& result,
                                                const cv::omnilines::DistortionFit& fit);

/** Writes, into the current map of @p fs, the map distortion_fit (terms, coefficients,
    sigmas, rvl_correlation, r_vl_ideal, rms_ideal_px, rms_fitted_px, held_out_cost,
    covered_elevation_deg, lines, points, status). */
void writeDistortionFit(cv::FileStorage& fs, const cv::omnilines::DistortionFit& fit,
                        double idealRvl);

//! One stdout line: the terms, the r_vl they go with and the RMS before and after.
std::string distortionSummary(const cv::omnilines::DistortionFit& fit, double idealRvl);

}  // namespace omnicalib

#endif
