// SPDX-License-Identifier: Apache-2.0
// The paracatadioptric calibration files of omnicalib calibrate / fit (CALIB.yaml).
#ifndef OMNICALIB_PARA_CALIBRATION_FILE_HPP
#define OMNICALIB_PARA_CALIBRATION_FILE_HPP

#include <opencv2/omnilines/paracatadioptric_calibrator.hpp>
#include <string>

namespace omnicalib {

/** @brief Reads the calibration H_c from CALIB.yaml: H_c (3x3), else r_c, f_c, s_k, c_x, c_y,
    else a para camera of `omnicalib detect` (model: para, r_vl, principal_point; r_c = 1,
    s_k = 0, f_c = r_vl).
    @throws CliError (EXIT_BAD_INPUT) naming the file and the missing or invalid key. */
cv::omnilines::ParacatadioptricIntrinsics readParaCalibration(const std::string& path);

}  // namespace omnicalib

#endif
