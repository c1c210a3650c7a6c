// SPDX-License-Identifier: Apache-2.0
// The per-frame work of omnicalib video and what frames pass on to later frames (the principal
// point, the valid area, the r_vl prior), arranged so that several frames can be detected at
// once and every frame's result still does not depend on how many run at once.
#ifndef OMNICALIB_VIDEO_SEQUENCE_HPP
#define OMNICALIB_VIDEO_SEQUENCE_HPP

#include <map>
#include <opencv2/omnilines.hpp>
#include <opencv2/omnilines/line_image_detector.hpp>
#include <string>
#include <vector>

#include "distortion_option.hpp"
#include "frame_source.hpp"
#include "rvl_sequence.hpp"

namespace omnicalib {

//! The options of omnicalib video that the per-frame work reads.
struct VideoOptions {
    std::string input;
    std::string model;
    std::string principalPoint;
    std::string mask;
    bool invertMask = false;
    double hyperFocal = 0;
    std::string solver = "3pt";
    int threads = 2;
    int seed = 1;
    std::string output;
    std::string summary;
    std::string overlayVideo;
    bool noPrior = false;
    std::string distortion = "none";  //!< --distortion: fitted once, in the camera's first frame
};

//! What one frame produced.
struct FrameRow {
    long index = 0;
    double rvl = 0;
    int lines = 0;
    const char* status = "unreadable";
    bool pointKnown = false;  //!< the principal point was decided when this frame was processed
};

/** What a frame receives from the frames before it, decided when its detection starts: always
    from the frames at least kFrameLag positions earlier, never from the ones in between, so
    the result of a frame is the same whether the frames run one after the other or several at
    once (up to kFrameLag of them). */
struct FrameContext {
    cv::Mat mask;            //!< the user's mask, the valid area of an earlier frame, or empty
    bool maskIsOwn = false;  //!< the mask is a detector's valid area (non-zero = valid)
    bool usePrior = false;   //!< [lo, hi] narrows RANSAC (the r_vl prior)
    double lo = 0, hi = 0;
    bool wantValidArea = false;  //!< keep this frame's valid area: none is cached yet
};

//! A frame's detection, as the ordered output needs it.
struct FrameOutcome {
    FrameRow row;
    cv::omnilines::DetectionResult result;
    cv::Mat validArea;  //!< filled when FrameContext::wantValidArea and the frame qualified
};

/** The frames of one sequence. The caller feeds the frames in order: admit() decides whether a
    frame can be processed at all, then either estimateFirst() (while the principal point is not
    decided; one frame at a time) or contextFor() + detectFrame() (any number at once, each on its
    own detector), and complete() receives every frame's outcome in order. */
class VideoSequence {
  public:
    //! How many frames back the prior and the valid area come from (and at most this many
    //! frames run at once).
    static constexpr int kFrameLag = 8;

    VideoSequence(const VideoOptions& o, int model, const cv::Mat& userMask);

    /** False (with @p row filled) when the frame cannot be processed: unreadable, or of another
        size than the first frame. Throws CliError for a principal point or a mask that does not
        fit the first frame. */
    bool admit(const Frame& frame, FrameRow& row);

    //! True once the principal point is given or estimated.
    bool pointDecided() const { return pointFrame_ >= 0; }
    /** True once the camera every later frame is detected with is decided: the principal point,
        and with --distortion the distortion terms (fitted in the first frame with line-images,
        where the point is estimated too). Until then frames go through estimateFirst(). */
    bool cameraDecided() const { return pointDecided() && (!distortion_.fit || fitFrame_ >= 0); }

    //! The frame's detection with the principal point estimated (estimatePrincipalPoint()), or
    //! given; decides the point, and with --distortion the terms (fitRadialDistortion() with a
    //! re-extraction), when the frame has line-images.
    FrameOutcome estimateFirst(const Frame& frame);

    //! The context of the frame at @p position (0-based, in input order); every frame at least
    //! kFrameLag positions earlier must have been completed. Called once per position, in order.
    FrameContext contextFor(long position);

    //! The frame's detection on @p detector in @p context; safe to run for several frames at once
    //! on distinct detectors.
    FrameOutcome detectFrame(const Frame& frame, const FrameContext& context,
                             cv::omnilines::LineImageDetector& detector) const;

    //! Records the outcome of the next frame in order.
    void complete(const FrameOutcome& outcome);

    //! The @p k-th detector for detectFrame() (created on first use; the first is the one of
    //! estimateFirst()).
    cv::omnilines::LineImageDetector& detector(int k);

    //! The principal point used, and how it was obtained (valid once decided).
    const cv::omnilines::PrincipalPointEstimate& principalPoint() const { return point_; }
    //! The frame the point was estimated in (0 when given), -1 while undecided.
    long principalPointFrame() const { return pointFrame_; }
    //! With --distortion: the fit every frame after fitFrame() is detected with.
    const cv::omnilines::DistortionFit& distortionFit() const { return fit_; }
    bool distortionFitted() const { return distortion_.fit && fitFrame_ >= 0; }
    long fitFrame() const { return fitFrame_; }
    //! The r_vl of the ideal detection of the fit's frame.
    double fitIdealRvl() const { return fitIdealRvl_; }

  private:
    void detectWith(const cv::Mat& image, const FrameContext& context, double lo, double hi,
                    cv::omnilines::LineImageDetector& detector,
                    cv::omnilines::DetectionResult& result) const;

    const VideoOptions& opts_;
    int model_;
    cv::Mat userMask_;
    cv::Size firstSize_;
    cv::omnilines::LineImageDetector::Params params_;
    std::vector<cv::Ptr<cv::omnilines::LineImageDetector> > detectors_;
    cv::omnilines::PrincipalPointEstimate point_;
    long pointFrame_ = -1;
    DistortionChoice distortion_;
    cv::omnilines::DistortionFit fit_;
    long fitFrame_ = -1;
    double fitIdealRvl_ = 0;
    // Completed frames, in order: whether each found line-images and its r_vl.
    std::vector<std::pair<bool, double> > done_;
    std::map<long, cv::Mat> offeredAreas_;  //!< valid areas of completed frames, not yet taken
    // The state of the frames up to position absorbed_ (inclusive), what contextFor() hands on.
    long absorbed_ = -1;
    RvlHistory history_;
    cv::Mat cachedArea_;
};

}  // namespace omnicalib

#endif
