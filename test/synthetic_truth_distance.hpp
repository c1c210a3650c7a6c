// SPDX-License-Identifier: Apache-2.0
// Distance from a pixel to the nearest ground-truth curve of a render (lines, distractors), for
// the synthetic-scene tests.
#ifndef OMNILINES_TEST_SYNTHETIC_TRUTH_DISTANCE_HPP
#define OMNILINES_TEST_SYNTHETIC_TRUTH_DISTANCE_HPP

#include <algorithm>
#include <cmath>
#include <map>
#include <opencv2/omnilines/synthetic_scene.hpp>
#include <utility>
#include <vector>

namespace omnilines_test {

//! Distance from a point to the nearest of the added polylines, through a grid of segments.
class TruthDistance {
  public:
    explicit TruthDistance(cv::Size size, double cell = 4.0)
        : cell_(cell), cols_(size.width / static_cast<int>(cell) + 3) {}

    void addLines(const cv::omnilines::SyntheticImage& img) {
        for (const cv::omnilines::SyntheticSegment& l : img.lines) add(l.imagePolylines);
    }
    void addDistractors(const cv::omnilines::SyntheticImage& img) {
        for (const cv::omnilines::SyntheticDistractor& d : img.distractors) add(d.imagePolylines);
    }
    //! Polylines with points at most 1 px apart (the truth's are 0.5 px).
    void add(const std::vector<std::vector<cv::Point2d> >& polylines) {
        for (const std::vector<cv::Point2d>& poly : polylines)
            for (size_t i = 1; i < poly.size(); ++i) {
                const cv::Point2d m = 0.5 * (poly[i - 1] + poly[i]);
                grid_[key(m.y) * cols_ + key(m.x)].push_back({poly[i - 1], poly[i]});
            }
    }

    //! The distance, or 1e9 when no curve is within about one cell.
    double operator()(cv::Point2d p) const {
        const int cx = key(p.x), cy = key(p.y);
        double best = 1e9;
        for (int dy = -1; dy <= 1; ++dy)
            for (int dx = -1; dx <= 1; ++dx) {
                const auto it = grid_.find((cy + dy) * cols_ + cx + dx);
                if (it == grid_.end()) continue;
                for (const auto& s : it->second) best = std::min(best, segmentDistance(p, s));
            }
        return best;
    }

  private:
    typedef std::pair<cv::Point2d, cv::Point2d> Segment;
    int key(double v) const { return static_cast<int>(std::floor(v / cell_)) + 1; }
    static double segmentDistance(cv::Point2d p, const Segment& s) {
        const cv::Point2d d = s.second - s.first;
        const double len2 = d.dot(d);
        const double t = len2 > 0 ? std::max(0.0, std::min(1.0, (p - s.first).dot(d) / len2)) : 0;
        return cv::norm(p - (s.first + t * d));
    }
    double cell_;
    int cols_;
    std::map<int, std::vector<Segment> > grid_;
};

}  // namespace omnilines_test

#endif
