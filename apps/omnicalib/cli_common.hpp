// SPDX-License-Identifier: Apache-2.0
// Shared pieces of the omnicalib subcommands: exit codes, errors, option parsing and atomic
// output files.
#ifndef OMNICALIB_CLI_COMMON_HPP
#define OMNICALIB_CLI_COMMON_HPP

#include <functional>
#include <opencv2/core.hpp>
#include <stdexcept>
#include <string>

namespace omnicalib {

//! Exit codes of every subcommand.
enum ExitCode {
    EXIT_OK = 0,
    EXIT_FAILED = 1,     //!< the input was fine but the job could not be done
    EXIT_BAD_INPUT = 2,  //!< bad command line, unreadable or malformed input
};

//! An error that ends the command with @p code and a one-line message on stderr.
class CliError : public std::runtime_error {
  public:
    CliError(int code, const std::string& message) : std::runtime_error(message), code_(code) {}
    int code() const { return code_; }

  private:
    int code_;
};

[[noreturn]] inline void badInput(const std::string& message) {
    throw CliError(EXIT_BAD_INPUT, message);
}
[[noreturn]] inline void couldNotDo(const std::string& message) {
    throw CliError(EXIT_FAILED, message);
}

//! Parses "U,V" into a finite point; throws CliError(EXIT_BAD_INPUT) naming @p what.
cv::Point2d parsePoint(const std::string& text, const std::string& what);
//! Parses "WxH" into a positive size.
cv::Size parseSize(const std::string& text, const std::string& what);
//! Checks that @p value is finite and inside [lo, hi]; throws CliError naming @p what.
double requireRange(double value, double lo, double hi, const std::string& what);
//! The model id of a command-line model name, or CliError listing the valid names.
int parseModel(const std::string& name);
/** @brief Reads an image with cv::imread @p flags; CliError(EXIT_BAD_INPUT) naming the file when
    it is missing, a directory, empty, not a decodable image, or smaller than 8x8 pixels. */
cv::Mat readImageFile(const std::string& path, int flags);
//! Reads an image (any depth, converted to 8-bit grey), at least 8x8 pixels; CliError naming the
//! file on failure.
cv::Mat readGrayImage(const std::string& path);

/** @brief Writes a file atomically: @p writer writes to a temporary path next to @p path, which
    is renamed over @p path only when the writer succeeded. A failing writer leaves nothing. */
void writeAtomically(const std::string& path,
                     const std::function<void(const std::string& tmpPath)>& writer);
//! Same for a PNG/JPEG/... image written with cv::imwrite.
void writeImageAtomically(const std::string& path, const cv::Mat& image);
/** @brief A temporary path next to @p path for a file written over a long time (a video, a CSV
    written row by row); publish it with commitTemporary() or delete it on failure. */
std::string temporaryPathFor(const std::string& path);
//! Renames @p tmpPath over @p path; CliError(EXIT_FAILED) if that fails (the temporary is removed).
void commitTemporary(const std::string& tmpPath, const std::string& path);
//! Checks before a long job that @p path can be written (its folder exists and is writable).
void requireWritable(const std::string& path);

//! Progress printer: a one-line bar on stderr when stderr is a terminal, silent otherwise.
class Progress {
  public:
    Progress(const std::string& label, long total);
    void update(long done);
    void finish();

  private:
    std::string label_;
    long total_;
    bool enabled_;
    double start_;
    double lastPrint_;
};

}  // namespace omnicalib

#endif
