// SPDX-License-Identifier: Apache-2.0
// This file is part of the omnilines module (cv::omnilines).
#ifndef OPENCV_OMNILINES_HPP
#define OPENCV_OMNILINES_HPP

/** @defgroup omnilines Line-images and self-calibration of omnidirectional cameras

Finds the images of straight 3D lines (line-images) in fisheye and catadioptric images and
calibrates the camera from them, from a single image and without a calibration target.

- Camera models with revolution symmetry, all parameterised by r_vl, the radius of the image of
  the vanishing line @cite BermudezCameo2015 : cv::omnilines::CameraModel.
- Line-images of planes through the viewpoint: cv::omnilines::LineImage.
- Automatic line-image extraction and r_vl from one image @cite BermudezCameo2015 :
  cv::omnilines::LineImageDetector; minimal solvers: solveLineImageThreePoints(),
  solveLineImageTwoPointsGradients().
- Paracatadioptric calibration from three or more lines and CATPARB @cite Barreto2006 :
  cv::omnilines::ParacatadioptricCalibrator, cv::omnilines::CatParbFitter, conic fitting.
- Rectified views, export to other calibration formats, vanishing points.
- Synthetic data with ground truth: cv::omnilines::simulateLineImages, rendered corridors.
*/

#include <opencv2/omnilines/camera_description.hpp>
#include <opencv2/omnilines/camera_model.hpp>
#include <opencv2/omnilines/catparb_fitter.hpp>
#include <opencv2/omnilines/conic.hpp>
#include <opencv2/omnilines/export_models.hpp>
#include <opencv2/omnilines/hyper_focal.hpp>
#include <opencv2/omnilines/line_image.hpp>
#include <opencv2/omnilines/line_image_detector.hpp>
#include <opencv2/omnilines/minimal_solvers.hpp>
#include <opencv2/omnilines/model_selection.hpp>
#include <opencv2/omnilines/multi_image_calibration.hpp>
#include <opencv2/omnilines/paracatadioptric_calibrator.hpp>
#include <opencv2/omnilines/principal_point.hpp>
#include <opencv2/omnilines/radial_distortion.hpp>
#include <opencv2/omnilines/rectification.hpp>
#include <opencv2/omnilines/vanishing_points.hpp>

#endif
