// SPDX-License-Identifier: Apache-2.0
// Per-frame r_vl over a sequence: the prior that narrows RANSAC on the next frame, and the
// robust sequence estimate of the summary.
#ifndef OMNICALIB_RVL_SEQUENCE_HPP
#define OMNICALIB_RVL_SEQUENCE_HPP

#include <deque>
#include <vector>

namespace omnicalib {

//! Robust location of a sample: median, then the mean of the values within 3 robust sigmas.
struct RobustEstimate {
    double value = 0;  //!< the estimate (0 for an empty sample)
    double sigma = 0;  //!< 1.4826 * MAD, the robust spread
    int inliers = 0;   //!< values within 3 robust sigmas of the median
};
RobustEstimate robustLocation(std::vector<double> values);

/** @brief The history of accepted per-frame r_vl values and the prior derived from it.

The prior is the median of the last @p window accepted values, so one bad frame (a black frame,
a frame of another camera) moves it not at all, and a real change of camera replaces it after
half a window. No prior is given before @p minFrames values have been seen. */
class RvlHistory {
  public:
    explicit RvlHistory(int window = 15, int minFrames = 3, double relativeWidth = 0.15)
        : window_(window), minFrames_(minFrames), width_(relativeWidth) {}
    void add(double rvl);
    //! True when a prior is available; then [lo, hi] is the r_vl range to search.
    bool prior(double& lo, double& hi) const;
    //! True when @p rvl lies inside the current prior (or when there is no prior yet).
    bool agrees(double rvl) const;

  private:
    double median() const;
    std::deque<double> recent_;
    int window_, minFrames_;
    double width_;
};

}  // namespace omnicalib

#endif
