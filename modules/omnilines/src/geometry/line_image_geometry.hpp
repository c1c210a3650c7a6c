// SPDX-License-Identifier: Apache-2.0
// The line-image geometry kernel [BC §3, eq 10-11, 21-22]: a camera model evaluated at many
// r_vl (ModelEval), the rays of image points at a given r_vl, the distance of a point to a
// line-image, the normal of the plane through a set of rays and r_vl fitted to one line-image.
// Used by every stage of LineImageDetector, by model selection, the detection score, the
// principal-point refinement and the multi-image calibration.
//
// The distance. d = n . (x, s y, -alpha(r)) is the algebraic distance of [BC eq 10];
// e = d / |grad d| with grad d of [BC eq 21-22] is the first-order geometric distance, in
// pixels. e is the canonical distance of the library: every threshold (thresholdPx, tauPx),
// every robust loss (robustScalePx) and every score is on e. It is the distance to the curve to
// first order near it (where inliers are), costs one alpha evaluation per point, has analytic
// derivatives in n, r_vl and the principal point, and is what [BC] fits with; the exact
// point-to-curve distance would need a 1-D search per point. Its evaluators, all of the same
// formula:
//  * residualAndGradient(): the reference, signed, from a centred point, with de/dn and de/dR
//    (pinned by a finite-difference test); residualWithPointGradient() adds de/d(principal point);
//  * approximateDistance(): |e| from precomputed rays (computeRays()), for the inner loops;
//  * residualStructure() uses the signed e of the same rays.
// LineImage::approximateDistance() (public API) is the same e through a CameraModel.
#ifndef OMNILINES_SRC_LINE_IMAGE_GEOMETRY_HPP
#define OMNILINES_SRC_LINE_IMAGE_GEOMETRY_HPP

#include <cmath>
#include <functional>
#include <limits>
#include <opencv2/core.hpp>
#include <vector>

#include "models/camera_models.hpp"
#include "models/radial_distortion.hpp"

namespace cv {
namespace omnilines {
namespace detection {

//! Elevations (angle from the axis) beyond this are never fitted (ModelEval::maxFitRadius()).
const double kMaxFitElevation = 140 * models::kPi / 180;

/** A camera described by its model functions, for fast evaluation at many r_vl; with a radial
    distortion (models/radial_distortion.hpp) every evaluator below takes the distorted alpha_d
    of doc/derivations/radial-distortion.md, and without one (the default) the ideal model's
    own functions, unchanged. */
struct ModelEval {
    const models::ModelOps* ops = nullptr;
    int type = 0;
    double hyperFocal = 0;
    int sign = 1;  //!< mirror sign s
    models::RadialDistortion distortion;

    ModelEval() {}
    ModelEval(int modelType, double f,
              const models::RadialDistortion& radial = models::RadialDistortion());
    models::ModelParams params(double R) const { return models::ModelParams{R, hyperFocal}; }
    //! The largest radius inside the domain for r_vl = R (infinity where unbounded).
    double maxRadius(double R) const;
    /** The largest radius a fit may use at r_vl = R: the image of kMaxFitElevation, or 10 deg
        inside the domain's elevation limit. Beyond it the projection squeezes so many directions
        into the image (near the antipode of equiangular and equisolid, near 90 deg of
        orthographic) that near-radial planes fit any curve there, and a fit that may move its
        points there by lowering r_vl always does. Linear in R except for hyper. */
    double maxFitRadius(double R) const;
    /** alpha(r) and k = alpha'(r) / r (alpha''(0) at r = 0) at r_vl = R in one evaluation:
        the model functions of camera_models.hpp share their sines and roots here. */
    void alphaSlope(double r, double R, double& alpha, double& k) const;
    //! alpha(r), alpha'(r) and alpha''(r) at r_vl = R in one evaluation.
    void alphaDerivatives(double r, double R, double& alpha, double& d1, double& d2) const;
};

/** Per-point data of one line-image evaluation at a fixed r_vl: the ray (x, s y, -alpha) and
    k = alpha'(r) / r, so that d = n . ray and grad d = (n_x - n_z k x, s n_y - n_z k y)
    [BC eq 10, 21-22]. valid is false outside the model's domain. */
struct PointRays {
    std::vector<double> ax, ay, az, k;
    std::vector<unsigned char> valid;

    void resize(size_t n) {
        ax.resize(n);
        ay.resize(n);
        az.resize(n);
        k.resize(n);
        valid.resize(n);
    }
};

//! Fills @p rays for the points @p idx of (x, y) centred coordinates at r_vl = R.
void computeRays(const ModelEval& model, double R, const float* x, const float* y,
                 const std::vector<int>& idx, Point2d principalPoint, PointRays& rays);

/** The canonical distance e = d / |grad d| (signed) of the centred point (cx, cy) to the
    line-image (R, n) [BC eq 10, 21-22], with de/dn (optional) and de/dR (optional). */
double residualAndGradient(const ModelEval& m, double cx, double cy, double R, const Vec3d& n,
                           Vec3d* dn, double* dR);

/** residualAndGradient() for the centred point (cx, cy) = (u - u0, v - v0), with de/dn, de/dR
    and de/d(cx, cy) (each optional). The principal point enters only through (cx, cy):
    de/du0 = -de/dcx and de/dv0 = -de/dcy. Derivation: doc/principal-point-and-model.md. */
double residualWithPointGradient(const ModelEval& m, double cx, double cy, double R, const Vec3d& n,
                                 Vec3d* dn, double* dR, Vec2d* dc);

//! alpha(r; R), k = alpha'(r) / r and their derivatives with respect to R.
struct AlphaTerms {
    double alpha = 0, k = 0, dAlphaDR = 0, dkDR = 0;
};

void alphaAndRDerivatives(const ModelEval& m, double r, double R, AlphaTerms& t);

/** The canonical distance (see the top of this file), unsigned, of point i of @p rays to the
    line-image n: the evaluator of the inner loops (thresholds, shares, scores).
    In ray coordinates (a_x, a_y) = (x, s y) the gradient norm needs no mirror sign:
    |grad d|^2 = (n_x - n_z k a_x)^2 + (n_y - n_z k a_y)^2. */
inline double approximateDistance(const PointRays& rays, size_t i, const Vec3d& n) {
    const double d = n[0] * rays.ax[i] + n[1] * rays.ay[i] + n[2] * rays.az[i];
    const double gx = n[0] - n[2] * rays.k[i] * rays.ax[i];
    const double gy = n[1] - n[2] * rays.k[i] * rays.ay[i];
    const double g = std::sqrt(gx * gx + gy * gy);
    return g > 0 ? std::abs(d) / g : std::abs(d) * 1e12;
}

/** @brief The angle (degrees) covered on the great circle of the plane @p n by the valid rays:
    360 minus the largest angular gap between them, so the points may come in any order. */
double extentDegrees(const PointRays& rays, const Vec3d& n);

/** @brief The sorted angles (radians) of the valid rays on the great circle of the plane @p n,
    in a fixed basis of that plane; at most about @p maxRays of them, evenly subsampled. */
void greatCircleAngles(const PointRays& rays, const Vec3d& n, std::vector<double>& angles,
                       size_t maxRays = static_cast<size_t>(-1));

/** @brief The arc the valid rays cover on the great circle of @p n: the complement of the largest
    gap between their angles (greatCircleAngles()), from @p start over @p width radians. */
void coveredArc(const PointRays& rays, const Vec3d& n, double& start, double& width);

//! Share of the valid points of @p rays within @p threshold (first-order distance) of n.
double fitShare(const PointRays& rays, const Vec3d& n, double threshold);

//! RMS of approximateDistance() over the valid rays of @p rays; -1 when none is valid.
double rmsDistance(const PointRays& rays, const Vec3d& n);

/** @brief How systematically the points of @p rays (in chain order) miss the line-image n.
    The signed first-order distances e_i along the chain are fitted by a cubic in the normalised
    position t in [-1, 1]: @p amplitude is the RMS of that cubic (pixels), the shape a curve
    leaves when it is not the line-image (a cable, the outline of a lamp); @p noise is the
    RMS of the rest (pixels), the edge noise. Both 0 with fewer than 8 valid points. */
void residualStructure(const PointRays& rays, const Vec3d& n, double& amplitude, double& noise);

/** @brief The normal minimising sum (d_i / |grad d_i|)^2 over the valid points of @p rays at a
    fixed r_vl [BC eq 11], solved as a weighted eigenproblem and re-weighted @p iterations times
    starting from @p normal (from unit weights when @p normal is zero). n_z >= 0 on return.
    Returns false (normal untouched) with fewer than two valid points or a degenerate set. */
bool fitNormal(const PointRays& rays, int iterations, Vec3d& normal);

/** Brent's minimisation of f on [a, b] (golden sections with parabolic steps), to a relative
    tolerance @p tol on x. Non-finite values are treated as +infinity. */
template <class F>
double brentMinimum(F&& f, double a, double b, double tol) {
    const double golden = 0.3819660112501051;
    double x = a + golden * (b - a), w = x, v = x;
    double fx = f(x), fw = fx, fv = fx;
    double d = 0, e = 0;
    for (int iter = 0; iter < 40; ++iter) {
        const double xm = 0.5 * (a + b);
        const double tol1 = tol * std::abs(x) + 1e-12, tol2 = 2 * tol1;
        if (std::abs(x - xm) <= tol2 - 0.5 * (b - a)) break;
        bool parabolic = false;
        if (std::abs(e) > tol1) {
            const double r = (x - w) * (fx - fv);
            double q = (x - v) * (fx - fw);
            double p = (x - v) * q - (x - w) * r;
            q = 2 * (q - r);
            if (q > 0) p = -p;
            q = std::abs(q);
            const double eOld = e;
            e = d;
            if (std::isfinite(p) && std::isfinite(q) && q > 0 &&
                std::abs(p) < std::abs(0.5 * q * eOld) && p > q * (a - x) && p < q * (b - x)) {
                d = p / q;
                const double u = x + d;
                if (u - a < tol2 || b - u < tol2) d = xm > x ? tol1 : -tol1;
                parabolic = true;
            }
        }
        if (!parabolic) {
            e = x >= xm ? a - x : b - x;
            d = golden * e;
        }
        const double u = std::abs(d) >= tol1 ? x + d : x + (d > 0 ? tol1 : -tol1);
        double fu = f(u);
        if (!std::isfinite(fu)) fu = std::numeric_limits<double>::infinity();
        if (fu <= fx) {
            (u >= x ? a : b) = x;
            v = w;
            fv = fw;
            w = x;
            fw = fx;
            x = u;
            fx = fu;
        } else {
            (u < x ? a : b) = u;
            if (fu <= fw || w == x) {
                v = w;
                fv = fw;
                w = u;
                fw = fu;
            } else if (fu <= fv || v == x || v == w) {
                v = u;
                fv = fu;
            }
        }
    }
    return x;
}

/** A one-dimensional minimiser: the x in [a, b] minimising f, to the relative tolerance tol on x
    (for bench/bench_line_rvl_search.cpp, which times fitLineRvl() with NLopt's). */
using ScalarMinimiser =
    std::function<double(const std::function<double(double)>& f, double a, double b, double tol)>;

/** @brief r_vl fitted to one line-image's points alone: Brent's search of log R in [lo, hi]
    minimising the smallest eigenvalue of the weighted scatter of the rays (the residual of the
    best plane at that R), over at most @p maxPoints evenly spread points. Weights come from
    @p normal. Returns the best R and updates the normal. @p minimiser replaces Brent's search
    (nullptr: Brent's, the detector's). */
double fitLineRvl(const ModelEval& model, const float* x, const float* y,
                  const std::vector<int>& idx, Point2d principalPoint, double lo, double hi,
                  Vec3d& normal, int maxPoints = 256, const ScalarMinimiser* minimiser = nullptr);

/** @brief fitLineRvl() for a line-image whose r_vl is known to be near @p seed (the line's own
    r_vl before its inliers were reselected, or the calibration's): the fine search alone, over
    seed * [1/1.2, 1.2] within [lo, hi], and the whole of fitLineRvl() when its minimum is not
    inside that window. */
double fitLineRvlNear(const ModelEval& model, const float* x, const float* y,
                      const std::vector<int>& idx, Point2d principalPoint, double seed, double lo,
                      double hi, Vec3d& normal, int maxPoints = 256);

//! An orthonormal basis (e1, e2) of the plane orthogonal to the unit vector @p n: the local
//! coordinates of a normal in the refinements.
void basisOf(const Vec3d& n, Vec3d& e1, Vec3d& e2);

}  // namespace detection
}  // namespace omnilines
}  // namespace cv

#endif
