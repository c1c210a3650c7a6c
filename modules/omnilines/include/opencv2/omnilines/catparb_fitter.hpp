// SPDX-License-Identifier: Apache-2.0
// This file is part of the omnilines module (cv::omnilines).
#ifndef OPENCV_OMNILINES_CATPARB_FITTER_HPP
#define OPENCV_OMNILINES_CATPARB_FITTER_HPP

#include <opencv2/core.hpp>
#include <opencv2/omnilines/conic.hpp>
#include <opencv2/omnilines/paracatadioptric_calibrator.hpp>

namespace cv {
namespace omnilines {

//! @addtogroup omnilines
//! @{

//! The single-line fitters of @cite Barreto2006 §4 and §5.4.
enum CatParbMethod {
    CATPARB_EIGEN = 0,  //!< CATPARB: least squares in the null space of Upsilon (eq. 21-24)
    CATPARB_DLE = 1,    //!< DLE: perspective rectification, then least squares (eq. 25-26)
};

/** @brief The constraints of Proposition 1 @cite Barreto2006 §4.1 as a real 3x6 matrix: a conic
w (eq. 6) is a paracatadioptric line-image of the calibration iff Upsilon w = 0.

With h1, h2, h3 the columns of H_c, I = H_c (1, i, 0) = h1 + i h2 and G, H = H_c (1, 0, -+i)
= h1 -+ i h3; the rows are Re(I^T W I), Im(I^T W I) / 2 and G^T W H (the bilinear form; the
third row of eq. 22 as printed is not, see doc/derivations/barreto-eq22.md), each as a row in w:
  m(h1) - m(h2),  b(h1, h2),  m(h1) + m(h3),
with b(u, v) = (u0 v0, u0 v1 + u1 v0, u1 v1, u0 v2 + u2 v0, u1 v2 + u2 v1, u2 v2), m(u) = b(u, u).
*/
CV_EXPORTS_W Matx<double, 3, 6> catparbConstraintMatrix(
    const ParacatadioptricIntrinsics& intrinsics);

/** @brief Fits the line-image of one 3D line in a calibrated paracatadioptric image
@cite Barreto2006 §4.2.

CATPARB minimises the algebraic distance (eq. 9) over the conics in the null space of Upsilon
(eq. 22-24), an eigenproblem of size 3; DLE back-projects the points to the perspective plane
z = 1 (eq. 25), fits the plane normal by least squares (eq. 26) and maps it back (eq. 3-4).
Both condition the data (Hartley).
*/
class CV_EXPORTS_W CatParbFitter : public Algorithm {
  public:
    struct CV_EXPORTS_W_SIMPLE Params {
        CV_WRAP Params() {}
        CV_PROP_RW int method = CATPARB_EIGEN;             //!< a CatParbMethod
        CV_PROP_RW ParacatadioptricIntrinsics intrinsics;  //!< the calibration H_c
        void read(const FileNode& fn);
        void write(FileStorage& fs) const;
    };

    //! @throws cv::Exception for an unknown method or invalid intrinsics.
    CV_WRAP static Ptr<CatParbFitter> create(const Params& params = Params());

    /** @brief Fits one line-image.
    @param points the image points (>= 2 distinct for CATPARB and DLE: a line-image has 2 DOF).
    @param[out] conic the line-image (unit coefficient vector, eq. 6).
    @param[out] normal the plane normal, camera frame (see ParacatadioptricIntrinsics), n_z >= 0.
    @return a ConicFitStatus (CONIC_FIT_TOO_FEW_POINTS, CONIC_FIT_DEGENERATE: outputs untouched).
    @throws cv::Exception for non-finite points. */
    CV_WRAP virtual int fit(InputArray points, CV_OUT Conic& conic, CV_OUT Vec3d& normal) const = 0;

    CV_WRAP virtual Params getParams() const = 0;
    CV_WRAP virtual void setParams(const Params& params) = 0;
};

//! @}

}  // namespace omnilines
}  // namespace cv

#endif
