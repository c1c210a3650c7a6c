// SPDX-License-Identifier: Apache-2.0
// Robust statistics of per-frame r_vl values.
#include "rvl_sequence.hpp"

#include <algorithm>
#include <cmath>

namespace omnicalib {

static double medianOf(std::vector<double> v) {
    if (v.empty()) return 0;
    const size_t mid = v.size() / 2;
    std::nth_element(v.begin(), v.begin() + mid, v.end());
    const double hi = v[mid];
    if (v.size() % 2) return hi;
    return 0.5 * (hi + *std::max_element(v.begin(), v.begin() + mid));
}

RobustEstimate robustLocation(std::vector<double> values) {
    RobustEstimate e;
    if (values.empty()) return e;
    const double med = medianOf(values);
    std::vector<double> dev(values.size());
    for (size_t i = 0; i < values.size(); ++i) dev[i] = std::abs(values[i] - med);
    e.sigma = 1.4826 * medianOf(dev);
    // Mean of the values within 3 robust sigmas (all equal to the median when MAD is 0).
    const double limit = e.sigma > 0 ? 3 * e.sigma : 0;
    double sum = 0;
    for (double v : values)
        if (std::abs(v - med) <= limit) {
            sum += v;
            ++e.inliers;
        }
    e.value = e.inliers ? sum / e.inliers : med;
    return e;
}

void RvlHistory::add(double rvl) {
    recent_.push_back(rvl);
    while (static_cast<int>(recent_.size()) > window_) recent_.pop_front();
}

double RvlHistory::median() const {
    return medianOf(std::vector<double>(recent_.begin(), recent_.end()));
}

bool RvlHistory::prior(double& lo, double& hi) const {
    if (static_cast<int>(recent_.size()) < minFrames_) return false;
    const double m = median();
    lo = m * (1 - width_);
    hi = m * (1 + width_);
    return true;
}

bool RvlHistory::agrees(double rvl) const {
    double lo, hi;
    if (!prior(lo, hi)) return true;
    return rvl >= lo && rvl <= hi;
}

}  // namespace omnicalib
