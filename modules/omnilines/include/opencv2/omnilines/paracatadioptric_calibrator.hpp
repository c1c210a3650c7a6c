// SPDX-License-Identifier: Apache-2.0
// This file is part of the omnilines module (cv::omnilines).
#ifndef OPENCV_OMNILINES_PARACATADIOPTRIC_CALIBRATOR_HPP
#define OPENCV_OMNILINES_PARACATADIOPTRIC_CALIBRATOR_HPP

#include <opencv2/core.hpp>
#include <opencv2/omnilines/conic.hpp>
#include <string>
#include <vector>

namespace cv {
namespace omnilines {

//! @addtogroup omnilines
//! @{

/** @brief The paracatadioptric calibration H_c of @cite Barreto2006 eq. 5.

H_c = [r_c f_c, s_k, c_x; 0, f_c / r_c, c_y; 0, 0, 1]: r_c^2 is the aspect ratio, f_c the
combined focal length of mirror and camera in pixels, s_k the skew, (c_x, c_y) the image centre.
For r_c = 1 and s_k = 0, f_c is the r_vl of CameraModel(MODEL_PARA, f_c, (c_x, c_y)).

Frames: the functions below take and return plane normals and rays in the omnilines camera
frame (x right, y down, z toward the scene). @cite Barreto2006 eq. 1-2 use a frame whose y axis
is the opposite of ours (his image is not mirrored, a paracatadioptric image is): a ray (x, y, z)
of ours is (x, -y, z) in eq. 1, and a normal n is (n_x, -n_y, n_z) in eq. 3.
*/
struct CV_EXPORTS_W_SIMPLE ParacatadioptricIntrinsics {
    CV_WRAP ParacatadioptricIntrinsics() {}
    CV_WRAP ParacatadioptricIntrinsics(double rc_, double fc_, double sk_, double cx_, double cy_)
        : rc(rc_), fc(fc_), sk(sk_), cx(cx_), cy(cy_) {}
    CV_PROP_RW double rc = 1;  //!< square root of the aspect ratio, > 0
    CV_PROP_RW double fc = 1;  //!< focal length in pixels, > 0
    CV_PROP_RW double sk = 0;  //!< skew in pixels
    CV_PROP_RW double cx = 0;  //!< image centre, pixels
    CV_PROP_RW double cy = 0;
    //! H_c of eq. 5.
    CV_WRAP Matx33d matrix() const;
    /** @brief From an upper-triangular H (scaled so that H(2,2) = 1).
        @throws cv::Exception if H is not of the form of eq. 5 (zeros below the diagonal,
        positive diagonal, finite). */
    CV_WRAP static ParacatadioptricIntrinsics fromMatrix(const Matx33d& H);
    //! Throws cv::Exception (StsBadArg) naming the bad parameter.
    CV_WRAP void validate() const;
};

/** @brief The line-image of the plane with normal @p normal (camera frame): the conic
H_c^-T Omega_bar H_c^-1 of @cite Barreto2006 eq. 3-4, with Omega_bar = [-n_z 0 n_x; 0 -n_z n_y;
n_x n_y n_z] (eq. 3 divided by n_z, so that planes through the axis give their line pair). */
CV_EXPORTS_W Conic paracatadioptricLineImage(const ParacatadioptricIntrinsics& intrinsics,
                                             const Vec3d& normal);
/** @brief The plane normal of a line-image conic (inverse of paracatadioptricLineImage): read
from H_c^T Omega H_c (eq. 4); unit length, n_z >= 0, camera frame. */
CV_EXPORTS_W Vec3d paracatadioptricNormal(const ParacatadioptricIntrinsics& intrinsics,
                                          const Conic& conic);
/** @brief Projects a ray (camera frame) to a pixel by @cite Barreto2006 eq. 1-2.
@return false for the ray along -z, which the model sends to infinity, and for a zero or
non-finite ray. @throws cv::Exception for invalid intrinsics (validate()). */
CV_EXPORTS_W bool paracatadioptricProject(const ParacatadioptricIntrinsics& intrinsics,
                                          const Vec3d& ray, CV_OUT Point2d& pixel);
/** @brief Unit ray of a pixel: h^-1(H_c^-1 x) of @cite Barreto2006 eq. 25, camera frame.
    @throws cv::Exception for invalid intrinsics or a non-finite pixel. */
CV_EXPORTS_W Vec3d paracatadioptricBackProject(const ParacatadioptricIntrinsics& intrinsics,
                                               Point2d pixel);

//! Outcome of a paracatadioptric calibration.
enum ParacatadioptricCalibrationStatus {
    PARA_CALIB_OK = 0,
    PARA_CALIB_TOO_FEW_LINES = 1,          //!< fewer than 3 line-images
    PARA_CALIB_BAD_LINE = 2,               //!< a line with < 5 distinct points, or collinear
    PARA_CALIB_FIT_FAILED = 3,             //!< the conic fits failed (degenerate data)
    PARA_CALIB_CONSTRUCTION_FAILED = 4,    //!< Table 1 steps 2-6 failed (no centre, ...)
    PARA_CALIB_NOT_POSITIVE_DEFINITE = 5,  //!< the absolute-conic image is not definite
};
//! A one-line explanation of a ParacatadioptricCalibrationStatus.
CV_EXPORTS_W std::string paracatadioptricCalibrationStatusMessage(int status);

//! The result of ParacatadioptricCalibrator::calibrate().
struct CV_EXPORTS_W_SIMPLE ParacatadioptricCalibration {
    CV_PROP_RW ParacatadioptricIntrinsics intrinsics;
    CV_PROP_RW std::vector<Conic> conics;  //!< the estimated line-images, input order
    CV_PROP_RW Point2d imageCenter;        //!< step 3 of Table 1 (the meet of the mu_ij)
    CV_PROP_RW Conic absoluteConic;        //!< step 6 of Table 1, H_c^-T H_c^-1 up to scale
    CV_PROP_RW int iterations = 0;         //!< Levenberg-Marquardt iterations (0: closed form)
    CV_PROP_RW bool converged = true;      //!< false when the iterations were exhausted
    CV_PROP_RW double rmsDistance = 0;     //!< RMS orthogonal distance of the points, pixels
};

/** @brief Table 1 of @cite Barreto2006 on given line-image conics: pairwise intersections
(step 2), the image centre (3), polars (4), their intersections I_i, J_i (5), the absolute
conic through them (6) and its Cholesky factorisation (7).
@return a ParacatadioptricCalibrationStatus; @p intrinsics is written only on PARA_CALIB_OK.
*/
CV_EXPORTS int calibrateFromLineImages(const std::vector<Conic>& conics,
                                       ParacatadioptricIntrinsics* intrinsics,
                                       Point2d* imageCenter = 0, Conic* absoluteConic = 0);

/** @brief Calibrates a paracatadioptric camera from the points of K >= 3 line-images
@cite Barreto2006 §3.

The K conics are estimated jointly, under the conditions that make them the images of lines
(eq. 12-14, with the last row of eq. 10 re-derived: see doc/derivations/barreto-eq10.md), and
the calibration is then read by the geometric construction of Table 1.
- zeroSkew and a known aspectRatio: the eigen solution of eq. 19 (closed form for K = 3; for
  K > 3 Levenberg-Marquardt on eq. 20, started from the eigen solution).
- otherwise: Levenberg-Marquardt on eq. 17 started from AMS fits (§5.3) and from the skewless
  closed form (Params::closedFormStart); zeroSkew alone fixes s_k = 0, aspectRatio alone r_c.
The constraints are imposed exactly (the limit lambda -> infinity of eq. 17, 20) by
parameterising the set of admissible conics.
*/
class CV_EXPORTS_W ParacatadioptricCalibrator : public Algorithm {
  public:
    struct CV_EXPORTS_W_SIMPLE Params {
        CV_WRAP Params() {}
        CV_PROP_RW bool zeroSkew = false;     //!< s_k = 0 is known
        CV_PROP_RW double aspectRatio = 0;    //!< r_c^2 when known (> 0); 0: unknown
        CV_PROP_RW int maxIterations = 200;   //!< Levenberg-Marquardt iterations
        CV_PROP_RW double tolerance = 1e-12;  //!< relative cost decrease that stops
        /** General path: besides the AMS start of @cite Barreto2006 §5.3, also start from the
            skewless closed form (r_c = 1 or the known r_c) and keep the better admissible
            result. false reproduces the paper's single start (and its failure rate). */
        CV_PROP_RW bool closedFormStart = true;
        void read(const FileNode& fn);
        void write(FileStorage& fs) const;
    };

    /** @param params settings. @throws cv::Exception for a negative or non-finite aspect
        ratio, maxIterations < 1 or tolerance <= 0. */
    CV_WRAP static Ptr<ParacatadioptricCalibrator> create(const Params& params = Params());

    /** @brief Calibrates from the points of the line-images.
    @param lines one point set (std::vector<Point2d>, or Nx2 / 2-channel arrays) per line.
    @param[out] result the calibration, written only when the status is PARA_CALIB_OK.
    @return a ParacatadioptricCalibrationStatus.
    @throws cv::Exception for non-finite points or malformed arrays. */
    CV_WRAP virtual int calibrate(InputArrayOfArrays lines,
                                  CV_OUT ParacatadioptricCalibration& result) const = 0;

    CV_WRAP virtual Params getParams() const = 0;
    CV_WRAP virtual void setParams(const Params& params) = 0;
};

//! @}

}  // namespace omnilines
}  // namespace cv

#endif
