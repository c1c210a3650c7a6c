// SPDX-License-Identifier: Apache-2.0
// Grouping of the pieces of one line-image spread over several chains, once r_vl is known: a
// line seen in pieces (tile edges cut at every checkerboard corner, a line behind an occluder,
// two chains of one edge meeting at a junction) is one plane through the viewpoint. Pieces too
// short to be line-images alone are fitted, then grouped with the line-images and with each
// other when their points lie on the same curve.
#include <algorithm>
#include <cmath>

#include "detector/detector_internal.hpp"

namespace cv {
namespace omnilines {
namespace detection {

namespace {

//! Largest angle between two normals of one group, a quick test before the points are checked.
const double kMaxNormalAngleDeg = 0.5;
//! Share of a piece's points that must lie within the pixel threshold of the group's curve.
const double kFitShare = 0.9;

struct Piece {
    std::vector<int> points;  // global indices, ascending
    Vec3d normal;
    int chain;
    bool accepted;  // an already accepted line-image
    int group = -1;
    PointRays rays;  // of the points at the calibration, computed once
};

void raysOf(const ModelEval& m, double R, const EdgeChains& chains, Point2d pp,
            const std::vector<int>& idx, PointRays& rays) {
    computeRays(m, R, chains.x.data(), chains.y.data(), idx, pp, rays);
}

bool similar(const Vec3d& a, const Vec3d& b) {
    return std::abs(a.dot(b)) > std::cos(kMaxNormalAngleDeg * models::kPi / 180);
}

//! An arc of the great circle of a plane: centre angle and half width, radians.
struct Arc {
    double centre, half;
};

//! The arc covered by the rays on the great circle of @p n (coveredArc()).
Arc arcOf(const PointRays& rays, const Vec3d& n) {
    double start, width;
    coveredArc(rays, n, start, width);
    return Arc{start + 0.5 * width, 0.5 * width};
}

/** True when the arcs overlap by more than @p tolerance radians. Pieces of one line-image
    continue each other along the curve; a piece beside a member (the other edge of a band, a
    parallel line converging toward the same vanishing point) overlaps it. */
bool overlaps(const Arc& a, const Arc& b, double tolerance) {
    double d = std::fmod(std::abs(a.centre - b.centre), 2 * models::kPi);
    if (d > models::kPi) d = 2 * models::kPi - d;
    return a.half + b.half - d > tolerance;
}

}  // namespace

void mergePieces(const EdgeChains& chains, const ModelEval& m, double R, Point2d pp,
                 const LineImageDetector::Params& params, std::vector<ChainLine>& lines) {
    const double threshold = params.thresholdPx;
    const int minPiece = std::max(10, params.minInliers / 3);
    // Pieces: the line-images, then the runs of unused points of every chain that one plane
    // fits (at least minPiece points, kFitShare of them within the threshold).
    std::vector<Piece> pieces;
    std::vector<unsigned char> used(chains.x.size(), 0);
    for (const ChainLine& l : lines) {
        for (int g : l.inliers) used[g] = 1;
        pieces.push_back(Piece{l.inliers, l.normal, l.chain, true, -1, PointRays()});
        raysOf(m, R, chains, pp, l.inliers, pieces.back().rays);
    }
    PointRays rays;
    std::vector<int> run;
    for (int c = 0; c < chains.count(); ++c) {
        for (int i = chains.begin[c]; i <= chains.begin[c + 1]; ++i) {
            if (i < chains.begin[c + 1] && !used[i]) {
                run.push_back(i);
                continue;
            }
            if (static_cast<int>(run.size()) >= minPiece) {
                raysOf(m, R, chains, pp, run, rays);
                Vec3d n(0, 0, 0);
                if (fitNormal(rays, 2, n) && fitShare(rays, n, threshold) >= kFitShare) {
                    pieces.push_back(Piece{run, n, c, false, -1, rays});
                }
            }
            run.clear();
        }
    }
    // Greedy grouping, line-images first and longer pieces first.
    std::vector<int> order(pieces.size());
    for (size_t i = 0; i < order.size(); ++i) order[i] = static_cast<int>(i);
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
        if (pieces[a].accepted != pieces[b].accepted) return pieces[a].accepted;
        return pieces[a].points.size() > pieces[b].points.size();
    });
    std::vector<ChainLine> out;
    for (int s : order) {
        if (pieces[s].group >= 0) continue;
        Piece& seed = pieces[s];
        seed.group = static_cast<int>(out.size());
        std::vector<int> members{s};
        std::vector<int> points = seed.points;
        Vec3d n = seed.normal;
        std::vector<Arc> arcs;
        arcs.push_back(arcOf(seed.rays, n));
        const double tolerance = 1.0 * models::kPi / 180;
        for (int t : order) {
            Piece& p = pieces[t];
            if (p.group >= 0 || !similar(n, p.normal)) continue;
            if (fitShare(p.rays, n, threshold) < kFitShare) continue;
            const Arc arc = arcOf(p.rays, n);
            bool beside = false;
            for (const Arc& a : arcs) beside = beside || overlaps(a, arc, tolerance);
            if (beside) continue;
            // Joined: refit the plane through all the points, and keep it only if every
            // member still fits it (no drift toward a neighbouring curve).
            std::vector<int> joined = points;
            joined.insert(joined.end(), p.points.begin(), p.points.end());
            raysOf(m, R, chains, pp, joined, rays);
            Vec3d nj = n;
            if (!fitNormal(rays, 2, nj)) continue;
            bool allFit = true;
            for (size_t k = 0; k <= members.size() && allFit; ++k)
                allFit = fitShare(k < members.size() ? pieces[members[k]].rays : p.rays, nj,
                                  threshold) >= kFitShare;
            if (!allFit) continue;
            p.group = seed.group;
            members.push_back(t);
            arcs.push_back(arc);
            points.swap(joined);
            n = nj;
        }
        std::sort(points.begin(), points.end());
        raysOf(m, R, chains, pp, points, rays);
        const bool keep = seed.accepted || (members.size() >= 2 &&
                                            static_cast<int>(points.size()) >= params.minInliers &&
                                            extentDegrees(rays, n) >= params.minExtentDegrees);
        if (!keep) {
            for (int t : members) pieces[t].group = -2;  // tried; stays unused
            continue;
        }
        ChainLine l;
        l.chain = seed.chain;
        l.rvl = R;
        l.normal = n[2] < 0 ? -n : n;
        l.inliers = points;
        out.push_back(std::move(l));
    }
    lines.swap(out);
}

}  // namespace detection
}  // namespace omnilines
}  // namespace cv
