// SPDX-License-Identifier: Apache-2.0
// Frames of a video file or of an image sequence (a printf pattern such as frames/%04d.png),
// decoded on a background thread so that decoding overlaps detection.
#ifndef OMNICALIB_FRAME_SOURCE_HPP
#define OMNICALIB_FRAME_SOURCE_HPP

#include <condition_variable>
#include <deque>
#include <memory>
#include <mutex>
#include <opencv2/core.hpp>
#include <string>
#include <thread>

namespace omnicalib {

//! One decoded frame; image is empty when the frame exists but could not be decoded.
struct Frame {
    long index = 0;
    cv::Mat image;  //!< 8-bit grey
};

class FrameSource {
  public:
    /** @brief Opens @p input: a pattern with '%' is read as an image sequence with cv::imread,
        anything else with cv::VideoCapture. Throws CliError(EXIT_BAD_INPUT) when the input is
        missing or not a video. @param queueSize frames decoded ahead at most. */
    explicit FrameSource(const std::string& input, size_t queueSize = 4);
    ~FrameSource();
    FrameSource(const FrameSource&) = delete;
    FrameSource& operator=(const FrameSource&) = delete;

    //! The next frame in order; false at the end of the input.
    bool next(Frame& frame);
    //! Frame count when the container says it (video files), -1 when unknown.
    long expectedFrames() const { return expected_; }
    //! Seconds the decoding thread has spent decoding so far.
    double decodeSeconds() const;

  private:
    struct Reader;
    void run();

    std::unique_ptr<Reader> reader_;
    long expected_ = -1;
    size_t queueSize_;
    std::deque<Frame> queue_;
    bool finished_ = false;
    bool stop_ = false;
    mutable std::mutex mutex_;
    std::condition_variable changed_;
    double decodeSeconds_ = 0;
    std::thread thread_;
};

}  // namespace omnicalib

#endif
