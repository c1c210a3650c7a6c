// SPDX-License-Identifier: Apache-2.0
// --distortion of detect and calibrate-images (distortion_option.hpp).
#include "distortion_option.hpp"

#include <cstdio>

#include "cli_common.hpp"

namespace omnicalib {

using namespace cv::omnilines;

void addDistortionOption(CLI::App* sub, std::string& text) {
    sub->add_option("--distortion", text,
                    "radial distortion on top of the model, fitted to the line-images with r_vl "
                    "and the principal point (doc/distortion.md): none (the ideal model), auto "
                    "(0-3 terms, chosen by held-out line-images), or a number of terms 0..3")
        ->capture_default_str();
}

DistortionChoice parseDistortionOption(const std::string& text) {
    DistortionChoice c;
    if (text == "none") return c;
    c.fit = true;
    if (text == "auto") return c;
    if (text.size() == 1 && text[0] >= '0' && text[0] <= '3') {
        c.terms = text[0] - '0';
        return c;
    }
    badInput("--distortion must be none, auto or a number of terms 0..3 (got '" + text + "')");
}

/** The provisional camera of the re-extraction: with auto, 2 terms. The ideal detection's
    pixels were selected by the ideal model's thresholds, and on them the terms hardly pay
    (measured on a rendered equiangular corridor with d = (0.1, -0.03): the held-out cost 0.7 %
    lower with 2 terms, 25 % lower on the pixels that the 3-term camera's detection finds): so
    auto decides on the second detection's pixels. */
const int kProvisionalTerms = 2;

DistortionFit fitDistortionAndReextract(const std::vector<cv::Mat>& images, const cv::Mat& mask,
                                        const LineImageDetector::Params& params,
                                        const DistortionChoice& choice, bool refinePrincipalPoint,
                                        std::vector<DetectionResult>& detections) {
    // The ideal model refined on the first detections' pixels: what a fallback returns.
    const auto idealFit = [&]() {
        DistortionFit ideal;
        fitRadialDistortion(detections, 0, refinePrincipalPoint, ideal);
        return ideal;
    };
    DistortionFit provisional;
    fitRadialDistortion(detections, choice.terms < 0 ? kProvisionalTerms : choice.terms,
                        refinePrincipalPoint, provisional);
    if (provisional.terms == 0) return provisional;
    CameraDescription camera(detections.front().model, provisional.principalPoint, true,
                             detections.front().hyperFocal);
    camera.distortion = provisional.coefficients;
    LineImageDetector::Params again = params;
    again.rvlMin = 0.97 * provisional.rvl;
    again.rvlMax = 1.03 * provisional.rvl;
    const cv::Ptr<LineImageDetector> detector = LineImageDetector::create(again);
    // Each image detected again with the provisional camera; one where that finds nothing
    // keeps its ideal detection's pixels.
    std::vector<DetectionResult> second = detections;
    int redetected = 0;
    for (size_t i = 0; i < images.size(); ++i) {
        DetectionResult d;
        detector->detect(images[i], camera, d, mask);
        if (!d.found()) continue;
        // Its pixels are fitted from the ideal start again (below); the start is the
        // provisional camera's point and r_vl for every image.
        d.distortion.clear();
        second[i] = d;
        ++redetected;
    }
    if (redetected == 0) {
        provisional.status += "; the re-extraction with the fitted camera found nothing";
        return choice.terms < 0 ? idealFit() : provisional;
    }
    for (DetectionResult& d : second) {
        d.principalPoint = provisional.principalPoint;
        d.rvl = provisional.rvl;
    }
    // The provisional terms are not taken on trust: the number of terms is chosen again (auto)
    // on the new pixels, and without terms there the ideal detections and model stand.
    DistortionFit refit;
    fitRadialDistortion(second, choice.terms, refinePrincipalPoint, refit);
    if (refit.terms == 0) {
        DistortionFit ideal = idealFit();
        ideal.status = refit.status + " on the pixels of a re-extraction with " +
                       std::to_string(provisional.terms) +
                       " provisional terms: the ideal model kept";
        ideal.heldOutCost = refit.heldOutCost;
        return ideal;
    }
    refit.status += " on the pixels of a re-extraction with the provisional camera (" +
                    std::to_string(provisional.terms) + " terms)";
    for (size_t i = 0; i < second.size(); ++i) {
        second[i].principalPoint = detections[i].principalPoint;  // each detection's own start
        second[i].rvl = detections[i].rvl;
    }
    detections = second;
    return refit;
}

DistortionFit fitDistortionAndReextract(const cv::Mat& image, const cv::Mat& mask,
                                        const LineImageDetector::Params& params,
                                        const DistortionChoice& choice, bool refinePrincipalPoint,
                                        DetectionResult& result) {
    std::vector<DetectionResult> detections{result};
    const DistortionFit fit = fitDistortionAndReextract(std::vector<cv::Mat>{image}, mask, params,
                                                        choice, refinePrincipalPoint, detections);
    result = detections.front();
    return fit;
}

DetectionResult withFittedCamera(const DetectionResult& result, const DistortionFit& fit) {
    DetectionResult out = result;
    const CameraModel camera = fit.camera();
    out.rvl = fit.rvl;
    out.rvlSigma = fit.rvlSigma;
    out.principalPoint = fit.principalPoint;
    out.nativeParameter = camera.nativeParameter();
    out.xi = camera.xi();
    out.distortion = fit.coefficients;
    return out;
}

void writeDistortionFit(cv::FileStorage& fs, const DistortionFit& fit, double idealRvl) {
    fs << "distortion_fit"
       << "{";
    fs << "terms" << fit.terms;
    fs << "coefficients" << fit.coefficients;
    fs << "sigmas" << fit.sigmas;
    fs << "rvl_correlation" << fit.rvlCorrelation;
    fs << "r_vl_ideal" << idealRvl;
    fs << "principal_point_refined" << static_cast<int>(fit.principalPointRefined);
    if (fit.principalPointRefined)
        fs << "principal_point_sigma"
           << "[" << fit.principalPointSigma.x << fit.principalPointSigma.y << "]";
    fs << "rms_ideal_px" << fit.rmsIdeal;
    fs << "rms_fitted_px" << fit.rmsFitted;
    fs << "held_out_cost" << fit.heldOutCost;
    fs << "covered_elevation_deg" << fit.coveredElevationDegrees;
    fs << "lines" << fit.lineCount;
    fs << "points" << fit.pointCount;
    fs << "status" << fit.status;
    fs << "}";
}

std::string distortionSummary(const DistortionFit& fit, double idealRvl) {
    std::string terms;
    for (size_t i = 0; i < fit.coefficients.size(); ++i) {
        char buf[64];
        std::snprintf(buf, sizeof buf, "%s%.4f", i ? ", " : "", fit.coefficients[i]);
        terms += buf;
    }
    char line[512];
    std::snprintf(line, sizeof line,
                  "distortion: %s [%s], r_vl %.2f px (ideal %.2f), RMS %.3f -> %.3f px over %d "
                  "line-images, valid up to %.1f deg",
                  fit.status.c_str(), terms.c_str(), fit.rvl, idealRvl, fit.rmsIdeal, fit.rmsFitted,
                  fit.lineCount, fit.coveredElevationDegrees);
    return line;
}

}  // namespace omnicalib
