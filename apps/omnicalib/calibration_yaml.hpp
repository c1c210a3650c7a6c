// SPDX-License-Identifier: Apache-2.0
// The strict reader of the calibration files omnicalib commands take (--calibration).
#ifndef OMNICALIB_CALIBRATION_YAML_HPP
#define OMNICALIB_CALIBRATION_YAML_HPP

#include <opencv2/omnilines/camera_model.hpp>
#include <string>

namespace omnicalib {

//! What a calibration writes as image_size when the size of its images is not known.
extern const char* const kUnknownImageSize;

//! A calibration file: the camera and the image size it was made for.
struct CalibrationFile {
    cv::omnilines::CameraModel camera;  //!< the camera with square pixels
    cv::Size imageSize;                 //!< empty when the file records it as unknown
    /** Non-square pixels (the aspect ratio and skew of a para H_c): pixel - pp = T (q - pp)
        for the pixel q of camera (the pixelTransform of export_models.hpp); identity else. */
    cv::Matx22d pixelTransform = cv::Matx22d::eye();
    //! True when pixelTransform is not the identity.
    bool hasPixelTransform() const { return pixelTransform != cv::Matx22d::eye(); }
};

/** @brief Reads a calibration written by omnicalib detect / calibrate (YAML, or JSON/XML by
    content): the keys model (a model name), image_size [w, h] or "unknown", principal_point
    [u, v], r_vl (focal for perspective), hyper_focal for hyper, distortion [d1, ...] when the
    camera has radial distortion terms, and for para the full H_c of
    calibrate (H_c, or r_c, f_c, s_k, c_x, c_y: its aspect ratio and skew go to
    pixelTransform; r_vl and principal_point must then agree with f_c and (c_x, c_y)); other
    keys are ignored.
    @throws CliError (EXIT_BAD_INPUT) naming the file and the missing or invalid key: a missing
    key, a wrong type, a non-finite or negative number, an unknown model, an unreadable or
    malformed file. Never crashes on a malformed file. */
CalibrationFile readCalibrationYaml(const std::string& path);

}  // namespace omnicalib

#endif
