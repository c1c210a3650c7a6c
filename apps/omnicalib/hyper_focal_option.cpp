// SPDX-License-Identifier: Apache-2.0
// The hyper focal of omnicalib detect estimated from the line-images (hyper_focal_option.hpp).
#include "hyper_focal_option.hpp"

#include <cstdio>
#include <vector>

#include "cli_common.hpp"
#include "detect_choices.hpp"

namespace omnicalib {

using namespace cv::omnilines;

namespace {

//! Detections of @p images with @p model (f = params.hyperFocal), at the given point or each
//! estimating its own; the found ones and their images in @p found, @p foundImages.
void detectAll(const LineImageDetector::Params& params, const std::vector<cv::Mat>& images,
               const cv::Mat& mask, int model, const cv::Point2d* givenPoint,
               std::vector<DetectionResult>& found, std::vector<cv::Mat>& foundImages) {
    found.clear();
    foundImages.clear();
    for (const cv::Mat& image : images) {
        DetectionResult d;
        DetectionChoices choices;
        detectWithChoices(params, image, mask, model, givenPoint, d, choices);
        if (!d.found()) continue;
        found.push_back(d);
        foundImages.push_back(image);
    }
}

}  // namespace

HyperFocalFit estimateHyperFocalOfImages(const LineImageDetector::Params& params,
                                         const std::vector<cv::Mat>& images, const cv::Mat& mask,
                                         const cv::Point2d* givenPoint) {
    const bool refinePoint = givenPoint == nullptr;
    LineImageDetector::Params p = params;
    p.hyperFocal = 0;
    std::vector<DetectionResult> dets;
    std::vector<cv::Mat> used;
    if (images.size() > 1)
        std::fprintf(stderr, "hyper focal: parabolic detections of %zu images\n", images.size());
    detectAll(p, images, mask, MODEL_PARA, givenPoint, dets, used);
    if (dets.empty()) couldNotDo("no line-image found to estimate the hyper focal from");
    HyperFocalFit fit;
    estimateHyperFocal(dets, used, refinePoint, fit);
    if (!(fit.hyperFocal > 0)) couldNotDo(fit.status + " (give --hyper-focal)");
    // Once more on the line-images of the hyper camera: they follow it farther than the
    // parabolic ones did.
    p.hyperFocal = fit.hyperFocal;
    if (images.size() > 1)
        std::fprintf(stderr, "hyper focal: %.1f px; hyper detections of %zu images\n",
                     fit.hyperFocal, images.size());
    detectAll(p, images, mask, MODEL_HYPER, givenPoint, dets, used);
    if (!dets.empty()) {
        HyperFocalFit again;
        estimateHyperFocal(dets, used, refinePoint, again);
        if (again.hyperFocal > 0) fit = again;
    }
    return fit;
}

HyperFocalFit estimateHyperFocalOfImage(const LineImageDetector::Params& params,
                                        const cv::Mat& image, const cv::Mat& mask,
                                        const cv::Point2d* givenPoint) {
    return estimateHyperFocalOfImages(params, std::vector<cv::Mat>{image}, mask, givenPoint);
}

void writeHyperFocalFit(cv::FileStorage& fs, const HyperFocalFit& fit) {
    fs << "hyper_focal_fit"
       << "{";
    fs << "hyper_focal" << fit.hyperFocal;
    fs << "hyper_focal_sigma" << fit.hyperFocalSigma;
    fs << "xi" << fit.xi;
    fs << "r_vl" << fit.rvl;
    fs << "r_vl_sigma" << fit.rvlSigma;
    fs << "r_vl_correlation" << fit.rvlCorrelation;
    fs << "determined" << static_cast<int>(fit.determined);
    fs << "principal_point_refined" << static_cast<int>(fit.principalPointRefined);
    fs << "gradient_seed" << fit.gradientSeed;
    fs << "gradient_triples" << fit.gradientTriples;
    fs << "scan_seed" << fit.scanSeed;
    fs << "rms_px" << fit.rms;
    fs << "lines" << fit.lineCount;
    fs << "points" << fit.pointCount;
    fs << "status" << fit.status;
    fs << "}";
}

std::string hyperFocalSummary(const HyperFocalFit& fit) {
    char line[512];
    std::snprintf(line, sizeof line,
                  "hyper focal estimated from the line-images: %.1f px (sd %.1f, xi %.4f, "
                  "correlation with r_vl %.2f)%s",
                  fit.hyperFocal, fit.hyperFocalSigma, fit.xi, fit.rvlCorrelation,
                  fit.determined ? ""
                                 : "; NOT DETERMINED: these line-images fit any such f "
                                   "(a mirror close to parabolic); give --hyper-focal if known");
    return line;
}

}  // namespace omnicalib
