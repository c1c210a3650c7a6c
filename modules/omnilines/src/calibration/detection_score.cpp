// SPDX-License-Identifier: Apache-2.0
// scoreDetections(): detections of one image (any models and principal points) compared on one
// set of points, the union of their inliers, by a truncated squared distance (MSAC) plus a
// penalty per parameter. Used to choose between starts of the principal-point estimate and
// between camera models (model_selection.cpp).
#include <algorithm>
#include <cmath>
#include <opencv2/omnilines/principal_point.hpp>
#include <set>
#include <utility>

#include "geometry/line_image_geometry.hpp"
#include "models/radial_distortion.hpp"

namespace cv {
namespace omnilines {

namespace {
//! The union is subsampled to at most this many points (evenly over its sorted order).
const size_t kMaxScorePoints = 20000;
}  // namespace

std::vector<double> scoreDetections(const std::vector<DetectionResult>& detections, double tauPx) {
    using namespace detection;
    if (!(tauPx > 0) || !std::isfinite(tauPx))
        CV_Error(Error::StsBadArg, "scoreDetections: tauPx must be a finite number > 0");
    const double tau2 = tauPx * tauPx;
    std::set<std::pair<float, float> > unique;
    for (const DetectionResult& d : detections)
        for (const DetectedLineImage& l : d.lines)
            for (const Point2f& p : l.inliers) unique.insert(std::make_pair(p.x, p.y));
    std::vector<double> scores(detections.size(), unique.empty() ? 2 * tau2 : tau2);
    if (unique.empty()) return scores;
    std::vector<float> x, y;
    const size_t stride = std::max<size_t>(1, unique.size() / kMaxScorePoints);
    size_t i = 0;
    for (const auto& p : unique)
        if (i++ % stride == 0) {
            x.push_back(p.first);
            y.push_back(p.second);
        }
    std::vector<int> idx(x.size());
    for (size_t k = 0; k < idx.size(); ++k) idx[k] = static_cast<int>(k);
    const double N = static_cast<double>(x.size());
    PointRays rays;
    for (size_t c = 0; c < detections.size(); ++c) {
        const DetectionResult& d = detections[c];
        if (!d.found()) continue;
        // A detection with distortion terms is scored under them, each term one more
        // parameter of the penalty.
        const ModelEval m(d.model, d.hyperFocal, models::RadialDistortion(d.distortion));
        computeRays(m, d.rvl, x.data(), y.data(), idx, d.principalPoint, rays);
        double sum = 0;
        for (size_t k = 0; k < idx.size(); ++k) {
            if (!rays.valid[k]) {
                sum += tau2;
                continue;
            }
            double best = tau2;
            for (const DetectedLineImage& l : d.lines) {
                const double e = approximateDistance(rays, k, l.normal);
                best = std::min(best, e * e);
            }
            sum += best;
        }
        const double parameters =
            1 + 2 * static_cast<double>(d.lines.size()) + static_cast<double>(d.distortion.size());
        scores[c] = (sum + tau2 * parameters) / N;
    }
    return scores;
}

}  // namespace omnilines
}  // namespace cv
