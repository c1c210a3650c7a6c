// SPDX-License-Identifier: Apache-2.0
// This file is part of the omnilines module (cv::omnilines).
#ifndef OPENCV_OMNILINES_EXPORT_MODELS_HPP
#define OPENCV_OMNILINES_EXPORT_MODELS_HPP

#include <opencv2/core.hpp>
#include <opencv2/omnilines/camera_model.hpp>
#include <string>

namespace cv {
namespace omnilines {

//! @addtogroup omnilines
//! @{

/** @brief The camera frame of an exported model.

omnilines' camera frame is right-handed in the world for every model: a catadioptric image is
a mirror image, which CameraModel expresses by mirroring the azimuth (mirrorSign() = -1,
@cite BermudezCameo2015 eq. 2). The unified model of cv::omnidir and Kalibr (Mei) and the
Kannala-Brandt model of cv::fisheye do not mirror: with positive focal lengths they describe a
catadioptric camera in the omnilines frame reflected in its x-z plane, (x, y, z) -> (x, -y, z),
which is the frame those tools' own calibrations of catadioptric cameras end up in.
*/
enum ExportFrame {
    /** fx, fy > 0. For para and hyper the exported frame is the omnilines frame with y negated
        (the result's yNegated is true): feed rays (x, -y, z). Dioptric models are unchanged. */
    EXPORT_FRAME_POSITIVE_FOCAL = 0,
    /** The exported frame is the omnilines frame for every model; para and hyper then get
        fy < 0 (cv::omnidir::projectPoints and cv::fisheye::projectPoints accept it). */
    EXPORT_FRAME_OMNILINES = 1
};

/** @brief The unified (sphere) model of C. Mei and P. Rives (ICRA 2007) as cv::omnidir uses
it: a ray X is normalised to X_s, projected to m = (X_s / (Z_s + xi), Y_s / (Z_s + xi)),
distorted by (1 + k1 |m|^2 + k2 |m|^4) (plus tangential p1, p2, zero here) and mapped by K.

For para and stereographic (xi = 1, gamma = r_vl), hyper (xi = cos(chi), gamma = r_vl xi, since
r = r_vl xi sin(phi) / (cos(phi) + xi) @cite BermudezCameo2015 eq. 3) and perspective (xi = 0,
gamma = f) the model is exact; for the other fisheyes xi, gamma, k1 and k2 are fitted.

Non-square pixels (the pixelTransform of the fits below): a camera of revolution symmetry
(CameraModel) whose pixel grid is sheared or stretched has the pixel p = pp + T (q - pp) for
the ray whose CameraModel pixel is q, pp the principal point and T = [t00, t01; 0, t11] upper
triangular with t00, t11 > 0 (t11 / t00 the aspect ratio of the focal lengths, t01 the skew).
The identity is square pixels. The paracatadioptric calibration H_c = [r_c f_c, s_k, c_x; 0, f_c /
r_c, c_y; 0, 0, 1] of @cite Barreto2006 eq. 5 is CameraModel(MODEL_PARA, f_c, (c_x, c_y)) with T =
[r_c, s_k / f_c; 0, 1 / r_c]. The fits carry T into K when the target holds it.
*/
struct CV_EXPORTS_W_SIMPLE MeiModel {
    CV_PROP_RW double xi = 0;
    /** T (gamma, 0, u0; 0, +-gamma, v0; 0, 0, 1) with the pixel transform T of the camera:
        K(0,1) is cv::omnidir's skew s (0 when the fit was asked not to keep it). */
    CV_PROP_RW Matx33d K;
    CV_PROP_RW Vec4d D;  //!< (k1, k2, p1, p2) of cv::omnidir; p1 = p2 = 0
    //! The fit covers the rays with elevation <= maxElevation (radians): a field of view of
    //! 2 maxElevation.
    CV_PROP_RW double maxElevation = 0;
    /** Largest image distance (pixels) to the camera over the covered rays, measured on a grid
        of elevations and azimuths; it includes what the model does not carry (droppedSkew). */
    CV_PROP_RW double maxError = 0;
    CV_PROP_RW double rmsError = 0;  //!< RMS over that grid, pixels
    //! True when the model reproduces the camera exactly (errors are rounding): never when a
    //! parameter was dropped.
    CV_PROP_RW bool exact = false;
    CV_PROP_RW bool yNegated = false;  //!< the exported frame is (x, -y, z) (see ExportFrame)
    //! The skew K(0,1) the camera has and the model was asked not to keep (pixels), else 0.
    CV_PROP_RW double droppedSkew = 0;
};

/** @brief The Kannala-Brandt model of cv::fisheye: theta = atan(|(x/z, y/z)|),
theta_d = theta (1 + k1 theta^2 + k2 theta^4 + k3 theta^6 + k4 theta^8), r = f theta_d.

Exact for the equiangular model (f = 2 r_vl / pi, k = 0); fitted for the others. Because
cv::fisheye measures theta with atan of the pinhole coordinates, it images only rays in front
of the camera (z > 0): the fit covers at most 89.5 degrees from the axis.
*/
struct CV_EXPORTS_W_SIMPLE KannalaBrandtModel {
    /** T (f, 0, u0; 0, +-f, v0; 0, 0, 1) with the pixel transform T of the camera: K(0,1) =
        alpha K(0,0) holds cv::fisheye's skew alpha, which cv::fisheye::projectPoints and
        distortPoints take as a separate argument (and cv::fisheye::calibrate returns in K). */
    CV_PROP_RW Matx33d K;
    CV_PROP_RW Vec4d D;                  //!< (k1, k2, k3, k4)
    CV_PROP_RW double maxElevation = 0;  //!< covered elevations, radians (see MeiModel)
    CV_PROP_RW double maxError = 0;      //!< pixels, measured as for MeiModel
    CV_PROP_RW double rmsError = 0;      //!< pixels
    CV_PROP_RW bool exact = false;
    CV_PROP_RW bool yNegated = false;
    CV_PROP_RW double droppedSkew = 0;  //!< see MeiModel
    //! cv::fisheye's alpha: K(0,1) / K(0,0).
    CV_WRAP double alpha() const { return K(0, 0) != 0 ? K(0, 1) / K(0, 0) : 0.0; }
};

//! The largest elevation the cv::fisheye model can image: 89.5 degrees, in radians.
CV_EXPORTS_W double kannalaBrandtMaxElevation();

/** @brief The elevation (radians) of the rays at the image's farthest corner from the
principal point, capped at the model's largest elevation: the field of view an export should
cover for a full image of @p imageSize. */
CV_EXPORTS_W double imageMaxElevation(const CameraModel& camera, Size imageSize);

/** @brief The Mei model of @p camera over the elevations [0, maxElevation].

The range is first capped where the unified model cannot follow (cos(phi) + xi must stay
positive and the image radius increasing). For the fitted models xi is found by a search over
[0, 8] with the linear coefficients (gamma, gamma k1, gamma k2) solved for each xi, then refined
to the smallest largest error (Lawson's iteratively reweighted least squares). If the largest
radial error exceeds @p tolerancePixels (divided by the largest stretch of @p pixelTransform)
the covered range is reduced to the largest one within it (tolerancePixels <= 0: keep the full
range). The covered range and its measured errors are in the result.
@param camera the calibrated camera.
@param maxElevation the elevations to cover, radians, > 0.
@param tolerancePixels largest acceptable image error of the radial fit.
@param frame an ExportFrame.
@param pixelTransform the camera's non-square pixels (see MeiModel), carried into K.
@param keepSkew false for a target without a skew (Kalibr): K(0,1) = 0, the skew goes to
       droppedSkew and into the measured error, and the model is not exact.
@throws cv::Exception for a bad argument, or if not even 1 degree can be covered within the
tolerance.
*/
CV_EXPORTS_W MeiModel fitMeiModel(const CameraModel& camera, double maxElevation,
                                  double tolerancePixels = 0.1,
                                  int frame = EXPORT_FRAME_POSITIVE_FOCAL,
                                  const Matx22d& pixelTransform = Matx22d::eye(),
                                  bool keepSkew = true);

/** @brief The Kannala-Brandt model of @p camera over the elevations [0, maxElevation] (capped
at kannalaBrandtMaxElevation()): (f, f k1, ..., f k4) by minimax linear least squares over the
elevations, the range reduced as in fitMeiModel() to keep the largest error within
@p tolerancePixels; @p pixelTransform and @p keepSkew as in fitMeiModel() (COLMAP and Kalibr
have no skew, cv::fisheye has alpha). */
CV_EXPORTS_W KannalaBrandtModel fitKannalaBrandt(const CameraModel& camera, double maxElevation,
                                                 double tolerancePixels = 0.1,
                                                 int frame = EXPORT_FRAME_POSITIVE_FOCAL,
                                                 const Matx22d& pixelTransform = Matx22d::eye(),
                                                 bool keepSkew = true);

/** @brief Writes a cv::omnidir calibration as a FileStorage map body: camera_matrix (with the
skew s in (0,1)), distortion_coefficients (1x4: k1, k2, p1, p2), xi, image_width, image_height,
and what the fit covers (covered_fov_deg, max_error_px, rms_error_px, exact, frame). */
CV_EXPORTS void writeOpenCVOmnidir(FileStorage& fs, const MeiModel& model, Size imageSize,
                                   const std::string& sourceModel);
/** @brief Writes a cv::fisheye calibration as a FileStorage map body: camera_matrix (as
cv::fisheye::calibrate returns it: (0,1) = alpha fx), alpha (the skew that
cv::fisheye::projectPoints takes separately), distortion_coefficients (1x4: k1..k4),
image_width, image_height and the coverage keys. */
CV_EXPORTS void writeOpenCVFisheye(FileStorage& fs, const KannalaBrandtModel& model, Size imageSize,
                                   const std::string& sourceModel);

/** @brief A Kalibr camchain YAML with one camera, cam0, of camera_model omni: intrinsics
[xi, fu, fv, pu, pv], distortion_model radtan, distortion_coeffs [k1, k2, r1, r2], resolution,
preceded by comments that give the covered field of view, the errors (and a dropped skew) and
the frame. Kalibr has no skew: @throws cv::Exception if K(0,1) is not 0 (fit with keepSkew
false). */
CV_EXPORTS_W std::string kalibrOmniCamchain(const MeiModel& model, Size imageSize,
                                            const std::string& sourceModel);
/** @brief Same with camera_model pinhole, intrinsics [fu, fv, pu, pv], distortion_model
equidistant, distortion_coeffs [k1, k2, k3, k4] (Kalibr's Kannala-Brandt); no skew either. */
CV_EXPORTS_W std::string kalibrEquidistantCamchain(const KannalaBrandtModel& model, Size imageSize,
                                                   const std::string& sourceModel);
/** @brief A COLMAP cameras.txt: its header comments, the coverage comments and one line
"ID OPENCV_FISHEYE W H fx fy cx cy k1 k2 k3 k4". COLMAP puts the centre of the top-left pixel
at (0.5, 0.5) where OpenCV (and omnilines) put it at (0, 0): cx and cy are shifted by 0.5.
OPENCV_FISHEYE has no skew: @throws cv::Exception if K(0,1) is not 0 (fit with keepSkew
false). */
CV_EXPORTS_W std::string colmapCamerasTxt(const KannalaBrandtModel& model, Size imageSize,
                                          const std::string& sourceModel, int cameraId = 1);

//! @}

}  // namespace omnilines
}  // namespace cv

#endif
