// SPDX-License-Identifier: Apache-2.0
// Shared helpers of the omnicalib subcommands.
#include "cli_common.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <opencv2/core/utility.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/omnilines.hpp>
#include <opencv2/omnilines/line_image_detector.hpp>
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

bool readDistortionTerms(const cv::FileNode& node, std::vector<double>& terms, std::string& why) {
    terms.clear();
    if (node.empty()) return true;
    why = "must be a list of finite numbers [d1, ...]";
    if (!node.isSeq()) return false;
    for (const cv::FileNode& t : node) {
        if ((!t.isReal() && !t.isInt()) || !std::isfinite(static_cast<double>(t))) return false;
        terms.push_back(static_cast<double>(t));
    }
    try {
        (void)cv::omnilines::CameraModel().withDistortion(terms);
    } catch (const cv::Exception& e) {
        why = e.err;
        return false;
    }
    return true;
}

std::vector<double> parseNumberList(const std::string& text, const std::string& what) {
    std::vector<double> out;
    size_t start = 0;
    while (start <= text.size()) {
        const size_t comma = text.find(',', start);
        const std::string item =
            text.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
        double value = 0;
        if (!parseDouble(item, value))
            badInput(what + " must be finite numbers separated by commas (got '" + text + "')");
        out.push_back(value);
        if (comma == std::string::npos) break;
        start = comma + 1;
    }
    return out;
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

std::string modelNameList(int set) {
    std::string names;
    for (int t = 0; t < cv::omnilines::cameraModelCount(); ++t) {
        if (set != MODELS_ALL && !cv::omnilines::cameraModelHasRvl(t)) continue;
        names += (names.empty() ? "" : ", ") + cv::omnilines::cameraModelName(t);
    }
    if (set == MODELS_WITH_RVL_OR_AUTO) names += ", auto";
    return names;
}

std::string modelAliasNote() {
    std::string note;
    for (int t = 0; t < cv::omnilines::cameraModelCount(); ++t)
        for (const std::string& a : cv::omnilines::cameraModelAliases(t))
            note += (note.empty() ? "" : "; ") + a + " is " + cv::omnilines::cameraModelName(t);
    return note;
}

//! The auto candidates as families ("para/stereographic, equiangular, ..., and hyper only with
//! --hyper-focal"), in the order selectCameraModel() runs them.
static std::string autoCandidateList() {
    using namespace cv::omnilines;
    std::vector<std::string> families, members, needFocal;
    for (int t = 0; t < cameraModelCount(); ++t) {
        if (!cameraModelHasRvl(t)) continue;
        if (cameraModelNeedsHyperFocal(t)) {
            needFocal.push_back(cameraModelName(t));
            continue;
        }
        const std::string family = cameraModelFamily(t);
        const auto it = std::find(families.begin(), families.end(), family);
        if (it == families.end()) {
            families.push_back(family);
            members.push_back(cameraModelName(t));
        } else {
            members[it - families.begin()] += "/" + cameraModelName(t);
        }
    }
    std::string list;
    for (const std::string& m : members) list += (list.empty() ? "" : ", ") + m;
    for (const std::string& m : needFocal) list += ", and " + m + " only with --hyper-focal";
    return list;
}

std::string modelHelp(int set) {
    std::string help = "camera model: " + modelNameList(set) + " (" + modelAliasNote();
    if (set == MODELS_WITH_RVL_OR_AUTO)
        help += "; auto: chosen by a penalised residual among " + autoCandidateList();
    return help + ")";
}

int parseModel(const std::string& name, int set) {
    const std::string valid = " (valid: " + modelNameList(set) + "; " + modelAliasNote() + ")";
    if (name == "auto") {
        if (set == MODELS_WITH_RVL_OR_AUTO) return kAutoModel;
        badInput("--model auto is not available for this command" + valid);
    }
    int type = -1;
    try {
        type = cv::omnilines::cameraModelFromName(name);  // names and aliases of the registry
    } catch (const cv::Exception&) {
        badInput("unknown camera model '" + name + "'" + valid);
    }
    if (set != MODELS_ALL && !cv::omnilines::cameraModelHasRvl(type))
        badInput("--model " + name + " has no r_vl to estimate" + valid);
    return type;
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

cv::Mat readMaskFile(const std::string& path, cv::Size size, bool invert) {
    const cv::Mat mask = readGrayImage(path);
    if (!size.empty() && mask.size() != size)
        badInput("--mask '" + path + "' is " + std::to_string(mask.cols) + "x" +
                 std::to_string(mask.rows) + ", the image " + std::to_string(size.width) + "x" +
                 std::to_string(size.height));
    const int nonZero = cv::countNonZero(mask);
    if (invert ? nonZero == static_cast<int>(mask.total()) : nonZero == 0)
        badInput("--mask '" + path + "' has no valid pixel");
    return mask;
}

void setWorkerThreads(int threads) {
    cv::setNumThreads(std::max(1, std::min(threads, cv::getNumberOfCPUs())));
}

int maskPolarityOption(bool invert) {
    return invert ? cv::omnilines::MASK_ZERO_IS_VALID : cv::omnilines::MASK_POLARITY_AUTO;
}

std::string maskPolarityNote(const std::string& path, bool invert, int validAreaSource) {
    if (invert || validAreaSource != cv::omnilines::VALID_AREA_MASK_INVERTED) return "";
    return "note: --mask '" + path +
           "' marks the valid area with its zero pixels (decided from the image: that side "
           "holds the scene); --invert-mask says so explicitly";
}

std::string folderPath(const std::string& path) {
    std::string p = path;
    while (p.size() > 1 && p.back() == '/') p.pop_back();
    return p;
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

void requireWritable(const std::string& given) {
    // "results/" names the folder results: its parent is the folder that must exist.
    const std::string path = folderPath(given);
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

void commitTemporary(const std::string& tmpPath, const std::string& path) {
    if (std::rename(tmpPath.c_str(), path.c_str()) != 0) {
        const std::string why = std::strerror(errno);
        std::remove(tmpPath.c_str());
        couldNotDo("could not write '" + path + "': " + why);
    }
}

}  // namespace omnicalib
