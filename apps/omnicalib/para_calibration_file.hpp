// SPDX-License-Identifier: Apache-2.0
// The paracatadioptric calibration files of omnicalib calibrate / fit (CALIB.yaml).
#ifndef OMNICALIB_PARA_CALIBRATION_FILE_HPP
#define OMNICALIB_PARA_CALIBRATION_FILE_HPP

#include <opencv2/core.hpp>
#include <opencv2/omnilines/paracatadioptric_calibrator.hpp>
#include <string>

namespace omnicalib {

/** @brief Reads the calibration H_c from CALIB.yaml: H_c (3x3), else r_c, f_c, s_k, c_x, c_y,
    else a para camera of `omnicalib detect` (model: para, r_vl, principal_point; r_c = 1,
    s_k = 0, f_c = r_vl).
    @throws CliError (EXIT_BAD_INPUT) naming the file and the missing or invalid key. */
cv::omnilines::ParacatadioptricIntrinsics readParaCalibration(const std::string& path);

/** @brief The full calibration of the map @p root when it holds one: H_c (3x3), else r_c, f_c,
    s_k, c_x, c_y. False when it has neither (a para camera given only by r_vl and
    principal_point). @throws CliError (EXIT_BAD_INPUT) naming @p path for a malformed one. */
bool readParaIntrinsics(const cv::FileNode& root, const std::string& path,
                        cv::omnilines::ParacatadioptricIntrinsics& intrinsics);

/** @brief The pixel transform (export_models.hpp) of H_c = [r_c f_c, s_k, c_x; 0, f_c / r_c,
    c_y]: T = [r_c, s_k / f_c; 0, 1 / r_c], the map from the square-pixel para camera of r_vl =
    f_c about (c_x, c_y) to the pixels of H_c. */
cv::Matx22d paraPixelTransform(const cv::omnilines::ParacatadioptricIntrinsics& intrinsics);

}  // namespace omnicalib

#endif
