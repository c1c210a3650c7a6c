// SPDX-License-Identifier: Apache-2.0
// The RANSAC template of the detector (modules/omnilines/src/numerics/ransac.hpp): the adaptive
// stopping rule against its closed form, and the loop on a toy estimator with known outliers.
#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

#include "numerics/ransac.hpp"

using namespace cv::omnilines::detection;

TEST_CASE("ransac: the number of attempts log(1 - p) / log(1 - w^k)", "[ransac]") {
    // w = 0.5, k = 3, p = 0.995: log(0.005) / log(0.875) = 39.68 -> 40 (Fischler and Bolles).
    CHECK(neededAttempts(0.5, 3, 0.995, 1000) == 40);
    // w = 0.8, k = 2: log(0.005) / log(0.36) = 5.19 -> 6.
    CHECK(neededAttempts(0.8, 2, 0.995, 1000) == 6);
    // The cap, an all-inlier set (one attempt), ratios out of [0, 1] clamped.
    CHECK(neededAttempts(0.1, 3, 0.995, 250) == 250);
    CHECK(neededAttempts(1.0, 3, 0.995, 250) == 1);
    CHECK(neededAttempts(1.7, 2, 0.995, 250) == 1);
    CHECK(neededAttempts(-0.3, 2, 0.995, 250) == 250);
    // Monotone: more inliers never need more attempts.
    int last = 1 << 30;
    for (double w = 0.05; w < 1; w += 0.05) {
        const int n = neededAttempts(w, 3, 0.995, 100000);
        CHECK(n <= last);
        last = n;
    }
}

TEST_CASE("ransac: the adaptive stop shrinks, keeps its floor, and ends on nearly all",
          "[ransac]") {
    RansacOptions o;
    o.maxAttempts = 200;
    o.minAttempts = 10;
    o.confidence = 0.995;
    AdaptiveStop stop(o, 3);
    CHECK(stop.needed() == 200);
    stop.improved(0, 50, 100);  // w = 0.5: 40 attempts
    CHECK(stop.needed() == 40);
    stop.improved(3, 30, 100);  // a worse ratio never raises the count again
    CHECK(stop.needed() == 40);
    stop.improved(5, 99, 100);  // w = 0.99: 2 attempts, but the floor is 10
    CHECK(stop.needed() == 10);
    // No floor above the cap.
    o.maxAttempts = 4;
    AdaptiveStop capped(o, 2);
    capped.improved(0, 100, 100);
    CHECK(capped.needed() == 4);
    // Nearly all: the current attempt is the last one.
    o.maxAttempts = 200;
    o.nearlyAllShare = 0.95;
    AdaptiveStop early(o, 3);
    early.improved(6, 94, 100);
    CHECK(early.needed() == 10);
    early.improved(7, 95, 100);
    CHECK(early.needed() == 8);
}

namespace {

/** Toy estimator: a line y = a x + b through 2 of the ordered points, inliers within 0.5. The
    points 0..59 lie on y = 2 x + 1; 60..99 are outliers far from it. */
struct LineEstimator {
    typedef cv::Vec2d Model;
    std::vector<cv::Point2d> pts;
    int generated = 0;
    int sampleSize() const { return 2; }
    int pointCount() const { return static_cast<int>(pts.size()); }
    int scoredCount() const { return static_cast<int>(pts.size()); }
    void generateModels(const int* pos, std::vector<Model>* models) {
        ++generated;
        const cv::Point2d p = pts[pos[0]], q = pts[pos[1]];
        if (p.x == q.x) return;
        const double a = (q.y - p.y) / (q.x - p.x);
        models->push_back(Model(a, p.y - a * p.x));
    }
    int scoreModel(const Model& m) const {
        int votes = 0;
        for (const cv::Point2d& p : pts) votes += std::abs(m[0] * p.x + m[1] - p.y) < 0.5;
        return votes;
    }
};

}  // namespace

TEST_CASE("ransac: the template finds the line and stops early", "[ransac]") {
    LineEstimator est;
    for (int i = 0; i < 60; ++i) est.pts.emplace_back(i, 2 * i + 1);
    for (int i = 0; i < 40; ++i) est.pts.emplace_back(i, 500 + 37 * ((i * 7) % 11));
    RansacOptions o;
    o.maxAttempts = 500;
    o.minAttempts = 10;
    o.minWindow = 10;
    cv::RNG rng(42);
    std::vector<cv::Vec2d> scratch;
    cv::Vec2d best;
    const int votes = ransac(est, rng, o, scratch, &best);
    CHECK(votes == 60);  // exactly the inlier set
    CHECK(best[0] == Approx(2.0));
    CHECK(best[1] == Approx(1.0));
    // w = 0.6, k = 2: 12 attempts suffice once the line is found; far fewer than the cap.
    CHECK(est.generated >= neededAttempts(0.6, 2, 0.995, 500));
    CHECK(est.generated < 100);
    // Seeded: the same seed gives the same attempts and the same model.
    LineEstimator again = est;
    again.generated = 0;
    cv::RNG rng2(42);
    cv::Vec2d best2;
    CHECK(ransac(again, rng2, o, scratch, &best2) == 60);
    CHECK(best2 == best);
    CHECK(again.generated == est.generated);
}
