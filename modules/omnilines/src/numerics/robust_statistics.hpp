// SPDX-License-Identifier: Apache-2.0
// Robust statistics shared by the detector, the principal-point estimate and the multi-image
// calibration: the median, the weighted median, the median absolute deviation, and Kasa's
// algebraic circle fit (the circles about the principal point that the detector rejects, the
// outer border that gives the principal point's prior).
#ifndef OMNILINES_SRC_ROBUST_STATISTICS_HPP
#define OMNILINES_SRC_ROBUST_STATISTICS_HPP

#include <opencv2/core.hpp>
#include <vector>

namespace cv {
namespace omnilines {
namespace robust {

//! The median of a non-empty set (the mean of the middle two for an even count).
double median(std::vector<double> values);

/** @brief The weighted median: the smallest value whose cumulative weight (values sorted)
    reaches half the total. Weights must be >= 0 and not all 0; equal weights give the lower
    median. */
double weightedMedian(const std::vector<double>& values, const std::vector<double>& weights);

//! The median absolute deviation of a non-empty set about @p centre: median |v_i - centre|.
double medianAbsoluteDeviation(const std::vector<double>& values, double centre);

//! kMadToSigma * medianAbsoluteDeviation() is the standard deviation of normal data.
const double kMadToSigma = 1.4826;

//! A circle fitted by fitCircleKasa(): its centre about the fit's origin, radius and RMS.
struct CircleFit {
    Point2d centre;  //!< about the origin given to fitCircleKasa()
    double radius = 0;
    double rms = 0;  //!< RMS of |p - centre| - radius over the points (pixels)
};

//! How fitCircleKasa() solves its linear least squares.
enum KasaSolve {
    KASA_NORMAL_EQUATIONS = 0,  //!< the 3x3 normal equations by Cholesky (fast, no allocation)
    KASA_SVD = 1,               //!< the n x 3 design matrix by SVD (robust to poor conditioning)
};

/** @brief Kasa's algebraic circle fit: the least squares of x^2 + y^2 + D x + E y + F = 0 over
    the points taken about @p origin. An origin near the points (their centroid, or the
    principal point for a circle about it) keeps the normal equations well conditioned; the SVD
    needs none. The detector's test of circles about the principal point uses the normal
    equations, the outer border of the principal-point estimate the SVD about (0, 0): each
    caller keeps the solve it had, so that neither result moves. False with fewer than 3
    points, a singular system or no real circle. */
bool fitCircleKasa(const float* x, const float* y, int count, Point2d origin, CircleFit& circle,
                   KasaSolve solve = KASA_NORMAL_EQUATIONS);
//! The same fit of @p points.
bool fitCircleKasa(const std::vector<Point2d>& points, Point2d origin, CircleFit& circle,
                   KasaSolve solve = KASA_NORMAL_EQUATIONS);

}  // namespace robust
}  // namespace omnilines
}  // namespace cv

#endif
