// SPDX-License-Identifier: Apache-2.0
// This file is part of the omnilines module (cv::omnilines).
#ifndef OPENCV_OMNILINES_RECTIFICATION_HPP
#define OPENCV_OMNILINES_RECTIFICATION_HPP

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/omnilines/camera_model.hpp>
#include <string>
#include <vector>

namespace cv {
namespace omnilines {

//! @addtogroup omnilines
//! @{

//! The output projections of the rectification (see RectifiedView).
enum RectificationViewType {
    RECTIFY_PERSPECTIVE = 0,     //!< a pinhole camera: 3D lines are straight
    RECTIFY_CYLINDRICAL = 1,     //!< a panorama on a cylinder around the view's vertical axis
    RECTIFY_EQUIRECTANGULAR = 2  //!< longitude / latitude, both linear in the pixel position
};

/** @brief Which orientation yaw = pitch = 0 means.

For a forward-looking fisheye the natural reference is the optical axis: the view looks along
it, with the image's x to the right and y down. For a catadioptric camera (or a fisheye pointed
at the sky) the axis of revolution is vertical and the interesting directions are around the
horizon: the reference then looks horizontally along the camera's x axis, with the camera axis
vertical, so that a cylindrical or equirectangular view is the usual panorama around the axis
and yaw turns around it. The camera axis z points at what the image centre shows: on the usual
catadioptric rig (camera below the mirror, looking up into it) the centre shows the camera
itself and the floor, so z points down (AXIS_DOWN).
*/
enum RectificationFrame {
    RECTIFY_FRAME_AUTO = 0,       //!< AXIS_DOWN for para and hyper, FORWARD for the others
    RECTIFY_FRAME_FORWARD = 1,    //!< the reference looks along the camera axis z (y down)
    RECTIFY_FRAME_AXIS_DOWN = 2,  //!< looks along camera x; camera z points down
    RECTIFY_FRAME_AXIS_UP = 3     //!< looks along camera x; camera z points up (at the sky)
};

//! The command-line name of a view ("perspective", "cylindrical", "equirectangular").
CV_EXPORTS_W std::string rectificationViewName(int view);
//! Parses a view name; throws cv::Exception (StsBadArg) listing the valid names.
CV_EXPORTS_W int rectificationViewFromName(const std::string& name);
//! The command-line name of a frame ("auto", "forward", "axis-down", "axis-up").
CV_EXPORTS_W std::string rectificationFrameName(int frame);
//! Parses a frame name; throws cv::Exception (StsBadArg) listing the valid names.
CV_EXPORTS_W int rectificationFrameFromName(const std::string& name);

/** @brief The geometry of a rectified image: which ray every output pixel shows.

The view has its own frame V: x right, y down, z forward (the centre of the output image). Its
orientation in the camera frame is R = B R_y(yaw) R_x(pitch), where the columns of B are the
reference's right, down and forward directions in the camera frame (RectificationFrame:
FORWARD B = I; AXIS_DOWN (0,1,0), (0,0,1), (1,0,0); AXIS_UP (0,-1,0), (0,0,-1), (1,0,0)), and
positive yaw turns the view to the right, positive pitch up. A ray r_V of the view is R r_V in
the camera frame.

Output pixels (u, v) have their centres at integer coordinates and the image centre is
(c_x, c_y) = ((w - 1) / 2, (h - 1) / 2). With the horizontal field of view F (radians):
- perspective: f = (w / 2) / tan(F / 2), r_V = (u - c_x, v - c_y, f); 0 < F < 180 deg;
- cylindrical: f = w / F, longitude lambda = (u - c_x) / f, r_V = (sin lambda, (v - c_y) / f,
  cos lambda): vertical lines (parallel to V's y) stay vertical; 0 < F <= 360 deg;
- equirectangular: f = w / F, lambda = (u - c_x) / f, latitude beta = (v - c_y) / f (positive
  down), r_V = (cos beta sin lambda, sin beta, cos beta cos lambda); 0 < F <= 360 deg. Pixels
  with |beta| > 90 deg show no ray.
The vertical field of view follows from the height (square pixels in each projection).
*/
class CV_EXPORTS_W_SIMPLE RectifiedView {
  public:
    //! A 640 x 480 perspective view with a 90 degree field of view, looking along the axis.
    CV_WRAP RectifiedView();
    /** @param view a RectificationViewType.
        @param size output size in pixels (both sides >= 1).
        @param fovDegrees horizontal field of view (see the class description for the range).
        @param yawDegrees rotation to the right about the reference's vertical axis, any
               finite value.
        @param pitchDegrees rotation up about the (yawed) horizontal axis, any finite value.
        @param reference the orientation of the view's frame for yaw = pitch = 0 in the
               camera frame (see referenceRotation()).
        @throws cv::Exception if an argument is out of range or not finite. */
    CV_WRAP RectifiedView(int view, Size size, double fovDegrees, double yawDegrees = 0,
                          double pitchDegrees = 0, const Matx33d& reference = Matx33d::eye());

    /** @brief The reference rotation B of @p frame for @p camera (RectificationFrame);
        AUTO picks AXIS_DOWN for catadioptric cameras and FORWARD otherwise. */
    CV_WRAP static Matx33d referenceRotation(const CameraModel& camera,
                                             int frame = RECTIFY_FRAME_AUTO);

    CV_WRAP int view() const { return view_; }
    CV_WRAP Size size() const { return size_; }
    CV_WRAP double fovDegrees() const { return fovDegrees_; }
    //! Focal length of the projection in pixels per unit (tangent or radian), see above.
    CV_WRAP double focal() const { return focal_; }
    //! Camera-from-view rotation R: a ray r_V of the view is R r_V in the camera frame.
    CV_WRAP Matx33d rotation() const { return rotation_; }
    /** @brief The pinhole matrix K of a perspective view (f, f, c_x, c_y); the pixel of a
        view-frame ray r_V is K r_V up to scale. @throws cv::Exception for other views. */
    CV_WRAP Matx33d cameraMatrix() const;

    /** @brief The unit ray (camera frame) that output pixel @p pixel shows.
        @return false for pixels that show no ray (equirectangular beyond the poles). */
    CV_WRAP bool pixelToRay(Point2d pixel, CV_OUT Vec3d& ray) const;
    /** @brief The output pixel of a camera-frame ray.
        @return false if the view does not show it (behind a perspective view, at a pole of a
        cylindrical view). Pixels outside the output image are returned as they are. */
    CV_WRAP bool rayToPixel(const Vec3d& ray, CV_OUT Point2d& pixel) const;
    /** @brief The camera-frame normal of the plane through the viewpoint and a straight image
        line a u + b v + c = 0 of a perspective view: n = R K^T (a, b, c), normalised.
        @throws cv::Exception for other views or a zero line. */
    CV_WRAP Vec3d planeNormalOfLine(const Vec3d& line) const;

  private:
    int view_;
    Size size_;
    double fovDegrees_;
    double focal_;
    Matx33d rotation_;
};

/** @brief cv::remap maps that draw the rectified view @p view from an image of @p camera.

For every output pixel, the ray RectifiedView::pixelToRay() is projected with
CameraModel::rayToPixel(). Pixels whose ray is outside the model's field of view (or that show
no ray) get map value -1 in both maps, which cv::remap with BORDER_CONSTANT draws as the border
value.
@param camera the calibrated camera.
@param view the output geometry.
@param map1 CV_32FC1 x coordinates (input columns) of the output pixels.
@param map2 CV_32FC1 y coordinates (input rows).
*/
CV_EXPORTS_W void computeRectificationMaps(const CameraModel& camera, const RectifiedView& view,
                                           OutputArray map1, OutputArray map2);

/** @brief Same, with the view given by its parameters (reference RECTIFY_FRAME_AUTO).
@param camera the calibrated camera.
@param view a RectificationViewType.
@param outSize output size in pixels.
@param fovDegrees horizontal field of view (RectifiedView).
@param yawDeg rotation to the right, degrees.
@param pitchDeg rotation up, degrees.
@param map1 CV_32FC1 x coordinates.
@param map2 CV_32FC1 y coordinates.
*/
CV_EXPORTS_W void computeRectificationMaps(const CameraModel& camera, int view, Size outSize,
                                           double fovDegrees, double yawDeg, double pitchDeg,
                                           OutputArray map1, OutputArray map2);

/** @brief Draws the rectified view of @p image (any type cv::remap accepts): the maps of
computeRectificationMaps() applied with @p interpolation and a black border. */
CV_EXPORTS_W void rectifyImage(InputArray image, const CameraModel& camera,
                               const RectifiedView& view, OutputArray rectified,
                               int interpolation = INTER_LINEAR);

//! @}

}  // namespace omnilines
}  // namespace cv

#endif
