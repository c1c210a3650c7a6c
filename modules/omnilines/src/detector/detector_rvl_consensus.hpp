// SPDX-License-Identifier: Apache-2.0
// r_vl from the evidence of the line-images, not from their head count [BC §5, "r_vl = median"
// made robust and weighted]: each line-image's own r_vl comes with the standard deviation its
// curvature information allows (a long arc far from the principal point tells much, a short
// near-radial piece almost nothing), and the votes are combined as a random-effects mean: real
// lenses are not ideal models, so the votes scatter more than their own precision says, and
// that excess (tau) both caps the weight of any single line and goes into the reported sigma.
#ifndef OMNILINES_SRC_DETECTOR_RVL_CONSENSUS_HPP
#define OMNILINES_SRC_DETECTOR_RVL_CONSENSUS_HPP

#include <vector>

#include "detector/detector_internal.hpp"

namespace cv {
namespace omnilines {
namespace detection {

//! One line-image's vote: its own r_vl and that estimate's standard deviation (pixels).
struct RvlVote {
    double rvl = 0;
    double sigma = 0;
};

/** @brief The standard deviation of the own r_vl of one line-image at its fit (R, n).

The Gauss-Newton covariance of (R, n) from the first-order geometric residuals
e_i = d_i / |grad d_i| [BC eq 10, 21-22] of at most @p maxPoints evenly spread points of @p idx:
sigma_R^2 = s^2 [(J^T J)^-1]_RR, with the residual scale s = max(RMS, @p floorPx) inflated by
sqrt(3) for the correlation of neighbouring edge pixels (a blurred edge moves a few pixels of a
chain together). Infinity when the line-image does not fix R (a radial line, a degenerate set).
@param rms if not null, the RMS residual (pixels). */
double ownRvlSigma(const ModelEval& model, double R, const Vec3d& n, const EdgeChains& chains,
                   const std::vector<int>& idx, Point2d principalPoint, double floorPx,
                   int maxPoints, double* rms);

//! The combined r_vl of a set of votes.
struct RvlConsensus {
    double rvl = 0;    //!< the consensus r_vl
    double sigma = 0;  //!< its standard deviation
    double tau = 0;    //!< the scatter of the votes beyond their own precision (pixels)
    std::vector<unsigned char> inlier;  //!< per vote: agrees with the consensus
};

//! The relative scatter the votes of a real lens are assumed to have at least, for gating.
const double kRvlScatterFloor = 0.02;

/** @brief The robust random-effects mean of @p votes, in log r_vl.

Starts at the densest vote (a kernel density whose weights are capped at the precision
kRvlScatterFloor), then repeatedly: the inliers as the votes within @p rejectZ combined standard
deviations sqrt(sigma_i^2 + max(tau^2, floor^2)) of the mean, the excess variance tau^2 by the
method of moments (DerSimonian and Laird) over them, and the mean weighted by
1 / (sigma_i^2 + tau^2). sigma = (sum of the inliers' weights)^-1/2. Votes with a non-finite
sigma do not vote; with none left, the plain median is returned with an infinite sigma. */
RvlConsensus combineRvlVotes(const std::vector<RvlVote>& votes, double rejectZ = 3.0);

/** @brief The delete-a-group jackknife standard deviation of the consensus r_vl (pixels).

The votes of one image are not independent: the lines at one elevation share the lens's
departure from the ideal model there, the lines on one side share the principal point's error,
so which line-images an image happens to have moves its r_vl more than the votes' own scatter
divided by their number says. With the votes grouped by such a shared cause (@p group[i] in
[0, @p groups), negative for none), the consensus R is recomputed without each group g in turn
(R_(-g)). For a weighted mean R_(-g) - R = -h_g / (1 - h_g) (R_g - R), h_g the group's share of
the weight, and Var R = sum_g h_g^2 Var R_g; so with the groups as clusters,
sigma^2 = G / (G - 1) sum_g (1 - h_g)^2 (R_(-g) - R)^2 over the G groups with votes (the
cluster-robust variance, with its small-sample factor). Unlike the plain jackknife it does not
blow up when one group holds most of the weight. @p full is combineRvlVotes(@p votes,
@p rejectZ), which the caller has already. 0 with fewer than 3 groups. */
double groupJackknifeSigma(const std::vector<RvlVote>& votes, const RvlConsensus& full,
                           const std::vector<int>& group, int groups, double rejectZ = 3.0);

}  // namespace detection
}  // namespace omnilines
}  // namespace cv

#endif
