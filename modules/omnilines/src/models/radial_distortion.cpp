// SPDX-License-Identifier: Apache-2.0
// The radial warp r_u(r) = r w(r) on top of a model (radial_distortion.hpp) and the distorted
// alpha with its derivatives (doc/derivations/radial-distortion.md).
#include "models/radial_distortion.hpp"

#include <algorithm>
#include <cmath>

namespace cv {
namespace omnilines {
namespace models {

//! r_u'(r) at t = r / R (it depends on t only): 1 + sum d_i ((2 i + 3) t^(2 i + 2) - 3 t^2).
static double slopeAtRatio(const double* d, int count, double t) {
    const double t2 = t * t;
    double s = 1, p = t2;  // p = t^(2 i + 2)
    for (int i = 1; i <= count; ++i) {
        p *= t2;
        s += d[i - 1] * ((2 * i + 3) * p - 3 * t2);
    }
    return s;
}

RadialDistortion::RadialDistortion(const std::vector<double>& terms) {
    if (terms.size() > static_cast<size_t>(kMaxDistortionTerms))
        CV_Error_(Error::StsBadArg, ("radial distortion: at most %d terms (got %d)",
                                     kMaxDistortionTerms, static_cast<int>(terms.size())));
    for (size_t i = 0; i < terms.size(); ++i) {
        if (!std::isfinite(terms[i]))
            CV_Error_(Error::StsBadArg, ("radial distortion: term d%d is not finite", int(i) + 1));
        d_[i] = terms[i];
    }
    // Trailing zero terms are the same camera with fewer terms.
    count_ = static_cast<int>(terms.size());
    while (count_ > 0 && d_[count_ - 1] == 0) --count_;
    // The first fold: a scan in t = r / R, then bisection to 1e-12.
    const double step = 1.0 / 256, tMax = 20;
    for (double t = step; t <= tMax; t += step) {
        if (slopeAtRatio(d_, count_, t) > 0) continue;
        double lo = t - step, hi = t;
        for (int it = 0; it < 60; ++it) {
            const double mid = 0.5 * (lo + hi);
            (slopeAtRatio(d_, count_, mid) > 0 ? lo : hi) = mid;
        }
        fold_ = lo;
        break;
    }
    // The warp must image the vanishing line: increasing up to r = r_vl at least.
    if (fold_ <= 1)
        CV_Error_(Error::StsBadArg,
                  ("radial distortion: the terms fold the image at %.3g r_vl, inside the "
                   "vanishing-line circle",
                   fold_));
}

RadialDistortion::RadialDistortion(const std::vector<double>& terms, double foldRatio)
    : count_(static_cast<int>(std::min<size_t>(terms.size(), kMaxDistortionTerms))),
      fold_(foldRatio) {
    for (int i = 0; i < count_; ++i) d_[i] = terms[i];
}

RadialWarp RadialDistortion::at(double r, double R) const {
    RadialWarp q;
    q.u = r;
    if (count_ == 0) return q;
    // w = 1 + sum d_i (t^(2i+2) - t^2), t = r / R: w(0) = 1 and w(R) = 1 for any terms;
    // w' / r = sum d_i ((2i+2) t^(2i) - 2) / R^2, w'' = sum d_i ((2i+2)(2i+1) t^(2i) - 2) / R^2.
    const double t = r / R, t2 = t * t, R2 = R * R;
    double w = 1, wr = 0, w2 = 0, p = 1;  // p = t^(2i)
    for (int i = 1; i <= count_; ++i) {
        const double d = d_[i - 1];
        p *= t2;
        w += d * (p * t2 - t2);
        wr += d * ((2 * i + 2) * p - 2) / R2;
        w2 += d * ((2 * i + 2) * (2 * i + 1) * p - 2) / R2;
    }
    const double w1 = wr * r;
    q.w = w;
    q.wr = wr;
    q.w2 = w2;
    q.u = r * w;
    q.du = w + r * w1;
    q.d2u = 2 * w1 + r * w2;
    return q;
}

double RadialDistortion::distort(double u, double R) const {
    if (count_ == 0 || !(u > 0)) return u;
    if (!std::isfinite(u)) return std::numeric_limits<double>::quiet_NaN();
    // Bracket [0, hi] with r_u(hi) >= u: the fold, or doubling while the warp increases.
    double hi;
    if (std::isfinite(fold_)) {
        hi = fold_ * R;
        if (undistort(hi, R) < u) return std::numeric_limits<double>::quiet_NaN();
    } else {
        hi = std::max(u, 1e-9);
        for (int i = 0; i < 200 && undistort(hi, R) < u; ++i) hi *= 2;
        if (undistort(hi, R) < u) return std::numeric_limits<double>::quiet_NaN();
    }
    double lo = 0, r = std::min(u, hi);
    for (int it = 0; it < 100; ++it) {
        const RadialWarp q = at(r, R);
        const double f = q.u - u;
        (f < 0 ? lo : hi) = r;
        if (std::abs(f) <= 1e-13 * u) return r;
        double next = r - f / q.du;
        if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);  // bisection when Newton leaves
        if (std::abs(next - r) <= 1e-15 * r) return next;
        r = next;
    }
    return r;
}

void distortedJet(const ModelOps& m, const ModelParams& p, const RadialDistortion& dist, double r,
                  bool second, AlphaJet& j) {
    const RadialWarp q = dist.at(r, p.R);
    AlphaJet a;
    (second ? m.jet : m.slope)(q.u, p, a);
    const double w = q.w, w2 = w * w;
    j.alpha = a.alpha / w;
    j.k = a.k * q.du - a.alpha * q.wr / w2;
    if (!second) return;
    const double w1 = q.wr * r;
    j.d1 = a.d1 * q.du / w - a.alpha * w1 / w2;
    j.d2 = a.d2 * q.du * q.du / w + a.d1 * (q.d2u / w - 2 * q.du * w1 / w2) -
           a.alpha * (q.w2 / w2 - 2 * w1 * w1 / (w2 * w));
}

void distortedRvlDerivatives(const ModelOps& m, const ModelParams& p, const RadialDistortion& dist,
                             double r, const AlphaJet& j, double* dAlphaDR, double* dkDR) {
    if (m.scalesWithRvl) {
        *dAlphaDR = (j.alpha - r * j.d1) / p.R;
        *dkDR = -j.d2 / p.R;
        return;
    }
    const double h = 1e-5 * p.R;
    AlphaJet plus, minus;
    distortedJet(m, ModelParams{p.R + h, p.f}, dist, r, false, plus);
    distortedJet(m, ModelParams{p.R - h, p.f}, dist, r, false, minus);
    *dAlphaDR = (plus.alpha - minus.alpha) / (2 * h);
    *dkDR = (plus.k - minus.k) / (2 * h);
}

double distortedMaxRadius(const ModelOps& m, const ModelParams& p, const RadialDistortion& dist) {
    const double uMax = m.maxRadius(p);
    const double fold = dist.foldRatio() * p.R;
    if (!std::isfinite(uMax)) return fold;
    const double r = dist.distort(uMax, p.R);
    return std::isfinite(r) ? std::min(r, fold) : fold;
}

}  // namespace models
}  // namespace omnilines
}  // namespace cv
