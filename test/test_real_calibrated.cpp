// SPDX-License-Identifier: Apache-2.0
// Real pixels in CI: `omnicalib detect` with the reference principal point on every image of
// the three cameras of ../shared/data/real-calibrated (chessboard references, see its README),
// with bounds at the measured values, so that a regression on real images fails. The
// measurement and its table are bench/exp_real_images.cpp (tools/real_images.sh,
// doc/real_images.md); the run, the YAML reading and the statistics are shared with it
// (real_image_runs.cpp). Skipped, saying so, when ../shared is absent (a user's fresh clone).
#include <algorithm>
#include <catch2/catch.hpp>

#include "cli_runner.hpp"
#include "real_image_runs.hpp"
#include "test_support.hpp"

using namespace omnilines_test;

namespace {

/** The bounds, per camera: |median r_vl error| against the reference, spread (max - min) /
    median of the per-image r_vl, the number of images with a border arc (a kept line-image
    hugging the rim or the occlusion circle, isBorderArc(): an upper bound that counts real
    lines near the rim too), with a ring (a border arc concentric with its border,
    isBorderRing()) and with an axis-normal line-image (plane normal within kAxisNormalDegrees
    of the axis). Each is the measured value plus a modest margin; tighten them here when the
    detector improves. */
struct RealBound {
    const char* camera;
    double maxAbsErrorPercent;
    double maxRangePercent;
    int maxBorderImages;
    int maxRingImages;
    int maxAxisNormalImages;
};

// clang-format off
// Measured on 2026-12-18 (the border rings rejected) with the reference principal point, by
// this test and by tools/real_images.sh (doc/data/real_images.md). Bounds: the error + about 1
// point, the range + about 2 points, the image counts + 1, at most all images (kaidan-omni's
// border-arc bound checks nothing: its arcs near the rim are real lines, see
// doc/real_images.md; gopro-hd2, one image, stays at 0). Rings: none measured, none allowed
// (with rejectBorderRings off, 1 of 17 and 2 of 8). The targets are 4 % / 3 % / 3 %,
// a range of 5 % and at most 1 image in 10: tighten towards them.
const RealBound kBounds[] = {
    // camera        |error| %  range %  border  rings  axis normal (images)
    {"kaidan-omni",  2.5,       8.0,     17,     0,     15},  // 1.5 %, 5.9 %, 17, 0, 14 of 17
    {"fisheye190",   9.5,       4.5,     7,      0,     2},   // 8.4 %, 2.6 %, 6, 0, 1 of 8
    {"gopro-hd2",    1.5,       0,       0,      0,     0},   // 0.7 %, one image, 0, 0, 0
};
// clang-format on

//! ../shared/data/real-calibrated, beside the folder of the real sample images ("" if absent).
std::string calibratedDataDir() {
    const std::string real = sharedDataDir();
    if (real.empty()) return "";
    const std::string dir = real + "/../real-calibrated";
    return pathExists(dir + "/README.md") ? dir : "";
}

}  // namespace

TEST_CASE("real-calibrated cameras: r_vl error, spread and rim line-images within the bounds",
          "[real][real_calibrated]") {
    if (omnicalibPath().empty()) OMNILINES_SKIP("no omnicalib in this build");
    const std::string dir = calibratedDataDir();
    if (dir.empty())
        OMNILINES_SKIP("no ../shared/data/real-calibrated: the real-image bounds are not checked");
    const std::vector<CameraSet> sets = calibratedSets(dir);
    for (const RealBound& b : kBounds) {
        const auto set = std::find_if(sets.begin(), sets.end(),
                                      [&](const CameraSet& s) { return s.name == b.camera; });
        REQUIRE(set != sets.end());
        INFO(b.camera);
        REQUIRE(!set->images.empty());
        DetectSetOptions o;
        o.omnicalib = omnicalibPath();
        o.outputDir = scratchDir(std::string("real_calibrated_") + b.camera);
        o.jobs = 2;  // one batch call, two images at a time on one thread each
        o.threads = 1;
        const std::vector<DetectionRun> runs = detectSet(*set, o);
        for (const DetectionRun& r : runs) {
            INFO(r.image << ": exit " << r.exitCode << " " << r.error);
            CHECK(r.found());
        }
        const SetStatistics s = setStatistics(
            runs, set->referenceRvl, std::vector<cv::Point2d>(runs.size(), set->referencePoint));
        INFO("median r_vl " << s.medianRvl << " (reference " << set->referenceRvl << "): error "
                            << s.medianErrorPercent << " %, range " << s.rangePercent
                            << " %, robust spread " << s.robustSpreadPercent
                            << " %, border arcs in " << s.borderImages << " of " << s.found
                            << " images, rings in " << s.ringImages << ", axis normal in "
                            << s.axisNormalImages);
        CHECK(std::abs(s.medianErrorPercent) <= b.maxAbsErrorPercent);
        if (runs.size() > 1) CHECK(s.rangePercent <= b.maxRangePercent);
        CHECK(s.borderImages <= b.maxBorderImages);
        CHECK(s.ringImages <= b.maxRingImages);
        CHECK(s.axisNormalImages <= b.maxAxisNormalImages);
    }
}
