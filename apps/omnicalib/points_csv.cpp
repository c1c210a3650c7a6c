// SPDX-License-Identifier: Apache-2.0
// Strict POINTS.csv reader (see points_csv.hpp).
#include "points_csv.hpp"

#include <sys/stat.h>

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <map>
#include <sstream>

#include "cli_common.hpp"

namespace omnicalib {

namespace {

const double kMaxCoordinate = 1e9;

std::string trim(const std::string& s) {
    size_t b = 0, e = s.size();
    while (b < e && (s[b] == ' ' || s[b] == '\t')) ++b;
    while (e > b && (s[e - 1] == ' ' || s[e - 1] == '\t')) --e;
    return s.substr(b, e - b);
}

std::vector<std::string> splitFields(const std::string& line) {
    std::vector<std::string> out;
    size_t start = 0;
    for (;;) {
        const size_t comma = line.find(',', start);
        out.push_back(trim(
            line.substr(start, comma == std::string::npos ? std::string::npos : comma - start)));
        if (comma == std::string::npos) break;
        start = comma + 1;
    }
    return out;
}

[[noreturn]] void fail(const std::string& name, size_t lineNo, const std::string& what) {
    badInput(name + ":" + std::to_string(lineNo) + ": " + what);
}

double number(const std::string& field, const char* column, const std::string& name,
              size_t lineNo) {
    if (field.empty()) fail(name, lineNo, std::string("empty ") + column);
    char* end = nullptr;
    errno = 0;
    const double v = std::strtod(field.c_str(), &end);
    if (end == field.c_str() || *end != '\0')
        fail(name, lineNo, std::string(column) + " '" + field + "' is not a number");
    if (errno == ERANGE || !std::isfinite(v) || std::abs(v) > kMaxCoordinate)
        fail(name, lineNo,
             std::string(column) + " '" + field + "' is not a finite number of magnitude <= 1e9");
    return v;
}

long long lineId(const std::string& field, const std::string& name, size_t lineNo) {
    if (field.empty()) fail(name, lineNo, "empty line id");
    char* end = nullptr;
    errno = 0;
    const long long v = std::strtoll(field.c_str(), &end, 10);
    if (end == field.c_str() || *end != '\0' || errno == ERANGE || v < -1000000000LL ||
        v > 1000000000LL)
        fail(name, lineNo, "line id '" + field + "' is not an integer in [-1e9, 1e9]");
    return v;
}

}  // namespace

PointsCsv parsePointsCsv(const std::string& text, const std::string& name) {
    PointsCsv out;
    std::map<long long, std::vector<cv::Point2d> > pts;
    std::map<long long, std::vector<cv::Vec2d> > grads;
    size_t lineNo = 0, pos = 0;
    bool haveHeader = false;
    size_t columns = 0;
    while (pos <= text.size()) {
        size_t nl = text.find('\n', pos);
        if (nl == std::string::npos) nl = text.size();
        std::string line = text.substr(pos, nl - pos);
        pos = nl + 1;
        ++lineNo;
        if (!line.empty() && line.back() == '\r') line.pop_back();
        if (line.find('\0') != std::string::npos) fail(name, lineNo, "binary data (NUL byte)");
        if (trim(line).empty()) {
            if (nl == text.size()) break;
            continue;
        }
        const std::vector<std::string> f = splitFields(line);
        if (!haveHeader) {
            if (f.size() == 3 && f[0] == "line" && f[1] == "u" && f[2] == "v") {
                columns = 3;
            } else if (f.size() == 5 && f[0] == "line" && f[1] == "u" && f[2] == "v" &&
                       f[3] == "gu" && f[4] == "gv") {
                columns = 5;
            } else {
                fail(name, lineNo, "the header must be 'line,u,v' or 'line,u,v,gu,gv'");
            }
            haveHeader = true;
            out.hasGradients = columns == 5;
            continue;
        }
        if (f.size() != columns)
            fail(name, lineNo,
                 "expected " + std::to_string(columns) + " fields, found " +
                     std::to_string(f.size()));
        const long long id = lineId(f[0], name, lineNo);
        const cv::Point2d p(number(f[1], "u", name, lineNo), number(f[2], "v", name, lineNo));
        pts[id].push_back(p);
        if (columns == 5)
            grads[id].push_back(
                cv::Vec2d(number(f[3], "gu", name, lineNo), number(f[4], "gv", name, lineNo)));
        ++out.rows;
        if (nl == text.size()) break;
    }
    if (!haveHeader) badInput(name + ": empty file (expected the header 'line,u,v')");
    if (out.rows == 0) badInput(name + ": no points after the header");
    for (auto& kv : pts) {
        out.ids.push_back(kv.first);
        out.lines.push_back(std::move(kv.second));
        if (out.hasGradients) out.gradients.push_back(std::move(grads[kv.first]));
    }
    return out;
}

PointsCsv readPointsCsv(const std::string& path) {
    struct stat st;
    if (stat(path.c_str(), &st) != 0)
        badInput("cannot open '" + path + "': " + std::strerror(errno));
    if (S_ISDIR(st.st_mode)) badInput("'" + path + "' is a directory, not a CSV file");
    std::ifstream in(path, std::ios::binary);
    if (!in) badInput("cannot open '" + path + "'");
    std::ostringstream ss;
    ss << in.rdbuf();
    if (in.bad()) badInput("cannot read '" + path + "'");
    return parsePointsCsv(ss.str(), path);
}

}  // namespace omnicalib
