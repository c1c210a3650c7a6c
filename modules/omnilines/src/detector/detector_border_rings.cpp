// SPDX-License-Identifier: Apache-2.0
// Line-images that are rings of the image's borders (detector_internal.hpp, markBorderRings):
// an arc just inside the lens circle or the mirror rim (a bright rim band, a reflection in the
// mount's bevel) or just outside the camera's reflection, concentric with that border. The
// tests of the RANSAC (fitsConcentricCircle) see circles about the principal point only over
// more than 20 deg of azimuth, where a real line bends away from any such circle; shorter arcs
// there, and arcs whose edge is too noisy for half the inlier threshold, pass them. Near a
// border a real line is told from a ring by its curvature alone: at its farthest point from the
// principal point a line-image is more curved than the circle through that point about the
// centre, by 2 a / r^2, a = r'(theta) |sin theta cos theta| / 2 (the apex expansion of
// concentricCircleSpread()'s comment). On the real-calibrated sets (kaidan-omni, fisheye190)
// the arcs of real lines within 10 % of the rim fit a circle about the border's centre 3-20
// times worse than their line-image (0.3-2.5 px against 0.1-0.3 px; circles fitted with a free
// centre land 10-150 px from it), the lens rim's own reflections as well as it (0.77 against
// 0.67 px on Fisheye190deg8).
#include <algorithm>
#include <cmath>
#include <limits>

#include "detector/detector_internal.hpp"

namespace cv {
namespace omnilines {
namespace detection {

namespace {

//! The band of a border, as a share of the outer radius: the rim's bevel and bright band, and
//! the halo of the camera's reflection, lie within it.
const double kBandShare = 0.1;
//! A line-image is near a border when this share of its inliers lies in the band.
const double kNearShare = 0.9;
//! The centre of a ring lies within this of the border circle's (pixels, plus the relative
//! part): the rings of a mirror are concentric with its rim to a pixel or two (kaidan-omni's
//! inner and outer circles: 1.3 px apart).
const double kCentreTolerancePx = 2.0;
const double kCentreTolerance = 0.005;

//! RMS first-order distance of the points to the line-image (R, n).
double lineRms(const ModelEval& model, double R, const Vec3d& n, const EdgeChains& chains,
               const std::vector<int>& inliers, Point2d pp) {
    PointRays rays;
    computeRays(model, R, chains.x.data(), chains.y.data(), inliers, pp, rays);
    const double rms = rmsDistance(rays, n);
    return rms >= 0 ? rms : std::numeric_limits<double>::infinity();
}

//! Share of the points whose distance to @p centre lies in [lo, hi].
double shareWithin(const EdgeChains& chains, const std::vector<int>& idx, Point2d centre, double lo,
                   double hi) {
    if (idx.empty()) return 0;
    size_t in = 0;
    for (int i : idx) {
        const double r = std::hypot(chains.x[i] - centre.x, chains.y[i] - centre.y);
        in += r >= lo && r <= hi;
    }
    return static_cast<double>(in) / idx.size();
}

}  // namespace

bool isBorderRing(const EdgeChains& chains, const ModelEval& model, double R, const Vec3d& n,
                  const std::vector<int>& inliers, Point2d pp, const ValidArea& area) {
    if (inliers.size() < 8 || !area.outerFound || !(area.outerRadius > 0)) return false;
    const double band = kBandShare * area.outerRadius;
    struct Border {
        bool found;
        Point2d centre;
        double lo, hi;
    };
    const Border borders[2] = {
        {true, area.outerCentre, area.outerRadius - band, area.outerRadius + band},
        {area.innerFound && area.innerRadius > 0, area.innerCentre,
         std::max(0.0, area.innerRadius - band), area.innerRadius + band},
    };
    double rms = -1;  // the line-image's, computed once when a border is near
    for (const Border& b : borders) {
        if (!b.found || shareWithin(chains, inliers, b.centre, b.lo, b.hi) < kNearShare) continue;
        if (rms < 0) rms = lineRms(model, R, n, chains, inliers, pp);
        const double bound = kConcentricAmbiguity * rms + kConcentricFloorPx;
        const double spread = concentricCircleSpread(chains, inliers, b.centre, kCentreTolerancePx,
                                                     0.0, bound, kCentreTolerance);
        if (spread <= bound) return true;
    }
    return false;
}

void markBorderRings(const EdgeChains& chains, const ModelEval& model, double R, Point2d pp,
                     const ValidArea& area, std::vector<ChainLine>& lines) {
    if (!area.outerFound) return;
    for (ChainLine& l : lines) {
        if (l.verdict != CANDIDATE_ACCEPTED) continue;
        if (isBorderRing(chains, model, R > 0 ? R : l.rvl, l.normal, l.inliers, pp, area))
            l.verdict = CANDIDATE_CONCENTRIC;
    }
}

}  // namespace detection
}  // namespace omnilines
}  // namespace cv
