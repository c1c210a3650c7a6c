// SPDX-License-Identifier: Apache-2.0
// The r_vl consensus of one image's line-images (detector_rvl_consensus.hpp): the random-effects
// mean of the votes and the cluster jackknife of the uncertainty the votes share.
#include <catch2/catch.hpp>
#include <cmath>
#include <opencv2/core.hpp>

#include "detector/detector_rvl_consensus.hpp"

using namespace cv::omnilines::detection;

namespace {

//! 40 votes of relative precision 0.5 % about 300 px (seeded), in 4 groups of 10.
std::vector<RvlVote> votesAbout(double rvl, cv::RNG& rng, int count = 40) {
    std::vector<RvlVote> v(count);
    for (RvlVote& x : v) {
        x.sigma = 0.005 * rvl;
        x.rvl = rvl + rng.gaussian(x.sigma);
    }
    return v;
}

}  // namespace

TEST_CASE("r_vl consensus: agreeing votes give their weighted mean and sigma / sqrt(n)",
          "[detector]") {
    cv::RNG rng(11);
    const std::vector<RvlVote> v = votesAbout(300, rng);
    const RvlConsensus c = combineRvlVotes(v);
    double mean = 0;
    for (const RvlVote& x : v) mean += x.rvl / v.size();
    // Equal precisions: the mean of the votes, up to the log-space mean and the weights
    // (s_i / R_i)^-2 that vary with R_i (3.5e-5 here).
    CHECK(c.rvl == Approx(mean).epsilon(1e-4));
    // 1.5 px / sqrt(40) = 0.237 px; the method-of-moments excess scatter of this draw adds 7 %.
    CHECK(c.sigma == Approx(1.5 / std::sqrt(40.0)).epsilon(0.1));
}

TEST_CASE("r_vl cluster jackknife: shared offsets count, independent noise does not add",
          "[detector]") {
    cv::RNG rng(5);
    std::vector<RvlVote> v = votesAbout(300, rng);
    std::vector<int> byIndex(v.size()), interleaved(v.size());
    for (size_t i = 0; i < v.size(); ++i) {
        byIndex[i] = static_cast<int>(i / 10);     // groups 0..3 of consecutive votes
        interleaved[i] = static_cast<int>(i % 4);  // every group a mix
    }
    const RvlConsensus iid = combineRvlVotes(v);
    // Independent votes: the jackknife estimates the same uncertainty as the consensus (within
    // the jackknife's own ~40 % error with 4 groups; measured 0.91 x).
    const double jkIid = groupJackknifeSigma(v, combineRvlVotes(v), byIndex, 4);
    CHECK(jkIid > 0.3 * iid.sigma);
    CHECK(jkIid < 2.5 * iid.sigma);
    // A shared offset per group (-3, -1, +1, +3 px: a lens misfit by elevation band): the mean
    // of 4 group means moves by about sd(offsets) / sqrt(4) = 1.1 px, far above the 0.24 px of
    // the votes' own precision.
    for (size_t i = 0; i < v.size(); ++i) v[i].rvl += -3.0 + 2.0 * byIndex[i];
    const double jkGrouped = groupJackknifeSigma(v, combineRvlVotes(v), byIndex, 4);
    CHECK(jkGrouped > 0.6);  // measured 1.22 px
    CHECK(jkGrouped > 2 * iid.sigma);
    // The same votes grouped without regard to the offsets see far less shared error.
    CHECK(groupJackknifeSigma(v, combineRvlVotes(v), interleaved, 4) <
          0.5 * jkGrouped);  // measured 0.15 px
    // Fewer than three groups: no estimate.
    std::vector<int> two(v.size());
    for (size_t i = 0; i < v.size(); ++i) two[i] = static_cast<int>(i % 2);
    CHECK(groupJackknifeSigma(v, combineRvlVotes(v), two, 2) == 0);
}

TEST_CASE("r_vl cluster jackknife: one group holding the weight does not inflate it",
          "[detector]") {
    cv::RNG rng(9);
    std::vector<RvlVote> v = votesAbout(300, rng, 30);
    std::vector<int> g(v.size());
    for (size_t i = 0; i < v.size(); ++i) g[i] = 1 + static_cast<int>(i % 3);
    // One long, precise line-image (group 0) agrees with the rest: leaving it out moves the
    // consensus to the weak votes' mean, but its share h ~ 1 weights that move by (1 - h)^2.
    v.push_back({300.0, 0.05});
    g.push_back(0);
    const RvlConsensus c = combineRvlVotes(v);
    const double jk = groupJackknifeSigma(v, combineRvlVotes(v), g, 4);
    CHECK(jk < 0.5);  // measured 0.21 px; the weak votes alone: 1.5 / sqrt(30) = 0.27 px
    CHECK(c.rvl == Approx(300).epsilon(1e-3));
}
