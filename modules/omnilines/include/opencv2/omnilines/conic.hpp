// SPDX-License-Identifier: Apache-2.0
// This file is part of the omnilines module (cv::omnilines).
#ifndef OPENCV_OMNILINES_CONIC_HPP
#define OPENCV_OMNILINES_CONIC_HPP

#include <opencv2/core.hpp>
#include <string>
#include <vector>

namespace cv {
namespace omnilines {

//! @addtogroup omnilines
//! @{

/** @brief A conic a x^2 + 2 b x y + c y^2 + 2 d x + 2 e y + f = 0 @cite Barreto2006 eq. 6-7.

The coefficient vector (a, b, c, d, e, f) is the point of P^5 of eq. 6; matrix() is the
symmetric 3x3 form [a b d; b c e; d e f], so that p^T C p = 0 for p = (x, y, 1). The factor 2
on b, d, e is the one of eq. 7; it differs from the (A, B, C, D, E, F) of cv::fitEllipse.
*/
class CV_EXPORTS_W_SIMPLE Conic {
  public:
    //! The zero conic (not a curve; isValid() is false).
    CV_WRAP Conic() : w_(0, 0, 0, 0, 0, 0) {}
    CV_WRAP Conic(double a, double b, double c, double d, double e, double f)
        : w_(a, b, c, d, e, f) {}
    //! From (a, b, c, d, e, f) in the order of eq. 6.
    CV_WRAP explicit Conic(const Vec6d& coefficients) : w_(coefficients) {}
    //! From a 3x3 matrix; the symmetric part is used.
    CV_WRAP static Conic fromMatrix(const Matx33d& m);
    /** @brief The ellipse of a rotated rectangle (OpenCV convention: size holds the full axis
        lengths, angle in degrees). */
    CV_WRAP static Conic fromRotatedRect(const RotatedRect& box);

    //! (a, b, c, d, e, f) in the order of eq. 6.
    CV_WRAP Vec6d coefficients() const { return w_; }
    CV_WRAP double a() const { return w_[0]; }
    CV_WRAP double b() const { return w_[1]; }
    CV_WRAP double c() const { return w_[2]; }
    CV_WRAP double d() const { return w_[3]; }
    CV_WRAP double e() const { return w_[4]; }
    CV_WRAP double f() const { return w_[5]; }
    //! The symmetric matrix [a b d; b c e; d e f] @cite Barreto2006 eq. 4.
    CV_WRAP Matx33d matrix() const;

    //! True when all coefficients are finite and not all zero.
    CV_WRAP bool isValid() const;
    //! The same conic scaled to a unit coefficient vector, first non-zero of (a, c, f) > 0.
    CV_WRAP Conic normalized() const;

    //! The algebraic distance of @cite Barreto2006 eq. 7 at a point.
    CV_WRAP double evaluate(Point2d p) const;
    //! Gradient (dF/dx, dF/dy) of evaluate().
    CV_WRAP Vec2d gradient(Point2d p) const;
    //! First-order (Sampson) distance |F| / |grad F| in the units of the points.
    CV_WRAP double sampsonDistance(Point2d p) const;
    /** @brief The orthogonal (Euclidean) distance from a point to the curve, by the roots of
        the quartic of the Lagrange conditions, polished by Newton's method.
        @return +infinity for a conic with no real points. */
    CV_WRAP double distance(Point2d p) const;
    //! The point of the curve closest to @p p; false for a conic with no real points.
    CV_WRAP bool closestPoint(Point2d p, CV_OUT Point2d& foot) const;

    //! The image of the conic under the point map x' = H x: H^-T C H^-1.
    CV_WRAP Conic transformed(const Matx33d& H) const;
    //! The polar line C x of a homogeneous point.
    CV_WRAP Vec3d polar(const Vec3d& point) const;

    //! True for a real, non-degenerate ellipse (circles included).
    CV_WRAP bool isEllipse() const;
    //! The centre of a central conic (ellipse or hyperbola); false for parabolas.
    CV_WRAP bool center(CV_OUT Point2d& centre) const;
    //! The ellipse as a rotated rectangle (full axis lengths); false if not an ellipse.
    CV_WRAP bool toRotatedRect(CV_OUT RotatedRect& box) const;
    //! @p n points of an ellipse, equally spaced in the parametric angle; empty otherwise.
    CV_WRAP std::vector<Point2d> sampleEllipse(int n) const;

  private:
    Vec6d w_;
};

/** @brief A homogeneous point with complex coordinates re + i im.

Conics meet lines and other conics in complex points (e.g. the images of the circular points
@cite Barreto2006 §3.1, §4.1); a real point has im = 0.
*/
struct CV_EXPORTS_W_SIMPLE ComplexPoint {
    CV_PROP_RW Vec3d re;
    CV_PROP_RW Vec3d im;
    //! True when the imaginary part is negligible against the real part (relative @p tol).
    CV_WRAP bool isReal(double tol = 1e-9) const;
    //! The affine point of a real, finite point; false at infinity or for a complex point.
    CV_WRAP bool toPoint(CV_OUT Point2d& p, double tol = 1e-9) const;
};

/** @brief The intersections of a line l (l^T x = 0) and a conic, real or complex.
@param[out] out cleared, then filled with the 0 or 2 intersection points (a tangent gives a
            double point twice); the line lying in a degenerate conic gives none.
@return the number of points.
*/
CV_EXPORTS int intersectLineConic(const Vec3d& line, const Conic& conic,
                                  std::vector<ComplexPoint>* out);

/** @brief The four intersections of two conics (real, complex and at infinity).

Through a degenerate member C1 + t C2 of the pencil, which splits into two (possibly complex)
lines; each line is then intersected with the better-conditioned conic, and every point is
polished by Newton's method on both equations.
@param[out] out cleared, then filled with the intersection points (4 for conics in general
            position, fewer when they share a component).
@return the number of points.
*/
CV_EXPORTS int intersectConics(const Conic& c1, const Conic& c2, std::vector<ComplexPoint>* out);

/** @brief The polar line C x of the homogeneous point @p point with respect to @p conic.
    @throws cv::Exception (StsBadArg) for an invalid conic or a non-finite or zero point. */
CV_EXPORTS_W Vec3d polarLine(const Conic& conic, const Vec3d& point);

/** @brief The least-squares conic through points that may be complex.

A complex point X gives the two real equations Re(X^T C X) = 0 and Im(X^T C X) = 0 (its
conjugate gives the same two), a real point one. Used for the absolute-conic image of
@cite Barreto2006 Table 1 step 6. The points are conditioned (Hartley) before solving.
@param points at least 5 equations' worth (e.g. 3 complex points).
@param[out] conic the conic (unit coefficient vector).
@return true on success; false for too few or degenerate points.
*/
CV_EXPORTS bool conicThroughPoints(const std::vector<ComplexPoint>& points, Conic* conic);

//! The standard fitters compared in @cite Barreto2006 §2.2.
enum ConicFitMethod {
    CONIC_FIT_LMS = 0,    //!< normal least squares: min |A w|, |w| = 1 (eq. 9)
    CONIC_FIT_AMS = 1,    //!< Taubin's approximate mean square @cite Taubin1991
    CONIC_FIT_FF = 2,     //!< Fitzgibbon's direct ellipse fit @cite Fitzgibbon1999 (Halir-Flusser)
    CONIC_FIT_GRAD = 3,   //!< gradient-weighted (Sampson) least squares, Levenberg-Marquardt
    CONIC_FIT_ORTHO = 4,  //!< orthogonal-distance least squares, Levenberg-Marquardt
};

//! Outcome of fitConic().
enum ConicFitStatus {
    CONIC_FIT_OK = 0,
    CONIC_FIT_TOO_FEW_POINTS = 1,  //!< fewer than 5 distinct finite points
    CONIC_FIT_DEGENERATE = 2,      //!< collinear points or no unique solution
    CONIC_FIT_NO_ELLIPSE = 3,      //!< FF found no ellipse (ORTHO: no ellipse to start from)
    CONIC_FIT_NOT_CONVERGED = 4,   //!< iterations exhausted; conic holds the best iterate
};

//! Options of the iterative fitters (GRAD, ORTHO).
struct CV_EXPORTS_W_SIMPLE ConicFitOptions {
    CV_WRAP ConicFitOptions() {}
    CV_PROP_RW int maxIterations = 100;   //!< Levenberg-Marquardt iterations
    CV_PROP_RW double tolerance = 1e-10;  //!< relative decrease of the cost that stops
};

/** @brief Fits a conic to 2D points with one of the methods of @cite Barreto2006 §2.2.

Every method conditions the data first (centroid to the origin, mean distance sqrt(2),
@cite Hartley1997) and maps the result back. GRAD starts from AMS; ORTHO from GRAD (or from FF
when GRAD gives no ellipse).
@param points Nx2 or 1xN 2-channel, CV_32F or CV_64F, or std::vector<Point2d/Point2f>.
@param method a ConicFitMethod.
@param[out] conic the fitted conic, unit coefficient vector; untouched unless the status is
            CONIC_FIT_OK or CONIC_FIT_NOT_CONVERGED.
@return a ConicFitStatus.
@throws cv::Exception for an unknown method, a malformed array or non-finite points.
*/
CV_EXPORTS_W int fitConic(InputArray points, int method, CV_OUT Conic& conic,
                          const ConicFitOptions& options = ConicFitOptions());

//! Command-line name of a method: lms, ams, ff, grad, ortho.
CV_EXPORTS_W std::string conicFitMethodName(int method);
//! Inverse of conicFitMethodName(); throws cv::Exception (StsBadArg) listing the names.
CV_EXPORTS_W int conicFitMethodFromName(const std::string& name);
//! A one-line explanation of a ConicFitStatus.
CV_EXPORTS_W std::string conicFitStatusMessage(int status);

//! @}

}  // namespace omnilines
}  // namespace cv

#endif
