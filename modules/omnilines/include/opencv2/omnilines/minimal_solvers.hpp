// SPDX-License-Identifier: Apache-2.0
// This file is part of the omnilines module (cv::omnilines).
#ifndef OPENCV_OMNILINES_MINIMAL_SOLVERS_HPP
#define OPENCV_OMNILINES_MINIMAL_SOLVERS_HPP

#include <opencv2/omnilines/camera_model.hpp>
#include <vector>

namespace cv {
namespace omnilines {

//! @addtogroup omnilines
//! @{

/** @defgroup omnilines_solvers Minimal solvers for r_vl and line-images
@ingroup omnilines

Minimal solvers of @cite BermudezCameo2015 §4, PoseLib style: one free function per solver,
inputs by const reference, solutions appended to an output vector (never cleared by the
per-solver functions), the number of solutions returned. The two dispatchers
solveLineImageThreePoints() and solveLineImageTwoPointsGradients() pick the solver of a model and
clear their output first.

Input conventions shared by every solver:
- points are centred pixel coordinates (u - u0, v - v0) in image axes; the mirror sign of the
  catadioptric models (para, hyper, [BC eq 2]) is applied inside;
- gradients are image intensity gradients (d/du, d/dv) at those points, any length and sign;
- only the first 3 (or 2) entries are used.

Every solution is admissible: r_vl finite, 0 < r_vl <= 1e4 * (largest sample radius) (beyond
that the curve is a straight line to double precision, the perspective limit of [BC Table
3(a)]), every sample point inside the model's domain (orthographic r <= r_vl, equisolid
r < sqrt(2) r_vl, equiangular r < 2 r_vl), and a finite unit normal with n_z >= 0. Degenerate
input (non-finite values, coincident points, points collinear with the principal point, zero
gradients, samples that only fit a straight line) gives zero solutions, never NaN.

All solvers are pure functions of their arguments: safe to call from several threads at once.

Exactness: the three-point solvers, the one-point calibrated normal, the hyper focal from three
gradients and the second-order solver on para and stereographic (whose alpha is quadratic) are
exact on noise-free data. The first-order solver and the second-order solver on the other models
approximate alpha(r) and are biased (doc/solvers.md measures by how much).
*/
//! @{

//! One solution of a minimal solver: the calibration r_vl and the plane normal it implies.
struct CV_EXPORTS_W_SIMPLE LineImageCandidate {
    CV_PROP_RW double rvl = 0;  //!< radius of the vanishing-line image, pixels, > 0
    CV_PROP_RW Vec3d normal;    //!< unit plane normal, camera frame of CameraModel
};

//! The minimal solvers the detector can use @cite BermudezCameo2015 §4.
enum MinimalSolverType {
    SOLVER_3PT = 0,        //!< three locations, [BC §4.1, eq 13, Table 3]
    SOLVER_2PT_FIRST = 1,  //!< two locations + gradients, first order [BC eq 26-28]
    SOLVER_2PT_SECOND = 2  //!< two locations + gradients, second order [BC eq 29-33]
};

/** @brief r_vl and the line-image from three points of one line-image @cite BermudezCameo2015 §4.1.

Dispatches to solveThreePointsPara(), solveThreePointsHyper(), solveThreePointsEquiangular(),
solveThreePointsStereographic(), solveThreePointsOrthographic() or solveThreePointsEquisolid().

@param model a CameraModelType (not perspective: its line-images carry no calibration).
@param hyperFocal the focal f of @cite BermudezCameo2015 Table 2, for MODEL_HYPER only.
@param centred the points as centred pixel coordinates (u - u0, v - v0), image axes (the
       mirror sign of catadioptric models is applied inside); the first three are used.
@param[out] out cleared, then filled with every real, admissible solution (r_vl > 0, all three
       points inside the model's domain), each with its normal from @cite BermudezCameo2015 eq. 11.
@return the number of solutions; 0 for degenerate input (fewer than 3 points, non-finite
       values, coincident points, points collinear with the principal point).
@throws cv::Exception (StsBadArg) for perspective or an unknown model or a hyper focal that is
       not finite and > 0; (StsNullPtr) for a null @p out.
*/
CV_EXPORTS int solveLineImageThreePoints(int model, double hyperFocal,
                                         const std::vector<Point2d>& centred,
                                         std::vector<LineImageCandidate>* out);

/** @brief r_vl and the line-image from two points and their image gradients
@cite BermudezCameo2015 §4.3.

Order 1 (solveTwoPointsFirstOrder()): alpha(r) ~ K1 (r - r_vl) [BC eq 26], solved by the
least-squares null vector of the 4x4 system [BC eq 27-28]; the r_vl it gives is model free.
Order 2 (solveTwoPointsSecondOrder()): alpha(r) ~ K1 (r - r_vl) + K2 (r - r_vl)^2 / (2 r_vl)
[BC eq 29-30] with K1, K2 of [BC Table 5]: the system [BC eq 31] (para, stereographic, equisolid,
hyper with a 1-D solve on K(r_vl)), [BC eq 32] for equiangular, the expansion about r = 0
[BC eq 33] for orthographic. The normal of every solution is the exact two-point normal for the
estimated r_vl [BC eq 12] (NORMAL_THROUGH_POINTS, as [BC §5] does): the line-image passes through
both points.

Both orders approximate alpha and are biased where the points are far from the vanishing-line
circle (doc/solvers.md; exact only for para and stereographic at order 2). Measured on
noise-free samples over fields of view of 150-220 deg, the equisolid order-2 expansion is poor
(K2 = 6): solveTwoPointsSecondOrderEquiangular() applied to equisolid points is more accurate.

@param model a CameraModelType; @param hyperFocal for MODEL_HYPER.
@param order 1 for the first-order (linear) approximation of alpha about r_vl (eq. 28, with the
       model's K1), 2 for the second-order one (eq. 31; eq. 32 for equiangular; eq. 33 about r = 0
       for orthographic).
@param centred two points, centred pixel coordinates as in solveLineImageThreePoints().
@param gradients intensity gradients at those points (any length and sign).
@param[out] out cleared, then filled with the admissible solutions (at most one).
@return the number of solutions; 0 for degenerate input (zero gradients, coincident points,
       radial line-images, samples that fit a straight line (gradients parallel to each other and
       normal to the chord), non-finite values).
@throws cv::Exception (StsBadArg) for perspective or an unknown model, an order other than 1 or
       2, or a hyper focal that is not finite and > 0; (StsNullPtr) for a null @p out.
*/
CV_EXPORTS int solveLineImageTwoPointsGradients(int model, double hyperFocal, int order,
                                                const std::vector<Point2d>& centred,
                                                const std::vector<Vec2d>& gradients,
                                                std::vector<LineImageCandidate>* out);

// ---- Location-based solvers, three points [BC §4.1] -------------------------------------------

/** @brief Paracatadioptric: r_vl^2 = sum l_i r_i^2 / sum l_i [BC Table 3(b)], l_i of [BC eq 13].
Closed form, at most one solution. Appends to @p out; @return the number appended. */
CV_EXPORTS int solveThreePointsPara(const std::vector<Point2d>& centred,
                                    std::vector<LineImageCandidate>* out);

//! @brief Stereographic fisheye: the closed form of [BC Table 3(e)] (same as para, unmirrored).
CV_EXPORTS int solveThreePointsStereographic(const std::vector<Point2d>& centred,
                                             std::vector<LineImageCandidate>* out);

/** @brief Hypercatadioptric with a known focal f: sqrt(r_vl^2 + f^2) = sum l_i sqrt(r_i^2 + f^2)
/ sum l_i [BC Table 3(c)], equivalently cos(chi) = f / sqrt(r_vl^2 + f^2) [BC eq 20].
Closed form, at most one solution. @throws cv::Exception if @p hyperFocal is not finite > 0. */
CV_EXPORTS int solveThreePointsHyper(double hyperFocal, const std::vector<Point2d>& centred,
                                     std::vector<LineImageCandidate>* out);

/** @brief Orthographic fisheye: sum l_i sqrt(r_vl^2 - r_i^2) = 0 [BC Table 3(f)], squared to
the biquadratic c1 r_vl^4 + 2 c2 r_vl^2 + c3 = 0 [BC eq 15-18] (eq. 17 with the sign corrected,
doc/derivations/orthographic-three-point.md); roots of the wrong sign pattern are rejected on the
unsquared equation. At most two solutions. */
CV_EXPORTS int solveThreePointsOrthographic(const std::vector<Point2d>& centred,
                                            std::vector<LineImageCandidate>* out);

/** @brief Equisolid fisheye: sum l_i (r_i^2 - r_vl^2) / sqrt(2 r_vl^2 - r_i^2) = 0
[BC Table 3(g)], squared to a degree-8 polynomial in r_vl^2 [BC eq 19, Appendix C] (re-derived:
doc/derivations/equisolid-three-point.md); all its real roots with r_vl > r_max / sqrt(2) are
found and checked on the unsquared equation. */
CV_EXPORTS int solveThreePointsEquisolid(const std::vector<Point2d>& centred,
                                         std::vector<LineImageCandidate>* out);

/** @brief Equiangular fisheye: sum l_i r_i cot(pi r_i / (2 r_vl)) = 0 [BC Table 3(d)], every root
with r_vl > r_max / 2: a pole-free rescaling of the equation is scanned over the whole admissible
interval and each sign change refined by Brent's method; pairs of close roots between two scan
samples are found by minimising the residual where it dips. At most three roots exist
(doc/derivations/equiangular-three-point.md). No allocation. */
CV_EXPORTS int solveThreePointsEquiangular(const std::vector<Point2d>& centred,
                                           std::vector<LineImageCandidate>* out);

/** @brief Equiangular fisheye as [BC §4.1] describes it: NLopt (BOBYQA) minimisation of the
squared residual of [BC Table 3(d)] from the linear estimate [BC eq 14]. Finds at most one root
and allocates; kept as the reference for solveThreePointsEquiangular(), which the detector uses.*/
CV_EXPORTS int solveThreePointsEquiangularNlopt(const std::vector<Point2d>& centred,
                                                std::vector<LineImageCandidate>* out);

// ---- Gradient-based solvers [BC §4.2-4.3, Appendix B] -----------------------------------------

/** @brief Where the two-point solvers take the normal of a solution from.

The approximate solvers (first and second order) estimate r_vl and n together, but n read off the
null vector carries the approximation error of alpha. [BC §5] recomputes n from the two points
and the estimated r_vl with the exact model [BC eq 11-12]; measured on noise-free data this
halves the normal error (doc/solvers.md), so it is the default and what the dispatcher uses. */
enum TwoPointNormal {
    NORMAL_THROUGH_POINTS = 0,  //!< exact two-point normal for the estimated r_vl [BC eq 12]
    NORMAL_FROM_SYSTEM = 1      //!< read off the null vector m (eq. 28, 31, 32, 33)
};

/** @brief The normal from one point and its gradient with a known calibration [BC eq 24-25].
@param camera the calibrated camera (its principal point is not used: @p centred is centred).
@param centred the point, centred pixel coordinates, image axes.
@param gradient the intensity gradient at the point.
@param[out] normal the unit normal (n_z >= 0).
@return 1, or 0 for a zero or non-finite gradient, a point outside the domain, or a degenerate
       pair (gradient along the radial direction at the principal point). */
CV_EXPORTS int solveOnePointGradientNormal(const CameraModel& camera, Point2d centred,
                                           Vec2d gradient, Vec3d* normal);

/** @brief The model-free first-order r_vl [BC eq 27]: the null vector m of the 4x4 system with
rows (x, s y, -r, 1) and (-g_y, s g_x, (x g_y - y g_x) / r, 0) is
lambda (n_x, n_y, n_z K1, n_z K1 r_vl), so r_vl = m4 / m3 whatever the model (the "m3 / m4" of
the text inverts the ratio; doc/derivations/two-point-gradient-solvers.md).
@param mirrorSign -1 for catadioptric cameras, +1 for dioptric ones.
@param[out] rvl the estimate. @return 1, or 0 for degenerate or non-admissible input. */
CV_EXPORTS int solveTwoPointsFirstOrderRvl(int mirrorSign, const std::vector<Point2d>& centred,
                                           const std::vector<Vec2d>& gradients, double* rvl);

/** @brief First-order two-point solver with the model known [BC eq 28]: r_vl from
solveTwoPointsFirstOrderRvl(); with NORMAL_FROM_SYSTEM n = (m1, m2, m3 / K1), K1 of [BC Table 5]
(hyper: K1 = cos(chi) = f / sqrt(r_vl^2 + f^2) at the estimated r_vl). Orthographic (K1
infinite) always takes the exact two-point normal. Appends at most one solution.
@param normal a TwoPointNormal. */
CV_EXPORTS int solveTwoPointsFirstOrder(int model, double hyperFocal,
                                        const std::vector<Point2d>& centred,
                                        const std::vector<Vec2d>& gradients,
                                        std::vector<LineImageCandidate>* out,
                                        int normal = NORMAL_THROUGH_POINTS);

/** @brief Second-order two-point solver [BC eq 29-31]: the null vector of the 4x5 system with
rows (x, s y, -(K1 - K2) r, K1 - K2/2, -K2 r^2 / 2) and
(-g_y, s g_x, (K1 - K2) c / r, 0, K2 c), c = x g_y - y g_x, is
m = lambda (n_x R, n_y R, n_z R, n_z R^2, n_z) (re-derived:
doc/derivations/two-point-gradient-solvers.md). Para, stereographic and equisolid use their
constant K1, K2; hyper (K1 = cos chi, K2 = cos^3 chi depend on r_vl) iterates r_vl -> K(r_vl) ->
r_vl to a fixed point from the first-order estimate. Equiangular goes to
solveTwoPointsSecondOrderEquiangular() (K1 - K2/2 = 0 empties a column), orthographic to
solveTwoPointsSecondOrderOrthographic(). Exact for para and stereographic. Appends at most one. */
CV_EXPORTS int solveTwoPointsSecondOrder(int model, double hyperFocal,
                                         const std::vector<Point2d>& centred,
                                         const std::vector<Vec2d>& gradients,
                                         std::vector<LineImageCandidate>* out,
                                         int normal = NORMAL_THROUGH_POINTS);

/** @brief Equiangular second order [BC eq 32]: K1 = pi/2, K2 = pi, the 4x4 system with rows
(x, y, pi r / 2, -pi r^2 / 2), (-g_y, g_x, -pi c / (2 r), pi c) and
m = lambda (n_x R, n_y R, n_z R, n_z), solved in least squares; r_vl = m3 / m4. */
CV_EXPORTS int solveTwoPointsSecondOrderEquiangular(const std::vector<Point2d>& centred,
                                                    const std::vector<Vec2d>& gradients,
                                                    std::vector<LineImageCandidate>* out,
                                                    int normal = NORMAL_THROUGH_POINTS);

/** @brief Orthographic second order about r = 0 [BC eq 33]: alpha ~ -R + r^2 / (2R), rows
(x, y, 1, -r^2 / 2), (-g_y, g_x, 0, c), m = lambda (n_x R, n_y R, n_z R^2, n_z) in least squares;
r_vl = sqrt(m3 / m4). */
CV_EXPORTS int solveTwoPointsSecondOrderOrthographic(const std::vector<Point2d>& centred,
                                                     const std::vector<Vec2d>& gradients,
                                                     std::vector<LineImageCandidate>* out,
                                                     int normal = NORMAL_THROUGH_POINTS);

/** @brief The hypercatadioptric focal f from three points and their gradients
@cite BermudezCameo2015 Appendix B: sum w_i / sqrt(r_i^2 + f^2) = 0 [BC eq 41-45], squared to a
quartic in f^2 [BC eq 46] (eq. 47-51 re-derived: doc/derivations/hyper-focal-three-gradients.md),
roots of the wrong sign pattern rejected. Follow with solveThreePointsHyper() for r_vl and n.
@param[out] focals appended with every admissible f (0 < f <= 1e4 r_max).
@return the number appended (at most 4). */
CV_EXPORTS int solveHyperFocalThreePointsGradients(const std::vector<Point2d>& centred,
                                                   const std::vector<Vec2d>& gradients,
                                                   std::vector<double>* focals);

/** @brief The normal of the line-image through two points for a known r_vl [BC eq 12], without
allocation (LineImage::normalFromPixels() is the general SVD version).
@param model a CameraModelType other than perspective; @param rvl > 0; @param hyperFocal for hyper.
@param[out] normal unit, n_z >= 0. @return false if a point is outside the domain or the rays are
parallel. */
CV_EXPORTS bool lineImageNormalFromTwoPoints(int model, double rvl, double hyperFocal, Point2d a,
                                             Point2d b, Vec3d* normal);

//! @}
//! @}

}  // namespace omnilines
}  // namespace cv

#endif
