// SPDX-License-Identifier: Apache-2.0
// Reader of paracatadioptric calibrations (see para_calibration_file.hpp).
#include "para_calibration_file.hpp"

#include <sys/stat.h>

#include <cerrno>
#include <cmath>
#include <cstring>

#include "cli_common.hpp"
#include "yaml_guard.hpp"

namespace omnicalib {

using cv::omnilines::ParacatadioptricIntrinsics;

namespace {

double real(const cv::FileNode& root, const char* key, const std::string& path) {
    const cv::FileNode n = root[key];
    if (n.empty()) badInput(path + ": missing key '" + key + "'");
    if (!n.isReal() && !n.isInt()) badInput(path + ": '" + key + "' is not a number");
    const double v = static_cast<double>(n);
    if (!std::isfinite(v)) badInput(path + ": '" + key + "' is not finite");
    return v;
}

}  // namespace

ParacatadioptricIntrinsics readParaCalibration(const std::string& path) {
    struct stat st;
    if (stat(path.c_str(), &st) != 0)
        badInput("cannot open '" + path + "': " + std::strerror(errno));
    if (S_ISDIR(st.st_mode)) badInput("'" + path + "' is a directory, not a calibration file");
    if (!fileStorageParsesInTime(path, cv::FileStorage::READ))
        badInput("'" + path + "' is not a valid YAML/XML/JSON file (the parser does not end)");
    cv::FileStorage fs;
    try {
        if (!fs.open(path, cv::FileStorage::READ)) badInput("'" + path + "' is not a YAML file");
    } catch (const std::exception&) {  // cv::Exception, or std::length_error from the parser
        badInput("'" + path + "' is not a valid YAML/XML/JSON file");
    }
    const cv::FileNode root = fs.root();
    if (!root.isMap()) badInput("'" + path + "' does not hold a map of keys");
    const cv::FileNode model = root["model"];
    if (!model.empty() && (!model.isString() || static_cast<std::string>(model) != "para"))
        badInput(path + ": model is not 'para' (a paracatadioptric calibration is needed)");
    ParacatadioptricIntrinsics p;
    if (readParaIntrinsics(root, path, p)) return p;
    try {
        const cv::FileNode pp = root["principal_point"];
        if (pp.empty() || !pp.isSeq() || pp.size() != 2)
            badInput(path + ": needs 'H_c', or 'f_c', or 'r_vl' and 'principal_point' [u, v]");
        const double u = static_cast<double>(pp[0]), v = static_cast<double>(pp[1]);
        p = ParacatadioptricIntrinsics(1, real(root, "r_vl", path), 0, u, v);
        p.validate();
    } catch (const cv::Exception& e) {
        badInput(path + ": " + e.err);
    }
    return p;
}

bool readParaIntrinsics(const cv::FileNode& root, const std::string& path,
                        ParacatadioptricIntrinsics& p) {
    try {
        const cv::FileNode h = root["H_c"];
        if (!h.empty()) {
            // Read by hand: `h >> Mat` trusts rows and cols and allocates rows x cols first
            // (a fuzzed "rows: $" asked for 51 GB).
            const cv::FileNode rows = h["rows"], cols = h["cols"], data = h["data"];
            if (!h.isMap() || !rows.isInt() || !cols.isInt() || static_cast<int>(rows) != 3 ||
                static_cast<int>(cols) != 3 || !data.isSeq() || data.size() != 9)
                badInput(path + ": 'H_c' must be a 3x3 matrix");
            cv::Matx33d H;
            for (int i = 0; i < 9; ++i) {
                if (!data[i].isReal() && !data[i].isInt())
                    badInput(path + ": 'H_c' must hold 9 numbers");
                H.val[i] = static_cast<double>(data[i]);
            }
            p = ParacatadioptricIntrinsics::fromMatrix(H);
        } else if (!root["f_c"].empty()) {
            p = ParacatadioptricIntrinsics(real(root, "r_c", path), real(root, "f_c", path),
                                           real(root, "s_k", path), real(root, "c_x", path),
                                           real(root, "c_y", path));
        } else {
            return false;
        }
        p.validate();
    } catch (const cv::Exception& e) {
        badInput(path + ": " + e.err);
    }
    return true;
}

cv::Matx22d paraPixelTransform(const ParacatadioptricIntrinsics& p) {
    return cv::Matx22d(p.rc, p.sk / p.fc, 0, 1 / p.rc);
}

}  // namespace omnicalib
