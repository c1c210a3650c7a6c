// SPDX-License-Identifier: Apache-2.0
// libFuzzer target: the POINTS.csv reader of omnicalib calibrate / fit, then a conic fit of
// every line it accepts. Bad input must end in CliError (the reader) or a status / cv::Exception
// (the fitter), never in a crash, an out-of-range access or a non-finite accepted value.
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <opencv2/omnilines/conic.hpp>
#include <string>

#include "cli_common.hpp"
#include "points_csv.hpp"

namespace {

void require(bool condition) {
    if (!condition) std::abort();  // an invariant of parsePointsCsv() broke: a finding
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    omnicalib::PointsCsv csv;
    try {
        csv = omnicalib::parsePointsCsv(text, "fuzz.csv");
    } catch (const omnicalib::CliError& e) {
        require(e.code() == omnicalib::EXIT_BAD_INPUT);
        return 0;
    }
    require(csv.ids.size() == csv.lines.size());
    require(!csv.hasGradients || csv.gradients.size() == csv.lines.size());
    size_t points = 0;
    for (size_t i = 0; i < csv.lines.size(); ++i) {
        if (i > 0) require(csv.ids[i - 1] < csv.ids[i]);
        points += csv.lines[i].size();
        for (const cv::Point2d& p : csv.lines[i])
            require(std::isfinite(p.x) && std::isfinite(p.y) && std::abs(p.x) <= 1e9 &&
                    std::abs(p.y) <= 1e9);
        if (csv.hasGradients) require(csv.gradients[i].size() == csv.lines[i].size());
    }
    require(points == csv.rows);
    for (const auto& line : csv.lines) {
        cv::omnilines::Conic conic;
        const int status = cv::omnilines::fitConic(line, cv::omnilines::CONIC_FIT_AMS, conic);
        if (status == cv::omnilines::CONIC_FIT_OK) {
            const cv::Vec6d w = conic.coefficients();
            for (int k = 0; k < 6; ++k) require(std::isfinite(w[k]));
        }
    }
    return 0;
}
