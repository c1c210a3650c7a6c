// SPDX-License-Identifier: Apache-2.0
// Canonical readings of one file by cv::FileStorage and by Python (storage_crosscheck.hpp).
#include "storage_crosscheck.hpp"

#include <unistd.h>

#include <cmath>
#include <cstdio>

#include "cli_runner.hpp"

namespace omnilines_test {

namespace {

const char* const kPython = "/usr/bin/python3";

std::string hexOf(const std::string& s) {
    static const char* digits = "0123456789abcdef";
    std::string out;
    for (unsigned char c : s) {
        out += digits[c >> 4];
        out += digits[c & 15];
    }
    return out;
}

std::string scriptPath() {
    return std::string(OMNILINES_SOURCE_DIR) + "/test/canonical_dump.py";
}

}  // namespace

std::string canonicalNode(const cv::FileNode& n) {
    if (n.isMap()) {
        std::string s = "{";
        for (cv::FileNodeIterator it = n.begin(); it != n.end(); ++it) {
            const cv::FileNode child = *it;
            s += "s:" + hexOf(child.name()) + ":" + canonicalNode(child) + ",";
        }
        return s + "}";
    }
    if (n.isSeq()) {
        std::string s = "[";
        for (const cv::FileNode& child : n) s += canonicalNode(child) + ",";
        return s + "]";
    }
    if (n.isInt()) return "i:" + std::to_string(static_cast<int>(n));
    if (n.isReal()) {
        if (std::isnan(static_cast<double>(n))) return "r:nan";  // the sign of a NaN is noise
        char buf[64];
        std::snprintf(buf, sizeof buf, "r:%.17g", static_cast<double>(n));
        return buf;
    }
    if (n.isString()) return "s:" + hexOf(n.string());
    if (n.isNone()) return "null";
    return "other";
}

std::string canonicalFileStorage(const std::string& path) {
    try {
        cv::FileStorage fs(path, cv::FileStorage::READ);
        if (!fs.isOpened()) return "error: not opened";
        return canonicalNode(fs.root());
    } catch (const cv::Exception& e) {
        return "error: " + e.err;
    }
}

std::string pythonYamlMissing() {
    if (access(kPython, X_OK) != 0) return std::string(kPython) + " is not installed";
    RunOptions o;
    const CliResult r = runProgram(kPython, {"-c", "import yaml"}, o);
    if (r.exitCode != 0)
        return "python3-yaml is not installed for " + std::string(kPython) +
               " (bash tools/deps.sh installs it)";
    return "";
}

PythonReading canonicalPython(const std::string& path, bool json) {
    PythonReading reading;
    if (access(kPython, X_OK) != 0) return reading;
    RunOptions o;
    const CliResult r = runProgram(kPython, {scriptPath(), json ? "json" : "yaml", path}, o);
    if (r.exitCode == 3) return reading;
    reading.available = true;
    reading.ok = r.exitCode == 0;
    reading.text = reading.ok ? r.out : r.err;
    return reading;
}

}  // namespace omnilines_test
