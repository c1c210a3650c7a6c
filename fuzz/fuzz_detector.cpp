// SPDX-License-Identifier: Apache-2.0
// libFuzzer target: LineImageDetector::detect() on small images synthesised from the input.
// Bytes 0-1 give the width and height (8 to 64 px), byte 2 the model (any but perspective) and
// the solver, bytes 3-4 the principal point (anywhere in the image), byte 5 whether the rest
// is also used as a mask; the remaining bytes are the pixels (repeated to fill the image).
// A result must be either "not found" or finite: r_vl > 0 and unit normals with n_z >= 0.
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <opencv2/core.hpp>
#include <opencv2/omnilines/line_image_detector.hpp>

namespace {

void require(bool condition) {
    if (!condition) std::abort();  // the detector returned garbage: a finding
}

using cv::omnilines::LineImageDetector;

//! Small budgets, so that one input takes milliseconds; short chains, so tiny images have some.
cv::Ptr<LineImageDetector> makeDetector(int solver, double hyperFocal) {
    LineImageDetector::Params p;
    p.minChainLength = 8;
    p.minInliers = 8;
    p.ransacIterations = 20;
    p.refineMaxEvaluations = 30;
    p.solver = solver;
    p.hyperFocal = hyperFocal;
    return LineImageDetector::create(p);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    if (size < 7) return 0;
    const int width = 8 + data[0] % 57, height = 8 + data[1] % 57;
    const int model = 1 + data[2] % 6;  // MODEL_PARA .. MODEL_EQUISOLID
    const int solver = (data[2] / 6) % 3;
    const cv::Point2d pp(data[3] * (width - 1) / 255.0, data[4] * (height - 1) / 255.0);
    const bool withMask = data[5] & 1;
    const uint8_t* pixels = data + 6;
    const size_t count = size - 6;
    cv::Mat image(height, width, CV_8UC1), mask;
    for (int i = 0; i < width * height; ++i) image.data[i] = pixels[i % count];
    if (withMask) mask = image > 127;
    const double hyperFocal = model == cv::omnilines::MODEL_HYPER ? 2.0 * (width + height) : 0.0;
    static cv::Ptr<LineImageDetector> detectors[3][2];
    cv::Ptr<LineImageDetector>& detector = detectors[solver][hyperFocal > 0];
    if (!detector)
        detector = makeDetector(solver, hyperFocal);
    else if (hyperFocal > 0) {
        LineImageDetector::Params p = detector->getParams();
        p.hyperFocal = hyperFocal;
        detector->setParams(p);
    }
    cv::omnilines::DetectionResult result;
    detector->detect(image, model, pp, result, mask);
    if (!result.found()) return 0;
    require(std::isfinite(result.rvl) && result.rvl > 0);
    for (const cv::omnilines::DetectedLineImage& l : result.lines) {
        require(std::abs(cv::norm(l.normal) - 1) < 1e-6);
        require(l.normal[2] >= 0);
    }
    return 0;
}
