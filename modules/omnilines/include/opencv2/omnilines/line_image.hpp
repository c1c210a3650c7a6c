// SPDX-License-Identifier: Apache-2.0
// This file is part of the omnilines module (cv::omnilines).
#ifndef OPENCV_OMNILINES_LINE_IMAGE_HPP
#define OPENCV_OMNILINES_LINE_IMAGE_HPP

#include <opencv2/omnilines/camera_model.hpp>
#include <vector>

namespace cv {
namespace omnilines {

//! @addtogroup omnilines
//! @{

/** @brief The image of a straight 3D line: the curve of a plane through the viewpoint
@cite BermudezCameo2015 §3.

The plane has unit normal n (n and -n describe the same line-image). A pixel with centred
coordinates (x, y) and radius r lies on the line-image when
d(x, y) = n_x x + s n_y y - n_z alpha(r) = 0 (eq. 6, 10), with s = CameraModel::mirrorSign().
*/
class CV_EXPORTS_W_SIMPLE LineImage {
  public:
    CV_WRAP LineImage();
    /** @param camera the calibrated camera.
        @param normal plane normal in the camera frame; normalised here.
        @throws cv::Exception if the normal is zero or not finite. */
    CV_WRAP LineImage(const CameraModel& camera, const Vec3d& normal);

    CV_WRAP const CameraModel& camera() const { return camera_; }
    //! Unit normal of the plane through the viewpoint and the 3D line.
    CV_WRAP Vec3d normal() const { return normal_; }

    /** @brief The algebraic distance of @cite BermudezCameo2015 eq. 10, in pixels (times |n|).
        NaN outside the model's domain. */
    CV_WRAP double algebraicDistance(Point2d pixel) const;
    //! The gradient (dd/du, dd/dv) of algebraicDistance() @cite BermudezCameo2015 eq. 21-22.
    CV_WRAP Vec2d distanceGradient(Point2d pixel) const;
    /** @brief First-order geometric distance |d| / |grad d| in pixels: the algebraic distance
        divided by the gradient norm; NaN outside the domain. */
    CV_WRAP double approximateDistance(Point2d pixel) const;

    /** @brief Pixel of the ray on the plane's great circle at angle t (radians).
        The circle is cos(t) e1 + sin(t) e2 with e1 = normalize(z x n) (or x if n is along z)
        and e2 = n x e1. @return false where that ray is outside the field of view. */
    CV_WRAP bool pointAt(double t, CV_OUT Point2d& pixel) const;

    /** @brief The visible parts of the curve as polylines, for drawing and tests.
        @param maxStep largest distance between consecutive points, in pixels.
        @param maxRadius keep points with radius below this (pixels from the principal point).
        Every returned polyline is a contiguous piece of the great circle inside the domain. */
    CV_WRAP std::vector<std::vector<Point2d> > samplePolylines(double maxStep = 2.0,
                                                               double maxRadius = 1e9) const;

    /** @brief The conic of the line-image for para, hyper, stereographic and orthographic
        @cite BermudezCameo2015 Appendix A (eq. 34-37): a pixel p = (u, v, 1) is on the curve
        when p^T C p = 0. The conic is in pixel coordinates (principal point included) and
        scaled to unit Frobenius norm. @throws cv::Exception for the other models. */
    CV_WRAP Matx33d conic() const;
    /** @brief The quartic of an equisolid line-image @cite BermudezCameo2015 Appendix A (eq.
       38-39), in centred coordinates: coefficients of x^4, x^3y, x^2y^2, x^2, xy^3, xy, y^4, y^2, 1
       in the order of eq. 38 (9 values). @throws cv::Exception for the other models. */
    CV_WRAP std::vector<double> equisolidQuartic() const;
    //! True where conic() is defined.
    CV_WRAP bool hasConic() const;
    /** @brief Evaluates the polynomial form (conic or quartic) at a pixel: zero on the curve.
        Normalised so that it is comparable to algebraicDistance() near the curve. */
    CV_WRAP double polynomialResidual(Point2d pixel) const;

    /** @brief The normal of the plane through the rays of two or more pixels
        @cite BermudezCameo2015 eq. 11-12, by SVD of the rows (x, s y, -alpha(r)).
        @return false (normal untouched) for fewer than two usable pixels or a degenerate set
        (coincident rays). */
    CV_WRAP static bool normalFromPixels(const CameraModel& camera,
                                         const std::vector<Point2d>& pixels, CV_OUT Vec3d& normal);

  private:
    CameraModel camera_;
    Vec3d normal_;
};

//! @}

}  // namespace omnilines
}  // namespace cv

#endif
