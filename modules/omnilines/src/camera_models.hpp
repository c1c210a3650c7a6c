// SPDX-License-Identifier: Apache-2.0
// The seven projection models of [BC §2], one small struct each, and the registry that
// dispatches on CameraModelType (COLMAP style).
//
// Every model is written in terms of R = r_vl (and, for hyper, the focal f of [BC Table 2]):
//   radius(phi)     r = h(phi)                       [BC Table 1, eq 3]
//   elevation(r)    phi = h^-1(r)
//   alpha(r)        -r cot(phi(r))                   [BC eq 5, Table 2]
//   dAlpha, d2Alpha first and second derivative      [BC Table 4]
//   maxElevation    supremum of the imaged elevations
//   native          the model's own parameter (f of [BC Table 1], f p, ...)
//
// Adding a model: write its struct here, add it to the registry in camera_models.cpp, add its
// name to cameraModelName(), and add it to the model lists of test/test_camera_models.cpp
// (the round trip, derivative and r_vl tests then cover it).
#ifndef OMNILINES_SRC_CAMERA_MODELS_HPP
#define OMNILINES_SRC_CAMERA_MODELS_HPP

#include <cmath>
#include <limits>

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

//! r = f tan(phi). alpha = -f (the sign of [BC Table 2] is flipped there: -r cot(phi) = -f).
struct Perspective {
    static double radius(double phi, const ModelParams& p) { return p.f * std::tan(phi); }
    static double elevation(double r, const ModelParams& p) { return std::atan(r / p.f); }
    static double alpha(double, const ModelParams& p) { return -p.f; }
    static double dAlpha(double, const ModelParams&) { return 0.0; }
    static double d2Alpha(double, const ModelParams&) { return 0.0; }
    static double maxElevation(const ModelParams&) { return kPi / 2; }
    static double native(const ModelParams& p) { return p.f; }
};

//! Sphere model with xi = 1: r = R tan(phi/2); alpha = r^2/(2R) - R/2 (= r^2/(4fp) - fp with
//! R = 2fp). Shared by para (mirrored) and stereographic (R = 2f).
struct Parabolic {
    static double radius(double phi, const ModelParams& p) { return p.R * std::tan(phi / 2); }
    static double elevation(double r, const ModelParams& p) { return 2 * std::atan(r / p.R); }
    static double alpha(double r, const ModelParams& p) { return r * r / (2 * p.R) - p.R / 2; }
    static double dAlpha(double r, const ModelParams& p) { return r / p.R; }
    static double d2Alpha(double, const ModelParams& p) { return 1 / p.R; }
    static double maxElevation(const ModelParams&) { return kPi; }
};

struct Para : Parabolic {
    static double native(const ModelParams& p) { return p.R / 2; }  // f p
};
struct Stereographic : Parabolic {
    static double native(const ModelParams& p) { return p.R / 2; }  // f of r = 2 f tan(phi/2)
};

/** Sphere model with 0 < xi < 1 [BC eq 3]: r = F sin(phi) / (cos(phi) + xi), F = f eta.
    With cos(chi) = xi and f = F / sin(chi) (the focal of [BC Table 2]) the line-image function is
    alpha = (cos(chi) sqrt(r^2+f^2) - f) / sin(chi); since tan(chi) = R / f this simplifies to
    alpha = f (sqrt(r^2 + f^2) - sqrt(R^2 + f^2)) / R  (derivation: doc/camera-models.md). */
struct Hyper {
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
    static double maxElevation(const ModelParams& p) { return std::acos(-xi(p)); }
    static double native(const ModelParams& p) { return p.f; }
};

//! r = f phi with f = 2R/pi; alpha = -r cot(r/f).
struct Equiangular {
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
    static double maxElevation(const ModelParams&) { return kPi; }
    static double native(const ModelParams& p) { return focal(p); }
};

//! r = R sin(phi); alpha = -sqrt(R^2 - r^2); defined for r <= R only.
struct Orthographic {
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
    static double maxElevation(const ModelParams&) { return kPi / 2; }
    static double native(const ModelParams& p) { return p.R; }
};

/** r = 2 f1 sin(phi/2) [BC Table 1], r_vl = sqrt(2) f1. [BC Tables 2-4] write F = 2 f1 = sqrt(2) R:
    alpha = (2 r^2 - F^2) / (2 sqrt(F^2 - r^2)), alpha' = r (3F^2 - 2r^2) / (2 (F^2 - r^2)^(3/2)),
    alpha'' = 3 F^4 / (2 (F^2 - r^2)^(5/2)). */
struct Equisolid {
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
    static double maxElevation(const ModelParams&) { return kPi; }
    static double native(const ModelParams& p) { return p.R / std::sqrt(2.0); }
};

//! Function table of one model.
struct ModelOps {
    double (*radius)(double, const ModelParams&);
    double (*elevation)(double, const ModelParams&);
    double (*alpha)(double, const ModelParams&);
    double (*dAlpha)(double, const ModelParams&);
    double (*d2Alpha)(double, const ModelParams&);
    double (*maxElevation)(const ModelParams&);
    double (*native)(const ModelParams&);
    int mirrorSign;       //!< -1 for catadioptric models [BC eq 2]
    bool radiusIsClosed;  //!< true where the domain includes maxElevation (orthographic)
};

//! The registry: the operations of model @p type (a CameraModelType); asserts on a bad id.
const ModelOps& modelOps(int type);

}  // namespace models
}  // namespace omnilines
}  // namespace cv

#endif
