// SPDX-License-Identifier: Apache-2.0
// omnicalib video: per-frame line-images and r_vl over a video or an image sequence [BC §6.2].
#include <cmath>
#include <cstdio>
#include <fstream>
#include <memory>
#include <opencv2/imgproc.hpp>
#include <opencv2/omnilines.hpp>
#include <opencv2/omnilines/line_image_detector.hpp>
#include <opencv2/videoio.hpp>

#include "cli_common.hpp"
#include "command_registry.hpp"
#include "detect_choices.hpp"
#include "detection_yaml.hpp"
#include "frame_source.hpp"
#include "output_files.hpp"
#include "progress.hpp"
#include "rvl_sequence.hpp"

namespace omnicalib {
namespace {

using cv::omnilines::DetectionResult;
using cv::omnilines::LineImageDetector;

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
};

//! What one frame produced.
struct FrameRow {
    long index = 0;
    double rvl = 0;
    int lines = 0;
    const char* status = "unreadable";
    bool pointKnown = false;  //!< the principal point was decided when this frame was processed
};

/** Detection over the frames, with the reuse across frames of the issue: one detector (its
    buffers), the valid area of the first good frame, and the r_vl prior of RvlHistory. The
    principal point is given, or estimated once, in the first frame with line-images
    (estimatePrincipalPoint(), as detect does), and then fixed for the whole sequence: estimating
    it in every frame would cost several detections per frame. */
class SequenceRunner {
  public:
    SequenceRunner(const VideoOptions& o, int model, const cv::Mat& userMask)
        : opts_(o), model_(model), userMask_(userMask) {
        params_.solver = parseSolver(o.solver);
        params_.hyperFocal = o.hyperFocal;
        params_.seed = o.seed;
        detector_ = LineImageDetector::create(params_);
        if (!o.principalPoint.empty()) {
            point_.principalPoint = point_.start =
                parsePoint(o.principalPoint, "--principal-point");
            point_.status = cv::omnilines::PRINCIPAL_POINT_GIVEN;
            pointFrame_ = 0;
        }
    }

    FrameRow process(const Frame& frame, DetectionResult& result) {
        FrameRow row;
        row.index = frame.index;
        if (frame.image.empty()) return row;
        const cv::Size size = frame.image.size();
        if (pointFrame_ >= 0 && !pointInside(size)) {
            if (!firstSize_.empty()) return row;  // a frame of another size: cannot be processed
            badInput("--principal-point lies outside the " + std::to_string(size.width) + "x" +
                     std::to_string(size.height) + " frames");
        }
        if (firstSize_.empty()) firstSize_ = size;
        cv::Mat mask;
        if (!userMask_.empty()) {
            if (userMask_.size() != size) {
                if (size == firstSize_) badInput("--mask is not of the frames' size");
                return row;
            }
            mask = userMask_;
        } else if (!cachedArea_.empty() && cachedArea_.size() == size) {
            mask = cachedArea_;
        }
        // A given mask's polarity is decided from the image (or by --invert-mask); the valid
        // area cached from an earlier frame is the detector's own, non-zero = valid.
        params_.maskPolarity = mask.empty() || !userMask_.empty()
                                   ? maskPolarityOption(opts_.invertMask)
                                   : cv::omnilines::MASK_NONZERO_IS_VALID;
        if (pointFrame_ < 0) {
            // Not decided yet: this frame's detection is the estimate's.
            detector_->setParams(params_);
            cv::omnilines::PrincipalPointEstimate estimate;
            cv::omnilines::estimatePrincipalPoint(detector_, frame.image, model_, result, estimate,
                                                  mask);
            if (result.found()) {
                point_ = estimate;
                pointFrame_ = frame.index;
            }
        } else {
            double lo = 0, hi = 0;
            const bool usePrior = !opts_.noPrior && history_.prior(lo, hi);
            detectWith(frame.image, mask, usePrior ? lo : 0, usePrior ? hi : 0, result);
            // A frame that the prior starved is tried once more without it, so that a change of
            // camera, or a prior made by a bad run of frames, is not carried on forever.
            if (usePrior && (!result.found() || result.lines.size() < 3))
                detectWith(frame.image, mask, 0, 0, result);
        }
        row.pointKnown = pointFrame_ >= 0;
        if (!result.found()) {
            row.status = "no_lines";
            return row;
        }
        row.status = "ok";
        row.rvl = result.rvl;
        row.lines = static_cast<int>(result.lines.size());
        history_.add(result.rvl);
        if (userMask_.empty() && cachedArea_.empty() && result.lines.size() >= 3)
            detector_->getValidArea(cachedArea_);
        return row;
    }

    //! The principal point used, and how it was obtained (valid once a frame decided it).
    const cv::omnilines::PrincipalPointEstimate& principalPoint() const { return point_; }
    //! The frame the point was estimated in (0 when given), -1 while undecided.
    long principalPointFrame() const { return pointFrame_; }

  private:
    bool pointInside(cv::Size size) const {
        const cv::Point2d& pp = point_.principalPoint;
        return pp.x >= 0 && pp.y >= 0 && pp.x < size.width && pp.y < size.height;
    }

    void detectWith(const cv::Mat& image, const cv::Mat& mask, double lo, double hi,
                    DetectionResult& result) {
        LineImageDetector::Params p = params_;
        p.rvlMin = lo;
        p.rvlMax = hi;
        detector_->setParams(p);
        detector_->detect(image, model_, point_.principalPoint, result,
                          mask.empty() ? cv::noArray() : cv::InputArray(mask));
    }

    const VideoOptions& opts_;
    int model_;
    cv::Mat userMask_;
    cv::Mat cachedArea_;
    cv::Size firstSize_;
    LineImageDetector::Params params_;
    cv::Ptr<LineImageDetector> detector_;
    RvlHistory history_;
    cv::omnilines::PrincipalPointEstimate point_;
    long pointFrame_ = -1;
};

//! One CSV row: frame,r_vl,lines,status,u0,v0,principal_point_status.
std::string csvRow(const FrameRow& row, const cv::omnilines::PrincipalPointEstimate& point) {
    std::string s = std::to_string(row.index) + ',';
    if (std::string(row.status) == "ok") s += cv::format("%.4f", row.rvl);
    s += ',' + std::to_string(row.lines) + ',' + row.status + ',';
    if (row.pointKnown)
        s += cv::format("%.4f,%.4f,", point.principalPoint.x, point.principalPoint.y) +
             cv::omnilines::principalPointStatusName(point.status);
    else
        s += ",,";
    return s + '\n';
}

void writeSummary(OutputFiles& outputs, const std::string& path, const VideoOptions& o,
                  const std::vector<FrameRow>& rows, const SequenceRunner& runner, double seconds,
                  double decodeSeconds) {
    std::vector<double> rvls;
    int ok = 0, none = 0, unreadable = 0;
    for (const FrameRow& r : rows) {
        if (std::string(r.status) == "ok") {
            ++ok;
            rvls.push_back(r.rvl);
        } else if (std::string(r.status) == "no_lines") {
            ++none;
        } else {
            ++unreadable;
        }
    }
    double mean = 0, var = 0;
    for (double v : rvls) mean += v;
    if (!rvls.empty()) mean /= rvls.size();
    for (double v : rvls) var += (v - mean) * (v - mean);
    const double stddev = rvls.size() > 1 ? std::sqrt(var / (rvls.size() - 1)) : 0;
    std::vector<double> sorted = rvls;
    std::sort(sorted.begin(), sorted.end());
    const double median = sorted.empty() ? 0
                          : sorted.size() % 2
                              ? sorted[sorted.size() / 2]
                              : 0.5 * (sorted[sorted.size() / 2 - 1] + sorted[sorted.size() / 2]);
    const RobustEstimate robust = robustLocation(rvls);
    outputs.writeStorage(path, [&](cv::FileStorage& fs) {
        fs << "input" << o.input << "model" << o.model;
        const cv::omnilines::PrincipalPointEstimate& pp = runner.principalPoint();
        fs << "principal_point"
           << "[:" << pp.principalPoint.x << pp.principalPoint.y << "]";
        writePrincipalPointChoice(fs, pp);
        fs << "principal_point_frame" << static_cast<int>(runner.principalPointFrame());
        fs << "frames" << static_cast<int>(rows.size()) << "frames_ok" << ok << "frames_no_lines"
           << none << "frames_unreadable" << unreadable;
        fs << "r_vl_median" << median << "r_vl_mean" << mean << "r_vl_std" << stddev;
        fs << "r_vl_sequence" << robust.value << "r_vl_sequence_sigma" << robust.sigma
           << "r_vl_sequence_frames" << robust.inliers;
        fs << "seconds" << seconds << "decode_seconds" << decodeSeconds << "frames_per_second"
           << (seconds > 0 ? rows.size() / seconds : 0.0);
    });
}

void run(const VideoOptions& o) {
    const int model = parseModel(o.model, MODELS_WITH_RVL);
    parseSolver(o.solver);
    requireHyperFocal(model, o.hyperFocal > 0);
    requireRange(o.hyperFocal, 0, 1e7, "--hyper-focal");
    if (o.threads < 1 || o.threads > 256) badInput("--threads must be from 1 to 256");
    if (!o.principalPoint.empty()) parsePoint(o.principalPoint, "--principal-point");
    requireWritable(o.output);
    if (!o.summary.empty()) requireWritable(o.summary);
    if (!o.overlayVideo.empty()) requireWritable(o.overlayVideo);
    cv::Mat mask;
    if (!o.mask.empty()) mask = readMaskFile(o.mask, cv::Size(), o.invertMask);
    cv::setNumThreads(o.threads);

    FrameSource source(o.input);
    SequenceRunner runner(o, model, mask);
    // Declared before the streams: on an exception they close first, then the temporaries go.
    OutputFiles outputs;
    const std::string csvTmp = outputs.reserve(o.output);
    std::ofstream csv(csvTmp);
    if (!csv) couldNotDo("cannot write '" + o.output + "'");
    csv << "frame,r_vl,lines,status,u0,v0,principal_point_status\n";
    cv::VideoWriter writer;
    std::vector<FrameRow> rows;
    Progress progress("video", source.expectedFrames() > 0 ? source.expectedFrames() : 0);
    const int64 start = cv::getTickCount();
    Frame frame;
    DetectionResult result;
    while (source.next(frame)) {
        const FrameRow row = runner.process(frame, result);
        rows.push_back(row);
        csv << csvRow(row, runner.principalPoint());
        if (!o.overlayVideo.empty() && !frame.image.empty()) {
            cv::Mat canvas;
            cv::cvtColor(frame.image, canvas, cv::COLOR_GRAY2BGR);
            if (std::string(row.status) == "ok") cv::omnilines::drawDetection(canvas, result);
            if (!writer.isOpened()) {
                writer.open(outputs.reserve(o.overlayVideo),
                            cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), 25, canvas.size());
                if (!writer.isOpened())
                    badInput("cannot write the overlay video '" + o.overlayVideo +
                             "' (use an .avi name)");
            }
            writer.write(canvas);
        }
        progress.update(static_cast<long>(rows.size()));
    }
    progress.finish();
    const double seconds = static_cast<double>(cv::getTickCount() - start) / cv::getTickFrequency();
    csv.close();
    writer.release();
    const bool anyOk = std::any_of(rows.begin(), rows.end(),
                                   [](const FrameRow& r) { return std::string(r.status) == "ok"; });
    if (!anyOk)
        couldNotDo("no line-image found in any of the " + std::to_string(rows.size()) +
                   " frames of '" + o.input + "'");
    if (!csv) couldNotDo("could not write '" + o.output + "'");
    if (!o.summary.empty())
        writeSummary(outputs, o.summary, o, rows, runner, seconds, source.decodeSeconds());
    outputs.commit();
    std::fprintf(stderr, "video: %zu frames in %.2f s (%.1f frames/s), principal point %s\n",
                 rows.size(), seconds, seconds > 0 ? rows.size() / seconds : 0.0,
                 principalPointSummary(runner.principalPoint()).c_str());
}

void setup(CLI::App& app) {
    auto o = std::make_shared<VideoOptions>();
    CLI::App* sub = app.add_subcommand(
        "video", "Estimate r_vl on every frame of a video or an image sequence (frames/%04d.png)");
    sub->add_option("input", o->input,
                    "a video file, or an image-sequence pattern such as frames/%04d.png")
        ->required();
    sub->add_option("--model", o->model, modelHelp(MODELS_WITH_RVL))->required();
    sub->add_option("--principal-point", o->principalPoint,
                    "U,V in pixels (default: estimated once, as by detect, in the first frame "
                    "with line-images, then fixed; the CSV and the summary record it and its "
                    "principal_point_status)");
    sub->add_option("--mask", o->mask,
                    "the valid area, the frames' size (default: found in the first frame with "
                    "line-images and reused); which side is valid is decided from the image "
                    "unless --invert-mask");
    sub->add_flag("--invert-mask", o->invertMask,
                  "the mask marks the valid area in black (zero), as the .pbm masks of the "
                  "authors' toolbox read by OpenCV do");
    sub->add_option("--hyper-focal", o->hyperFocal,
                    "hyper only: the focal f of [BC Table 2], pixels");
    sub->add_option("--solver", o->solver,
                    "minimal solver: 3pt, 2pt (first order) or 2pt2 (second order)")
        ->capture_default_str();
    sub->add_option("--threads", o->threads, "worker threads for the detector")
        ->capture_default_str();
    sub->add_option("--seed", o->seed, "seed of the RANSAC generators")->capture_default_str();
    sub->add_option("-o,--output", o->output,
                    "per-frame CSV: frame,r_vl,lines,status,u0,v0,principal_point_status")
        ->required();
    sub->add_option("--summary", o->summary, "YAML summary: counts, r_vl statistics, throughput");
    sub->add_option("--overlay-video", o->overlayVideo,
                    "an .avi (MJPG) with the line-images drawn on every frame");
    sub->add_flag("--no-prior", o->noPrior,
                  "do not narrow each frame's search with the r_vl of earlier frames");
    sub->footer(
        "Each frame is one CSV row with status ok, no_lines or unreadable; a bad frame never ends "
        "the run.\nExit codes: 0 done, 1 no line-image in any frame, 2 bad input. The outputs are "
        "published together when the run succeeds; a run that fails leaves every existing file "
        "as it was.");
    sub->callback([o]() { run(*o); });
}

const CommandRegistration registration{"video", &setup};

}  // namespace
}  // namespace omnicalib
