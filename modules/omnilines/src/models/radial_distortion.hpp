// SPDX-License-Identifier: Apache-2.0
// The radial distortion of doc/derivations/radial-distortion.md: a warp of the image about the
// principal point that keeps the circle r = r_vl and the scale at the centre,
//   r_u(r) = r w(r),  w(r) = 1 + sum_{i=1..N} d_i ((r / R)^(2 i + 2) - (r / R)^2),
// so that the pixel at radius r of the real camera sees the ray the ideal model of parameter
// R sees at r_u, and alpha_d(r) = alpha_model(r_u) / w(r) (closed form, no root finding).
// w(0) = 1 because line-images cannot see the scale of alpha (a ray map (x, y, z) ->
// (x, y, k z) takes planes through the viewpoint to planes): a warp free at the centre would
// trade with that invisible scale. N = 0 is the ideal model, exactly: every caller takes the
// ideal path when !active().
#ifndef OMNILINES_SRC_RADIAL_DISTORTION_HPP
#define OMNILINES_SRC_RADIAL_DISTORTION_HPP

#include <vector>

#include "models/camera_models.hpp"

namespace cv {
namespace omnilines {
namespace models {

//! At most this many terms d_1..d_N (doc/derivations/radial-distortion.md).
constexpr int kMaxDistortionTerms = 3;

//! The warp and its derivatives in r at one radius.
struct RadialWarp {
    double w = 1;    //!< r_u / r
    double wr = 0;   //!< w'(r) / r (bounded at r = 0: w is even)
    double w2 = 0;   //!< w''(r)
    double u = 0;    //!< r_u
    double du = 1;   //!< r_u'(r) = w + r w'
    double d2u = 0;  //!< r_u''(r) = 2 w' + r w''
};

class RadialDistortion {
  public:
    RadialDistortion() {}
    /** @throws cv::Exception (StsBadArg) for more than kMaxDistortionTerms terms, a term that
        is not finite, or terms that fold the image inside the circle r = r_vl. */
    explicit RadialDistortion(const std::vector<double>& terms);
    /** Terms already validated, with their foldRatio(): no check and no search for the fold
        (CameraModel keeps the fold of its terms, so that its per-pixel functions skip both). */
    RadialDistortion(const std::vector<double>& terms, double foldRatio);

    bool active() const { return count_ > 0; }
    int count() const { return count_; }
    double term(int i) const { return d_[i]; }
    std::vector<double> terms() const { return std::vector<double>(d_, d_ + count_); }

    //! The warp at radius @p r for r_vl = R.
    RadialWarp at(double r, double R) const;
    //! r_u(r) for r_vl = R.
    double undistort(double r, double R) const { return r * at(r, R).w; }
    /** r with r_u(r) = @p u (the forward map, for rendering and rayToPixel): the single root in
        [0, foldRatio() R]; NaN when @p u is beyond the largest r_u before the fold. Newton from
        r = u, safeguarded by bisection. */
    double distort(double u, double R) const;
    /** The smallest t = r / R > 0 at which r_u'(r) <= 0 (the warp folds the image there), or
        +infinity if it stays increasing up to t = 20. The warp is homogeneous in (r, R), so
        the fold radius is foldRatio() R for every R. */
    double foldRatio() const { return fold_; }

  private:
    int count_ = 0;
    double d_[kMaxDistortionTerms] = {0, 0, 0};
    double fold_ = kInf;
};

/** alpha_d, k_d = alpha_d' / r (and with @p second: alpha_d', alpha_d'') at radius @p r of the
    model @p m distorted by @p dist, from the model's own jet at r_u:
      alpha_d  = A / w
      k_d      = k_A(u) u' - A w_r / w^2                (w_r = w' / r)
      alpha_d' = A' u' / w - A w' / w^2
      alpha_d''= A'' u'^2 / w + A' (u'' / w - 2 u' w' / w^2) - A (w'' / w^2 - 2 w'^2 / w^3)
    with A, A', A'', k_A the model's alpha and derivatives at u = r_u(r) (derivation:
    doc/derivations/radial-distortion.md). */
void distortedJet(const ModelOps& m, const ModelParams& p, const RadialDistortion& dist, double r,
                  bool second, AlphaJet& j);

/** d alpha_d / dR and d k_d / dR at (r, R). The warp is homogeneous of degree one in (r, R),
    so for the models that scale with R alpha_d is too and the ideal identities hold with
    alpha -> alpha_d: dalpha/dR = (alpha - r alpha') / R, dk/dR = -alpha'' / R. Hyper (f fixed
    in pixels) is differentiated by central differences in R. @p j is the jet with second. */
void distortedRvlDerivatives(const ModelOps& m, const ModelParams& p, const RadialDistortion& dist,
                             double r, const AlphaJet& j, double* dAlphaDR, double* dkDR);

/** The largest radius of the distorted model's domain for r_vl = R: the image of the model's
    own domain limit, and never beyond the fold. */
double distortedMaxRadius(const ModelOps& m, const ModelParams& p, const RadialDistortion& dist);

}  // namespace models
}  // namespace omnilines
}  // namespace cv

#endif
