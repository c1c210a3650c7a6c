// SPDX-License-Identifier: Apache-2.0
// RANSAC of LineImageDetector [BC §5, Algorithm 1]: per chain, candidates from a minimal
// solver vote with a dynamic threshold [BC Fig 15]; the best one is kept while the chain still
// holds a line-image. Also the calibrated variant used to re-extract every chain once r_vl is
// known. Chains run in cv::parallel_for_, each with its own generator seeded from
// (seed, chain index), so results do not depend on the thread count or scheduling.
#include <algorithm>
#include <cmath>
#include <opencv2/core/utility.hpp>

#include "detector/detector_internal.hpp"
#include "numerics/ransac.hpp"

namespace cv {
namespace omnilines {
namespace detection {

namespace {

//! Largest gap (in chain samples) inside one run of inliers.
const int kMaxGap = 4;
//! Points scored per candidate: the remaining points of a chain, subsampled to about this many.
const int kScoredPoints = 160;
//! RANSAC success probability used for the adaptive number of attempts.
const double kConfidence = 0.995;
//! A candidate that this share of the scored points votes for ends a chain's attempts.
const double kNearlyAll = 0.95;
//! A continuation shorter than this (samples) never makes a run a curved contour.
const int kMinContinuation = 8;
//! Inliers on a circle about the principal point over more than this azimuth are a rim, a ring
//! or an occlusion circle (fitsConcentricCircle); the chains' own test uses the same 20 deg.
const double kConcentricArc = 20 * 3.14159265358979323846 / 180;
//! Share of a continuation that leaves the line-image when the contour is curved.
const double kCurvedShare = 0.3;

/** The longest run of flagged samples along the chain order, gaps of at most kMaxGap samples
    allowed: a line-image is a contiguous piece of its chain. */
void longestRun(const std::vector<int>& remaining, const std::vector<unsigned char>& flag,
                std::vector<int>& run) {
    run.clear();
    std::vector<int> cur;
    int lastIdx = -1;
    for (size_t i = 0; i < remaining.size(); ++i) {
        if (!flag[i]) continue;
        if (!cur.empty() && remaining[i] - lastIdx > kMaxGap + 1) {
            if (cur.size() > run.size()) run.swap(cur);
            cur.clear();
        }
        cur.push_back(remaining[i]);
        lastIdx = remaining[i];
    }
    if (cur.size() > run.size()) run.swap(cur);
}

struct Candidate {
    double R = 0;
    Vec3d n;
    double threshold = 0;
};

/** Algebraic distance [BC eq 10] of the centred point (cx, cy) to the line-image (R, n), and its
    gradient [BC eq 21-22]; false outside the domain. */
bool distanceAt(const ModelEval& m, double R, const Vec3d& n, double cx, double cy, double& d,
                Vec2d* grad) {
    const double r = std::sqrt(cx * cx + cy * cy);
    if (!(r < m.maxRadius(R) * (1 - 1e-9))) return false;
    double a, k;
    m.alphaSlope(r, R, a, k);
    if (!std::isfinite(a)) return false;
    d = n[0] * cx + m.sign * n[1] * cy - n[2] * a;
    if (grad) *grad = Vec2d(n[0] - n[2] * k * cx, m.sign * n[1] - n[2] * k * cy);
    return std::isfinite(d);
}

/** The dynamic threshold of [BC Fig 15]: from each defining point step delta_px along the
    analytic normal of the curve (the gradient of eq 21-22) and evaluate the algebraic distance
    there; the threshold is the mean. Returns 0 when it cannot be formed. */
double dynamicThreshold(const ModelEval& m, double R, const Vec3d& n, const double* cx,
                        const double* cy, int k, double delta) {
    double sum = 0;
    for (int j = 0; j < k; ++j) {
        double d0;
        Vec2d g;
        if (!distanceAt(m, R, n, cx[j], cy[j], d0, &g)) return 0;
        const double gn = norm(g);
        if (!(gn > 0)) return 0;
        double d1;
        if (!distanceAt(m, R, n, cx[j] + delta * g[0] / gn, cy[j] + delta * g[1] / gn, d1, nullptr))
            return 0;
        sum += std::abs(d1 - d0);
    }
    return sum / k;
}

//! Per-thread scratch of one chain's RANSAC.
struct Scratch {
    std::vector<int> remaining, run, scored, all;
    std::vector<unsigned char> flag;
    std::vector<double> cx, cy;  // centred coordinates of the whole chain
    std::vector<Point2d> sample;
    std::vector<Vec2d> grads;
    std::vector<LineImageCandidate> solutions;
    std::vector<Candidate> candidates;         // the models of one RANSAC attempt
    std::vector<double> radius, alpha, slope;  // one vote's radii, alpha and k
    PointRays chainRays;   // rays of the whole chain at the current r_vl, by position in chain
    PointRays rays;        // rays of a subset (the run)
    PointRays sampleRays;  // rays of one minimal sample at a prior's bound
};

//! Flags the points within the threshold of the candidate (algebraic test [BC Fig 15]).
int voteAlgebraic(const ModelEval& m, const Candidate& c, Scratch& s, int b,
                  const std::vector<int>& points, std::vector<unsigned char>* flags) {
    const double rMax = m.maxRadius(c.R) * (1 - 1e-9);
    const size_t n = points.size();
    // The radii, then alpha of all of them in one call of the model's batch (outside the
    // domain at r = 0, unused).
    s.radius.resize(n);
    s.alpha.resize(n);
    s.slope.resize(n);
    for (size_t i = 0; i < n; ++i) {
        const double x = s.cx[points[i] - b], y = s.cy[points[i] - b];
        s.radius[i] = std::sqrt(x * x + y * y);
        s.alpha[i] = s.radius[i] < rMax ? s.radius[i] : 0.0;
    }
    m.ops->slopes(s.alpha.data(), static_cast<int>(n), m.params(c.R), s.alpha.data(),
                  s.slope.data());
    int votes = 0;
    if (flags) flags->assign(n, 0);
    for (size_t i = 0; i < n; ++i) {
        if (!(s.radius[i] < rMax)) continue;
        const double x = s.cx[points[i] - b], y = s.cy[points[i] - b];
        const double d = c.n[0] * x + m.sign * c.n[1] * y - c.n[2] * s.alpha[i];
        if (std::abs(d) < c.threshold) {
            ++votes;
            if (flags) (*flags)[i] = 1;
        }
    }
    return votes;
}

//! The rays of the whole chain [b, e) at r_vl = R, into s.chainRays.
void chainRays(const ModelEval& m, double R, const EdgeChains& chains, int c, Point2d pp,
               Scratch& s) {
    const int b = chains.begin[c], e = chains.begin[c + 1];
    s.all.resize(e - b);
    for (int i = b; i < e; ++i) s.all[i - b] = i;
    computeRays(m, R, chains.x.data(), chains.y.data(), s.all, pp, s.chainRays);
}

//! Copies the chain rays of the points @p idx (global indices, chain starts at @p b).
void gatherRays(const PointRays& from, int b, const std::vector<int>& idx, PointRays& to) {
    const size_t n = idx.size();
    to.resize(n);
    for (size_t i = 0; i < n; ++i) {
        const int j = idx[i] - b;
        to.ax[i] = from.ax[j];
        to.ay[i] = from.ay[j];
        to.az[i] = from.az[j];
        to.k[i] = from.k[j];
        to.valid[i] = from.valid[j];
    }
}

//! Inlier run of a line-image with a pixel threshold on the first-order geometric distance,
//! over the remaining points, using the chain rays.
void pixelRun(const Vec3d& n, int b, double thresholdPx, Scratch& s) {
    s.flag.assign(s.remaining.size(), 0);
    for (size_t i = 0; i < s.remaining.size(); ++i) {
        const int j = s.remaining[i] - b;
        s.flag[i] = s.chainRays.valid[j] && approximateDistance(s.chainRays, j, n) < thresholdPx;
    }
    longestRun(s.remaining, s.flag, s.run);
}

//! Removes the run's points from the remaining ones.
void removeRun(Scratch& s) {
    std::vector<int> keep;
    keep.reserve(s.remaining.size());
    size_t j = 0;
    for (int idx : s.remaining) {
        while (j < s.run.size() && s.run[j] < idx) ++j;
        if (j < s.run.size() && s.run[j] == idx) continue;
        keep.push_back(idx);
    }
    s.remaining.swap(keep);
}

/** True when the run s.run is a circle about the principal point rather than the line-image
    @p n: its points fit such a circle (concentricCircleSpread()) within half the inlier
    threshold, and no clearly worse than the line-image (kConcentricAmbiguity times its RMS
    pixel residual, at the rays s.chainRays of the chain starting at @p b, plus a floor). */
bool fitsConcentricCircle(const EdgeChains& chains, Point2d pp, int b, const Vec3d& n,
                          double thresholdPx, Scratch& s) {
    const double spread =
        concentricCircleSpread(chains, s.run, pp, 3.0, kConcentricArc, 0.5 * thresholdPx);
    if (!(spread < 0.5 * thresholdPx)) return false;
    double sum2 = 0;
    for (int idx : s.run) {
        const double e = approximateDistance(s.chainRays, idx - b, n);
        sum2 += e * e;
    }
    const double lineRms = std::sqrt(sum2 / s.run.size());
    return spread < kConcentricAmbiguity * lineRms + kConcentricFloorPx;
}

/** Final check and normal of one extracted run at the calibration of s.chainRays: refits the
    normal, reselects the run, requires minInliers and minExtentDegrees. */
bool acceptRun(int b, const LineImageDetector::Params& params, Scratch& s, Vec3d& n) {
    for (int pass = 0; pass < 2; ++pass) {
        if (static_cast<int>(s.run.size()) < params.minInliers) return false;
        gatherRays(s.chainRays, b, s.run, s.rays);
        if (!fitNormal(s.rays, 2, n)) return false;
        pixelRun(n, b, params.thresholdPx, s);
    }
    if (static_cast<int>(s.run.size()) < params.minInliers) return false;
    gatherRays(s.chainRays, b, s.run, s.rays);
    return extentDegrees(s.rays, n) >= params.minExtentDegrees;
}

/** The chain's unclaimed samples that continue the run on either side (consecutive, gaps of at
    most kMaxGap samples), at most @p maxEach on each side. */
void continuation(const std::vector<int>& remaining, const std::vector<int>& run, int maxEach,
                  std::vector<int>& out) {
    out.clear();
    if (run.empty()) return;
    const auto first = std::lower_bound(remaining.begin(), remaining.end(), run.front());
    int last = run.front(), taken = 0;
    for (auto it = first; it != remaining.begin() && taken < maxEach;) {
        --it;
        if (last - *it > kMaxGap + 1) break;
        out.push_back(*it);
        last = *it;
        ++taken;
    }
    last = run.back();
    taken = 0;
    for (auto it = std::upper_bound(remaining.begin(), remaining.end(), run.back());
         it != remaining.end() && taken < maxEach; ++it) {
        if (*it - last > kMaxGap + 1) break;
        out.push_back(*it);
        last = *it;
        ++taken;
    }
}

/** True when the run is a piece of a curved contour that only locally fits a line-image: its
    chain (split at corners, so smooth here) continues beyond it for at least kMinContinuation
    samples and a quarter of its length, and the best line-image of run and continuation
    together, with its own r_vl in [R / 1.5, 1.5 R], still leaves more than kCurvedShare of the
    continuation farther than twice the threshold. A real line cut short by the misfit of an
    ideal model (a real lens) is followed by its continuation once r_vl is free; a cable, the
    outline of a lamp or a ring is not. */
bool isCurvedContour(const ModelEval& m, double R, const EdgeChains& chains, Point2d pp,
                     const std::vector<int>& remaining, const std::vector<int>& run,
                     double thresholdPx, Scratch& s) {
    const int maxEach = std::max(kMinContinuation, static_cast<int>(run.size()) / 2);
    std::vector<int>& ext = s.scored;  // free at this point of both bodies
    continuation(remaining, run, maxEach, ext);
    if (static_cast<int>(ext.size()) < std::max(kMinContinuation, static_cast<int>(run.size()) / 4))
        return false;
    std::vector<int> all = run;
    all.insert(all.end(), ext.begin(), ext.end());
    std::sort(all.begin(), all.end());
    Vec3d n(0, 0, 0);
    computeRays(m, R, chains.x.data(), chains.y.data(), all, pp, s.rays);
    if (!fitNormal(s.rays, 2, n)) return false;
    const double Rall =
        fitLineRvlNear(m, chains.x.data(), chains.y.data(), all, pp, R, R / 1.5, R * 1.5, n, 96);
    computeRays(m, Rall, chains.x.data(), chains.y.data(), ext, pp, s.rays);
    return fitShare(s.rays, n, 2 * thresholdPx) < 1 - kCurvedShare;
}

//! The options of both RANSAC loops from the detector's parameters.
RansacOptions ransacOptions(const LineImageDetector::Params& params, double nearlyAllShare) {
    RansacOptions o;
    o.maxAttempts = params.ransacIterations;
    o.minAttempts = std::min(10, params.ransacIterations);
    o.confidence = kConfidence;
    o.nearlyAllShare = nearlyAllShare;
    o.minWindow = params.minInliers;
    return o;
}

/** The uncalibrated estimator [BC §5, Algorithm 1]: a minimal solver's candidates (r_vl, n)
    from 3 points (or 2 with their gradients), each with the dynamic threshold of [BC Fig 15]
    from its defining points, voted for by the scored points with the algebraic distance. */
class UncalibratedEstimator {
  public:
    typedef Candidate Model;
    UncalibratedEstimator(const ModelEval& model, const EdgeChains& chains,
                          const LineImageDetector::Params& params, double lo, double hi, int begin,
                          Scratch& s)
        : model_(model),
          chains_(chains),
          params_(params),
          lo_(lo),
          hi_(hi),
          b_(begin),
          s_(s),
          k_(params.solver == SOLVER_3PT ? 3 : 2),
          hasPrior_(params.rvlMin > 0 || params.rvlMax > 0) {}

    int sampleSize() const { return k_; }
    int pointCount() const { return static_cast<int>(s_.remaining.size()); }
    int scoredCount() const { return static_cast<int>(s_.scored.size()); }

    void generateModels(const int* pos, std::vector<Candidate>* models) {
        double cx[3], cy[3];
        s_.sample.clear();
        s_.grads.clear();
        for (int j = 0; j < k_; ++j) {
            const int g = s_.remaining[pos[j]];
            cx[j] = s_.cx[g - b_];
            cy[j] = s_.cy[g - b_];
            s_.sample.emplace_back(cx[j], cy[j]);
            s_.grads.emplace_back(chains_.dx[g], chains_.dy[g]);
        }
        if (k_ == 3)
            solveLineImageThreePoints(model_.type, model_.hyperFocal, s_.sample, &s_.solutions);
        else
            solveLineImageTwoPointsGradients(model_.type, model_.hyperFocal,
                                             params_.solver == SOLVER_2PT_FIRST ? 1 : 2, s_.sample,
                                             s_.grads, &s_.solutions);
        for (const LineImageCandidate& sol : s_.solutions) {
            Candidate cand;
            if (sol.rvl >= lo_ && sol.rvl <= hi_) {
                const double nn = norm(sol.normal);
                if (!(nn > 0) || !std::isfinite(nn)) continue;
                cand.R = sol.rvl;
                cand.n = sol.normal / nn;
            } else {
                // Outside a prior (Params::rvlMin/rvlMax): the sample's line-image at the
                // prior's nearer bound. The r_vl of a minimal sample from a short or noisy run
                // is often far off while the run does fit a line-image of the prior's range;
                // dropping such samples leaves RANSAC without candidates, and its adaptive
                // stop then runs every chain to the last attempt (a third of the frame rate of
                // omnicalib video, measured). Without a prior the range is only a sanity bound.
                if (!hasPrior_ || !(sol.rvl > 0) || !std::isfinite(sol.rvl)) continue;
                cand.R = sol.rvl < lo_ ? lo_ : hi_;
                if (!sampleNormalAt(cand.R, cx, cy, cand.n)) continue;
            }
            cand.threshold =
                dynamicThreshold(model_, cand.R, cand.n, cx, cy, k_, params_.thresholdPx);
            if (!(cand.threshold > 0) || !std::isfinite(cand.threshold)) continue;
            models->push_back(cand);
        }
    }

    int scoreModel(const Candidate& cand) const {
        return voteAlgebraic(model_, cand, s_, b_, s_.scored, nullptr);
    }

  private:
    //! The normal of the plane through the rays of the sample (centred cx, cy) at r_vl = R.
    bool sampleNormalAt(double R, const double* cx, const double* cy, Vec3d& n) {
        PointRays& rays = s_.sampleRays;
        rays.resize(k_);
        const double rMax = model_.maxRadius(R) * (1 - 1e-9);
        for (int j = 0; j < k_; ++j) {
            const double r = std::sqrt(cx[j] * cx[j] + cy[j] * cy[j]);
            if (!(r < rMax)) return false;
            double a, slope;
            model_.alphaSlope(r, R, a, slope);
            rays.ax[j] = cx[j];
            rays.ay[j] = model_.sign * cy[j];
            rays.az[j] = -a;
            rays.k[j] = slope;
            rays.valid[j] = std::isfinite(a) && std::isfinite(slope);
        }
        n = Vec3d(0, 0, 0);
        return fitNormal(rays, 2, n);
    }

    const ModelEval& model_;
    const EdgeChains& chains_;
    const LineImageDetector::Params& params_;
    double lo_, hi_;
    int b_;
    Scratch& s_;
    int k_;
    bool hasPrior_;
};

/** The calibrated estimator: r_vl known, the plane through the rays of two points [BC eq 12],
    voted for by every stride-th remaining point with the first-order geometric distance in
    pixels. */
class CalibratedEstimator {
  public:
    typedef Vec3d Model;
    CalibratedEstimator(const PointRays& rays, const std::vector<int>& local, int stride,
                        double thresholdPx)
        : all_(rays), local_(local), stride_(stride), thresholdPx_(thresholdPx) {}

    int sampleSize() const { return 2; }
    int pointCount() const { return static_cast<int>(local_.size()); }
    int scoredCount() const {
        const int m = pointCount();
        return (m + stride_ - 1) / stride_;
    }

    void generateModels(const int* pos, std::vector<Vec3d>* models) const {
        const int i1 = local_[pos[0]], i2 = local_[pos[1]];
        if (!all_.valid[i1] || !all_.valid[i2]) return;
        // Two rays span the plane [BC eq 12].
        Vec3d n = Vec3d(all_.ax[i1], all_.ay[i1], all_.az[i1])
                      .cross(Vec3d(all_.ax[i2], all_.ay[i2], all_.az[i2]));
        const double nn = norm(n);
        if (!(nn > 0)) return;
        models->push_back(n / nn);
    }

    int scoreModel(const Vec3d& n) const {
        int votes = 0;
        const int m = pointCount();
        for (int i = 0; i < m; i += stride_)
            votes +=
                all_.valid[local_[i]] && approximateDistance(all_, local_[i], n) < thresholdPx_;
        return votes;
    }

  private:
    const PointRays& all_;
    const std::vector<int>& local_;
    int stride_;
    double thresholdPx_;
};

class UncalibratedBody : public ParallelLoopBody {
  public:
    UncalibratedBody(const EdgeChains& chains, const std::vector<int>& selected,
                     const ModelEval& model, Point2d pp, double lo, double hi,
                     const LineImageDetector::Params& params,
                     std::vector<std::vector<ChainLine> >& out)
        : chains_(chains),
          selected_(selected),
          model_(model),
          pp_(pp),
          lo_(lo),
          hi_(hi),
          params_(params),
          out_(out) {}

    void operator()(const Range& range) const override {
        Scratch s;
        for (int j = range.start; j < range.end; ++j) processChain(selected_[j], s, out_[j]);
    }

  private:
    void processChain(int c, Scratch& s, std::vector<ChainLine>& lines) const {
        RNG rng(chainSeed(params_.seed, c));
        const int b = chains_.begin[c], e = chains_.begin[c + 1];
        s.cx.resize(e - b);
        s.cy.resize(e - b);
        for (int i = b; i < e; ++i) {
            s.cx[i - b] = chains_.x[i] - pp_.x;
            s.cy[i - b] = chains_.y[i] - pp_.y;
        }
        s.remaining.resize(e - b);
        for (int i = b; i < e; ++i) s.remaining[i - b] = i;
        UncalibratedEstimator estimator(model_, chains_, params_, lo_, hi_, b, s);
        const RansacOptions options = ransacOptions(params_, kNearlyAll);
        while (static_cast<int>(lines.size()) < params_.maxLinesPerChain &&
               static_cast<int>(s.remaining.size()) >= params_.minInliers) {
            const int m = static_cast<int>(s.remaining.size());
            // The points that vote: the remaining ones, evenly subsampled.
            s.scored.clear();
            const int stride = std::max(1, m / kScoredPoints);
            for (int i = 0; i < m; i += stride) s.scored.push_back(s.remaining[i]);
            Candidate best;
            const int bestVotes = ransac(estimator, rng, options, s.candidates, &best);
            if (bestVotes < 3) break;
            // All the remaining points vote for the best candidate; its longest run is the
            // line-image. Local optimisation: r_vl and the normal fitted to the run, then the run
            // reselected with the pixel threshold.
            voteAlgebraic(model_, best, s, b, s.remaining, &s.flag);
            longestRun(s.remaining, s.flag, s.run);
            if (static_cast<int>(s.run.size()) < params_.minInliers) break;
            Vec3d n = best.n;
            const double R =
                fitLineRvl(model_, chains_.x.data(), chains_.y.data(), s.run, pp_,
                           std::max(lo_, best.R / 1.5), std::min(hi_, best.R * 1.5), n, 96);
            chainRays(model_, R, chains_, c, pp_, s);
            pixelRun(n, b, params_.thresholdPx, s);
            if (!acceptRun(b, params_, s, n)) break;
            ChainLine line;
            line.chain = c;
            line.rvl = fitLineRvlNear(model_, chains_.x.data(), chains_.y.data(), s.run, pp_, R,
                                      std::max(lo_, R / 1.2), std::min(hi_, R * 1.2), n, 64);
            line.normal = n;
            line.inliers = s.run;
            if (isConcentricPlane(n, params_.concentricTiltDegrees) ||
                fitsConcentricCircle(chains_, pp_, b, n, params_.thresholdPx, s))
                line.verdict = CANDIDATE_CONCENTRIC;
            else if (isCurvedContour(model_, line.rvl, chains_, pp_, s.remaining, s.run,
                                     params_.thresholdPx, s))
                line.verdict = CANDIDATE_CURVED;
            lines.push_back(line);
            removeRun(s);
        }
    }

    const EdgeChains& chains_;
    const std::vector<int>& selected_;
    ModelEval model_;
    Point2d pp_;
    double lo_, hi_;
    const LineImageDetector::Params& params_;
    std::vector<std::vector<ChainLine> >& out_;
};

class CalibratedBody : public ParallelLoopBody {
  public:
    CalibratedBody(const EdgeChains& chains, const std::vector<int>& ids, const ModelEval& model,
                   double R, Point2d pp, const LineImageDetector::Params& params,
                   std::vector<std::vector<ChainLine> >& out)
        : chains_(chains), ids_(ids), model_(model), R_(R), pp_(pp), params_(params), out_(out) {}

    void operator()(const Range& range) const override {
        Scratch s;
        for (int j = range.start; j < range.end; ++j) processChain(ids_[j], s, out_[j]);
    }

  private:
    void processChain(int c, Scratch& s, std::vector<ChainLine>& lines) const {
        RNG rng(chainSeed(params_.seed, c) ^ 0x5bd1e995ull);
        const int b = chains_.begin[c], e = chains_.begin[c + 1];
        s.remaining.resize(e - b);
        for (int i = b; i < e; ++i) s.remaining[i - b] = i;
        // Rays of the whole chain at the known calibration, computed once.
        chainRays(model_, R_, chains_, c, pp_, s);
        const PointRays& all = s.chainRays;
        std::vector<int> local;  // positions in the chain of the remaining points
        std::vector<Vec3d> normals;
        const RansacOptions options = ransacOptions(params_, 0.0);  // no early end
        while (static_cast<int>(lines.size()) < params_.maxLinesPerChain &&
               static_cast<int>(s.remaining.size()) >= params_.minInliers) {
            const int m = static_cast<int>(s.remaining.size());
            local.resize(m);
            for (int i = 0; i < m; ++i) local[i] = s.remaining[i] - b;
            const int stride = std::max(1, m / kScoredPoints);
            CalibratedEstimator estimator(all, local, stride, params_.thresholdPx);
            Vec3d best;
            const int bestVotes = ransac(estimator, rng, options, normals, &best);
            if (bestVotes < 2) break;
            pixelRun(best, b, params_.thresholdPx, s);
            Vec3d n = best;
            if (!acceptRun(b, params_, s, n)) break;
            ChainLine line;
            line.chain = c;
            line.rvl = R_;
            line.normal = n;
            line.inliers = s.run;
            if (isConcentricPlane(n, params_.concentricTiltDegrees) ||
                fitsConcentricCircle(chains_, pp_, b, n, params_.thresholdPx, s))
                line.verdict = CANDIDATE_CONCENTRIC;
            else if (isCurvedContour(model_, R_, chains_, pp_, s.remaining, s.run,
                                     params_.thresholdPx, s))
                line.verdict = CANDIDATE_CURVED;
            lines.push_back(line);
            removeRun(s);
        }
    }

    const EdgeChains& chains_;
    const std::vector<int>& ids_;
    const ModelEval& model_;
    double R_;
    Point2d pp_;
    const LineImageDetector::Params& params_;
    std::vector<std::vector<ChainLine> >& out_;
};

}  // namespace

void countRejected(std::vector<ChainLine>& lines, RejectionCounts& counts) {
    size_t kept = 0;
    for (size_t i = 0; i < lines.size(); ++i) {
        const int verdict = lines[i].verdict;
        if (verdict == CANDIDATE_CONCENTRIC) ++counts.concentric;
        if (verdict == CANDIDATE_CURVED) ++counts.curved;
        if (verdict != CANDIDATE_ACCEPTED) continue;
        if (kept != i) lines[kept] = std::move(lines[i]);  // never a self-move (empties vectors)
        ++kept;
    }
    lines.resize(kept);
}

namespace {

void flatten(std::vector<std::vector<ChainLine> >& perChain, std::vector<ChainLine>& out) {
    out.clear();
    for (auto& v : perChain)
        for (auto& l : v) out.push_back(std::move(l));
}

}  // namespace

void ransacUncalibrated(const EdgeChains& chains, const std::vector<int>& selected,
                        const ModelEval& model, Point2d principalPoint, double rvlLo, double rvlHi,
                        const LineImageDetector::Params& params, std::vector<ChainLine>& out) {
    std::vector<std::vector<ChainLine> > perChain(selected.size());
    parallel_for_(
        Range(0, static_cast<int>(selected.size())),
        UncalibratedBody(chains, selected, model, principalPoint, rvlLo, rvlHi, params, perChain));
    flatten(perChain, out);
}

void ransacCalibrated(const EdgeChains& chains, const std::vector<int>& chainIds,
                      const ModelEval& model, double R, Point2d principalPoint,
                      const LineImageDetector::Params& params, std::vector<ChainLine>& out) {
    std::vector<std::vector<ChainLine> > perChain(chainIds.size());
    parallel_for_(Range(0, static_cast<int>(chainIds.size())),
                  CalibratedBody(chains, chainIds, model, R, principalPoint, params, perChain));
    flatten(perChain, out);
}

uint64_t chainSeed(int seed, int index) {
    // splitmix64 of the pair: nearby seeds and indices give unrelated streams.
    uint64_t z =
        (static_cast<uint64_t>(static_cast<uint32_t>(seed)) << 32) ^ static_cast<uint32_t>(index);
    z += 0x9E3779B97F4A7C15ull;
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    z ^= z >> 31;
    return z ? z : 1;
}

}  // namespace detection
}  // namespace omnilines
}  // namespace cv
