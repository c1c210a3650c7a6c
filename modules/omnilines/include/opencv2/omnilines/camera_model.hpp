// SPDX-License-Identifier: Apache-2.0
// This file is part of the omnilines module (cv::omnilines).
#ifndef OPENCV_OMNILINES_CAMERA_MODEL_HPP
#define OPENCV_OMNILINES_CAMERA_MODEL_HPP

#include <opencv2/core.hpp>
#include <string>
#include <vector>

namespace cv {
namespace omnilines {

//! @addtogroup omnilines
//! @{

/** @brief The central projection models with revolution symmetry of @cite BermudezCameo2015 §2.

The names returned by cameraModelName() are the command-line names: perspective, para, hyper,
equiangular, stereographic, orthographic, equisolid.
*/
enum CameraModelType {
    MODEL_PERSPECTIVE = 0,    //!< r = f tan(phi); r_vl is infinite, the model is parameterised by f
    MODEL_PARA = 1,           //!< paracatadioptric (sphere model, xi = 1), mirrored azimuth
    MODEL_HYPER = 2,          //!< hypercatadioptric (sphere model, 0 < xi < 1), mirrored azimuth
    MODEL_EQUIANGULAR = 3,    //!< fisheye r = f phi
    MODEL_STEREOGRAPHIC = 4,  //!< fisheye r = 2 f tan(phi / 2)
    MODEL_ORTHOGRAPHIC = 5,   //!< fisheye r = f sin(phi)
    MODEL_EQUISOLID = 6       //!< fisheye r = 2 f sin(phi / 2)
};

//! Number of entries of CameraModelType (the built-in models).
static const int CAMERA_MODEL_COUNT = 7;

/** @brief Number of registered models: CAMERA_MODEL_COUNT plus any model a program added to
the library's registry (src/models/camera_models.hpp, registerModel()); ids run from 0 to this - 1.
*/
CV_EXPORTS_W int cameraModelCount();

//! @brief The command-line name of a model ("para", "equiangular", ...).
//! @throws cv::Exception (StsBadArg) for an unknown id.
CV_EXPORTS_W std::string cameraModelName(int type);

//! @brief Other names a model is known by (equiangular: "equidistant", as cv::fisheye, Kalibr
//! and COLMAP call r = f phi); empty for most models.
CV_EXPORTS_W std::vector<std::string> cameraModelAliases(int type);

//! @brief One line for listings: the model's projection and its own parameter.
CV_EXPORTS_W std::string cameraModelDescription(int type);

//! @brief False for perspective, whose r_vl is infinite (parameterised by its focal length).
CV_EXPORTS_W bool cameraModelHasRvl(int type);

//! @brief True for hyper, which needs the focal f of @cite BermudezCameo2015 Table 2 besides r_vl.
CV_EXPORTS_W bool cameraModelNeedsHyperFocal(int type);

/** @brief Parses a model name as written by cameraModelName(), or one of its aliases.
@throws cv::Exception (StsBadArg) naming the unknown model and the valid names.
*/
CV_EXPORTS_W int cameraModelFromName(const std::string& name);

//! @brief All model names, in id order (CameraModelType order for the built-in ones).
CV_EXPORTS_W std::vector<std::string> cameraModelNames();

/** @brief One calibrated central camera with revolution symmetry.

Every model is parameterised by r_vl, the radius in pixels of the image of the vanishing line
(the circle of rays at elevation phi = 90 deg) @cite BermudezCameo2015 §3.1, and the principal
point. The hypercatadioptric model needs a second parameter, the focal f of
@cite BermudezCameo2015 Table 2 (hyperFocal), equivalently the sphere-model xi = cos(chi) with
tan(chi) = r_vl / f. The perspective model has r_vl = infinity and is parameterised by its focal
length (hyperFocal holds it; use CameraModel::perspective()).

Camera frame: x right, y down, z along the axis of revolution toward the scene. A pixel (u, v)
has centred coordinates (x, y) = (u - u0, v - v0) and radius r = |(x, y)|. A ray at elevation phi
and azimuth theta is (sin phi cos theta, sin phi sin theta, cos phi). Dioptric models keep the
azimuth, (x, y) = r (cos theta, sin theta); catadioptric models mirror it,
(x, y) = r (cos theta, -sin theta) @cite BermudezCameo2015 eq. 2. mirrorSign() is that sign.

All models share alpha(r) = -r cot(phi(r)) @cite BermudezCameo2015 eq. 5, so that a ray through
pixel (x, y) is proportional to (x, s y, -alpha(r)) and a plane with normal n images to the
line-image n_x x + s n_y y - n_z alpha(r) = 0 (eq. 6).

A camera may carry a radial distortion on top of its model (withDistortion()): the pixel at
radius r sees the ray the ideal model sees at r_u(r) = r (1 + sum_i d_i (t^(2 i + 2) - t^2)),
t = r / r_vl, a warp that keeps the circle r = r_vl, so that r_vl stays the 90 deg radius of the
profile, and the scale at the centre, which line-images cannot see
(doc/derivations/radial-distortion.md). alpha(), the elevation, the pixel-ray maps and every
consumer of the camera then use the distorted profile; with no terms (the default) the camera
is the ideal model, exactly.
*/
class CV_EXPORTS_W_SIMPLE CameraModel {
  public:
    //! An equiangular camera with r_vl = 500 px at the origin; assign a real one before use.
    CV_WRAP CameraModel();
    /** @param type a CameraModelType.
        @param rvl radius of the vanishing-line image in pixels, > 0 (ignored for perspective).
        @param principalPoint (u0, v0) in pixels.
        @param hyperFocal f of @cite BermudezCameo2015 Table 2 for MODEL_HYPER; the focal length
               for MODEL_PERSPECTIVE; ignored otherwise.
        @throws cv::Exception if a parameter is not finite or out of range. */
    CV_WRAP CameraModel(int type, double rvl, Point2d principalPoint, double hyperFocal = 0);

    //! A perspective camera with focal length @p focal pixels.
    CV_WRAP static CameraModel perspective(double focal, Point2d principalPoint);
    /** @brief A camera from the model's own parameter (see nativeParameter()).
        For hyper, @p native is the focal f and @p xi the mirror parameter (0 < xi < 1). */
    CV_WRAP static CameraModel fromNativeParameter(int type, double native, Point2d principalPoint,
                                                   double xi = 0);

    CV_WRAP int type() const { return type_; }
    CV_WRAP std::string name() const { return cameraModelName(type_); }
    //! r_vl in pixels; +infinity for perspective.
    CV_WRAP double rvl() const { return rvl_; }
    CV_WRAP Point2d principalPoint() const { return principalPoint_; }
    //! The hyper focal f (hyper), the focal length (perspective), 0 otherwise.
    CV_WRAP double hyperFocal() const { return hyperFocal_; }
    //! +1 for dioptric models, -1 for catadioptric ones (para, hyper) @cite BermudezCameo2015
    //! eq. 2.
    CV_WRAP int mirrorSign() const;
    //! True for para and hyper.
    CV_WRAP bool isCatadioptric() const;

    //! A copy with another r_vl (and, for hyper, the same hyper focal).
    CV_WRAP CameraModel withRvl(double rvl) const;
    //! A copy with another principal point.
    CV_WRAP CameraModel withPrincipalPoint(Point2d principalPoint) const;
    /** @brief A copy with the radial distortion terms d_1..d_N (N <= 3; empty: the ideal model).
        @throws cv::Exception (StsBadArg) for more than 3 terms, a term that is not finite, terms
        that fold the image inside the circle r = r_vl, or a perspective camera. */
    CV_WRAP CameraModel withDistortion(const std::vector<double>& terms) const;
    //! The radial distortion terms d_1..d_N (empty for the ideal model).
    CV_WRAP std::vector<double> distortion() const { return distortion_; }
    //! r_u(r): the radius at which the ideal model sees what this camera sees at @p r.
    CV_WRAP double undistortRadius(double r) const;

    /** @brief The model's own parameter: f of @cite BermudezCameo2015 Table 1 for the fisheyes
        (equisolid: r = 2 f sin(phi/2), so r_vl = sqrt(2) f), f p = r_vl / 2 for para, the focal
        f for hyper and perspective. */
    CV_WRAP double nativeParameter() const;
    //! Sphere-model xi: 1 for para and stereographic, cos(chi) for hyper, 0 for perspective.
    CV_WRAP double xi() const;

    //! alpha(r) = -r cot(phi(r)) @cite BermudezCameo2015 eq. 5 and Table 2.
    CV_WRAP double alpha(double r) const;
    //! d alpha / d r @cite BermudezCameo2015 Table 4.
    CV_WRAP double dAlpha(double r) const;
    //! d^2 alpha / d r^2.
    CV_WRAP double d2Alpha(double r) const;
    /** @brief K1 = alpha'(r_vl), K2 = alpha''(r_vl) r_vl @cite BermudezCameo2015 Table 5.
        Not finite for orthographic and perspective (returns +infinity). */
    CV_WRAP double K1() const;
    CV_WRAP double K2() const;

    //! Elevation phi (radians) of the rays imaged at radius r; NaN if r is outside the domain.
    CV_WRAP double elevationFromRadius(double r) const;
    //! Radius of the image of rays at elevation phi; NaN outside the domain.
    CV_WRAP double radiusFromElevation(double phi) const;
    //! The largest elevation the model images (pi for para, equiangular, ...; pi/2 for ortho).
    CV_WRAP double maxElevation() const;
    //! The largest image radius of the model's domain (+infinity where unbounded).
    CV_WRAP double maxRadius() const;

    /** @brief Back-projects a pixel to a unit ray in the camera frame.
        @return false (and leaves @p ray alone) if the pixel lies outside the model's domain. */
    CV_WRAP bool pixelToRay(Point2d pixel, CV_OUT Vec3d& ray) const;
    /** @brief Projects a ray (any length > 0) to a pixel.
        @return false if the ray is outside the field of view of the model. */
    CV_WRAP bool rayToPixel(const Vec3d& ray, CV_OUT Point2d& pixel) const;

    //! Writes the model as a FileStorage map body (model, r_vl, principal_point, hyper_focal,
    //! and distortion when there are terms).
    void write(FileStorage& fs) const;
    //! Reads what write() wrote; throws cv::Exception on missing or invalid fields.
    void read(const FileNode& node);

  private:
    int type_;
    double rvl_;
    Point2d principalPoint_;
    double hyperFocal_;
    std::vector<double> distortion_;
    double distortionFold_ = 0;  //!< the warp's fold, in units of r_vl (with terms)
};

//! @}

}  // namespace omnilines
}  // namespace cv

#endif
