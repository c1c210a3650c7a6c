// SPDX-License-Identifier: Apache-2.0
// FrameSource: a decoding thread in front of cv::VideoCapture or cv::imread.
#include "frame_source.hpp"

#include <sys/stat.h>

#include <cctype>
#include <cstdio>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>
#include <opencv2/videoio/registry.hpp>

#include "cli_common.hpp"

namespace omnicalib {

namespace {

bool fileExists(const std::string& path) {
    struct stat st;
    return stat(path.c_str(), &st) == 0 && S_ISREG(st.st_mode);
}

std::string formatPattern(const std::string& pattern, long index) {
    std::vector<char> buf(pattern.size() + 64);
    std::snprintf(buf.data(), buf.size(), pattern.c_str(), index);
    return buf.data();
}

cv::Mat toGray(const cv::Mat& img) {
    if (img.empty()) return img;
    cv::Mat gray;
    if (img.channels() == 3)
        cv::cvtColor(img, gray, cv::COLOR_BGR2GRAY);
    else if (img.channels() == 4)
        cv::cvtColor(img, gray, cv::COLOR_BGRA2GRAY);
    else
        gray = img;
    if (gray.depth() != CV_8U) {
        double lo, hi;
        cv::minMaxLoc(gray, &lo, &hi);
        gray.convertTo(gray, CV_8U, hi > lo ? 255.0 / (hi - lo) : 1.0,
                       hi > lo ? -lo * 255.0 / (hi - lo) : 0);
    }
    return gray;
}

//! Accepts exactly one integer conversion (%d, %04d, ...) and no other '%' directive.
bool isSequencePattern(const std::string& s) {
    int conversions = 0;
    for (size_t i = 0; i < s.size(); ++i) {
        if (s[i] != '%') continue;
        size_t j = i + 1;
        while (j < s.size() && (std::isdigit(static_cast<unsigned char>(s[j])) || s[j] == '0')) ++j;
        if (j >= s.size() || s[j] != 'd') return false;
        ++conversions;
        i = j;
    }
    return conversions == 1;
}

}  // namespace

struct FrameSource::Reader {
    bool sequence = false;
    std::string pattern;
    long nextIndex = 0;
    cv::VideoCapture capture;
    long count = -1;
    int consecutiveFailures = 0;

    //! Reads the next frame; false at the end.
    bool read(Frame& frame) {
        frame.index = nextIndex;
        if (sequence) {
            const std::string path = formatPattern(pattern, nextIndex);
            if (!fileExists(path)) return false;
            ++nextIndex;
            try {
                frame.image = toGray(cv::imread(path, cv::IMREAD_UNCHANGED));
            } catch (const cv::Exception&) {
                frame.image.release();
            }
            return true;
        }
        cv::Mat img;
        bool ok = false;
        try {
            ok = capture.read(img);
        } catch (const cv::Exception&) {
            ok = false;
        }
        if (!ok || img.empty()) {
            // Past the declared end, or too many failures in a row: the stream is over.
            if (count < 0 || nextIndex >= count || ++consecutiveFailures > 25) return false;
            ++nextIndex;
            frame.image.release();
            return true;
        }
        consecutiveFailures = 0;
        ++nextIndex;
        frame.image = toGray(img);
        return true;
    }
};

FrameSource::FrameSource(const std::string& input, size_t queueSize)
    : reader_(new Reader), queueSize_(std::max<size_t>(1, queueSize)) {
    if (isSequencePattern(input)) {
        reader_->sequence = true;
        reader_->pattern = input;
        // Sequences start at 0 or 1 (the usual conventions), at most a few frames later.
        long first = -1;
        for (long i = 0; i <= 5 && first < 0; ++i)
            if (fileExists(formatPattern(input, i))) first = i;
        if (first < 0)
            badInput("no frame of the image sequence '" + input +
                     "' exists (tried indices 0 to 5)");
        reader_->nextIndex = first;
    } else {
        struct stat st;
        if (stat(input.c_str(), &st) != 0) badInput("cannot open '" + input + "': no such file");
        if (S_ISDIR(st.st_mode)) badInput("'" + input + "' is a directory, not a video");
        bool opened = false;
        try {
            // FFmpeg first: the other backends (GStreamer, the image-sequence reader) print
            // their own diagnostics on stderr for files they cannot open.
            const int api =
                cv::videoio_registry::hasBackend(cv::CAP_FFMPEG) ? cv::CAP_FFMPEG : cv::CAP_ANY;
            opened = reader_->capture.open(input, api);
        } catch (const cv::Exception&) {
            opened = false;
        }
        if (!opened) badInput("'" + input + "' is not a video that OpenCV can open");
        const double n = reader_->capture.get(cv::CAP_PROP_FRAME_COUNT);
        if (n > 0 && n < 1e9) reader_->count = static_cast<long>(n);
        expected_ = reader_->count;
        // A file that opens but yields no frame at all is not a video either.
        cv::Mat probe;
        bool ok = false;
        try {
            ok = reader_->capture.read(probe) && !probe.empty();
        } catch (const cv::Exception&) {
            ok = false;
        }
        if (!ok)
            badInput("'" + input +
                     "' is not a video that OpenCV can decode (no frame could be read)");
        queue_.push_back(Frame{0, toGray(probe)});
        reader_->nextIndex = 1;
    }
    thread_ = std::thread(&FrameSource::run, this);
}

FrameSource::~FrameSource() {
    {
        std::lock_guard<std::mutex> lock(mutex_);
        stop_ = true;
    }
    changed_.notify_all();
    if (thread_.joinable()) thread_.join();
}

void FrameSource::run() {
    for (;;) {
        {
            std::unique_lock<std::mutex> lock(mutex_);
            changed_.wait(lock, [&] { return stop_ || queue_.size() < queueSize_; });
            if (stop_) break;
        }
        Frame frame;
        const int64 t0 = cv::getTickCount();
        const bool more = reader_->read(frame);
        const double dt = static_cast<double>(cv::getTickCount() - t0) / cv::getTickFrequency();
        std::lock_guard<std::mutex> lock(mutex_);
        decodeSeconds_ += dt;
        if (!more) {
            finished_ = true;
            changed_.notify_all();
            break;
        }
        queue_.push_back(std::move(frame));
        changed_.notify_all();
    }
}

bool FrameSource::next(Frame& frame) {
    std::unique_lock<std::mutex> lock(mutex_);
    changed_.wait(lock, [&] { return !queue_.empty() || finished_; });
    if (queue_.empty()) return false;
    frame = std::move(queue_.front());
    queue_.pop_front();
    changed_.notify_all();
    return true;
}

double FrameSource::decodeSeconds() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return decodeSeconds_;
}

}  // namespace omnicalib
