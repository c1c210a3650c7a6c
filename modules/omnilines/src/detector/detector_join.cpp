// SPDX-License-Identifier: Apache-2.0
// Joining the pieces of one 3D line before r_vl is known (detector_internal.hpp, joinPieces):
// a chessboard row, a door frame behind an occluder or a wall edge cut by a lamp is found as
// several short line-images, each with a poorly determined r_vl of its own; joined, their arc is
// long and its curvature fixes r_vl, which is where the information of a real image is.
#include <algorithm>
#include <cmath>

#include "detector/detector_internal.hpp"

namespace cv {
namespace omnilines {
namespace detection {

namespace {

//! Pieces whose normals at the provisional r_vl are farther apart than this are never joined.
const double kMaxNormalAngleDeg = 4.0;
//! Share of each piece's points that must lie within the pixel threshold of the joint curve.
const double kFitShare = 0.85;
//! Pieces may overlap along their great circle by at most this (degrees): more is a parallel
//! line beside it (the other edge of a band), not a continuation.
const double kMaxOverlapDeg = 1.0;
//! The joined line may have gaps (occluders, the other colour of a chessboard) of at most this
//! along its great circle (degrees): with three free parameters any two distant arcs fit one
//! curve, and such a union would vote with the precision of a long arc it does not have.
const double kMaxGapDeg = 25.0;
//! Before the joint fit, a candidate must have this share of its points within this multiple of
//! the threshold of the seed's line-image at the provisional r_vl (a wrong R0 bends it).
const double kPrecheckShare = 0.5, kPrecheckFactor = 4.0;
//! The union's RMS residual may exceed the pieces' pooled RMS by this factor and offset (px).
const double kRmsFactor = 1.25, kRmsOffsetPx = 0.05;

struct Piece {
    PointRays raysAtR0;   //!< the piece's rays at the provisional r_vl (every seed's precheck)
    Vec3d normalAtR0;     //!< normal at the provisional r_vl
    double start, width;  //!< arc on the great circle of normalAtR0 (radians)
    int group = -1;
};

//! Overlap (radians) of two arcs of (nearly) the same great circle.
double overlap(double s1, double w1, double s2, double w2) {
    // Centre distance on the circle, then the overlap of two intervals of half widths w/2.
    double d = std::fmod(std::abs((s1 + 0.5 * w1) - (s2 + 0.5 * w2)), 2 * models::kPi);
    if (d > models::kPi) d = 2 * models::kPi - d;
    return 0.5 * (w1 + w2) - d;
}

//! The largest gap (radians) between the rays along the great circle of n, the outer gap (the
//! complement of the extent) excluded.
double largestInnerGap(const PointRays& rays, const Vec3d& n) {
    std::vector<double> a;
    greatCircleAngles(rays, n, a);
    if (a.size() < 2) return 0;
    double first = a.front() + 2 * models::kPi - a.back(), second = 0;
    for (size_t i = 1; i < a.size(); ++i) {
        const double g = a[i] - a[i - 1];
        if (g > first) {
            second = first;
            first = g;
        } else if (g > second) {
            second = g;
        }
    }
    return second;
}

//! RMS first-order distance of the valid rays to the line-image n.
double rmsResidual(const PointRays& rays, const Vec3d& n) {
    double sq = 0;
    int used = 0;
    for (size_t i = 0; i < rays.ax.size(); ++i)
        if (rays.valid[i]) {
            const double e = approximateDistance(rays, i, n);
            sq += e * e;
            ++used;
        }
    return used ? std::sqrt(sq / used) : 0;
}

}  // namespace

void joinPieces(const EdgeChains& chains, const ModelEval& model, double R0, double rvlLo,
                double rvlHi, Point2d pp, const LineImageDetector::Params& params,
                std::vector<ChainLine>& lines) {
    if (lines.size() < 2 || !(R0 > 0)) return;
    const float* x = chains.x.data();
    const float* y = chains.y.data();
    PointRays rays;
    std::vector<Piece> pieces(lines.size());
    std::vector<double> ownRms(lines.size());
    for (size_t i = 0; i < lines.size(); ++i) {
        PointRays& atR0 = pieces[i].raysAtR0;
        computeRays(model, R0, x, y, lines[i].inliers, pp, atR0);
        Vec3d n = lines[i].normal;
        if (!fitNormal(atR0, 2, n)) n = lines[i].normal;
        pieces[i].normalAtR0 = n;
        coveredArc(atR0, n, pieces[i].start, pieces[i].width);
        computeRays(model, lines[i].rvl, x, y, lines[i].inliers, pp, rays);
        ownRms[i] = rmsResidual(rays, lines[i].normal);
    }
    const double maxGap = kMaxGapDeg * models::kPi / 180;
    std::vector<int> order(lines.size());
    for (size_t i = 0; i < order.size(); ++i) order[i] = static_cast<int>(i);
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
        return lines[a].inliers.size() > lines[b].inliers.size();
    });
    const double cosGate = std::cos(kMaxNormalAngleDeg * models::kPi / 180);
    const double maxOverlap = kMaxOverlapDeg * models::kPi / 180;
    std::vector<ChainLine> out;
    for (int s : order) {
        if (pieces[s].group >= 0) continue;
        pieces[s].group = static_cast<int>(out.size());
        std::vector<int> members{s};
        ChainLine joined = lines[s];
        bool ownRvlStale = false;
        for (int t : order) {
            if (pieces[t].group >= 0) continue;
            // Near a member's plane, continuing one within the largest gap, beside none.
            bool near = false, beside = false, close = false;
            for (int m : members) {
                const double o =
                    overlap(pieces[m].start, pieces[m].width, pieces[t].start, pieces[t].width);
                near = near || std::abs(pieces[m].normalAtR0.dot(pieces[t].normalAtR0)) >= cosGate;
                beside = beside || o > maxOverlap;
                close = close || o >= -maxGap;
            }
            if (!near || beside || !close) continue;
            // A cheap look first: most candidates miss the seed's curve at R0 by far.
            if (fitShare(pieces[t].raysAtR0, pieces[s].normalAtR0,
                         kPrecheckFactor * params.thresholdPx) < kPrecheckShare)
                continue;
            // The union with its own r_vl and normal; every member must still fit it.
            std::vector<int> pts = joined.inliers;
            pts.insert(pts.end(), lines[t].inliers.begin(), lines[t].inliers.end());
            std::sort(pts.begin(), pts.end());
            // The pooled RMS of the pieces on their own fits, point-weighted.
            double pooled = 0, count = 0;
            for (size_t k = 0; k <= members.size(); ++k) {
                const int idx = k < members.size() ? members[k] : t;
                const double np = static_cast<double>(lines[idx].inliers.size());
                pooled += np * ownRms[idx] * ownRms[idx];
                count += np;
            }
            pooled = std::sqrt(pooled / count);
            const auto unionFits = [&](double R, const Vec3d& n) {
                computeRays(model, R, x, y, pts, pp, rays);
                if (largestInnerGap(rays, n) > maxGap) return false;
                if (rmsResidual(rays, n) > kRmsFactor * pooled + kRmsOffsetPx) return false;
                // Each member's share within the threshold, from the union's rays (the
                // members' points are among the sorted pts).
                for (size_t k = 0; k <= members.size(); ++k) {
                    const std::vector<int>& own =
                        k < members.size() ? lines[members[k]].inliers : lines[t].inliers;
                    int in = 0, valid = 0;
                    for (int g : own) {
                        const size_t i = std::lower_bound(pts.begin(), pts.end(), g) - pts.begin();
                        if (!rays.valid[i]) continue;
                        ++valid;
                        in += approximateDistance(rays, i, n) < params.thresholdPx;
                    }
                    if ((valid ? double(in) / valid : 0) < kFitShare) return false;
                }
                return true;
            };
            // First at the group's own r_vl with only the normal refitted (cheap, and enough
            // where the r_vl is right); then with the r_vl free as well.
            double R = joined.rvl;
            Vec3d n = joined.normal;
            computeRays(model, R, x, y, pts, pp, rays);
            bool fits = fitNormal(rays, 2, n) && unionFits(R, n);
            bool refitted = false;
            if (!fits) {
                n = joined.normal;
                R = fitLineRvl(model, x, y, pts, pp, std::max(rvlLo, R0 / 1.5),
                               std::min(rvlHi, R0 * 1.5), n, 128);
                fits = unionFits(R, n);
                refitted = true;
            }
            if (!fits) continue;
            pieces[t].group = pieces[s].group;
            members.push_back(t);
            joined.inliers.swap(pts);
            joined.normal = n;
            joined.rvl = R;
            ownRvlStale = !refitted;
        }
        // The group's own r_vl, once, when joins at a fixed r_vl left it unrefined.
        if (ownRvlStale)
            joined.rvl = fitLineRvlNear(model, x, y, joined.inliers, pp, joined.rvl,
                                        std::max(rvlLo, R0 / 1.5), std::min(rvlHi, R0 * 1.5),
                                        joined.normal, 128);
        out.push_back(std::move(joined));
    }
    lines.swap(out);
}

}  // namespace detection
}  // namespace omnilines
}  // namespace cv
