// SPDX-License-Identifier: Apache-2.0
// Strict reader of calibration YAML files: every key checked, every failure one message.
#include "calibration_yaml.hpp"

#include <sys/stat.h>

#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <opencv2/core.hpp>
#include <sstream>
#include <vector>

#include "cli_common.hpp"
#include "para_calibration_file.hpp"
#include "yaml_guard.hpp"

namespace omnicalib {

const char* const kUnknownImageSize = "unknown";

namespace {

//! Calibration files are small; anything larger is not one (and would be slow to parse).
constexpr long long kMaxFileBytes = 16 << 20;
//! Largest accepted image side, as for --size.
constexpr double kMaxSide = 32768;
//! Largest accepted r_vl / focal, as omnicalib models accepts.
constexpr double kMaxParameter = 1e7;

class Reader {
  public:
    Reader(const cv::FileNode& root, const std::string& path) : root_(root), path_(path) {}

    [[noreturn]] void fail(const std::string& key, const std::string& problem) const {
        badInput("calibration '" + path_ + "': key '" + key + "' " + problem);
    }

    cv::FileNode require(const std::string& key) const {
        const cv::FileNode n = root_[key];
        if (n.empty() || n.isNone()) fail(key, "is missing");
        return n;
    }

    std::string string(const std::string& key) const {
        const cv::FileNode n = require(key);
        if (!n.isString()) fail(key, "must be a string");
        return n.string();
    }

    static bool isNumber(const cv::FileNode& n) { return n.isInt() || n.isReal(); }

    //! A finite number in [lo, hi] (lo > 0 means strictly positive).
    double number(const cv::FileNode& n, const std::string& key, double lo, double hi) const {
        if (!isNumber(n)) fail(key, "must be a number");
        const double v = n.isInt() ? static_cast<double>(static_cast<int>(n)) : n.real();
        if (!std::isfinite(v)) fail(key, "must be finite");
        if (v < 0) fail(key, "must not be negative");
        if (lo > 0 && !(v > 0)) fail(key, "must be greater than 0");
        if (v > hi) fail(key, "is out of range (at most " + std::to_string(hi) + ")");
        return v;
    }

    double number(const std::string& key, double lo, double hi) const {
        return number(require(key), key, lo, hi);
    }

    //! A sequence of exactly two numbers in [0, hi].
    cv::Point2d pair(const std::string& key, double hi, bool whole) const {
        const cv::FileNode n = require(key);
        if (!n.isSeq() || n.size() != 2) fail(key, "must be a list of two numbers [a, b]");
        const double a = number(n[0], key, whole ? 1 : 0, hi);
        const double b = number(n[1], key, whole ? 1 : 0, hi);
        if (whole && (a != std::floor(a) || b != std::floor(b)))
            fail(key, "must hold whole numbers");
        return cv::Point2d(a, b);
    }

  private:
    cv::FileNode root_;
    std::string path_;
};

void checkFile(const std::string& path) {
    struct stat st;
    if (stat(path.c_str(), &st) != 0)
        badInput("cannot open calibration '" + path + "': " + std::strerror(errno));
    if (S_ISDIR(st.st_mode)) badInput("calibration '" + path + "' is a directory");
    if (st.st_size == 0) badInput("calibration '" + path + "' is an empty file");
    if (st.st_size > kMaxFileBytes)
        badInput("calibration '" + path + "' is too large to be a calibration file");
}

//! The file's bytes; a YAML file without the "%YAML" directive gets one, since
//! cv::FileStorage recognises YAML only by it (JSON and XML are recognised by '{' and '<').
std::string readContent(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) badInput("cannot open calibration '" + path + "'");
    std::ostringstream bytes;
    bytes << in.rdbuf();
    std::string content = bytes.str();
    const size_t first = content.find_first_not_of(" \t\r\n");
    if (first == std::string::npos) badInput("calibration '" + path + "' is an empty file");
    if (content[first] != '%' && content[first] != '{' && content[first] != '<')
        content = "%YAML:1.0\n" + content;
    return content;
}

}  // namespace

CalibrationFile readCalibrationYaml(const std::string& path) {
    checkFile(path);
    const std::string content = readContent(path);
    if (!fileStorageParsesInTime(content, cv::FileStorage::READ | cv::FileStorage::MEMORY))
        badInput("calibration '" + path + "' is malformed (the YAML/JSON/XML parser does not end)");
    cv::FileStorage fs;
    try {
        if (!fs.open(content, cv::FileStorage::READ | cv::FileStorage::MEMORY))
            badInput("calibration '" + path + "' is not a readable YAML/JSON/XML file");
    } catch (const std::exception&) {
        // cv::Exception, and std::length_error that OpenCV 4.6's YAML parser throws on some
        // malformed files (found by fuzz_calibration_yaml).
        badInput("calibration '" + path + "' is malformed (not valid YAML/JSON/XML)");
    }
    CalibrationFile out;
    try {
        const cv::FileNode root = fs.root();
        if (!root.isMap()) badInput("calibration '" + path + "' must be a map of keys");
        const Reader r(root, path);
        const std::string name = r.string("model");
        int type = -1;
        std::string valid;
        for (const std::string& m : cv::omnilines::cameraModelNames()) {
            if (m == name) type = cv::omnilines::cameraModelFromName(m);
            valid += (valid.empty() ? "" : ", ") + m;
        }
        if (type < 0)
            r.fail("model", "is '" + name + "', not a camera model (valid: " + valid + ")");
        const cv::FileNode sizeNode = r.require("image_size");
        if (sizeNode.isString() && sizeNode.string() != kUnknownImageSize)
            r.fail("image_size",
                   std::string("must be [width, height] or \"") + kUnknownImageSize + "\"");
        if (!sizeNode.isString()) {
            const cv::Point2d size = r.pair("image_size", kMaxSide, true);
            out.imageSize = cv::Size(static_cast<int>(size.x), static_cast<int>(size.y));
        }
        const cv::Point2d pp = r.pair("principal_point", kMaxSide, false);
        using cv::omnilines::CameraModel;
        if (!cv::omnilines::cameraModelHasRvl(type)) {
            out.camera =
                CameraModel::fromNativeParameter(type, r.number("focal", 1, kMaxParameter), pp);
        } else {
            const double rvl = r.number("r_vl", 1, kMaxParameter);
            const double f = cv::omnilines::cameraModelNeedsHyperFocal(type)
                                 ? r.number("hyper_focal", 1, kMaxParameter)
                                 : 0.0;
            out.camera = CameraModel(type, rvl, pp, f);
            // The radial distortion terms of detect/calibrate-images --distortion (optional).
            std::vector<double> terms;
            std::string why;
            if (!readDistortionTerms(root["distortion"], terms, why)) r.fail("distortion", why);
            out.camera = out.camera.withDistortion(terms);
        }
        cv::omnilines::ParacatadioptricIntrinsics h;
        if (type == cv::omnilines::MODEL_PARA && readParaIntrinsics(root, path, h)) {
            // The full H_c of calibrate: its square-pixel part must be the camera above.
            const double tol = 1e-6 * std::max(1.0, h.fc);
            if (std::abs(out.camera.rvl() - h.fc) > tol)
                r.fail("r_vl", "disagrees with f_c of H_c");
            if (std::abs(pp.x - h.cx) > tol || std::abs(pp.y - h.cy) > tol)
                r.fail("principal_point", "disagrees with (c_x, c_y) of H_c");
            out.pixelTransform = paraPixelTransform(h);
        }
    } catch (const cv::Exception& e) {
        badInput("calibration '" + path + "' is invalid: " + e.err);
    }
    return out;
}

}  // namespace omnicalib
