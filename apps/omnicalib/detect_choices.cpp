// SPDX-License-Identifier: Apache-2.0
// omnicalib detect: the principal point and the model when they are not given
// (detect_choices.hpp).
#include "detect_choices.hpp"

#include <cmath>

namespace omnicalib {

using namespace cv::omnilines;

void detectWithChoices(const LineImageDetector::Params& params, const cv::Mat& image,
                       const cv::Mat& mask, int model, const cv::Point2d* givenPoint,
                       DetectionResult& result, DetectionChoices& choices) {
    const cv::Ptr<LineImageDetector> detector = LineImageDetector::create(params);
    choices = DetectionChoices();
    // One description of the camera: the model (any, under --model auto), the point when
    // --principal-point gives it (otherwise estimated), the hyper focal of --hyper-focal.
    CameraDescription camera(model == kAutoModel ? MODEL_EQUIANGULAR : model, params.hyperFocal);
    if (givenPoint) {
        camera.principalPoint = *givenPoint;
        camera.principalPointKnown = true;
    }
    if (model == kAutoModel) {
        selectCameraModel(detector, image, camera, ModelSelectionParams(), result,
                          choices.selection, choices.principalPoint, mask);
        choices.modelSelected = true;
        return;
    }
    estimatePrincipalPoint(detector, image, camera, result, choices.principalPoint, mask);
}

void writePrincipalPointChoice(cv::FileStorage& fs, const PrincipalPointEstimate& p) {
    fs << "principal_point_status" << principalPointStatusName(p.status);
    if (p.status != PRINCIPAL_POINT_GIVEN) {
        fs << "principal_point_start"
           << "[:" << p.start.x << p.start.y << "]";
        fs << "principal_point_start_name" << p.startName;
        if (std::isfinite(p.standardDeviationPx))
            fs << "principal_point_sd" << p.standardDeviationPx;
        fs << "principal_point_border_prior" << static_cast<int>(p.borderPriorUsed);
        if (!p.reason.empty()) fs << "principal_point_note" << p.reason;
    }
}

std::string principalPointSummary(const PrincipalPointEstimate& p) {
    std::string s = cv::format("(%.1f, %.1f) ", p.principalPoint.x, p.principalPoint.y);
    if (p.status == PRINCIPAL_POINT_GIVEN) return s + "given";
    if (p.status == PRINCIPAL_POINT_ESTIMATED)
        return s + (std::isfinite(p.standardDeviationPx)
                        ? cv::format("estimated (sd %.2f px%s)", p.standardDeviationPx,
                                     p.borderPriorUsed ? ", with the border's centre" : "")
                        : std::string("estimated"));
    return s + "ill-conditioned (the start, " + p.startName +
           (p.reason.empty() ? std::string(")") : ": " + p.reason + ")");
}

void writeDetectionChoices(cv::FileStorage& fs, const DetectionChoices& c) {
    writePrincipalPointChoice(fs, c.principalPoint);
    if (!c.modelSelected) return;
    const ModelSelection& s = c.selection;
    fs << "model_selection"
       << "{";
    fs << "family" << s.family;
    fs << "score" << s.score;
    if (!s.runnerUpFamily.empty()) {
        fs << "runner_up" << s.runnerUpFamily;
        fs << "runner_up_score" << s.runnerUpScore;
    }
    fs << "scores"
       << "{";
    for (const ModelCandidate& m : s.candidates) fs << m.family << m.score;
    fs << "}";
    fs << "}";
}

}  // namespace omnicalib
