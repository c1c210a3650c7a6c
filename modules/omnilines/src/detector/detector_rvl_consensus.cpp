// SPDX-License-Identifier: Apache-2.0
// r_vl from the line-images' own estimates weighted by their information
// (detector_rvl_consensus.hpp).
#include "detector/detector_rvl_consensus.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "geometry/line_image_geometry.hpp"
#include "numerics/robust_statistics.hpp"

namespace cv {
namespace omnilines {
namespace detection {

double ownRvlSigma(const ModelEval& model, double R, const Vec3d& n, const EdgeChains& chains,
                   const std::vector<int>& idx, Point2d pp, double floorPx, int maxPoints,
                   double* rms) {
    const double inf = std::numeric_limits<double>::infinity();
    if (rms) *rms = 0;
    if (idx.size() < 4 || !(R > 0)) return inf;
    Vec3d e1, e2;
    const Vec3d nn = n / norm(n);
    basisOf(nn, e1, e2);
    const size_t stride = std::max<size_t>(1, idx.size() / std::max(4, maxPoints));
    Matx33d JtJ = Matx33d::zeros();
    double sq = 0;
    int used = 0;
    // A line-image reaching beyond the fitted part of the domain fixes no r_vl: its own fit
    // sits at the limit (ModelEval::maxFitRadius()).
    const double rMax = model.maxFitRadius(R) * (1 + 1e-3);
    for (size_t i = 0; i < idx.size(); i += stride) {
        const double cx = chains.x[idx[i]] - pp.x, cy = chains.y[idx[i]] - pp.y;
        if (!(std::hypot(cx, cy) < rMax)) return inf;
        Vec3d dn;
        double dR;
        const double e = residualAndGradient(model, cx, cy, R, nn, &dn, &dR);
        if (!std::isfinite(e) || !std::isfinite(dR)) continue;
        // R enters relatively (log R): the columns are then of comparable size for any R.
        const Vec3d J(dR * R, dn.dot(e1), dn.dot(e2));
        for (int a = 0; a < 3; ++a)
            for (int b = 0; b < 3; ++b) JtJ(a, b) += J[a] * J[b];
        sq += e * e;
        ++used;
    }
    if (used < 4) return inf;
    const double residual = std::sqrt(sq / used);
    if (rms) *rms = residual;
    // Each retained point stands for `stride` points of the chain.
    JtJ *= static_cast<double>(stride);
    Matx33d cov;
    if (invert(JtJ, cov, DECOMP_CHOLESKY) == 0) return inf;
    const double s = std::max(residual, floorPx) * std::sqrt(3.0);
    const double varLogR = cov(0, 0) * s * s;
    if (!(varLogR > 0) || !std::isfinite(varLogR)) return inf;
    return R * std::sqrt(varLogR);
}

RvlConsensus combineRvlVotes(const std::vector<RvlVote>& votes, double rejectZ) {
    CV_Assert(!votes.empty());
    const size_t k = votes.size();
    RvlConsensus out;
    out.inlier.assign(k, 0);
    // In log r_vl: votes are scale-like and their sigmas relative.
    std::vector<double> v(k), s2(k);
    std::vector<unsigned char> usable(k, 0);
    for (size_t i = 0; i < k; ++i) {
        const double R = votes[i].rvl, s = votes[i].sigma / R;
        usable[i] = R > 0 && std::isfinite(R) && std::isfinite(s) && s > 0;
        v[i] = usable[i] ? std::log(R) : 0;
        s2[i] = usable[i] ? s * s : 0;
    }
    const double floor2 = kRvlScatterFloor * kRvlScatterFloor;
    // Start at the densest vote: a kernel density of the votes, each weighted at most as a vote
    // of relative precision kRvlScatterFloor, so that several agreeing votes outweigh one very
    // precise vote elsewhere (a curved contour or a ring whose long arc fixes a wrong r_vl).
    int start = -1;
    double bestDensity = -1;
    for (size_t j = 0; j < k; ++j) {
        if (!usable[j]) continue;
        double density = 0;
        for (size_t i = 0; i < k; ++i) {
            if (!usable[i]) continue;
            const double var = s2[i] + floor2, d = v[i] - v[j];
            density += std::exp(-0.5 * d * d / var) / var;
        }
        if (density > bestDensity) {
            bestDensity = density;
            start = static_cast<int>(j);
        }
    }
    if (start < 0) {
        // No vote with a usable precision: the plain median.
        std::vector<double> values;
        for (const RvlVote& vote : votes) values.push_back(vote.rvl);
        out.rvl = robust::median(values);
        out.sigma = std::numeric_limits<double>::infinity();
        return out;
    }
    double mu = v[start], tau2 = 0, sumW = 0;
    for (int iter = 0; iter < 30; ++iter) {
        // Inliers: within rejectZ of the current mean, with at least the floor as scatter.
        std::vector<unsigned char> in(k, 0);
        for (size_t i = 0; i < k; ++i)
            in[i] = usable[i] &&
                    std::abs(v[i] - mu) <= rejectZ * std::sqrt(s2[i] + std::max(tau2, floor2));
        // DerSimonian-Laird tau^2 over the inliers.
        double sw = 0, sw2 = 0, swx = 0;
        int count = 0;
        for (size_t i = 0; i < k; ++i)
            if (in[i]) {
                const double w = 1 / s2[i];
                sw += w;
                sw2 += w * w;
                swx += w * v[i];
                ++count;
            }
        if (count == 0) break;
        const double fixed = swx / sw;
        double Q = 0;
        for (size_t i = 0; i < k; ++i)
            if (in[i]) Q += (v[i] - fixed) * (v[i] - fixed) / s2[i];
        const double denom = sw - sw2 / sw;
        const double newTau2 =
            count > 1 && denom > 0 ? std::max(0.0, (Q - (count - 1)) / denom) : 0.0;
        double rw = 0, rwx = 0;
        for (size_t i = 0; i < k; ++i)
            if (in[i]) {
                const double w = 1 / (s2[i] + newTau2);
                rw += w;
                rwx += w * v[i];
            }
        const double newMu = rwx / rw;
        const bool settled =
            in == out.inlier && std::abs(newMu - mu) <= 1e-12 && std::abs(newTau2 - tau2) <= 1e-12;
        mu = newMu;
        tau2 = newTau2;
        sumW = rw;
        out.inlier = in;
        if (settled) break;
    }
    out.rvl = std::exp(mu);
    out.tau = std::sqrt(tau2) * out.rvl;
    out.sigma = sumW > 0 ? out.rvl / std::sqrt(sumW) : std::numeric_limits<double>::infinity();
    return out;
}

double groupJackknifeSigma(const std::vector<RvlVote>& votes, const RvlConsensus& full,
                           const std::vector<int>& group, int groups, double rejectZ) {
    CV_Assert(votes.size() == group.size() && votes.size() == full.inlier.size() && groups > 0);
    if (!std::isfinite(full.sigma)) return 0;
    // Each group's share h_g of the consensus's weight (inliers, 1 / (s_i^2 + tau^2) in log).
    const double tauRel = full.tau / full.rvl;
    std::vector<double> share(groups, 0);
    double total = 0;
    for (size_t i = 0; i < votes.size(); ++i) {
        if (!full.inlier[i] || group[i] < 0 || group[i] >= groups) continue;
        const double s = votes[i].sigma / votes[i].rvl, w = 1 / (s * s + tauRel * tauRel);
        share[group[i]] += w;
        total += w;
    }
    if (!(total > 0)) return 0;
    std::vector<RvlVote> rest;
    double ss = 0;
    int G = 0;
    for (int g = 0; g < groups; ++g) {
        if (!(share[g] > 0)) continue;
        rest.clear();
        for (size_t i = 0; i < votes.size(); ++i)
            if (group[i] != g) rest.push_back(votes[i]);
        if (rest.size() < 2) continue;
        const RvlConsensus c = combineRvlVotes(rest, rejectZ);
        if (!std::isfinite(c.rvl) || !std::isfinite(c.sigma)) continue;
        const double h = share[g] / total, d = (1 - h) * (c.rvl - full.rvl);
        ss += d * d;
        ++G;
    }
    return G >= 3 ? std::sqrt(G / (G - 1.0) * ss) : 0.0;
}

}  // namespace detection
}  // namespace omnilines
}  // namespace cv
