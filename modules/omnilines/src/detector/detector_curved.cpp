// SPDX-License-Identifier: Apache-2.0
// Curved contours that only locally fit a line-image (detector_internal.hpp, markCurvedLines):
// the outline of a lamp, a cable, a ring of a mirror. Within the inlier threshold a smooth curve
// can follow a line-image for a long way, but not to the noise level: its residual along the arc
// keeps a systematic shape (measured as the cubic part of the signed residuals,
// residualStructure()), while a true line's residual is edge noise. Measured on rendered corridors
// with painted circles, ellipses and cables (noise sigma 4): the cubic part is at most 0.14 px for
// 95 % of the true lines and at least 0.18 px for 90 % of the false ones; the threshold also
// grows with the edge noise of short lines, which alone would leave a cubic part.
#include <algorithm>
#include <cmath>

#include "detector/detector_internal.hpp"

namespace cv {
namespace omnilines {
namespace detection {

namespace {

//! Short line-images must have their own r_vl within this relative band of the calibration's.
const double kShortRvlBand = 0.1;

//! The points of a line-image in chain order, at most about 400 of them, evenly spread.
void orderedSubset(const std::vector<int>& inliers, std::vector<int>& out) {
    out.clear();
    const size_t stride = std::max<size_t>(1, inliers.size() / 400);
    for (size_t i = 0; i < inliers.size(); i += stride) out.push_back(inliers[i]);
}

}  // namespace

bool misfitsLineImage(const ModelEval& model, double R, const Vec3d& n, const EdgeChains& chains,
                      const std::vector<int>& inliers, Point2d pp, double maxAmplitudePx) {
    std::vector<int> sub;
    orderedSubset(inliers, sub);
    PointRays rays;
    computeRays(model, R, chains.x.data(), chains.y.data(), sub, pp, rays);
    double amplitude, noise;
    residualStructure(rays, n, amplitude, noise);
    // Edge noise alone leaves a cubic part too: about noise sqrt(4 / N_eff) for N_eff
    // independent points, a third of the chain's (a blurred edge moves neighbours together).
    // Twice that is not taken for a curve.
    const int used = std::max(1, static_cast<int>(std::count(rays.valid.begin(), rays.valid.end(),
                                                             static_cast<unsigned char>(1))));
    const double stride = static_cast<double>(inliers.size()) / sub.size();
    const double noiseLevel = 2 * noise * std::sqrt(12.0 / (used * stride));
    return amplitude > std::max(maxAmplitudePx, noiseLevel);
}

void markCurvedLines(const EdgeChains& chains, const ModelEval& model, double R, Point2d pp,
                     const LineImageDetector::Params& params, double rvlScatter,
                     std::vector<ChainLine>& lines) {
    if (!(params.maxSystematicResidualPx > 0)) return;
    for (ChainLine& l : lines) {
        if (l.verdict != CANDIDATE_ACCEPTED) continue;
        const double Rl = R > 0 ? R : l.rvl;
        if (!misfitsLineImage(model, Rl, l.normal, chains, l.inliers, pp,
                              params.maxSystematicResidualPx)) {
            // A short piece of a gently curved contour fits any line-image to the noise level;
            // what it cannot do is agree with the calibration on its own curvature. A short
            // line whose own r_vl lies farther than kShortRvlBand (and 3 scatters) from R is
            // not confirmed as a line.
            if (R > 0 && static_cast<int>(l.inliers.size()) < 2 * params.minInliers) {
                Vec3d n = l.normal;
                const double own = fitLineRvlNear(model, chains.x.data(), chains.y.data(),
                                                  l.inliers, pp, R, R / 1.5, R * 1.5, n, 96);
                if (std::abs(std::log(own / R)) > std::max(kShortRvlBand, 3 * rvlScatter))
                    l.verdict = CANDIDATE_CURVED;
            }
            continue;
        }
        // At a common r_vl a real line of a real lens misfits too: the ideal model is not its
        // lens. Then its own r_vl follows it, and lies within the scatter of the votes.
        if (R > 0 && rvlScatter > 0) {
            Vec3d n = l.normal;
            const double own = fitLineRvlNear(model, chains.x.data(), chains.y.data(), l.inliers,
                                              pp, R, R / 1.5, R * 1.5, n, 128);
            const bool inBand = std::abs(std::log(own / R)) <= 3 * rvlScatter;
            if (inBand && !misfitsLineImage(model, own, n, chains, l.inliers, pp,
                                            params.maxSystematicResidualPx))
                continue;
        }
        l.verdict = CANDIDATE_CURVED;
    }
}

}  // namespace detection
}  // namespace omnilines
}  // namespace cv
