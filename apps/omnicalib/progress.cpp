// SPDX-License-Identifier: Apache-2.0
// Progress on stderr (see progress.hpp).
#include "progress.hpp"

#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <opencv2/core/utility.hpp>

namespace omnicalib {

namespace {

double wallSeconds() {
    return static_cast<double>(cv::getTickCount()) / cv::getTickFrequency();
}

double intervalFromEnvironment() {
    const char* text = std::getenv("OMNICALIB_PROGRESS_SECONDS");
    if (!text || !*text) return 5.0;
    char* end = nullptr;
    const double v = std::strtod(text, &end);
    return end && *end == '\0' && v >= 0 && v <= 3600 ? v : 5.0;
}

}  // namespace

Progress::Progress(const std::string& label, long total)
    : Progress(label, total, stderr, isatty(STDERR_FILENO) != 0, intervalFromEnvironment(),
               wallSeconds) {}

Progress::Progress(const std::string& label, long total, std::FILE* out, bool terminal,
                   double intervalSeconds, std::function<double()> clock)
    : label_(label),
      total_(total),
      out_(out),
      terminal_(terminal),
      interval_(intervalSeconds),
      clock_(std::move(clock)),
      start_(clock_()),
      lastPrint_(start_) {}

void Progress::update(long done) {
    if (finished_) return;
    done_ = done;
    const double now = clock_();
    if (terminal_) {
        // The bar at most every 0.1 s, and always when the job reaches its total.
        if (done == lastDone_) return;
        if (!(total_ > 0 && done >= total_) && now - lastPrint_ < 0.1 && lastDone_ >= 0) return;
        printBar(done, now);
        return;
    }
    if (now - lastPrint_ < interval_ || done == lastPrinted_) return;
    printLine(done, now, false);
}

void Progress::finish() {
    if (finished_) return;
    finished_ = true;
    const double now = clock_();
    const long done = total_ > 0 ? total_ : done_;
    if (terminal_) {
        if (done != lastDone_) printBar(done, now);
        std::fprintf(out_, "\n");
        std::fflush(out_);
        return;
    }
    // Short jobs stay quiet in a log; one that reported progress also reports its end.
    if (lastPrinted_ >= 0) printLine(done, now, true);
}

void Progress::printBar(long done, double now) {
    lastPrint_ = now;
    lastDone_ = done;
    const double elapsed = now - start_;
    const double rate = elapsed > 0 ? done / elapsed : 0;
    const double left = rate > 0 && total_ > 0 ? (total_ - done) / rate : 0;
    const int width = 30;
    const int filled = total_ > 0 ? static_cast<int>(width * std::min(done, total_) / total_) : 0;
    std::fprintf(out_, "\r%s [%s%s] %ld/%ld  %.1f/s  %.0fs left ", label_.c_str(),
                 std::string(filled, '#').c_str(), std::string(width - filled, '.').c_str(), done,
                 total_, rate, left);
    std::fflush(out_);
}

void Progress::printLine(long done, double now, bool final) {
    lastPrint_ = now;
    lastPrinted_ = done;
    const double elapsed = now - start_;
    const double rate = elapsed > 0 ? done / elapsed : 0;
    if (final) {
        std::fprintf(out_, "%s: %ld done in %.1f s (%.1f/s)\n", label_.c_str(), done, elapsed,
                     rate);
    } else if (total_ > 0) {
        const double left = rate > 0 ? (total_ - done) / rate : 0;
        std::fprintf(out_, "%s: %ld/%ld (%.0f %%), %.1f/s, about %.0f s left\n", label_.c_str(),
                     done, total_, 100.0 * done / total_, rate, left);
    } else {
        std::fprintf(out_, "%s: %ld done, %.1f/s\n", label_.c_str(), done, rate);
    }
    std::fflush(out_);
}

}  // namespace omnicalib
