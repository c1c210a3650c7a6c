// SPDX-License-Identifier: Apache-2.0
// This file is part of the omnilines module (cv::omnilines).
#ifndef OPENCV_OMNILINES_PARACATADIOPTRIC_SIMULATION_HPP
#define OPENCV_OMNILINES_PARACATADIOPTRIC_SIMULATION_HPP

#include <opencv2/omnilines/paracatadioptric_calibrator.hpp>
#include <vector>

namespace cv {
namespace omnilines {

//! @addtogroup omnilines
//! @{

/** @brief Settings of the simulation scheme of @cite Barreto2006 §5.1 with a full H_c.

K plane normals are drawn uniformly on the sphere; the part of each great circle inside the
field of view (elevation at most fovDegrees / 2 from the axis: the half circle with z >= 0 for
the 180 deg of the paper) holds an arc of amplitude arcDegrees, placed uniformly in it and
sampled by pointsPerLine equally spaced rays, projected by eq. 1-2; Gaussian noise of sigma
pixels is added to both coordinates. Normals whose visible part is shorter than the arc, or
with |n_z| < minNormalZ, are drawn again.
*/
struct CV_EXPORTS_W_SIMPLE ParacatadioptricSimulationParams {
    CV_WRAP ParacatadioptricSimulationParams() {}
    CV_PROP_RW int lines = 3;            //!< K
    CV_PROP_RW int pointsPerLine = 100;  //!< N (>= 2)
    CV_PROP_RW double arcDegrees = 90;   //!< theta, amplitude of the visible arc on the sphere
    CV_PROP_RW double fovDegrees = 180;  //!< field of view, (0, 360)
    CV_PROP_RW double sigma = 0;         //!< pixel noise standard deviation
    CV_PROP_RW double minNormalZ = 0;    //!< reject planes too close to the axis
    CV_PROP_RW uint64 seed = 1;          //!< same seed, same data
};

//! One simulated line-image with its ground truth.
struct CV_EXPORTS_W_SIMPLE SimulatedParacatadioptricLine {
    CV_PROP_RW Vec3d normal;                     //!< unit plane normal, camera frame
    CV_PROP_RW Conic conic;                      //!< true line-image (eq. 4), unit coefficients
    CV_PROP_RW std::vector<Point2d> truePoints;  //!< noise-free samples of the visible arc
    CV_PROP_RW std::vector<Point2d> points;      //!< the same with noise
    CV_PROP_RW double arcStart = 0;              //!< great-circle angle of the first sample
};

/** @brief Simulates K paracatadioptric line-images @cite Barreto2006 §5.1.

Normals are in the omnilines camera frame (see ParacatadioptricIntrinsics); the great circle of
a normal n is cos(t) e1 + sin(t) e2 with e1 = normalize(z x n) (x when n is along z), e2 = n x e1,
the same parameterisation as LineImage::pointAt().
@throws cv::Exception for invalid intrinsics or settings.
*/
CV_EXPORTS_W std::vector<SimulatedParacatadioptricLine> simulateParacatadioptricLines(
    const ParacatadioptricIntrinsics& intrinsics, const ParacatadioptricSimulationParams& params);

/** @brief Pixels of the great circle of @p normal inside the field of view (the "whole
line-image", not only a visible arc), @p samples equally spaced in angle. */
CV_EXPORTS_W std::vector<Point2d> paracatadioptricLineImageSamples(
    const ParacatadioptricIntrinsics& intrinsics, const Vec3d& normal, int samples,
    double fovDegrees = 180);

//! @}

}  // namespace omnilines
}  // namespace cv

#endif
