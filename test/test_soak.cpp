// SPDX-License-Identifier: Apache-2.0
// Soak: 2,000 detections in one process with one LineImageDetector; the resident set size at
// the end is within 5 % of the one after the warm-up (no leak, no unbounded cache growth).
// Tagged [soak] and labelled "soak" in CTest: not part of the default run (ctest -L soak).
#include <unistd.h>

#include <catch2/catch.hpp>
#include <fstream>
#include <opencv2/core.hpp>
#include <opencv2/omnilines/line_image_detector.hpp>
#include <opencv2/omnilines/synthetic_scene.hpp>

using namespace cv::omnilines;

namespace {

//! Resident set size of this process in bytes (second field of /proc/self/statm, in pages).
double residentBytes() {
    std::ifstream statm("/proc/self/statm");
    long long size = 0, resident = 0;
    statm >> size >> resident;
    return static_cast<double>(resident) * static_cast<double>(sysconf(_SC_PAGESIZE));
}

}  // namespace

TEST_CASE("soak: 2000 detections in one process, RSS growth under 5 %", "[.][soak]") {
    const cv::Size size(480, 360);
    const CameraModel camera(MODEL_EQUIANGULAR, rvlForImage(size, 0.7), cv::Point2d(239.5, 179.5));
    const Scene scene = Scene::corridor();
    const std::vector<CameraPose> poses =
        corridorTrajectory(scene, presetPose(scene, VIEW_CORRIDOR), 8);
    std::vector<cv::Mat> frames;
    RenderParams render;
    render.adaptive = true;
    for (size_t i = 0; i < poses.size(); ++i) {
        render.noiseSeed = 1 + i;
        frames.push_back(renderSyntheticImage(camera, size, scene, poses[i], render).image);
    }
    const cv::Ptr<LineImageDetector> detector = LineImageDetector::create();
    cv::RNG rng(5);
    cv::Mat frame, noise(size, CV_16SC1);
    auto detectOne = [&](int i) {
        // Every detection sees a different image: the frame plus seeded +-2 grey-level noise.
        rng.fill(noise, cv::RNG::UNIFORM, -2, 3);
        frames[i % frames.size()].convertTo(frame, CV_16SC1);
        frame += noise;
        frame.convertTo(frame, CV_8UC1);
        DetectionResult result;
        detector->detect(frame, MODEL_EQUIANGULAR, camera.principalPoint(), result);
        return result.found();
    };
    const int warmup = 50, total = 2000;
    for (int i = 0; i < warmup; ++i) REQUIRE(detectOne(i));
    const double start = residentBytes();
    int found = 0;
    for (int i = warmup; i < total; ++i) found += detectOne(i);
    const double end = residentBytes();
    const double growth = (end - start) / start;
    WARN("soak: RSS " << start / 1048576 << " MiB after " << warmup << " detections, "
                      << end / 1048576 << " MiB after " << total << " (growth " << 100 * growth
                      << " %), found in " << found << " of " << total - warmup);
    CHECK(found == total - warmup);
    // measured (Release, GCC 12): 81.08 MiB after the warm-up, 81.18 MiB at the end: 0.13 %.
    CHECK(growth < 0.05);
}
