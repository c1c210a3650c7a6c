// SPDX-License-Identifier: Apache-2.0
// Shared pieces of the omnicalib subcommands: exit codes, errors, option parsing, model names
// and output paths.
#ifndef OMNICALIB_CLI_COMMON_HPP
#define OMNICALIB_CLI_COMMON_HPP

#include <opencv2/core.hpp>
#include <opencv2/omnilines/camera_model.hpp>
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
/** The radial distortion terms of an optional `distortion` key of a result file (empty when
    @p node is): false, with the reason in @p why, when it is not a list of finite numbers or
    the terms are not a valid distortion (CameraModel::withDistortion()). */
bool readDistortionTerms(const cv::FileNode& node, std::vector<double>& terms, std::string& why);
//! "A,B,C": finite numbers separated by commas; badInput() naming @p what otherwise.
std::vector<double> parseNumberList(const std::string& text, const std::string& what);
//! Parses "WxH" into a positive size.
cv::Size parseSize(const std::string& text, const std::string& what);
//! Checks that @p value is finite and inside [lo, hi]; throws CliError naming @p what.
double requireRange(double value, double lo, double hi, const std::string& what);

//! The model id omnicalib detect uses for --model auto (not a CameraModelType).
const int kAutoModel = -1;
//! True when @p model (a CameraModelType, or kAutoModel) needs --hyper-focal to run.
inline bool modelNeedsHyperFocal(int model) {
    return model != kAutoModel && cv::omnilines::cameraModelNeedsHyperFocal(model);
}
//! Checks that a model needing the hyper focal got --hyper-focal; throws CliError otherwise.
inline void requireHyperFocal(int model, bool hyperFocalGiven) {
    if (modelNeedsHyperFocal(model) && !hyperFocalGiven)
        badInput("--model " + cv::omnilines::cameraModelName(model) +
                 " needs --hyper-focal F (the focal f of [BC Table 2], pixels)");
}
//! Which model names a command takes.
enum ModelNames {
    MODELS_ALL = 0,               //!< every camera model (simulate, models)
    MODELS_WITH_RVL = 1,          //!< every model but perspective (calibrate-images, video)
    MODELS_WITH_RVL_OR_AUTO = 2,  //!< those and auto (detect)
};
//! The names of @p set as a help text or an error lists them ("para, hyper, ...").
std::string modelNameList(int set);
//! The aliases of the registry's models ("equidistant is equiangular").
std::string modelAliasNote();
//! The --model help of a command taking the names of @p set, generated from the registry.
std::string modelHelp(int set);
/** @brief The model id of a command-line model name of @p set: a CameraModelType, or kAutoModel
    for auto. `equidistant` (the name cv::fisheye, Kalibr and COLMAP use for r = f theta) is
    equiangular. CliError(EXIT_BAD_INPUT) listing the names of @p set otherwise. */
int parseModel(const std::string& name, int set = MODELS_ALL);

/** @brief Reads an image with cv::imread @p flags; CliError(EXIT_BAD_INPUT) naming the file when
    it is missing, a directory, empty, not a decodable image, or smaller than 8x8 pixels. */
cv::Mat readImageFile(const std::string& path, int flags);
//! Reads an image (any depth, converted to 8-bit grey), at least 8x8 pixels; CliError naming the
//! file on failure.
cv::Mat readGrayImage(const std::string& path);

/** @brief A --mask image, read as 8-bit grey and kept as it is: the detector decides its
    polarity from the image (the valid side holds the scene) unless @p invert (--invert-mask)
    says that its zero pixels are the valid ones (maskPolarityOption()). CliError naming the
    file when it is unreadable, not of @p size (unless @p size is empty) or has no valid pixel. */
cv::Mat readMaskFile(const std::string& path, cv::Size size, bool invert);
/** @brief cv::setNumThreads for --threads: at most the machine's cores, since more only make
    OpenCV's TBB backend print a warning on every run (the detections do not depend on it). */
void setWorkerThreads(int threads);
//! LineImageDetector::Params::maskPolarity for --invert-mask (@p invert) or its absence.
int maskPolarityOption(bool invert);
/** @brief The stderr note when the detector took the zero pixels of a --mask as the valid ones
    without --invert-mask ("" otherwise), so that the decision is never silent. */
std::string maskPolarityNote(const std::string& path, bool invert, int validAreaSource);

//! A folder path without its trailing slashes ("results/" -> "results"; "/" stays "/").
std::string folderPath(const std::string& path);
/** @brief A temporary path next to @p path (same folder, same extension, the process id in the
    name); see also OutputFiles (output_files.hpp), which every command writes its outputs with. */
std::string temporaryPathFor(const std::string& path);
//! Renames @p tmpPath over @p path; CliError(EXIT_FAILED) if that fails (the temporary is removed).
void commitTemporary(const std::string& tmpPath, const std::string& path);
//! Checks before a long job that @p path can be written (its folder exists and is writable).
void requireWritable(const std::string& path);

}  // namespace omnicalib

#endif
