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
#include "frame_source.hpp"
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
    double hyperFocal = 0;
    std::string solver = "3pt";
    int threads = 2;
    int seed = 1;
    std::string output;
    std::string summary;
    std::string overlayVideo;
    bool noPrior = false;
};

int parseSolver(const std::string& s) {
    if (s == "3pt") return cv::omnilines::SOLVER_3PT;
    if (s == "2pt") return cv::omnilines::SOLVER_2PT_FIRST;
    if (s == "2pt2") return cv::omnilines::SOLVER_2PT_SECOND;
    badInput("unknown solver '" + s + "' (valid: 3pt, 2pt, 2pt2)");
}

//! What one frame produced.
struct FrameRow {
    long index = 0;
    double rvl = 0;
    int lines = 0;
    const char* status = "unreadable";
};

//! Detection over the frames, with the reuse across frames of the issue: one detector (its
//! buffers), the valid area of the first good frame, and the r_vl prior of RvlHistory.
class SequenceRunner {
  public:
    SequenceRunner(const VideoOptions& o, int model, const cv::Mat& userMask)
        : opts_(o), model_(model), userMask_(userMask) {
        params_.solver = parseSolver(o.solver);
        params_.hyperFocal = o.hyperFocal;
        params_.seed = o.seed;
        detector_ = LineImageDetector::create(params_);
    }

    FrameRow process(const Frame& frame, DetectionResult& result) {
        FrameRow row;
        row.index = frame.index;
        if (frame.image.empty()) return row;
        const cv::Size size = frame.image.size();
        cv::Point2d pp(size.width / 2.0, size.height / 2.0);
        if (!opts_.principalPoint.empty())
            pp = parsePoint(opts_.principalPoint, "--principal-point");
        if (!(pp.x >= 0 && pp.y >= 0 && pp.x < size.width && pp.y < size.height)) {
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
        double lo = 0, hi = 0;
        const bool usePrior = !opts_.noPrior && history_.prior(lo, hi);
        detectWith(frame.image, pp, mask, usePrior ? lo : 0, usePrior ? hi : 0, result);
        // A frame that the prior starved is tried once more without it, so that a change of
        // camera, or a prior made by a bad run of frames, is not carried on forever.
        if (usePrior && (!result.found() || result.lines.size() < 3))
            detectWith(frame.image, pp, mask, 0, 0, result);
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

  private:
    void detectWith(const cv::Mat& image, cv::Point2d pp, const cv::Mat& mask, double lo, double hi,
                    DetectionResult& result) {
        LineImageDetector::Params p = params_;
        p.rvlMin = lo;
        p.rvlMax = hi;
        detector_->setParams(p);
        detector_->detect(image, model_, pp, result,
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
};

void writeSummary(const std::string& path, const VideoOptions& o, const std::vector<FrameRow>& rows,
                  double seconds, double decodeSeconds) {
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
    writeAtomically(path, [&](const std::string& tmp) {
        cv::FileStorage fs(tmp, cv::FileStorage::WRITE | cv::FileStorage::FORMAT_YAML);
        if (!fs.isOpened()) couldNotDo("cannot write '" + path + "'");
        fs << "input" << o.input << "model" << o.model;
        fs << "frames" << static_cast<int>(rows.size()) << "frames_ok" << ok << "frames_no_lines"
           << none << "frames_unreadable" << unreadable;
        fs << "r_vl_median" << median << "r_vl_mean" << mean << "r_vl_std" << stddev;
        fs << "r_vl_sequence" << robust.value << "r_vl_sequence_sigma" << robust.sigma
           << "r_vl_sequence_frames" << robust.inliers;
        fs << "seconds" << seconds << "decode_seconds" << decodeSeconds << "frames_per_second"
           << (seconds > 0 ? rows.size() / seconds : 0.0);
        fs.release();
    });
}

void run(const VideoOptions& o) {
    const int model = parseModel(o.model);
    if (model == cv::omnilines::MODEL_PERSPECTIVE)
        badInput("the perspective model has no r_vl to estimate");
    parseSolver(o.solver);
    if (model == cv::omnilines::MODEL_HYPER && !(o.hyperFocal > 0))
        badInput("the hyper model needs --hyper-focal F > 0");
    requireRange(o.hyperFocal, 0, 1e7, "--hyper-focal");
    if (o.threads < 1 || o.threads > 256) badInput("--threads must be from 1 to 256");
    if (!o.principalPoint.empty()) parsePoint(o.principalPoint, "--principal-point");
    requireWritable(o.output);
    if (!o.summary.empty()) requireWritable(o.summary);
    if (!o.overlayVideo.empty()) requireWritable(o.overlayVideo);
    cv::Mat mask;
    if (!o.mask.empty()) mask = readGrayImage(o.mask);
    cv::setNumThreads(o.threads);

    FrameSource source(o.input);
    SequenceRunner runner(o, model, mask);
    Progress progress("video", source.expectedFrames() > 0 ? source.expectedFrames() : 0);
    const std::string csvTmp = temporaryPathFor(o.output);
    std::ofstream csv(csvTmp);
    if (!csv) couldNotDo("cannot write '" + o.output + "'");
    csv << "frame,r_vl,lines,status\n";
    std::string videoTmp;
    cv::VideoWriter writer;
    std::vector<FrameRow> rows;
    const int64 start = cv::getTickCount();
    Frame frame;
    DetectionResult result;
    try {
        while (source.next(frame)) {
            const FrameRow row = runner.process(frame, result);
            rows.push_back(row);
            csv << row.index << ',';
            if (std::string(row.status) == "ok") csv << cv::format("%.4f", row.rvl);
            csv << ',' << row.lines << ',' << row.status << '\n';
            if (!o.overlayVideo.empty() && !frame.image.empty()) {
                cv::Mat canvas;
                cv::cvtColor(frame.image, canvas, cv::COLOR_GRAY2BGR);
                if (std::string(row.status) == "ok") cv::omnilines::drawDetection(canvas, result);
                if (!writer.isOpened()) {
                    videoTmp = temporaryPathFor(o.overlayVideo);
                    writer.open(videoTmp, cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), 25,
                                canvas.size());
                    if (!writer.isOpened())
                        badInput("cannot write the overlay video '" + o.overlayVideo +
                                 "' (use an .avi name)");
                }
                writer.write(canvas);
            }
            progress.update(static_cast<long>(rows.size()));
        }
    } catch (...) {
        csv.close();
        std::remove(csvTmp.c_str());
        if (!videoTmp.empty()) {
            writer.release();
            std::remove(videoTmp.c_str());
        }
        throw;
    }
    progress.finish();
    const double seconds = static_cast<double>(cv::getTickCount() - start) / cv::getTickFrequency();
    csv.close();
    writer.release();
    const bool anyOk = std::any_of(rows.begin(), rows.end(),
                                   [](const FrameRow& r) { return std::string(r.status) == "ok"; });
    if (!anyOk) {
        std::remove(csvTmp.c_str());
        if (!videoTmp.empty()) std::remove(videoTmp.c_str());
        couldNotDo("no line-image found in any of the " + std::to_string(rows.size()) +
                   " frames of '" + o.input + "'");
    }
    if (!csv.good() && !csv.eof()) couldNotDo("could not write '" + o.output + "'");
    commitTemporary(csvTmp, o.output);
    if (!videoTmp.empty()) commitTemporary(videoTmp, o.overlayVideo);
    if (!o.summary.empty()) writeSummary(o.summary, o, rows, seconds, source.decodeSeconds());
    std::fprintf(stderr, "video: %zu frames in %.2f s (%.1f frames/s)\n", rows.size(), seconds,
                 seconds > 0 ? rows.size() / seconds : 0.0);
}

void setup(CLI::App& app) {
    auto o = std::make_shared<VideoOptions>();
    CLI::App* sub = app.add_subcommand(
        "video", "Estimate r_vl on every frame of a video or an image sequence (frames/%04d.png)");
    sub->add_option("input", o->input,
                    "a video file, or an image-sequence pattern such as frames/%04d.png")
        ->required();
    sub->add_option("--model", o->model,
                    "camera model: para, hyper, equiangular, stereographic, "
                    "orthographic, equisolid")
        ->required();
    sub->add_option("--principal-point", o->principalPoint,
                    "U,V in pixels (default: the frame centre)");
    sub->add_option("--mask", o->mask, "image of the valid area (white = valid), the frames' size");
    sub->add_option("--hyper-focal", o->hyperFocal,
                    "hyper only: the focal f of [BC Table 2], pixels");
    sub->add_option("--solver", o->solver,
                    "minimal solver: 3pt, 2pt (first order) or 2pt2 (second order)")
        ->capture_default_str();
    sub->add_option("--threads", o->threads, "worker threads for the detector")
        ->capture_default_str();
    sub->add_option("--seed", o->seed, "seed of the RANSAC generators")->capture_default_str();
    sub->add_option("-o,--output", o->output, "per-frame CSV: frame,r_vl,lines,status")->required();
    sub->add_option("--summary", o->summary, "YAML summary: counts, r_vl statistics, throughput");
    sub->add_option("--overlay-video", o->overlayVideo,
                    "an .avi (MJPG) with the line-images drawn on every frame");
    sub->add_flag("--no-prior", o->noPrior,
                  "do not narrow each frame's search with the r_vl of earlier frames");
    sub->footer(
        "Each frame is one CSV row with status ok, no_lines or unreadable; a bad frame never ends "
        "the run.\nExit codes: 0 done, 1 no line-image in any frame, 2 bad input.");
    sub->callback([o]() { run(*o); });
}

const CommandRegistration registration{"video", &setup};

}  // namespace
}  // namespace omnicalib
