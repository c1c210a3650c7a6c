// SPDX-License-Identifier: Apache-2.0
// Test helpers that need more than a header.
#include "test_support.hpp"

#include <sys/stat.h>

#include <cstdlib>

namespace omnilines_test {

cv::omnilines::DetectionResult detectionOfTwelveLines(const cv::omnilines::CameraModel& camera,
                                                      double sigma, uint64_t seed,
                                                      cv::Point2d startPoint, double startRvl) {
    cv::omnilines::SyntheticLineParams p;
    p.lines = 12;
    p.pointsPerLine = 300;
    p.arcDegrees = 80;
    p.maxElevationDegrees = 100;
    p.sigma = sigma;
    p.minNormalZ = 0.2;
    p.seed = seed;
    return detectionOfLines(camera, cv::omnilines::simulateLineImages(camera, p), startPoint,
                            startRvl, false);
}

cv::omnilines::DetectionResult detectionOfLines(
    const cv::omnilines::CameraModel& camera,
    const std::vector<cv::omnilines::SyntheticLine>& lines, cv::Point2d startPoint, double startRvl,
    bool truePoints) {
    cv::omnilines::DetectionResult d;
    d.model = camera.type();
    d.imageSize = cv::Size(1024, 768);
    d.principalPoint = startPoint;
    d.hyperFocal = camera.hyperFocal();
    d.rvl = startRvl;
    for (const cv::omnilines::SyntheticLine& s : lines) {
        cv::omnilines::DetectedLineImage l;
        l.normal = s.normal[2] < 0 ? -s.normal : s.normal;
        for (const cv::Point2d& p : truePoints ? s.truePoints : s.points) l.inliers.emplace_back(p);
        d.lines.push_back(l);
    }
    return d;
}

std::string sharedDataDir() {
    const char* env = std::getenv("OMNILINES_REAL_DATA");
    const std::string dir = env ? env : OMNILINES_SHARED_DATA_DIR;
    struct stat st;
    if (stat(dir.c_str(), &st) == 0 && S_ISDIR(st.st_mode)) return dir;
    return "";
}

}  // namespace omnilines_test
