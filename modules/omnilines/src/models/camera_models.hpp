// SPDX-License-Identifier: Apache-2.0
// The seven projection models of [BC §2], one small struct each, and the one list of models
// (BuiltinModels) that every dispatch on CameraModelType in the library and in omnicalib is
// generated from (COLMAP's sensor/models.h style).
//
// Every model is written in terms of R = r_vl (and, for hyper, the focal f of [BC Table 2]):
//   radius(phi)     r = h(phi)                       [BC Table 1, eq 3]
//   elevation(r)    phi = h^-1(r)
//   alpha(r)        -r cot(phi(r))                   [BC eq 5, Table 2]
//   dAlpha, d2Alpha first and second derivative      [BC Table 4]
//   jet<second>     alpha and k = alpha'/r (with second: also alpha', alpha'') in one
//                   evaluation: the detector's inner loop, where they share sines and roots
//   maxElevation    supremum of the imaged elevations; maxRadius the domain limit in pixels
//   K1, K2          the gradient quantities of [BC §4.2, Table 5]: alpha'(R), alpha''(R) R
//   native          the model's own parameter (f of [BC Table 1], f p, ...); fromNative inverse
//   solveThreePoints, solveSecondOrder  its minimal solvers [BC §4.1, §4.3]
//   exactMei, exactKannalaBrandt, centredConic, quartic  what exists in closed form
//   name, aliases, formula, parameter   the command-line face (omnicalib models, --help)
// ModelDefaults<M> supplies what a model does not write itself: jet from alpha/dAlpha/d2Alpha,
// maxRadius = radius(maxElevation), K1/K2 from dAlpha/d2Alpha at R, the three-point solver by
// a scan of [BC eq 13] over R, the second-order solver with constant K1, K2 [BC eq 31], and no
// closed-form conversions.
//
// Adding a model (what test/test_model_registry.cpp does with its "tritangent" model):
//  1. write a struct deriving from ModelDefaults<Self> with id, name, aliases, formula,
//     parameter, radius, elevation, alpha, dAlpha, d2Alpha, maxElevation, native, fromNative
//     (and override any default above for which a closed form or a faster path exists);
//  2. built in: give it the next CameraModelType id and append it to BuiltinModels below (the
//     registry asserts that ids follow the list); from outside the library: call
//     registerModel<Struct>() once before using it, which returns its id;
//  3. test it: the round trip, derivative, solver and detection checks of
//     test/test_model_registry.cpp run on any registered model id.
// Nothing else changes: CameraModel, the solvers, LineImage, the detector, the exports and
// omnicalib (models, --model, --help) read the registry.
#ifndef OMNILINES_SRC_CAMERA_MODELS_HPP
#define OMNILINES_SRC_CAMERA_MODELS_HPP

#include <cmath>
#include <limits>
#include <opencv2/core.hpp>
#include <opencv2/omnilines/minimal_solvers.hpp>
#include <vector>

namespace cv {
namespace omnilines {
namespace models {

constexpr double kPi = 3.14159265358979323846;
constexpr double kInf = std::numeric_limits<double>::infinity();

//! Parameters shared by all model functions: R = r_vl, f = hyper focal or perspective focal.
struct ModelParams {
    double R;
    double f;
};

/** alpha(r), alpha'(r), alpha''(r) (filled by jet<true>; jet<false> may leave them) and
    k = alpha'(r) / r, whose
    limit at the principal point is alpha''(0): the ray is (x, s y, -alpha) and its image
    gradient involves k [BC eq 10, 21-22]. */
struct AlphaJet {
    double alpha = 0, d1 = 0, d2 = 0, k = 0;
};

// ---- Library entries a model uses by default (they dispatch through the registry by id) ----

/** Three-point solver for any model whose alpha is homogeneous of degree one in (r, R): the
    plumb-line function sum l_i alpha(r_i; R) of [BC eq 13] scanned over R on a logarithmic grid
    from the domain limit to kMaxRvlOverRadius, each sign change refined by Brent's method. */
int solveThreePointsByScan(int model, double hyperFocal, const std::vector<Point2d>& centred,
                           std::vector<LineImageCandidate>* out);
/** Second-order two-point solver with the model's constant K1, K2 [BC eq 29-31] (para,
    stereographic, equisolid). */
int solveSecondOrderConstantK(int model, double hyperFocal, const std::vector<Point2d>& centred,
                              const std::vector<Vec2d>& gradients,
                              std::vector<LineImageCandidate>* out, int normal);
//! Second-order solver for hyper: K depends on R, solved as a fixed point (solver_gradients.cpp).
int solveSecondOrderHyper(double hyperFocal, const std::vector<Point2d>& centred,
                          const std::vector<Vec2d>& gradients, std::vector<LineImageCandidate>* out,
                          int normal);

//! What a model inherits unless it writes its own (see the file comment).
template <class M>
struct ModelDefaults {
    static constexpr const char* aliases = "";      //!< other names, comma separated
    static constexpr const char* family = nullptr;  //!< model selection family (default: name)
    static constexpr int mirrorSign = +1;           //!< -1 for catadioptric models [BC eq 2]
    static constexpr bool catadioptric = false;
    static constexpr bool radiusIsClosed = false;  //!< the domain includes maxElevation (ortho)
    static constexpr bool hasRvl = true;           //!< false for perspective (r_vl infinite)
    static constexpr bool needsFocal = false;      //!< f is a second parameter (hyper)
    //! alpha(r; R) = R psi(r / R): the fit radius is linear in R and dalpha/dR follows from
    //! alpha and alpha' (false for hyper, whose f is fixed in pixels).
    static constexpr bool scalesWithRvl = true;

    template <bool Second>
    static void jet(double r, const ModelParams& p, AlphaJet& j) {
        j.alpha = M::alpha(r, p);
        j.d1 = M::dAlpha(r, p);
        if (Second) j.d2 = M::d2Alpha(r, p);
        j.k = r > 1e-9 ? j.d1 / r : M::d2Alpha(0.0, p);
    }
    static double maxRadius(const ModelParams& p) { return M::radius(M::maxElevation(p), p); }
    static double xi(const ModelParams&) { return 0.0; }
    static double K1(const ModelParams& p) { return M::dAlpha(p.R, p); }
    static double K2(const ModelParams& p) { return M::d2Alpha(p.R, p) * p.R; }
    //! d alpha / dR and d k / dR at (r, R) from the jet (with d2): for alpha = R psi(r / R),
    //! d alpha / dR = (alpha - r alpha') / R and d alpha' / dR = -r alpha'' / R, so that
    //! dk/dR = -alpha''(r) / R.
    static void rvlDerivatives(double r, const ModelParams& p, const AlphaJet& j, double* dAlphaDR,
                               double* dkDR) {
        *dAlphaDR = (j.alpha - r * j.d1) / p.R;
        *dkDR = -j.d2 / p.R;
    }
    static int solveThreePoints(int id, double f, const std::vector<Point2d>& c,
                                std::vector<LineImageCandidate>* out) {
        return solveThreePointsByScan(id, f, c, out);
    }
    static int solveSecondOrder(int id, double f, const std::vector<Point2d>& c,
                                const std::vector<Vec2d>& g, std::vector<LineImageCandidate>* out,
                                int normal) {
        return solveSecondOrderConstantK(id, f, c, g, out, normal);
    }
    //! The exact unified (Mei) model r = gamma sin(phi) / (cos(phi) + xi), if there is one.
    static bool exactMei(const ModelParams&, double*, double*) { return false; }
    //! The exact Kannala-Brandt model (theta_d = theta, focal), if there is one.
    static bool exactKannalaBrandt(const ModelParams&, double*) { return false; }
    //! The line-image of normal (nx, s ny, nz) as a centred conic, if it is one.
    static bool centredConic(double, double, double, const ModelParams&, Matx33d*) { return false; }
    //! The line-image as the quartic of [BC eq 38] (9 coefficients), if it is one.
    static bool quartic(double, double, double, const ModelParams&, double*) { return false; }
};

//! r = f tan(phi). alpha = -f (the sign of [BC Table 2] is flipped there: -r cot(phi) = -f).
struct Perspective : ModelDefaults<Perspective> {
    static constexpr int id = MODEL_PERSPECTIVE;
    static constexpr const char* name = "perspective";
    static constexpr const char* formula = "r = f tan(phi)";
    static constexpr const char* parameter = "own parameter: f";
    static constexpr bool hasRvl = false;
    static constexpr bool scalesWithRvl = false;
    static double radius(double phi, const ModelParams& p) { return p.f * std::tan(phi); }
    static double elevation(double r, const ModelParams& p) { return std::atan(r / p.f); }
    static double alpha(double, const ModelParams& p) { return -p.f; }
    static double dAlpha(double, const ModelParams&) { return 0.0; }
    static double d2Alpha(double, const ModelParams&) { return 0.0; }
    static double maxElevation(const ModelParams&) { return kPi / 2; }
    static double maxRadius(const ModelParams&) { return kInf; }
    static double K1(const ModelParams&) { return kInf; }
    static double K2(const ModelParams&) { return kInf; }
    static double native(const ModelParams& p) { return p.f; }
    static ModelParams fromNative(double f, double) { return ModelParams{kInf, f}; }
    static bool exactMei(const ModelParams& p, double* xi, double* gamma) {
        *xi = 0;  // r = f tan(phi)
        *gamma = p.f;
        return true;
    }
    static bool centredConic(double nx, double ny, double nz, const ModelParams& p, Matx33d* Q) {
        // n_x x + n_y y + n_z f = 0 (alpha = -f): a line, written as the degenerate conic l l^T.
        const Vec3d l(nx, ny, nz * p.f);
        *Q = l * l.t();
        return true;
    }
};

//! Sphere model with xi = 1: r = R tan(phi/2); alpha = r^2/(2R) - R/2 (= r^2/(4fp) - fp with
//! R = 2fp). Shared by para (mirrored) and stereographic (R = 2f).
template <class M>
struct Parabolic : ModelDefaults<M> {
    static constexpr const char* family = "para_stereographic";
    static double radius(double phi, const ModelParams& p) { return p.R * std::tan(phi / 2); }
    static double elevation(double r, const ModelParams& p) { return 2 * std::atan(r / p.R); }
    static double alpha(double r, const ModelParams& p) { return r * r / (2 * p.R) - p.R / 2; }
    static double dAlpha(double r, const ModelParams& p) { return r / p.R; }
    static double d2Alpha(double, const ModelParams& p) { return 1 / p.R; }
    template <bool Second>
    static void jet(double r, const ModelParams& p, AlphaJet& j) {
        const double R = p.R;
        j.alpha = r * r / (2 * R) - R / 2;
        if (Second) {
            j.d1 = r / R;
            j.d2 = 1 / R;
        }
        j.k = 1 / R;
    }
    static double maxElevation(const ModelParams&) { return kPi; }
    static double maxRadius(const ModelParams&) { return kInf; }
    static double xi(const ModelParams&) { return 1.0; }
    static double K1(const ModelParams&) { return 1.0; }  // [BC Table 5]
    static double K2(const ModelParams&) { return 1.0; }
    static double native(const ModelParams& p) { return p.R / 2; }
    static ModelParams fromNative(double native, double) { return ModelParams{2 * native, 0.0}; }
    static bool exactMei(const ModelParams& p, double* xi, double* gamma) {
        *xi = 1;  // r = r_vl tan(phi/2) = r_vl sin(phi) / (cos(phi) + 1)
        *gamma = p.R;
        return true;
    }
    static bool centredConic(double nx, double ny, double nz, const ModelParams& p, Matx33d* Q) {
        // n_x x + n_y y = n_z (r^2/(2R) - R/2)  (Table 2) -> conic [BC eq 34-35 with xi = 1]
        const double R = p.R;
        *Q = Matx33d(nz / (2 * R), 0, -nx / 2, 0, nz / (2 * R), -ny / 2, -nx / 2, -ny / 2,
                     -nz * R / 2);
        return true;
    }
};

//! Paracatadioptric: the parabolic line-image function, mirrored azimuth; own parameter f p.
struct Para : Parabolic<Para> {
    static constexpr int id = MODEL_PARA;
    static constexpr const char* name = "para";
    static constexpr const char* formula = "parabolic mirror";
    static constexpr const char* parameter = "own parameter: f p = r_vl / 2";
    static constexpr int mirrorSign = -1;
    static constexpr bool catadioptric = true;
    static int solveThreePoints(int, double, const std::vector<Point2d>& c,
                                std::vector<LineImageCandidate>* out) {
        return solveThreePointsPara(c, out);
    }
};

//! Stereographic fisheye r = 2 f tan(phi/2): the parabolic line-image function, R = 2 f.
struct Stereographic : Parabolic<Stereographic> {
    static constexpr int id = MODEL_STEREOGRAPHIC;
    static constexpr const char* name = "stereographic";
    static constexpr const char* formula = "r = 2 f tan(phi/2)";
    static constexpr const char* parameter = "own parameter: f = r_vl / 2";
    static int solveThreePoints(int, double, const std::vector<Point2d>& c,
                                std::vector<LineImageCandidate>* out) {
        return solveThreePointsStereographic(c, out);
    }
};

/** Sphere model with 0 < xi < 1 [BC eq 3]: r = F sin(phi) / (cos(phi) + xi), F = f eta.
    With cos(chi) = xi and f = F / sin(chi) (the focal of [BC Table 2]) the line-image function is
    alpha = (cos(chi) sqrt(r^2+f^2) - f) / sin(chi); since tan(chi) = R / f this simplifies to
    alpha = f (sqrt(r^2 + f^2) - sqrt(R^2 + f^2)) / R  (derivation: doc/camera-models.md). */
struct Hyper : ModelDefaults<Hyper> {
    static constexpr int id = MODEL_HYPER;
    static constexpr const char* name = "hyper";
    static constexpr const char* formula = "hyperbolic mirror";
    static constexpr const char* parameter = "needs --hyper-focal f; xi = cos(chi)";
    static constexpr int mirrorSign = -1;
    static constexpr bool catadioptric = true;
    static constexpr bool needsFocal = true;
    static constexpr bool scalesWithRvl = false;
    static double xi(const ModelParams& p) { return p.f / std::hypot(p.R, p.f); }
    static double radius(double phi, const ModelParams& p) {
        const double x = xi(p);
        return p.R * x * std::sin(phi) / (std::cos(phi) + x);
    }
    static double elevation(double r, const ModelParams& p) { return std::atan2(r, -alpha(r, p)); }
    static double alpha(double r, const ModelParams& p) {
        return p.f * (std::hypot(r, p.f) - std::hypot(p.R, p.f)) / p.R;
    }
    static double dAlpha(double r, const ModelParams& p) {
        return p.f * r / (p.R * std::hypot(r, p.f));
    }
    static double d2Alpha(double r, const ModelParams& p) {
        const double q = std::hypot(r, p.f);
        return p.f * p.f * p.f / (p.R * q * q * q);
    }
    template <bool Second>
    static void jet(double r, const ModelParams& p, AlphaJet& j) {
        // alpha'' = f^3 / (R (r^2 + f^2)^(3/2))
        const double f = p.f, R = p.R, q = std::sqrt(r * r + f * f);
        j.alpha = f * (q - std::sqrt(R * R + f * f)) / R;
        if (Second) {
            j.d1 = f * r / (R * q);
            j.d2 = f * f * f / (R * q * q * q);
        }
        j.k = f / (R * q);
    }
    static double maxElevation(const ModelParams& p) { return std::acos(-xi(p)); }
    static double maxRadius(const ModelParams&) { return kInf; }
    //! [BC Table 5]: K1 = cos(chi) = f / sqrt(R^2 + f^2), K2 = cos^3(chi).
    static double K1(const ModelParams& p) { return p.f / std::hypot(p.R, p.f); }
    static double K2(const ModelParams& p) {
        const double c = K1(p);
        return c * c * c;
    }
    //! alpha = f (q - Q) / R, Q = sqrt(R^2 + f^2): d alpha / dR = -alpha / R - f / Q, and
    //! alpha' = f r / (R q) gives dk/dR = -k / R.
    static void rvlDerivatives(double, const ModelParams& p, const AlphaJet& j, double* dAlphaDR,
                               double* dkDR) {
        const double Q = std::hypot(p.R, p.f);
        *dAlphaDR = -j.alpha / p.R - p.f / Q;
        *dkDR = -j.k / p.R;
    }
    static double native(const ModelParams& p) { return p.f; }
    static ModelParams fromNative(double f, double xi) {
        if (!(xi > 0 && xi < 1))
            CV_Error_(Error::StsBadArg, ("hyper needs 0 < xi < 1 (got %g)", xi));
        // xi = cos(chi), r_vl = f tan(chi)  [BC Table 2]
        return ModelParams{f * std::sqrt(1 - xi * xi) / xi, f};
    }
    static int solveThreePoints(int, double f, const std::vector<Point2d>& c,
                                std::vector<LineImageCandidate>* out) {
        return solveThreePointsHyper(f, c, out);
    }
    static int solveSecondOrder(int, double f, const std::vector<Point2d>& c,
                                const std::vector<Vec2d>& g, std::vector<LineImageCandidate>* out,
                                int normal) {
        return solveSecondOrderHyper(f, c, g, out, normal);
    }
    static bool exactMei(const ModelParams& p, double* x, double* gamma) {
        *x = xi(p);  // r = r_vl xi sin(phi) / (cos(phi) + xi)
        *gamma = p.R * xi(p);
        return true;
    }
    static bool centredConic(double nx, double ny, double nz, const ModelParams& p, Matx33d* Q) {
        // sin(chi)(n_x x + n_y y) + f n_z = n_z cos(chi) sqrt(r^2 + f^2), squared [BC eq 35]
        const double f = p.f, R = p.R;
        const double h = std::hypot(R, f), s = R / h, c = f / h;
        const double s2 = s * s, c2 = c * c, nz2 = nz * nz;
        *Q = Matx33d(nx * nx * s2 - nz2 * c2, nx * ny * s2, f * s * nx * nz,  //
                     nx * ny * s2, ny * ny * s2 - nz2 * c2, f * s * ny * nz,  //
                     f * s * nx * nz, f * s * ny * nz,
                     f * f * s2 * nz2);  // f^2 (1 - cos^2) n_z^2
        return true;
    }
};

//! r = f phi with f = 2R/pi; alpha = -r cot(r/f).
struct Equiangular : ModelDefaults<Equiangular> {
    static constexpr int id = MODEL_EQUIANGULAR;
    static constexpr const char* name = "equiangular";
    // cv::fisheye, Kalibr (pinhole-equi) and COLMAP call r = f theta "equidistant".
    static constexpr const char* aliases = "equidistant";
    static constexpr const char* formula = "r = f phi";
    static constexpr const char* parameter = "own parameter: f = 2 r_vl / pi";
    static double focal(const ModelParams& p) { return 2 * p.R / kPi; }
    static double radius(double phi, const ModelParams& p) { return focal(p) * phi; }
    static double elevation(double r, const ModelParams& p) { return r / focal(p); }
    static double alpha(double r, const ModelParams& p) {
        const double f = focal(p), x = r / f;
        // -r cot(x) = -f x cot(x); x cot(x) -> 1 - x^2/3 near 0.
        if (std::abs(x) < 1e-6) return -f * (1 - x * x / 3);
        return -f * x * std::cos(x) / std::sin(x);
    }
    static double dAlpha(double r, const ModelParams& p) {
        const double f = focal(p), x = r / f;
        if (std::abs(x) < 1e-4) return 2 * x / 3;  // series of -cot x + x csc^2 x
        const double s = std::sin(x);
        return -std::cos(x) / s + x / (s * s);
    }
    static double d2Alpha(double r, const ModelParams& p) {
        const double f = focal(p), x = r / f;
        if (std::abs(x) < 1e-4) return 2 / (3 * f);
        const double s = std::sin(x);
        // d/dr(-cot x + x csc^2 x) = (2 csc^2 x - 2 x csc^2 x cot x) / f
        return 2 * (1 - x * std::cos(x) / s) / (f * s * s);
    }
    template <bool Second>
    static void jet(double r, const ModelParams& p, AlphaJet& j) {
        // f = 2R / pi, x = r / f: alpha = -f x cot x, alpha' = -cot x + x / sin^2 x,
        // alpha'' = 2 (1 - x cot x) / (f sin^2 x); the series of alpha, alpha' near 0.
        const double f = 2 * p.R / kPi, x = r / f;
        if (x > 1e-4) {
            const double sn = std::sin(x), cs = std::cos(x);
            // Both forms of alpha are kept as the detector had them before the registry (the
            // slope -f x cos / sin, the second-order jet -f x cot): they differ by an ulp, which
            // the joint refinement turns into 4e-9 relative in r_vl and the per-line r_vl fits
            // into 1e-4 px; keeping them keeps every detection bitwise as it was.
            j.alpha = Second ? -f * x * (cs / sn) : -f * x * cs / sn;
            j.d1 = -cs / sn + x / (sn * sn);
            if (Second) j.d2 = 2 * (1 - x * (cs / sn)) / (f * sn * sn);
            j.k = j.d1 / r;
            return;
        }
        ModelDefaults<Equiangular>::jet<Second>(r, p, j);
    }
    static double maxElevation(const ModelParams&) { return kPi; }
    static double maxRadius(const ModelParams& p) { return 2 * p.R; }  // phi < 180 deg
    static double K1(const ModelParams&) { return kPi / 2; }           // [BC Table 5]
    static double K2(const ModelParams&) { return kPi; }
    static double native(const ModelParams& p) { return focal(p); }
    static ModelParams fromNative(double f, double) { return ModelParams{f * kPi / 2, 0.0}; }
    static int solveThreePoints(int, double, const std::vector<Point2d>& c,
                                std::vector<LineImageCandidate>* out) {
        return solveThreePointsEquiangular(c, out);
    }
    //! K1 - K2 / 2 = 0 empties a column of [BC eq 31]: the reduced system [BC eq 32].
    static int solveSecondOrder(int, double, const std::vector<Point2d>& c,
                                const std::vector<Vec2d>& g, std::vector<LineImageCandidate>* out,
                                int normal) {
        return solveTwoPointsSecondOrderEquiangular(c, g, out, normal);
    }
    static bool exactKannalaBrandt(const ModelParams& p, double* focal) {
        *focal = 2 * p.R / CV_PI;  // r = f phi: theta_d = theta, all k zero
        return true;
    }
};

//! r = R sin(phi); alpha = -sqrt(R^2 - r^2); defined for r <= R only.
struct Orthographic : ModelDefaults<Orthographic> {
    static constexpr int id = MODEL_ORTHOGRAPHIC;
    static constexpr const char* name = "orthographic";
    static constexpr const char* formula = "r = f sin(phi)";
    static constexpr const char* parameter = "own parameter: f = r_vl";
    static constexpr bool radiusIsClosed = true;
    static double radius(double phi, const ModelParams& p) { return p.R * std::sin(phi); }
    static double elevation(double r, const ModelParams& p) { return std::asin(r / p.R); }
    static double alpha(double r, const ModelParams& p) { return -std::sqrt(p.R * p.R - r * r); }
    static double dAlpha(double r, const ModelParams& p) {
        return r / std::sqrt(p.R * p.R - r * r);
    }
    static double d2Alpha(double r, const ModelParams& p) {
        const double q = p.R * p.R - r * r;
        return p.R * p.R / (q * std::sqrt(q));
    }
    template <bool Second>
    static void jet(double r, const ModelParams& p, AlphaJet& j) {
        // alpha' = r / sqrt(R^2 - r^2), alpha'' = R^2 / (R^2 - r^2)^(3/2)
        const double R = p.R, q = std::sqrt(R * R - r * r);
        j.alpha = -q;
        if (Second) {
            j.d1 = r / q;
            j.d2 = R * R / (q * q * q);
        }
        j.k = 1 / q;
    }
    static double maxElevation(const ModelParams&) { return kPi / 2; }
    static double maxRadius(const ModelParams& p) { return p.R; }  // the rim belongs to it
    //! alpha'(R) is infinite [BC Table 5]: the first-order solver keeps only the exact normal.
    static double K1(const ModelParams&) { return kInf; }
    static double K2(const ModelParams&) { return kInf; }
    static double native(const ModelParams& p) { return p.R; }
    static ModelParams fromNative(double f, double) { return ModelParams{f, 0.0}; }
    static int solveThreePoints(int, double, const std::vector<Point2d>& c,
                                std::vector<LineImageCandidate>* out) {
        return solveThreePointsOrthographic(c, out);
    }
    //! K1 infinite: the expansion about r = 0 [BC eq 33].
    static int solveSecondOrder(int, double, const std::vector<Point2d>& c,
                                const std::vector<Vec2d>& g, std::vector<LineImageCandidate>* out,
                                int normal) {
        return solveTwoPointsSecondOrderOrthographic(c, g, out, normal);
    }
    static bool centredConic(double nx, double ny, double nz, const ModelParams& p, Matx33d* Q) {
        // (n_x x + n_y y)^2 = n_z^2 (R^2 - r^2)  [BC eq 36-37]
        const double R = p.R;
        *Q = Matx33d(nx * nx + nz * nz, nx * ny, 0, nx * ny, ny * ny + nz * nz, 0, 0, 0,
                     -R * R * nz * nz);
        return true;
    }
};

/** r = 2 f1 sin(phi/2) [BC Table 1], r_vl = sqrt(2) f1. [BC Tables 2-4] write F = 2 f1 = sqrt(2) R:
    alpha = (2 r^2 - F^2) / (2 sqrt(F^2 - r^2)), alpha' = r (3F^2 - 2r^2) / (2 (F^2 - r^2)^(3/2)),
    alpha'' = 3 F^4 / (2 (F^2 - r^2)^(5/2)). */
struct Equisolid : ModelDefaults<Equisolid> {
    static constexpr int id = MODEL_EQUISOLID;
    static constexpr const char* name = "equisolid";
    static constexpr const char* formula = "r = 2 f sin(phi/2)";
    static constexpr const char* parameter = "own parameter: f = r_vl / sqrt(2)";
    static double bigF(const ModelParams& p) { return std::sqrt(2.0) * p.R; }
    static double radius(double phi, const ModelParams& p) { return bigF(p) * std::sin(phi / 2); }
    static double elevation(double r, const ModelParams& p) { return 2 * std::asin(r / bigF(p)); }
    static double alpha(double r, const ModelParams& p) {
        const double F = bigF(p);
        return (2 * r * r - F * F) / (2 * std::sqrt(F * F - r * r));
    }
    static double dAlpha(double r, const ModelParams& p) {
        const double F = bigF(p), q = F * F - r * r;
        return r * (3 * F * F - 2 * r * r) / (2 * q * std::sqrt(q));
    }
    static double d2Alpha(double r, const ModelParams& p) {
        const double F = bigF(p), q = F * F - r * r;
        return 3 * F * F * F * F / (2 * q * q * std::sqrt(q));
    }
    template <bool Second>
    static void jet(double r, const ModelParams& p, AlphaJet& j) {
        // The formulas above with F^2 = 2 R^2 (one root shared by all three).
        const double F2 = 2 * p.R * p.R, q = F2 - r * r, sq = std::sqrt(q);
        j.alpha = (2 * r * r - F2) / (2 * sq);
        if (Second) {
            j.d1 = r * (3 * F2 - 2 * r * r) / (2 * q * sq);
            j.d2 = 3 * F2 * F2 / (2 * q * q * sq);
        }
        j.k = (3 * F2 - 2 * r * r) / (2 * q * sq);
    }
    static double maxElevation(const ModelParams&) { return kPi; }
    static double maxRadius(const ModelParams& p) { return std::sqrt(2.0) * p.R; }  // phi < 180
    static double K1(const ModelParams&) { return 2.0; }                            // Table 5
    static double K2(const ModelParams&) { return 6.0; }
    static double native(const ModelParams& p) { return p.R / std::sqrt(2.0); }
    static ModelParams fromNative(double f, double) { return ModelParams{std::sqrt(2.0) * f, 0.0}; }
    static int solveThreePoints(int, double, const std::vector<Point2d>& c,
                                std::vector<LineImageCandidate>* out) {
        return solveThreePointsEquisolid(c, out);
    }
    static bool quartic(double nx, double ny, double nz, const ModelParams& p, double* q) {
        // From 2 L sqrt(F^2 - r^2) = n_z (2 r^2 - F^2), L = n_x x + n_y y, F = sqrt(2) r_vl,
        // squared: 4 L^2 (F^2 - r^2) - n_z^2 (2 r^2 - F^2)^2 = 0, in the monomials of [BC eq 38]:
        // x^4, x^3 y, x^2 y^2, x^2, x y^3, x y, y^4, y^2, 1.
        const double F2 = 2 * p.R * p.R;
        const double a = nx * nx, b = ny * ny, c = nz * nz, m = nx * ny;
        const double coefficients[9] = {-4 * (a + c),     -8 * m,           -4 * a - 4 * b - 8 * c,
                                        4 * F2 * (a + c), -8 * m,           8 * F2 * m,
                                        -4 * (b + c),     4 * F2 * (b + c), -F2 * F2 * c};
        std::copy(coefficients, coefficients + 9, q);
        return true;
    }
};

// ---- The registry ------------------------------------------------------------------------

/** alpha and k = alpha'/r of @p n radii in one call (the detector's inner loops): the model's
    jet inlined in a loop, so that the registry costs one indirect call per batch, not per
    point. @p alpha may alias @p r (each radius is read before its alpha is written). */
template <class M>
void slopesOf(const double* r, int n, const ModelParams& p, double* alpha, double* k) {
    for (int i = 0; i < n; ++i) {
        AlphaJet j;
        M::template jet<false>(r[i], p, j);
        alpha[i] = j.alpha;
        k[i] = j.k;
    }
}

//! Function table of one model, generated from its struct by makeOps().
struct ModelOps {
    int id;
    const char* name;
    const char* aliases;
    const char* family;
    const char* formula;
    const char* parameter;
    int mirrorSign;
    bool catadioptric;
    bool radiusIsClosed;
    bool hasRvl;
    bool needsFocal;
    bool scalesWithRvl;
    double (*radius)(double, const ModelParams&);
    double (*elevation)(double, const ModelParams&);
    double (*alpha)(double, const ModelParams&);
    double (*dAlpha)(double, const ModelParams&);
    double (*d2Alpha)(double, const ModelParams&);
    void (*slope)(double, const ModelParams&, AlphaJet&);  //!< alpha and k (d1 not always)
    void (*jet)(double, const ModelParams&, AlphaJet&);    //!< alpha, d1, d2 and k
    void (*slopes)(const double*, int, const ModelParams&, double*, double*);  //!< slopesOf
    double (*maxElevation)(const ModelParams&);
    double (*maxRadius)(const ModelParams&);
    double (*xi)(const ModelParams&);
    double (*K1)(const ModelParams&);
    double (*K2)(const ModelParams&);
    void (*rvlDerivatives)(double, const ModelParams&, const AlphaJet&, double*, double*);
    double (*native)(const ModelParams&);
    ModelParams (*fromNative)(double, double);
    int (*solveThreePoints)(int, double, const std::vector<Point2d>&,
                            std::vector<LineImageCandidate>*);
    int (*solveSecondOrder)(int, double, const std::vector<Point2d>&, const std::vector<Vec2d>&,
                            std::vector<LineImageCandidate>*, int);
    bool (*exactMei)(const ModelParams&, double*, double*);
    bool (*exactKannalaBrandt)(const ModelParams&, double*);
    bool (*centredConic)(double, double, double, const ModelParams&, Matx33d*);
    bool (*quartic)(double, double, double, const ModelParams&, double*);
};

//! The table of model @p M under the id @p id.
template <class M>
ModelOps makeOps(int id) {
    return ModelOps{id,
                    M::name,
                    M::aliases,
                    M::family ? M::family : M::name,
                    M::formula,
                    M::parameter,
                    M::mirrorSign,
                    M::catadioptric,
                    M::radiusIsClosed,
                    M::hasRvl,
                    M::needsFocal,
                    M::scalesWithRvl,
                    &M::radius,
                    &M::elevation,
                    &M::alpha,
                    &M::dAlpha,
                    &M::d2Alpha,
                    &M::template jet<false>,
                    &M::template jet<true>,
                    &slopesOf<M>,
                    &M::maxElevation,
                    &M::maxRadius,
                    &M::xi,
                    &M::K1,
                    &M::K2,
                    &M::rvlDerivatives,
                    &M::native,
                    &M::fromNative,
                    &M::solveThreePoints,
                    &M::solveSecondOrder,
                    &M::exactMei,
                    &M::exactKannalaBrandt,
                    &M::centredConic,
                    &M::quartic};
}

//! A list of model structs.
template <class... M>
struct ModelList {
    static std::vector<ModelOps> tables() { return {makeOps<M>(M::id)...}; }
};

//! The built-in models, in CameraModelType order: the one list every dispatch comes from.
using BuiltinModels =
    ModelList<Perspective, Para, Hyper, Equiangular, Stereographic, Orthographic, Equisolid>;

//! The registry: the operations of model @p type; throws StsBadArg for an unknown id.
const ModelOps& modelOps(int type);
//! True if @p type is a registered model id.
bool isRegistered(int type);
//! Number of registered models (CAMERA_MODEL_COUNT plus those added by registerModel()).
int modelCount();

/** Adds a model defined outside the library and returns its id (the next free one). Call it
    before the model is used from several threads: the registry is read without a lock. The
    name must be new. */
int registerModel(ModelOps ops);
template <class M>
int registerModel() {
    return registerModel(makeOps<M>(modelCount()));
}

}  // namespace models
}  // namespace omnilines
}  // namespace cv

#endif
