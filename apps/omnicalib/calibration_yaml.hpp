// SPDX-License-Identifier: Apache-2.0
// The strict reader of the calibration files omnicalib commands take (--calibration).
#ifndef OMNICALIB_CALIBRATION_YAML_HPP
#define OMNICALIB_CALIBRATION_YAML_HPP

#include <opencv2/omnilines/camera_model.hpp>
#include <string>

namespace omnicalib {

//! A calibration file: the camera and the image size it was made for.
struct CalibrationFile {
    cv::omnilines::CameraModel camera;
    cv::Size imageSize;
};

/** @brief Reads a calibration written by omnicalib detect / calibrate (YAML, or JSON/XML by
    content): the keys model (a model name), image_size [w, h], principal_point [u, v], r_vl
    (focal for perspective) and hyper_focal for hyper; other keys are ignored.
    @throws CliError (EXIT_BAD_INPUT) naming the file and the missing or invalid key: a missing
    key, a wrong type, a non-finite or negative number, an unknown model, an unreadable or
    malformed file. Never crashes on a malformed file. */
CalibrationFile readCalibrationYaml(const std::string& path);

}  // namespace omnicalib

#endif
