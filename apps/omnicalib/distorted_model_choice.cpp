// SPDX-License-Identifier: Apache-2.0
// The model family chosen with its distortion terms (distorted_model_choice.hpp).
#include "distorted_model_choice.hpp"

#include <cstdio>
#include <opencv2/omnilines/line_image.hpp>
#include <opencv2/omnilines/principal_point.hpp>

namespace omnicalib {

using namespace cv::omnilines;

DistortedModelChoice chooseDistortedModel(const cv::Mat& image, const cv::Mat& mask,
                                          const LineImageDetector::Params& params,
                                          const DistortionChoice& choice, bool refinePoint,
                                          const ModelSelection& selection, DetectionResult& result,
                                          DistortionFit& fit, DetectionResult& written) {
    DistortedModelChoice out;
    std::vector<DetectionResult> ideal, distorted;
    std::vector<DistortionFit> fits;
    for (const ModelCandidate& c : selection.candidates) {
        if (!(c.rvl > 0)) continue;
        std::fprintf(stderr, "model with distortion: fitting %s ...\n", c.family.c_str());
        DetectionResult d;
        LineImageDetector::create(params)->detect(image, c.model, c.principalPoint, d, mask);
        if (!d.found()) continue;
        const DistortionFit f =
            fitDistortionAndReextract(image, mask, params, choice, refinePoint, d);
        out.families.push_back(c.family);
        out.terms.push_back(f.terms);
        out.rvls.push_back(f.rvl);
        ideal.push_back(d);
        fits.push_back(f);
        // The line-images' normals under the fitted camera (the re-extraction's are those of
        // the provisional one): the score takes each point's nearest line-image as it is.
        DetectionResult w = withFittedCamera(d, f);
        const CameraModel camera = f.camera();
        for (DetectedLineImage& l : w.lines) {
            std::vector<cv::Point2d> pixels(l.inliers.begin(), l.inliers.end());
            cv::Vec3d n;
            if (LineImage::normalFromPixels(camera, pixels, n)) l.normal = n;
        }
        distorted.push_back(w);
    }
    if (distorted.empty()) return out;
    out.scores = scoreDetections(distorted, ModelSelectionParams().tauPx);
    for (size_t i = 0; i < out.scores.size(); ++i) {
        const int k = static_cast<int>(i);
        if (out.families[i] == selection.family) out.chosen = k;
        if (out.bestFit < 0 || out.scores[i] < out.scores[out.bestFit]) out.bestFit = k;
    }
    // The family stays the ideal comparison's: measured on the real-calibrated cameras, the
    // distorted fits pick the family closest to the reference less often (15 of 26 images
    // against 20 of 26, doc/distortion.md): with terms, the families trade with the profile's
    // invisible scale and with each other.
    if (out.chosen < 0) out.chosen = out.bestFit;
    result = ideal[out.chosen];
    fit = fits[out.chosen];
    written = distorted[out.chosen];
    return out;
}

void writeDistortedModelChoice(cv::FileStorage& fs, const DistortedModelChoice& c) {
    if (c.chosen < 0) return;
    fs << "model_selection_distortion"
       << "{";
    fs << "family" << c.families[c.chosen];
    fs << "score" << c.scores[c.chosen];
    fs << "best_fit" << c.families[c.bestFit];
    fs << "best_fit_score" << c.scores[c.bestFit];
    fs << "candidates"
       << "[";
    for (size_t i = 0; i < c.families.size(); ++i)
        fs << "{"
           << "family" << c.families[i] << "score" << c.scores[i] << "terms" << c.terms[i] << "r_vl"
           << c.rvls[i] << "}";
    fs << "]";
    fs << "}";
}

std::string distortedModelSummary(const DistortedModelChoice& c) {
    if (c.chosen < 0) return "model with distortion: no candidate found line-images";
    char line[320];
    if (c.bestFit != c.chosen)
        std::snprintf(line, sizeof line,
                      "model with distortion: %s kept (%d terms, score %.4f px^2); compared with "
                      "their terms, %s ranks first (%d terms, %.2fx of that score)",
                      c.families[c.chosen].c_str(), c.terms[c.chosen], c.scores[c.chosen],
                      c.families[c.bestFit].c_str(), c.terms[c.bestFit],
                      c.scores[c.bestFit] / c.scores[c.chosen]);
    else
        std::snprintf(line, sizeof line,
                      "model with distortion: %s (%d terms, score %.4f px^2) also ranks first "
                      "compared with the other families' terms",
                      c.families[c.chosen].c_str(), c.terms[c.chosen], c.scores[c.chosen]);
    return line;
}

}  // namespace omnicalib
