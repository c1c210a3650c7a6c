// SPDX-License-Identifier: Apache-2.0
// VideoSequence (video_sequence.hpp): the per-frame detection of omnicalib video and the state
// that frames hand on, always from kFrameLag frames back.
#include "video_sequence.hpp"

#include <string>

#include "cli_common.hpp"
#include "detection_yaml.hpp"

namespace omnicalib {

using cv::omnilines::DetectionResult;
using cv::omnilines::LineImageDetector;

VideoSequence::VideoSequence(const VideoOptions& o, int model, const cv::Mat& userMask)
    : opts_(o), model_(model), userMask_(userMask) {
    params_.solver = parseSolver(o.solver);
    params_.hyperFocal = o.hyperFocal;
    params_.seed = o.seed;
    params_.maskPolarity = maskPolarityOption(o.invertMask);
    distortion_ = parseDistortionOption(o.distortion);
    if (!o.principalPoint.empty()) {
        point_.principalPoint = point_.start = parsePoint(o.principalPoint, "--principal-point");
        point_.status = cv::omnilines::PRINCIPAL_POINT_GIVEN;
        pointFrame_ = 0;
    }
}

bool VideoSequence::admit(const Frame& frame, FrameRow& row) {
    row = FrameRow();
    row.index = frame.index;
    row.pointKnown = pointDecided();
    if (frame.image.empty()) return false;
    const cv::Size size = frame.image.size();
    const cv::Point2d& pp = point_.principalPoint;
    const bool inside = pp.x >= 0 && pp.y >= 0 && pp.x < size.width && pp.y < size.height;
    if (pointDecided() && !inside) {
        if (!firstSize_.empty()) return false;  // a frame of another size: cannot be processed
        badInput("--principal-point lies outside the " + std::to_string(size.width) + "x" +
                 std::to_string(size.height) + " frames");
    }
    if (firstSize_.empty()) firstSize_ = size;
    if (!userMask_.empty() && userMask_.size() != size) {
        if (size == firstSize_) badInput("--mask is not of the frames' size");
        return false;
    }
    return true;
}

LineImageDetector& VideoSequence::detector(int k) {
    while (static_cast<int>(detectors_.size()) <= k)
        detectors_.push_back(LineImageDetector::create(params_));
    return *detectors_[k];
}

FrameOutcome VideoSequence::estimateFirst(const Frame& frame) {
    FrameOutcome out;
    out.row.index = frame.index;
    LineImageDetector& det = detector(0);
    det.setParams(params_);
    const bool given = pointDecided();
    if (given) {
        det.detect(frame.image, model_, point_.principalPoint, out.result,
                   userMask_.empty() ? cv::noArray() : cv::InputArray(userMask_));
    } else {
        cv::omnilines::PrincipalPointEstimate estimate;
        cv::omnilines::estimatePrincipalPoint(detectors_[0], frame.image, model_, out.result,
                                              estimate, userMask_);
        if (out.result.found()) {
            point_ = estimate;
            pointFrame_ = frame.index;
        }
    }
    if (out.result.found() && userMask_.empty() && cachedArea_.empty() &&
        out.result.lines.size() >= 3)
        det.getValidArea(out.validArea);
    if (out.result.found() && distortion_.fit) {
        // The camera of every later frame: this frame's fit, its point refined with the terms
        // when it was estimated (and well determined).
        fitIdealRvl_ = out.result.rvl;
        const bool refinePoint = point_.status == cv::omnilines::PRINCIPAL_POINT_ESTIMATED;
        fit_ = fitDistortionAndReextract(frame.image, userMask_, params_, distortion_, refinePoint,
                                         out.result);
        if (refinePoint) point_.principalPoint = fit_.principalPoint;
        out.result = withFittedCamera(out.result, fit_);
        fitFrame_ = frame.index;
    }
    out.row.pointKnown = pointDecided();
    if (out.result.found()) {
        out.row.status = "ok";
        out.row.rvl = out.result.rvl;
        out.row.lines = static_cast<int>(out.result.lines.size());
    } else {
        out.row.status = "no_lines";
    }
    return out;
}

FrameContext VideoSequence::contextFor(long position) {
    // Absorb the frames that are now kFrameLag back, in order.
    for (; absorbed_ < position - kFrameLag; ++absorbed_) {
        const long next = absorbed_ + 1;
        CV_Assert(next < static_cast<long>(done_.size()));
        if (done_[next].first) history_.add(done_[next].second);
        const auto area = offeredAreas_.find(next);
        if (area != offeredAreas_.end()) {
            if (cachedArea_.empty()) cachedArea_ = area->second;
            offeredAreas_.erase(area);
        }
    }
    FrameContext c;
    if (!userMask_.empty()) {
        c.mask = userMask_;
    } else if (!cachedArea_.empty()) {
        c.mask = cachedArea_;
        c.maskIsOwn = true;
    }
    c.wantValidArea = userMask_.empty() && cachedArea_.empty();
    c.usePrior = !opts_.noPrior && history_.prior(c.lo, c.hi);
    return c;
}

void VideoSequence::detectWith(const cv::Mat& image, const FrameContext& context, double lo,
                               double hi, LineImageDetector& detector,
                               DetectionResult& result) const {
    LineImageDetector::Params p = params_;
    p.rvlMin = lo;
    p.rvlMax = hi;
    // A given mask's polarity is decided from the image (or by --invert-mask); a valid area
    // cached from an earlier frame is the detector's own, non-zero = valid.
    if (context.maskIsOwn) p.maskPolarity = cv::omnilines::MASK_NONZERO_IS_VALID;
    detector.setParams(p);
    const cv::InputArray mask = context.mask.empty() ? cv::noArray() : cv::InputArray(context.mask);
    if (distortionFitted() && fit_.terms > 0) {
        // The fitted distorted camera: its point is known, r_vl is each frame's.
        cv::omnilines::CameraDescription camera(model_, point_.principalPoint, true,
                                                params_.hyperFocal);
        camera.distortion = fit_.coefficients;
        detector.detect(image, camera, result, mask);
        return;
    }
    detector.detect(image, model_, point_.principalPoint, result, mask);
}

FrameOutcome VideoSequence::detectFrame(const Frame& frame, const FrameContext& context,
                                        LineImageDetector& detector) const {
    FrameOutcome out;
    out.row.index = frame.index;
    out.row.pointKnown = true;
    if (context.usePrior) {
        detectWith(frame.image, context, context.lo, context.hi, detector, out.result);
        // A frame that the prior starved is tried once more without it, so that a change of
        // camera, or a prior made by a bad run of frames, is not carried on forever.
        if (!out.result.found() || out.result.lines.size() < 3)
            detectWith(frame.image, context, 0, 0, detector, out.result);
    } else {
        detectWith(frame.image, context, 0, 0, detector, out.result);
    }
    if (!out.result.found()) {
        out.row.status = "no_lines";
        return out;
    }
    out.row.status = "ok";
    out.row.rvl = out.result.rvl;
    out.row.lines = static_cast<int>(out.result.lines.size());
    if (context.wantValidArea && out.result.lines.size() >= 3) detector.getValidArea(out.validArea);
    return out;
}

void VideoSequence::complete(const FrameOutcome& outcome) {
    const bool ok = std::string(outcome.row.status) == "ok";
    if (!outcome.validArea.empty())
        offeredAreas_[static_cast<long>(done_.size())] = outcome.validArea;
    done_.emplace_back(ok, outcome.row.rvl);
}

}  // namespace omnicalib
