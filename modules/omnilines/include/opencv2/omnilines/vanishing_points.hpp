// SPDX-License-Identifier: Apache-2.0
// This file is part of the omnilines module (cv::omnilines).
#ifndef OPENCV_OMNILINES_VANISHING_POINTS_HPP
#define OPENCV_OMNILINES_VANISHING_POINTS_HPP

#include <opencv2/core.hpp>
#include <opencv2/omnilines/camera_model.hpp>
#include <opencv2/omnilines/line_image.hpp>
#include <vector>

namespace cv {
namespace omnilines {

//! @addtogroup omnilines
//! @{

/** @brief The common direction of two parallel 3D lines from their line-images.

A 3D line with direction d lies in the plane through the viewpoint with normal n, so
n^T d = 0. Two parallel lines give two planes that both contain d: d = n1 x n2 / |n1 x n2|.
This holds for every central camera; its images are the vanishing points
(vanishingPoints()), which for para, hyper and stereographic cameras are two of the
intersections of the two line-image conics @cite Barreto2006 §6.
@param normal1 normal of the first line's plane (any length > 0).
@param normal2 normal of the second.
@param direction unit direction n1 x n2 / |n1 x n2| (its sign follows the cross product).
@param minAngleDegrees the planes must differ by at least this angle; a smaller angle (nearly
       the same line-image) makes the direction meaningless; cv::Exception if not finite.
@return false (direction untouched) for zero, non-finite or nearly parallel normals.
*/
CV_EXPORTS_W bool vanishingDirection(const Vec3d& normal1, const Vec3d& normal2,
                                     CV_OUT Vec3d& direction, double minAngleDegrees = 0.1);

/** @brief The direction of a group of parallel 3D lines from two or more line-images, by least
squares: the unit d that minimises sum_i (n_i^T d)^2 over the unit normals n_i, i.e. the
eigenvector of sum_i n_i n_i^T with the smallest eigenvalue.
@return false for fewer than two usable normals or when they are all (nearly) parallel. */
CV_EXPORTS_W bool vanishingDirectionFromNormals(const std::vector<Vec3d>& normals,
                                                CV_OUT Vec3d& direction);

//! @brief vanishingDirection() of two LineImage (their normals).
CV_EXPORTS_W bool vanishingDirectionOfLineImages(const LineImage& line1, const LineImage& line2,
                                                 CV_OUT Vec3d& direction);

/** @brief The vanishing points of a direction: the images of the rays +d and -d.
@param camera the calibrated camera.
@param direction the 3D direction, camera frame (any length > 0).
@param points the images of +d then -d, each only where the model images it.
@return the number of points (0, 1 or 2). */
CV_EXPORTS_W int vanishingPoints(const CameraModel& camera, const Vec3d& direction,
                                 CV_OUT std::vector<Point2d>& points);

/** @brief The angle between two 3D line directions in degrees, in [0, 90]: lines have no
orientation, so d and -d are the same line direction. NaN for a zero or non-finite input. */
CV_EXPORTS_W double angleBetweenLines(const Vec3d& direction1, const Vec3d& direction2);

//! @}

}  // namespace omnilines
}  // namespace cv

#endif
