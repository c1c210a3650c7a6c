// SPDX-License-Identifier: Apache-2.0
// This file is part of the omnilines module (cv::omnilines).
#ifndef OPENCV_OMNILINES_SYNTHETIC_LINES_HPP
#define OPENCV_OMNILINES_SYNTHETIC_LINES_HPP

#include <opencv2/omnilines/line_image.hpp>
#include <vector>

namespace cv {
namespace omnilines {

//! @addtogroup omnilines
//! @{

/** @brief Settings of the point-set simulation of @cite Barreto2006 §5.1, for any model.

Normals are drawn uniformly on the sphere; the part of the great circle with elevation at most
maxElevation is the visible part; an arc of amplitude arcDegrees is placed uniformly inside it and
sampled by pointsPerLine equally spaced rays; Gaussian noise of sigma pixels is added to every
projected point. Normals whose visible part is shorter than the arc are drawn again.
*/
struct CV_EXPORTS_W_SIMPLE SyntheticLineParams {
    CV_WRAP SyntheticLineParams() {}
    CV_PROP_RW int lines = 3;            //!< K, the number of line-images
    CV_PROP_RW int pointsPerLine = 100;  //!< N, samples per visible arc (>= 2)
    CV_PROP_RW double arcDegrees = 90;   //!< theta, amplitude of the visible arc on the sphere
    CV_PROP_RW double maxElevationDegrees = 90;  //!< field of view / 2 (default: a hemisphere)
    CV_PROP_RW double sigma = 0;                 //!< pixel noise standard deviation
    CV_PROP_RW double gradientSigmaDegrees = 0;  //!< noise on the gradient direction
    CV_PROP_RW double minNormalZ = 0;  //!< reject normals with |n_z| below this (radial lines)
    CV_PROP_RW uint64 seed = 1;        //!< seed of the generator; same seed, same data
};

//! One simulated line-image with ground truth.
struct CV_EXPORTS_W_SIMPLE SyntheticLine {
    CV_PROP_RW Vec3d normal;                     //!< true unit plane normal
    CV_PROP_RW std::vector<Point2d> truePoints;  //!< noise-free pixels on the curve
    CV_PROP_RW std::vector<Point2d> points;      //!< the same with pixel noise
    /** Unit image gradient direction at each true point: the normal of the curve, i.e. the
        normalised analytic gradient of @cite BermudezCameo2015 eq. 21-22 (with direction noise
        when gradientSigmaDegrees > 0). Its sign is that of the analytic gradient. */
    CV_PROP_RW std::vector<Vec2d> gradients;
};

/** @brief Simulates K line-images with ground truth following @cite Barreto2006 §5.1.
@throws cv::Exception for invalid settings (no lines, fewer than 2 points, non-finite numbers,
an arc larger than the visible part can ever be).
*/
CV_EXPORTS_W std::vector<SyntheticLine> simulateLineImages(const CameraModel& camera,
                                                           const SyntheticLineParams& params);

//! @}

}  // namespace omnilines
}  // namespace cv

#endif
