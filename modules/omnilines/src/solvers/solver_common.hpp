// SPDX-License-Identifier: Apache-2.0
// Shared pieces of the minimal solvers of [BC §4]: input preparation (mirror sign, scaling),
// the admissibility test of a candidate r_vl, the fast two-ray normal of [BC eq 12], and a
// bracketing root finder. Everything here works on a fixed number of stack values: the solvers
// are called thousands of times per image and must not allocate.
//
// Working frame. Every solver maps its input to "mirrored, scaled" coordinates:
//   x~ = x / s,  y~ = m y / s  (m = mirror sign of the model, [BC eq 2]),  rho = r / s,
// with s = the largest radius of the sample. In that frame every model is dioptric
// (d = n_x x~ + n_y y~ - n_z alpha~(rho)) and alpha is homogeneous of degree one in
// (r, r_vl, f), so the solvers find R~ = r_vl / s (and f~ = f / s) and the normal n is the same
// as in the camera frame. Gradients get the same mirror, g~ = (g_x, m g_y) / |g|.
#ifndef OMNILINES_SRC_SOLVER_COMMON_HPP
#define OMNILINES_SRC_SOLVER_COMMON_HPP

#include <algorithm>
#include <cmath>
#include <opencv2/omnilines/minimal_solvers.hpp>
#include <vector>

#include "models/camera_models.hpp"

namespace cv {
namespace omnilines {
namespace solvers {

//! Largest r_vl a solver returns, as a multiple of the largest sample radius. Beyond it the
//! line-image is indistinguishable from a straight line (the perspective limit, [BC Table 3(a)])
//! and r_vl is noise.
constexpr double kMaxRvlOverRadius = 1e4;
//! Two sample points closer than this (relative to the largest radius) are coincident.
constexpr double kCoincidentTolerance = 1e-9;
//! The cofactors l_i of [BC eq 13] all below this (relative): the points are collinear with
//! the principal point, i.e. on a radial line-image, which carries no calibration.
constexpr double kRadialTolerance = 1e-12;

//! One sample point in the mirrored, scaled working frame.
struct WorkPoint {
    double x, y, rho;
};

//! One sample gradient in the working frame (unit length), with c = x~ g~_y - y~ g~_x and
//! c / rho (0 at the principal point, where it is undefined and multiplies nothing useful).
struct WorkGradient {
    double gx, gy, c, cOverRho;
};

//! Mirror sign of a model id (para and hyper mirror the azimuth, [BC eq 2]).
inline int mirrorSignOf(int model) {
    return models::modelOps(model).mirrorSign;
}

/** Throws StsBadArg (naming @p who) for perspective, an unknown model id, or a hyper model
    without a finite focal f > 0. */
void requireSolvableModel(int model, double hyperFocal, const char* who);

/** Validates @p count points (finite, pairwise distinct, not all at the principal point) and
    maps them to the working frame. @return false for degenerate input. */
bool prepareWorkPoints(const Point2d* centred, int count, int mirrorSign, WorkPoint* work,
                       double* scale);
//! The same for the first @p count entries of a vector (false if it is shorter).
inline bool prepareWorkPoints(const std::vector<Point2d>& centred, int count, int mirrorSign,
                              WorkPoint* work, double* scale) {
    return static_cast<int>(centred.size()) >= count &&
           prepareWorkPoints(centred.data(), count, mirrorSign, work, scale);
}

/** Validates @p count gradients (finite, non-zero) and maps them to the working frame of the
    points @p work. @return false for degenerate input. */
bool prepareWorkGradients(const std::vector<Vec2d>& gradients, int count, int mirrorSign,
                          const WorkPoint* work, WorkGradient* out);

//! The cofactors l_1, l_2, l_3 of [BC eq 13]; false if all vanish (radial line-image).
bool threePointCofactors(const WorkPoint* p, double l[3]);

/** True when every sample radius is inside the domain of @p model for R~ = @p rvl (scaled):
    below the model's maxRadius (orthographic rho <= R~, equisolid rho < sqrt(2) R~,
    equiangular rho < 2 R~; the other models image every radius). */
bool insideDomain(int model, double rvl, const WorkPoint* p, int count);

//! insideDomain() and 0 < R~ <= kMaxRvlOverRadius (false for NaN).
inline bool rvlAdmissible(int model, double rvl, const WorkPoint* p, int count) {
    return rvl > 0 && rvl <= kMaxRvlOverRadius && insideDomain(model, rvl, p, count);
}

/** The unit normal of the plane through the rays of work points @p a and @p b for R~ = @p rvl
    and f~ = @p focal [BC eq 12]: the cross product of the rows (x~, y~, -alpha~(rho)), each
    scaled to unit length (they are then the unit rays). Sign: n_z >= 0.
    @return false when the rays are (numerically) parallel or alpha is not finite. */
bool normalFromTwoWorkPoints(int model, double rvl, double focal, const WorkPoint& a,
                             const WorkPoint& b, Vec3d* normal);

/** [BC eq 11] for three points with an exact r_vl: the rows have rank two, the null vector is
    the largest of the three pairwise cross products (the best conditioned pair). */
bool normalFromThreeWorkPoints(int model, double rvl, double focal, const WorkPoint* p,
                               Vec3d* normal);

//! Unit normal with the sign convention of the solvers (n_z >= 0, then n_y >= 0, n_x >= 0).
bool canonicalUnitNormal(double nx, double ny, double nz, Vec3d* normal);

/** Appends a candidate (r_vl in pixels = R~ * scale) if it is admissible and its normal is
    well defined; the normal comes from the three-point null space when @p count == 3, from the
    first two points otherwise. @return 1 if appended, 0 otherwise. */
int pushThreePointCandidate(int model, double rvlScaled, double focalScaled, double scale,
                            const WorkPoint* p, std::vector<LineImageCandidate>* out);

/** The search for a pair of close equiangular roots between two scan samples of one sign
    (solver_three_points.cpp): the golden section (always, in the library) or NLopt's BOBYQA,
    for bench/bench_equiangular_pairs.cpp, which measures the two. Process-wide. */
enum HiddenPairSearch { HIDDEN_PAIR_GOLDEN = 0, HIDDEN_PAIR_NLOPT = 1 };
void setHiddenPairSearch(HiddenPairSearch search);

/** Brent's method for a root of @p f in [a, b] with f(a) = fa, f(b) = fb of opposite signs:
    inverse quadratic interpolation and secant steps, falling back to bisection whenever they
    leave the bracket or converge slowly. Converges to machine precision (relative to |b - a|
    and the root).

    Why not a dependency's: neither has a bracketed scalar root finder. NLopt only minimises:
    [BC §4.1]'s own way, BOBYQA on G^2 from [BC eq 14], is solveThreePointsEquiangularNlopt(),
    kept as the reference. Measured (doc/derivations/equiangular-three-point.md, the test
    "equiangular: bracketing agrees with the NLopt search from [BC eq 14]", and
    `build/bench/bench_solvers`, doc/solvers.md "Speed"): it finds the same root as this
    bracketing on 3600 samples whenever a root exists, but returns at most one where about 5 %
    of the triples have two admissible roots, allocates 7 times a call and is 3.7 times slower
    (103 k against 386 k calls/s in doc/solvers.md; 48 k against 208 k in a rerun on a loaded
    machine), in the RANSAC's inner loop. Eigen's HybridNonLinearSolver
    (unsupported, MINPACK's hybrd) solves n-dimensional systems from a start point and may leave
    the bracket; it was not measured here. */
template <class F>
double brentRoot(F&& f, double a, double b, double fa, double fb) {
    if (fa == 0) return a;
    if (fb == 0) return b;
    double c = a, fc = fa, d = b - a, e = d;
    for (int iter = 0; iter < 200; ++iter) {
        if ((fb > 0) == (fc > 0)) {  // keep the root between b and c
            c = a;
            fc = fa;
            d = e = b - a;
        }
        if (std::abs(fc) < std::abs(fb)) {  // b is the best estimate
            a = b;
            b = c;
            c = a;
            fa = fb;
            fb = fc;
            fc = fa;
        }
        const double tol = 4e-16 * std::abs(b) + 1e-300;
        const double m = 0.5 * (c - b);
        if (std::abs(m) <= tol || fb == 0) return b;
        if (std::abs(e) >= tol && std::abs(fa) > std::abs(fb)) {
            double p, q;
            const double s = fb / fa;
            if (a == c) {  // secant
                p = 2 * m * s;
                q = 1 - s;
            } else {  // inverse quadratic interpolation
                const double qq = fa / fc, r = fb / fc;
                p = s * (2 * m * qq * (qq - r) - (b - a) * (r - 1));
                q = (qq - 1) * (r - 1) * (s - 1);
            }
            if (p > 0)
                q = -q;
            else
                p = -p;
            if (2 * p < std::min(3 * m * q - std::abs(tol * q), std::abs(e * q))) {
                e = d;
                d = p / q;
            } else {
                d = m;
                e = m;
            }
        } else {
            d = m;
            e = m;
        }
        a = b;
        fa = fb;
        b += std::abs(d) > tol ? d : (m > 0 ? tol : -tol);
        fb = f(b);
    }
    return b;
}

}  // namespace solvers
}  // namespace omnilines
}  // namespace cv

#endif
