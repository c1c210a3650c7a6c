// SPDX-License-Identifier: Apache-2.0
// The detection result file of omnicalib (format: doc/file-formats.md): written by
// `omnicalib detect`, and by any command that stores per-image line-images.
#ifndef OMNICALIB_DETECTION_YAML_HPP
#define OMNICALIB_DETECTION_YAML_HPP

#include <opencv2/core.hpp>
#include <opencv2/omnilines/line_image_detector.hpp>
#include <string>

namespace omnicalib {

//! The name written in the `format` field of a detection file.
extern const char* const kDetectionFormat;
//! The version written in the `version` field.
const int kDetectionFormatVersion = 1;

//! What a detection file records besides the result itself.
struct DetectionProvenance {
    std::string image;          //!< the input image path ("" to omit)
    std::string solver;         //!< "3pt", "2pt" or "2pt2"
    int seed = 1;               //!< the RANSAC seed
    bool inlierPoints = false;  //!< also store every inlier pixel of every line-image
    //! A joint result of several images: the caller writes its own r_vl_sigma and rejected
    //! list, and the per-image valid area and rejection counts stay in the per-image files.
    bool jointResult = false;
};

/** Why the r_vl of a found detection is not reliable enough to report ("" when it is): fewer
    than 3 line-images constrain it, or its standard deviation exceeds 5 % (a real camera's
    images give 0.1-0.7 %, see doc/real_images.md). A confident wrong r_vl is worse than none. */
std::string unreliableReason(const cv::omnilines::DetectionResult& r);

//! The command-line name of a MinimalSolverType ("3pt", "2pt", "2pt2").
std::string solverName(int solver);
//! The MinimalSolverType of a command-line name; CliError(EXIT_BAD_INPUT) if unknown.
int parseSolver(const std::string& name);

//! "automatic", "mask" or "mask_inverted" (a ValidAreaSource).
std::string validAreaSourceName(int source);
/** @brief Writes the map valid_area (source, outer/inner border circles when found, margin,
    valid share of the image) into the current map of @p fs. */
void writeValidArea(cv::FileStorage& fs, const cv::omnilines::ValidArea& area);

/** @brief Writes @p result as the top-level map of @p fs (format, model, image_size,
    principal_point, r_vl, r_vl_sigma, hyper_focal for hyper, valid_area, rejected, lines, ...). */
void writeDetection(cv::FileStorage& fs, const cv::omnilines::DetectionResult& result,
                    const DetectionProvenance& provenance);

/** @brief Reads what writeDetection() wrote. Inlier pixels are read when present; otherwise each
    line's inliers are left empty.
    @param inlierCounts if not null, receives each line's `inliers` count.
    @throws CliError(EXIT_BAD_INPUT) naming the first missing or invalid field. */
cv::omnilines::DetectionResult readDetection(const cv::FileNode& root,
                                             std::vector<int>* inlierCounts = nullptr);

//! readDetection() of a file; CliError(EXIT_BAD_INPUT) if it cannot be opened or parsed.
cv::omnilines::DetectionResult loadDetection(const std::string& path,
                                             std::vector<int>* inlierCounts = nullptr);

}  // namespace omnicalib

#endif
