// SPDX-License-Identifier: Apache-2.0
// omnicalib video: per-frame line-images and r_vl over a video or an image sequence [BC §6.2].
#include <cmath>
#include <cstdio>
#include <deque>
#include <fstream>
#include <future>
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
#include "video_sequence.hpp"

namespace omnicalib {
namespace {

using cv::omnilines::DetectionResult;
using cv::omnilines::LineImageDetector;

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
                  const std::vector<FrameRow>& rows, const VideoSequence& runner, double seconds,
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
        if (runner.distortionFitted()) {
            // The camera the frames after distortion_frame were detected with.
            const cv::omnilines::DistortionFit& fit = runner.distortionFit();
            if (fit.terms > 0) fs << "distortion" << fit.coefficients;
            fs << "distortion_frame" << static_cast<int>(runner.fitFrame());
            writeDistortionFit(fs, fit, runner.fitIdealRvl());
        }
    });
}

void run(const VideoOptions& o) {
    const int model = parseModel(o.model, MODELS_WITH_RVL);
    parseSolver(o.solver);
    requireHyperFocal(model, o.hyperFocal > 0);
    requireRange(o.hyperFocal, 0, 1e7, "--hyper-focal");
    if (o.threads < 1 || o.threads > 256) badInput("--threads must be from 1 to 256");
    if (!o.principalPoint.empty()) parsePoint(o.principalPoint, "--principal-point");
    parseDistortionOption(o.distortion);
    requireWritable(o.output);
    if (!o.summary.empty()) requireWritable(o.summary);
    if (!o.overlayVideo.empty()) requireWritable(o.overlayVideo);
    cv::Mat mask;
    if (!o.mask.empty()) mask = readMaskFile(o.mask, cv::Size(), o.invertMask);
    setWorkerThreads(o.threads);

    FrameSource source(o.input);
    VideoSequence sequence(o, model, mask);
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
    // The rows, the overlay and the progress of one finished frame, in input order.
    auto emit = [&](const Frame& frame, const FrameOutcome& out) {
        sequence.complete(out);
        rows.push_back(out.row);
        csv << csvRow(out.row, sequence.principalPoint());
        if (!o.overlayVideo.empty() && !frame.image.empty()) {
            cv::Mat canvas;
            cv::cvtColor(frame.image, canvas, cv::COLOR_GRAY2BGR);
            if (std::string(out.row.status) == "ok")
                cv::omnilines::drawDetection(canvas, out.result);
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
    };
    // Frames in flight, oldest first. Once the principal point is decided, up to `workers`
    // frames are detected at once, each on its own detector (two frames on two cores instead of
    // one frame's parallel stages, which leave a core idle most of the time); what a frame
    // takes from earlier frames comes from kFrameLag frames back, so the results are the same
    // for every --threads.
    struct InFlight {
        long position;
        Frame frame;
        std::future<FrameOutcome> outcome;
    };
    std::deque<InFlight> inFlight;
    const int workers = std::min(o.threads, VideoSequence::kFrameLag);
    auto finishOldest = [&]() {
        InFlight f = std::move(inFlight.front());
        inFlight.pop_front();
        emit(f.frame, f.outcome.get());
    };
    Frame frame;
    for (long position = 0; source.next(frame); ++position) {
        FrameOutcome rejected;
        if (!sequence.admit(frame, rejected.row)) {
            std::promise<FrameOutcome> ready;
            ready.set_value(rejected);
            inFlight.push_back(InFlight{position, frame, ready.get_future()});
            continue;
        }
        if (!sequence.cameraDecided()) {
            // The estimate's frames, one at a time with every thread: the point (and the
            // distortion) is the state of every later frame.
            while (!inFlight.empty()) finishOldest();
            emit(frame, sequence.estimateFirst(frame));
            continue;
        }
        while (
            static_cast<int>(inFlight.size()) >= workers ||
            (!inFlight.empty() && inFlight.front().position <= position - VideoSequence::kFrameLag))
            finishOldest();
        const FrameContext context = sequence.contextFor(position);
        // Free: the frames in flight hold the other residues of the last `workers` positions.
        cv::omnilines::LineImageDetector& detector =
            sequence.detector(static_cast<int>(position % workers));
        const Frame current = frame;
        inFlight.push_back(
            InFlight{position, current,
                     std::async(std::launch::async, [&sequence, &detector, current, context]() {
                         return sequence.detectFrame(current, context, detector);
                     })});
    }
    while (!inFlight.empty()) finishOldest();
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
        writeSummary(outputs, o.summary, o, rows, sequence, seconds, source.decodeSeconds());
    outputs.commit();
    std::fprintf(stderr, "video: %zu frames in %.2f s (%.1f frames/s), principal point %s\n",
                 rows.size(), seconds, seconds > 0 ? rows.size() / seconds : 0.0,
                 principalPointSummary(sequence.principalPoint()).c_str());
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
    sub->add_option("--threads", o->threads,
                    "worker threads: up to 8 frames are detected at once, one per thread "
                    "(the results do not depend on the number)")
        ->capture_default_str();
    sub->add_option("--seed", o->seed, "seed of the RANSAC generators")->capture_default_str();
    sub->add_option("-o,--output", o->output,
                    "per-frame CSV: frame,r_vl,lines,status,u0,v0,principal_point_status")
        ->required();
    sub->add_option("--summary", o->summary, "YAML summary: counts, r_vl statistics, throughput");
    sub->add_option("--overlay-video", o->overlayVideo,
                    "an .avi (MJPG) with the line-images drawn on every frame");
    addDistortionOption(sub, o->distortion);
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
