// SPDX-License-Identifier: Apache-2.0
// One calibration from several images of one camera: rejection of the images that disagree
// (median/MAD test on their own r_vl), the joint refinement of multi_image_refinement.cpp over
// every used image's line-images, and the two-pass pipeline from images.
#include "opencv2/omnilines/multi_image_calibration.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <opencv2/omnilines/principal_point.hpp>

#include "calibration/multi_image_refinement.hpp"
#include "geometry/line_image_geometry.hpp"
#include "numerics/robust_statistics.hpp"

namespace cv {
namespace omnilines {

void MultiImageCalibrationParams::validate() const {
    if (!(std::isfinite(rejectSigmas) && rejectSigmas > 0))
        CV_Error(Error::StsBadArg, "MultiImageCalibrationParams: rejectSigmas must be > 0");
    if (!(std::isfinite(rejectRelative) && rejectRelative >= 0))
        CV_Error(Error::StsBadArg, "MultiImageCalibrationParams: rejectRelative must be >= 0");
    if (!(std::isfinite(robustScalePx) && robustScalePx > 0))
        CV_Error(Error::StsBadArg, "MultiImageCalibrationParams: robustScalePx must be > 0");
    if (maxLinesPerImage < 1)
        CV_Error(Error::StsBadArg, "MultiImageCalibrationParams: maxLinesPerImage must be >= 1");
    if (pointsPerLine < 3)
        CV_Error(Error::StsBadArg, "MultiImageCalibrationParams: pointsPerLine must be >= 3");
    if (maxEvaluations < 1)
        CV_Error(Error::StsBadArg, "MultiImageCalibrationParams: maxEvaluations must be >= 1");
    if (!(std::isfinite(reextractionPrior) && reextractionPrior > 0 && reextractionPrior < 0.5))
        CV_Error(Error::StsBadArg,
                 "MultiImageCalibrationParams: reextractionPrior must be in (0, 0.5)");
}

CameraModel MultiImageCalibration::camera() const {
    if (!(rvl > 0))
        CV_Error(Error::StsBadArg, "MultiImageCalibration::camera: no calibration (r_vl is 0)");
    return CameraModel(model, rvl, principalPoint, hyperFocal);
}

namespace {

using robust::median;

std::string format(const char* fmt, double a, double b, double c) {
    char buf[160];
    std::snprintf(buf, sizeof buf, fmt, a, b, c);
    return buf;
}

//! The size most inputs have (ties: the first seen).
Size majoritySize(const std::vector<DetectionResult>& d) {
    std::map<std::pair<int, int>, int> votes;
    Size best;
    int bestVotes = 0;
    for (const DetectionResult& r : d) {
        const int v = ++votes[std::make_pair(r.imageSize.width, r.imageSize.height)];
        if (v > bestVotes) {
            bestVotes = v;
            best = r.imageSize;
        }
    }
    return best;
}

void checkConsistent(const std::vector<DetectionResult>& detections) {
    if (detections.empty())
        CV_Error(Error::StsBadArg, "calibrateFromDetections: no detection given");
    const DetectionResult& a = detections.front();
    for (const DetectionResult& d : detections) {
        if (d.model != a.model)
            CV_Error(Error::StsBadArg, "calibrateFromDetections: the detections mix camera models");
        if (std::abs(d.hyperFocal - a.hyperFocal) > 1e-9 * std::max(1.0, a.hyperFocal))
            CV_Error(Error::StsBadArg, "calibrateFromDetections: the detections mix hyper focals");
    }
}

//! The longest line-images of one detection, each with evenly spread points.
void collectLines(const DetectionResult& d, const MultiImageCalibrationParams& params,
                  std::vector<multi::JointLine>& out) {
    std::vector<size_t> order(d.lines.size());
    for (size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) {
        return d.lines[a].inliers.size() > d.lines[b].inliers.size();
    });
    const size_t keep = std::min(order.size(), static_cast<size_t>(params.maxLinesPerImage));
    for (size_t k = 0; k < keep; ++k) {
        const DetectedLineImage& l = d.lines[order[k]];
        if (l.inliers.size() < 3) continue;
        multi::JointLine j;
        j.normal = l.normal;
        const size_t stride =
            std::max<size_t>(1, l.inliers.size() / static_cast<size_t>(params.pointsPerLine));
        for (size_t i = 0; i < l.inliers.size(); i += stride)
            j.points.emplace_back(l.inliers[i].x, l.inliers[i].y);
        out.push_back(std::move(j));
    }
}

}  // namespace

void calibrateFromDetections(const std::vector<DetectionResult>& detections,
                             MultiImageCalibration& calibration,
                             const MultiImageCalibrationParams& params) {
    params.validate();
    checkConsistent(detections);
    MultiImageCalibration c;
    c.model = detections.front().model;
    c.hyperFocal = detections.front().hyperFocal;
    c.imageSize = majoritySize(detections);
    c.images.resize(detections.size());

    // Rejection 1: nothing found, another image size.
    std::vector<size_t> candidates;
    for (size_t i = 0; i < detections.size(); ++i) {
        const DetectionResult& d = detections[i];
        ImageCalibrationEstimate& e = c.images[i];
        e.rvl = d.rvl;
        e.lines = static_cast<int>(d.lines.size());
        if (!d.found())
            e.reason = "no line-image found";
        else if (d.imageSize != c.imageSize)
            e.reason = "image size " + std::to_string(d.imageSize.width) + "x" +
                       std::to_string(d.imageSize.height) + " differs from " +
                       std::to_string(c.imageSize.width) + "x" + std::to_string(c.imageSize.height);
        else
            candidates.push_back(i);
    }
    // Rejection 2: own r_vl far from the median (robust sigma 1.4826 MAD, floor
    // rejectRelative of the median).
    if (!candidates.empty()) {
        std::vector<double> rvls;
        for (size_t i : candidates) rvls.push_back(detections[i].rvl);
        const double med = median(rvls);
        const double sigma = robust::kMadToSigma * robust::medianAbsoluteDeviation(rvls, med);
        const double gate = std::max(params.rejectSigmas * sigma, params.rejectRelative * med);
        for (size_t i : candidates) {
            const double r = detections[i].rvl;
            if (std::abs(r - med) > gate)
                c.images[i].reason =
                    format("own r_vl %.2f px is %.1f %% from the consensus %.2f px", r,
                           100 * (r / med - 1), med);
            else
                c.images[i].used = true;
        }
    }
    std::vector<size_t> used;
    std::vector<double> usedRvl, ppx, ppy;
    for (size_t i = 0; i < detections.size(); ++i)
        if (c.images[i].used) {
            used.push_back(i);
            usedRvl.push_back(detections[i].rvl);
            ppx.push_back(detections[i].principalPoint.x);
            ppy.push_back(detections[i].principalPoint.y);
        }
    c.usedImages = static_cast<int>(used.size());
    if (used.empty()) {
        calibration = c;
        return;
    }
    c.rvlMedian = median(usedRvl);
    c.principalPoint = Point2d(median(ppx), median(ppy));
    if (used.size() > 1) {
        c.rvlSigmaSpread = robust::kMadToSigma *
                           robust::medianAbsoluteDeviation(usedRvl, c.rvlMedian) /
                           std::sqrt(static_cast<double>(used.size()));
    }

    multi::JointProblem problem;
    problem.R0 = c.rvlMedian;
    problem.principalPoint = c.principalPoint;
    problem.refinePrincipalPoint = params.refinePrincipalPoint;
    problem.robustScalePx = params.robustScalePx;
    problem.maxEvaluations = params.maxEvaluations;
    for (size_t i : used) collectLines(detections[i], params, problem.lines);
    c.usedLines = static_cast<int>(problem.lines.size());
    const detection::ModelEval model(c.model, c.hyperFocal);
    const multi::JointSolution s = multi::refineAcrossImages(model, problem);
    c.rvl = s.ok ? s.R : c.rvlMedian;
    c.refined = s.ok;
    if (s.ok) {
        c.principalPoint = s.principalPoint;
        c.principalPointRefined = params.refinePrincipalPoint;
        c.rvlSigmaCurvature = s.sigmaR;
        c.principalPointSigma = s.sigmaPrincipalPoint;
        c.rmsResidual = s.rms;
    }
    calibration = c;
}

LineImageDetector::Params reextractionParams(const LineImageDetector::Params& base,
                                             const MultiImageCalibration& calibration,
                                             const MultiImageCalibrationParams& params) {
    params.validate();
    if (!calibration.found())
        CV_Error(Error::StsBadArg, "reextractionParams: the calibration has no r_vl");
    LineImageDetector::Params p = base;
    p.rvlMin = calibration.rvl * (1 - params.reextractionPrior);
    p.rvlMax = calibration.rvl * (1 + params.reextractionPrior);
    return p;
}

void calibrateFromImages(InputArrayOfArrays images, int model, Point2d principalPoint,
                         const LineImageDetector::Params& detectorParams,
                         MultiImageCalibration& calibration,
                         const MultiImageCalibrationParams& params,
                         std::vector<DetectionResult>* detections, InputArray mask,
                         const std::function<void(int, int)>& progress) {
    params.validate();
    std::vector<Mat> mats;
    images.getMatVector(mats);
    if (mats.empty()) CV_Error(Error::StsBadArg, "calibrateFromImages: no image given");
    const Mat maskMat = mask.getMat();
    Ptr<LineImageDetector> detector = LineImageDetector::create(detectorParams);
    std::vector<DetectionResult> first(mats.size());
    const int total = static_cast<int>(mats.size());
    for (size_t i = 0; i < mats.size(); ++i) {
        detector->detect(mats[i], model, principalPoint, first[i], maskMat);
        if (progress) progress(static_cast<int>(i) + 1, total);
    }
    MultiImageCalibration pass1;
    calibrateFromDetections(first, pass1, params);
    if (!pass1.found()) {
        calibration = pass1;
        if (detections) *detections = first;
        return;
    }
    // Second pass on the images used: the joint principal point and a narrow r_vl prior. The
    // rejected images keep their first result and reason (a narrow prior would pull them in).
    detector->setParams(reextractionParams(detectorParams, pass1, params));
    std::vector<DetectionResult> second = first;
    std::vector<DetectionResult> usedSecond;
    std::vector<size_t> usedIndex;
    for (size_t i = 0; i < mats.size(); ++i) {
        if (!pass1.images[i].used) continue;
        detector->detect(mats[i], model, pass1.principalPoint, second[i], maskMat);
        if (progress)
            progress(total + static_cast<int>(usedIndex.size()) + 1, total + pass1.usedImages);
        usedSecond.push_back(second[i]);
        usedIndex.push_back(i);
    }
    // The second pass's own r_vl are held within the prior, so the consensus test of the first
    // pass stands: here only an image without line-images drops out.
    MultiImageCalibrationParams keepAll = params;
    keepAll.rejectSigmas = keepAll.rejectRelative = 1e9;
    MultiImageCalibration pass2;
    calibrateFromDetections(usedSecond, pass2, keepAll);
    if (!pass2.found()) {
        calibration = pass1;
        if (detections) *detections = first;
        return;
    }
    // Report the first pass's own estimates (free of the prior) and its spread; the second
    // pass decides which images are used.
    MultiImageCalibration out = pass2;
    out.images = pass1.images;
    out.rvlMedian = pass1.rvlMedian;
    out.rvlSigmaSpread = pass1.rvlSigmaSpread;
    for (size_t k = 0; k < usedIndex.size(); ++k) {
        ImageCalibrationEstimate& e = out.images[usedIndex[k]];
        e.used = pass2.images[k].used;
        e.lines = pass2.images[k].lines;
        if (!e.used) e.reason = pass2.images[k].reason + " (second pass)";
    }
    calibration = out;
    if (detections) *detections = second;
}

}  // namespace omnilines
}  // namespace cv

namespace cv {
namespace omnilines {

void calibrateFromImages(InputArrayOfArrays images, const CameraDescription& camera,
                         const LineImageDetector::Params& detectorParams,
                         MultiImageCalibration& calibration,
                         const MultiImageCalibrationParams& params,
                         std::vector<DetectionResult>* detections, InputArray mask,
                         const std::function<void(int, int)>& progress) {
    camera.validate();
    LineImageDetector::Params dp = detectorParams;
    if (camera.hyperFocal > 0) dp.hyperFocal = camera.hyperFocal;
    MultiImageCalibrationParams mp = params;
    mp.refinePrincipalPoint = !camera.principalPointKnown;
    Point2d start = camera.principalPoint;
    if (!camera.hasPrincipalPoint()) {
        // The start: the estimate in the first image where line-images are found (the image
        // centre when there is none: the calibration then finds nothing either).
        std::vector<Mat> mats;
        images.getMatVector(mats);
        if (mats.empty()) CV_Error(Error::StsBadArg, "calibrateFromImages: no image given");
        start = Point2d((mats[0].cols - 1) / 2.0, (mats[0].rows - 1) / 2.0);
        const Ptr<LineImageDetector> detector = LineImageDetector::create(dp);
        for (const Mat& m : mats) {
            DetectionResult r;
            PrincipalPointEstimate e;
            estimatePrincipalPoint(detector, m, camera, r, e, mask);
            if (r.found()) {
                start = e.principalPoint;
                break;
            }
        }
    }
    calibrateFromImages(images, camera.model, start, dp, calibration, mp, detections, mask,
                        progress);
}

}  // namespace omnilines
}  // namespace cv
