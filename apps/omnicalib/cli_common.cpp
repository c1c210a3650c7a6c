// SPDX-License-Identifier: Apache-2.0
// Shared helpers of the omnicalib subcommands.
#include "cli_common.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/omnilines.hpp>
#include <sstream>

namespace omnicalib {

static bool parseDouble(const std::string& s, double& out) {
    if (s.empty()) return false;
    char* end = nullptr;
    errno = 0;
    out = std::strtod(s.c_str(), &end);
    return errno == 0 && end && *end == '\0' && std::isfinite(out);
}

cv::Point2d parsePoint(const std::string& text, const std::string& what) {
    const size_t comma = text.find(',');
    double u = 0, v = 0;
    if (comma == std::string::npos || !parseDouble(text.substr(0, comma), u) ||
        !parseDouble(text.substr(comma + 1), v))
        badInput(what + " must be two finite numbers 'U,V' (got '" + text + "')");
    return cv::Point2d(u, v);
}

cv::Size parseSize(const std::string& text, const std::string& what) {
    const size_t x = text.find('x');
    double w = 0, h = 0;
    if (x == std::string::npos || !parseDouble(text.substr(0, x), w) ||
        !parseDouble(text.substr(x + 1), h) || w < 1 || h < 1 || w > 32768 || h > 32768 ||
        w != std::floor(w) || h != std::floor(h))
        badInput(what + " must be 'WxH' with whole numbers from 1 to 32768 (got '" + text + "')");
    return cv::Size(static_cast<int>(w), static_cast<int>(h));
}

double requireRange(double value, double lo, double hi, const std::string& what) {
    if (!std::isfinite(value) || value < lo || value > hi) {
        std::ostringstream os;
        os << what << " must be a finite number in [" << lo << ", " << hi << "] (got " << value
           << ")";
        badInput(os.str());
    }
    return value;
}

int parseModel(const std::string& name) {
    try {
        return cv::omnilines::cameraModelFromName(name);
    } catch (const cv::Exception& e) {
        badInput(e.err);
    }
}

cv::Mat readImageFile(const std::string& path, int flags) {
    struct stat st;
    if (stat(path.c_str(), &st) != 0)
        badInput("cannot open '" + path + "': " + std::strerror(errno));
    if (S_ISDIR(st.st_mode)) badInput("'" + path + "' is a directory, not an image");
    if (st.st_size == 0) badInput("'" + path + "' is an empty file");
    cv::Mat img;
    try {
        img = cv::imread(path, flags);
    } catch (const cv::Exception&) {
        img.release();
    }
    if (img.empty()) badInput("'" + path + "' is not a readable image");
    // Smaller images hold no line-image (and the detector's corner statistics need 4 px).
    if (img.cols < 8 || img.rows < 8)
        badInput("'" + path + "' is " + std::to_string(img.cols) + "x" + std::to_string(img.rows) +
                 " pixels, too small (at least 8x8)");
    return img;
}

cv::Mat readGrayImage(const std::string& path) {
    return readImageFile(path, cv::IMREAD_GRAYSCALE);
}

std::string temporaryPathFor(const std::string& path) {
    // Keep the extension last so that cv::imwrite picks the right encoder.
    const size_t slash = path.find_last_of('/');
    const size_t dot = path.find_last_of('.');
    const std::string suffix = ".tmp" + std::to_string(::getpid());
    if (dot != std::string::npos && (slash == std::string::npos || dot > slash))
        return path.substr(0, dot) + suffix + path.substr(dot);
    return path + suffix;
}

void requireWritable(const std::string& path) {
    const size_t slash = path.find_last_of('/');
    const std::string dir =
        slash == std::string::npos ? "." : (slash == 0 ? "/" : path.substr(0, slash));
    struct stat st;
    if (stat(dir.c_str(), &st) != 0 || !S_ISDIR(st.st_mode))
        badInput("cannot write '" + path + "': folder '" + dir + "' does not exist");
    if (access(dir.c_str(), W_OK) != 0)
        badInput("cannot write '" + path + "': folder '" + dir + "' is not writable");
    if (stat(path.c_str(), &st) == 0 && S_ISDIR(st.st_mode))
        badInput("cannot write '" + path + "': it is a directory");
}

void writeAtomically(const std::string& path,
                     const std::function<void(const std::string&)>& writer) {
    requireWritable(path);
    const std::string tmp = temporaryPathFor(path);
    try {
        writer(tmp);
    } catch (...) {
        std::remove(tmp.c_str());
        throw;
    }
    struct stat st;
    if (stat(tmp.c_str(), &st) != 0 || st.st_size == 0) {
        std::remove(tmp.c_str());
        couldNotDo("could not write '" + path + "'");
    }
    commitTemporary(tmp, path);
}

void commitTemporary(const std::string& tmpPath, const std::string& path) {
    if (std::rename(tmpPath.c_str(), path.c_str()) != 0) {
        const std::string why = std::strerror(errno);
        std::remove(tmpPath.c_str());
        couldNotDo("could not write '" + path + "': " + why);
    }
}

void writeImageAtomically(const std::string& path, const cv::Mat& image) {
    writeAtomically(path, [&](const std::string& tmp) {
        bool ok = false;
        try {
            ok = cv::imwrite(tmp, image);
        } catch (const cv::Exception&) {
            ok = false;
        }
        if (!ok)
            badInput("cannot write image '" + path + "' (unknown image extension or write error)");
    });
}

Progress::Progress(const std::string& label, long total)
    : label_(label),
      total_(total),
      enabled_(isatty(STDERR_FILENO) != 0),
      start_(static_cast<double>(cv::getTickCount()) / cv::getTickFrequency()),
      lastPrint_(-1) {}

void Progress::update(long done) {
    if (!enabled_) return;
    const double now = static_cast<double>(cv::getTickCount()) / cv::getTickFrequency();
    if (done < total_ && now - lastPrint_ < 0.1) return;
    lastPrint_ = now;
    const double elapsed = now - start_;
    const double rate = elapsed > 0 ? done / elapsed : 0;
    const double left = rate > 0 && total_ > 0 ? (total_ - done) / rate : 0;
    const int width = 30;
    const int filled = total_ > 0 ? static_cast<int>(width * done / total_) : 0;
    std::fprintf(stderr, "\r%s [%s%s] %ld/%ld  %.1f/s  %.0fs left ", label_.c_str(),
                 std::string(filled, '#').c_str(), std::string(width - filled, '.').c_str(), done,
                 total_, rate, left);
    std::fflush(stderr);
}

void Progress::finish() {
    if (!enabled_) return;
    update(total_);
    std::fprintf(stderr, "\n");
}

}  // namespace omnicalib
