// SPDX-License-Identifier: Apache-2.0
// RANSAC once, as a template over an estimator (the shape of PoseLib's ransac<Estimator>): the
// detector's uncalibrated [BC §5, Algorithm 1] and calibrated loops are two small estimators
// of detector_ransac.cpp. Samples are drawn from windows of an ordered set (the points of one
// edge chain, in chain order): a line-image is a contiguous piece of its chain, so a window
// that lies inside it gives an all-inlier sample far more often than a uniform draw would.
//
// An estimator provides
//   typedef ... Model;
//   int sampleSize() const;      points per minimal sample (at most kMaxSampleSize)
//   int pointCount() const;      size of the ordered set the windows are drawn from
//   int scoredCount() const;     number of points that vote (the denominator of the ratio)
//   void generateModels(const int* positions, std::vector<Model>* models);
//   int scoreModel(const Model& model) const;   votes (inliers among the scored points)
#ifndef OMNILINES_SRC_RANSAC_HPP
#define OMNILINES_SRC_RANSAC_HPP

#include <algorithm>
#include <cmath>
#include <opencv2/core.hpp>
#include <vector>

namespace cv {
namespace omnilines {
namespace detection {

//! Largest minimal sample the loop draws.
constexpr int kMaxSampleSize = 3;

struct RansacOptions {
    int maxAttempts = 100;  //!< the cap on attempts (Params::ransacIterations)
    //! Attempts made however good the first candidates are (min(10, maxAttempts) by default:
    //! a chain's first all-inlier sample is often a poor one, e.g. three close points).
    int minAttempts = 10;
    double confidence = 0.995;  //!< probability of drawing one all-inlier sample
    //! A candidate with at least this share of the scored points ends the attempts (0: never).
    double nearlyAllShare = 0;
    int minWindow = 1;  //!< shortest sampling window (the smallest line-image, in samples)
};

/** Number of attempts that draw an all-inlier sample of @p sampleSize points with probability
    @p confidence when a share @p inlierRatio of the points are inliers:
    log(1 - confidence) / log(1 - w^k) (Fischler and Bolles), at most @p cap, 1 when w^k = 1. */
inline int neededAttempts(double inlierRatio, int sampleSize, double confidence, int cap) {
    const double w = std::pow(std::max(1e-6, std::min(1.0, inlierRatio)), sampleSize);
    if (w >= 1 - 1e-12) return 1;
    const double n = std::log(1 - confidence) / std::log(1 - w);
    return n < cap ? static_cast<int>(std::ceil(n)) : cap;
}

/** The adaptive stopping rule: the number of attempts shrinks to neededAttempts() of the best
    candidate's inlier ratio each time a better candidate is found, never below minAttempts
    (nor above maxAttempts), and to the current attempt when the candidate holds nearly all. */
class AdaptiveStop {
  public:
    AdaptiveStop(const RansacOptions& options, int sampleSize)
        : options_(options), sampleSize_(sampleSize), needed_(options.maxAttempts) {}
    //! Attempts to make in total (the loop runs while attempt < needed()).
    int needed() const { return needed_; }
    //! A better candidate with @p votes of @p scored points was found at attempt @p attempt.
    void improved(int attempt, int votes, int scored) {
        needed_ = std::min(needed_, neededAttempts(double(votes) / scored, sampleSize_,
                                                   options_.confidence, options_.maxAttempts));
        needed_ = std::max(needed_, std::min(options_.minAttempts, options_.maxAttempts));
        if (options_.nearlyAllShare > 0 &&
            votes >= options_.nearlyAllShare * static_cast<double>(scored))
            needed_ = attempt + 1;
    }

  private:
    RansacOptions options_;
    int sampleSize_;
    int needed_;
};

//! A random window [start, start + len) of m samples, at least minLen long (all of it first).
inline void randomWindow(RNG& rng, int attempt, int m, int minLen, int& start, int& len) {
    if (attempt == 0 || m <= minLen || rng.uniform(0, 2) == 0) {
        start = 0;
        len = m;
        return;
    }
    len = rng.uniform(minLen, m + 1);
    start = rng.uniform(0, m - len + 1);
}

//! k sample positions inside a window, one in each of k equal parts of it.
inline void spreadSample(RNG& rng, int start, int len, int k, int* out) {
    for (int j = 0; j < k; ++j) {
        const int a = start + (len * j) / k, b = start + (len * (j + 1)) / k;
        out[j] = b > a ? rng.uniform(a, b) : a;
    }
}

/** Runs RANSAC with @p estimator: per attempt a window, a spread sample in it, the estimator's
    models, each scored; the best is kept in @p best. @p models is scratch (no allocation per
    attempt). @return the best model's votes (0 if no model was scored above 0). */
template <class Estimator>
int ransac(Estimator& estimator, RNG& rng, const RansacOptions& options,
           std::vector<typename Estimator::Model>& models, typename Estimator::Model* best) {
    const int k = estimator.sampleSize();
    CV_DbgAssert(k > 0 && k <= kMaxSampleSize);
    AdaptiveStop stop(options, k);
    int bestVotes = 0;
    for (int attempt = 0; attempt < stop.needed(); ++attempt) {
        int start, len, pos[kMaxSampleSize];
        randomWindow(rng, attempt, estimator.pointCount(), options.minWindow, start, len);
        spreadSample(rng, start, len, k, pos);
        models.clear();
        estimator.generateModels(pos, &models);
        for (const typename Estimator::Model& model : models) {
            const int votes = estimator.scoreModel(model);
            if (votes > bestVotes) {
                bestVotes = votes;
                *best = model;
                stop.improved(attempt, votes, estimator.scoredCount());
            }
        }
    }
    return bestVotes;
}

}  // namespace detection
}  // namespace omnilines
}  // namespace cv

#endif
