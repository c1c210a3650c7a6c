// SPDX-License-Identifier: Apache-2.0
// evaluateLineImages: is a reported line-image the image of a true 3D line of a render? The
// matching rule of the detector benchmarks (precision, recall) and of their tests.
#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <opencv2/imgproc.hpp>
#include <set>

#include "opencv2/omnilines/synthetic_scene.hpp"

namespace cv {
namespace omnilines {

namespace {

constexpr double kPi = 3.14159265358979323846;

/** The curves of a truth (polylines, points <= truthStepPixels apart) in a grid of cells, to
    find the curves near a pixel. */
class PolylineIndex {
  public:
    PolylineIndex(Size size, double radius)
        : cell_(std::max(4.0, radius + 1)),
          cols_(static_cast<int>(size.width / cell_) + 3),
          radius_(radius) {}

    //! Adds the curve @p id, in pieces of at most 1 px filed under their midpoints (a pixel
    //! within the radius of a piece is then at most one cell from its midpoint's cell).
    void add(const std::vector<std::vector<Point2d> >& polylines, int id) {
        for (const std::vector<Point2d>& poly : polylines)
            for (size_t i = 1; i < poly.size(); ++i) {
                const Point2d a = poly[i - 1], d = poly[i] - poly[i - 1];
                const int n = std::max(1, static_cast<int>(std::ceil(norm(d))));
                for (int k = 0; k < n; ++k) {
                    const Point2d p0 = a + d * (static_cast<double>(k) / n);
                    const Point2d p1 = a + d * (static_cast<double>(k + 1) / n);
                    const Point2d m = 0.5 * (p0 + p1);
                    grid_[key(m.y) * cols_ + key(m.x)].push_back(Piece{p0, p1, id});
                }
            }
    }

    //! The ids of the curves within the radius of @p p.
    void near(Point2d p, std::set<int>& out) const {
        out.clear();
        const int64_t cx = key(p.x), cy = key(p.y);
        for (int64_t dy = -1; dy <= 1; ++dy)
            for (int64_t dx = -1; dx <= 1; ++dx) {
                const auto it = grid_.find((cy + dy) * cols_ + cx + dx);
                if (it == grid_.end()) continue;
                for (const Piece& s : it->second)
                    if (distance(p, s) <= radius_) out.insert(s.id);
            }
    }

  private:
    struct Piece {
        Point2d a, b;
        int id;
    };
    int64_t key(double v) const { return static_cast<int64_t>(std::floor(v / cell_)) + 1; }
    static double distance(Point2d p, const Piece& s) {
        const Point2d d = s.b - s.a;
        const double len2 = d.dot(d);
        const double t = len2 > 0 ? std::max(0.0, std::min(1.0, (p - s.a).dot(d) / len2)) : 0;
        return norm(p - (s.a + t * d));
    }
    double cell_;
    int64_t cols_;
    double radius_;
    std::map<int64_t, std::vector<Piece> > grid_;
};

//! Truth lines whose planes are within @p degrees share a group (one line-image).
std::vector<int> planeGroups(const std::vector<SyntheticSegment>& lines, double degrees) {
    const double c = std::cos(degrees * kPi / 180);
    std::vector<int> group(lines.size(), -1);
    int groups = 0;
    for (size_t i = 0; i < lines.size(); ++i) {
        if (group[i] >= 0) continue;
        group[i] = groups;
        for (size_t j = i + 1; j < lines.size(); ++j)
            if (group[j] < 0 && std::abs(lines[i].normal.dot(lines[j].normal)) > c)
                group[j] = groups;
        ++groups;
    }
    return group;
}

double largestChordDistance(const std::vector<Point2d>& piece) {
    if (piece.size() < 3) return 0;
    const Point2d a = piece.front(), d = piece.back() - piece.front();
    const double len = norm(d);
    double worst = 0;
    for (const Point2d& p : piece) {
        const Point2d q = p - a;
        worst = std::max(worst, len > 0 ? std::abs(q.x * d.y - q.y * d.x) / len : norm(q));
    }
    return worst;
}

/** The long, curved truth lines measured on their parts inside the scene area shrunk by the
    margin (and the image frame): a detector ignores edges next to the border of its valid area
    by design. */
std::vector<int> expectedLines(const SyntheticImage& truth, const TruthMatchParams& p) {
    Mat inside;
    const int m = std::max(0, p.borderMarginPixels);
    erode(truth.sceneMask, inside, getStructuringElement(MORPH_ELLIPSE, Size(2 * m + 1, 2 * m + 1)),
          Point(-1, -1), 1, BORDER_CONSTANT, Scalar(0));
    const auto in = [&](Point2d q) {
        const int x = cvRound(q.x), y = cvRound(q.y);
        return x >= 0 && y >= 0 && x < inside.cols && y < inside.rows && inside.at<uchar>(y, x);
    };
    std::vector<int> out;
    for (size_t l = 0; l < truth.lines.size(); ++l) {
        double length = 0, dev = 0;
        for (const std::vector<Point2d>& poly : truth.lines[l].imagePolylines) {
            std::vector<Point2d> piece;
            for (size_t i = 0; i <= poly.size(); ++i) {
                if (i < poly.size() && in(poly[i])) {
                    if (!piece.empty()) length += norm(poly[i] - piece.back());
                    piece.push_back(poly[i]);
                    continue;
                }
                dev = std::max(dev, largestChordDistance(piece));
                piece.clear();
            }
        }
        if (length >= p.minLengthPixels && dev >= p.minChordDeviationPixels)
            out.push_back(static_cast<int>(l));
    }
    return out;
}

void validate(const TruthMatchParams& p) {
    if (!(std::isfinite(p.maxPixelDistance) && p.maxPixelDistance > 0 &&
          std::isfinite(p.minInlierFraction) && p.minInlierFraction > 0 &&
          p.minInlierFraction <= 1 && std::isfinite(p.maxNormalAngleDegrees) &&
          p.maxNormalAngleDegrees >= 0 && std::isfinite(p.planeGroupDegrees) &&
          p.planeGroupDegrees >= 0 && std::isfinite(p.minLengthPixels) &&
          std::isfinite(p.minChordDeviationPixels) && p.borderMarginPixels >= 0 &&
          p.minInliersOnLine >= 1))
        CV_Error(Error::StsBadArg,
                 "evaluateLineImages: the tolerances must be finite, maxPixelDistance > 0, "
                 "minInlierFraction in (0, 1], the angles and the margin >= 0 and "
                 "minInliersOnLine >= 1");
}

}  // namespace

double TruthEvaluation::precision() const {
    return matches.empty() ? std::numeric_limits<double>::quiet_NaN()
                           : static_cast<double>(truePositives) / matches.size();
}

double TruthEvaluation::recall() const {
    if (expectedLines.empty()) return std::numeric_limits<double>::quiet_NaN();
    int found = 0;
    for (uchar f : expectedFound) found += f ? 1 : 0;
    return static_cast<double>(found) / expectedLines.size();
}

TruthEvaluation evaluateLineImages(const SyntheticImage& truth, const std::vector<Vec3d>& normals,
                                   const std::vector<std::vector<Point2f> >& inliers,
                                   const TruthMatchParams& p) {
    if (normals.size() != inliers.size())
        CV_Error(Error::StsBadArg, "evaluateLineImages: one inlier set per normal is needed");
    if (truth.sceneMask.empty() || truth.sceneMask.size() != truth.imageSize)
        CV_Error(Error::StsBadArg,
                 "evaluateLineImages: the truth needs its sceneMask and polylines (a render, not "
                 "a truth file)");
    validate(p);
    PolylineIndex lineIndex(truth.imageSize, p.maxPixelDistance);
    for (size_t l = 0; l < truth.lines.size(); ++l)
        lineIndex.add(truth.lines[l].imagePolylines, static_cast<int>(l));
    PolylineIndex distractorIndex(truth.imageSize, p.maxPixelDistance);
    for (size_t d = 0; d < truth.distractors.size(); ++d)
        distractorIndex.add(truth.distractors[d].imagePolylines, static_cast<int>(d));
    const std::vector<int> group = planeGroups(truth.lines, p.planeGroupDegrees);

    TruthEvaluation e;
    e.expectedLines = expectedLines(truth, p);
    e.expectedFound.assign(e.expectedLines.size(), 0);
    std::set<int> foundLines;
    std::set<int> near, nearGroups;
    for (size_t k = 0; k < normals.size(); ++k) {
        LineImageMatch m;
        m.normalErrorDegrees = std::numeric_limits<double>::quiet_NaN();
        const std::vector<Point2f>& pts = inliers[k];
        std::map<int, int> lineVotes, groupVotes, distractorVotes;
        for (const Point2f& q : pts) {
            lineIndex.near(Point2d(q), near);
            nearGroups.clear();
            for (int l : near) {
                ++lineVotes[l];
                nearGroups.insert(group[l]);
            }
            for (int g : nearGroups) ++groupVotes[g];
        }
        // The truth planes holding enough of the inliers; of them, the one closest to the
        // reported normal (two planes can share pixels: short lines, lines near a common point).
        const Vec3d n = normals[k];
        const double nn = norm(n);
        const auto mainLineOf = [&](int g) {
            int main = -1, mainVotes = 0;
            for (const auto& kv : lineVotes)
                if (group[kv.first] == g && kv.second > mainVotes) {
                    main = kv.first;
                    mainVotes = kv.second;
                }
            return main;
        };
        const auto angleTo = [&](int line) {
            if (!(nn > 0)) return std::numeric_limits<double>::quiet_NaN();
            const double c = std::min(1.0, std::abs(n.dot(truth.lines[line].normal)) / nn);
            return std::acos(c) * 180 / kPi;
        };
        int best = -1, bestVotes = 0, main = -1;
        double bestAngle = std::numeric_limits<double>::infinity();
        for (const auto& kv : groupVotes) {
            if (kv.second < p.minInlierFraction * pts.size()) continue;
            const int line = mainLineOf(kv.first);
            const double a = angleTo(line);
            if (a < bestAngle) {
                best = kv.first;
                bestVotes = kv.second;
                main = line;
                bestAngle = a;
            }
        }
        if (best < 0)  // no plane holds enough: report the one holding most
            for (const auto& kv : groupVotes)
                if (kv.second > bestVotes) {
                    best = kv.first;
                    bestVotes = kv.second;
                }
        if (main < 0 && best >= 0) main = mainLineOf(best);
        if (main >= 0) m.normalErrorDegrees = angleTo(main);
        m.onTruthFraction = pts.empty() ? 0.0 : static_cast<double>(bestVotes) / pts.size();
        if (main >= 0 && m.onTruthFraction >= p.minInlierFraction &&
            m.normalErrorDegrees <= p.maxNormalAngleDegrees) {
            m.line = main;
            ++e.truePositives;
            const int need =
                std::max(1, std::min(p.minInliersOnLine, static_cast<int>(pts.size()) / 2));
            for (const auto& kv : lineVotes)
                if (group[kv.first] == best && kv.second >= need) foundLines.insert(kv.first);
        } else {
            for (const Point2f& q : pts) {
                distractorIndex.near(Point2d(q), near);
                for (int d : near) ++distractorVotes[d];
            }
            int top = -1, topVotes = 0;
            for (const auto& kv : distractorVotes)
                if (kv.second > topVotes) {
                    top = kv.first;
                    topVotes = kv.second;
                }
            if (top >= 0 && 2 * topVotes >= static_cast<int>(pts.size())) m.distractor = top;
        }
        e.matches.push_back(m);
    }
    for (size_t i = 0; i < e.expectedLines.size(); ++i)
        e.expectedFound[i] = foundLines.count(e.expectedLines[i]) ? 1 : 0;
    return e;
}

}  // namespace omnilines
}  // namespace cv
