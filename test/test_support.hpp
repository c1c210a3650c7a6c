// SPDX-License-Identifier: Apache-2.0
// Shared helpers of the test suite: the camera zoo every model test runs over.
#ifndef OMNILINES_TEST_SUPPORT_HPP
#define OMNILINES_TEST_SUPPORT_HPP

#include <opencv2/omnilines.hpp>
#include <opencv2/omnilines/simulation.hpp>
#include <string>
#include <vector>

/** Skips the rest of a test case, saying why. Catch2 v2 has no SKIP: the message is printed as a
    warning with the marker [SKIPPED], which CTest's SKIP_REGULAR_EXPRESSION turns into a skipped
    test (test/CMakeLists.txt). Use only at the top of a TEST_CASE. */
#define OMNILINES_SKIP(why)        \
    do {                           \
        WARN("[SKIPPED] " << why); \
        return;                    \
    } while (0)

namespace omnilines_test {

//! A representative set of cameras: every model with several r_vl (and hyper focals).
inline std::vector<cv::omnilines::CameraModel> cameraZoo(bool includePerspective = true) {
    using namespace cv::omnilines;
    const cv::Point2d pp(512.3, 383.7);
    std::vector<CameraModel> zoo;
    if (includePerspective) zoo.push_back(CameraModel::perspective(450, pp));
    for (int type = 1; type < CAMERA_MODEL_COUNT; ++type) {
        for (double rvl : {250.0, 480.0, 900.0}) {
            if (type == MODEL_HYPER) {
                for (double f : {150.0, 700.0, 3000.0}) zoo.emplace_back(type, rvl, pp, f);
            } else {
                zoo.emplace_back(type, rvl, pp);
            }
        }
    }
    return zoo;
}

inline std::string describe(const cv::omnilines::CameraModel& c) {
    return c.name() + " r_vl=" + std::to_string(c.rvl()) + " f=" + std::to_string(c.hyperFocal());
}

//! The folder of the real sample images, or "" when ../shared is absent.
std::string sharedDataDir();

/** A detection of @p camera holding 12 simulated line-images (simulateLineImages(): 300 pixels
    over 80 deg each, up to 100 deg of elevation, n_z >= 0.2, noise @p sigma, @p seed) as its
    inliers, with @p startPoint and @p startRvl as its principal point and r_vl: the input of
    the camera fits (distortion, hyper focal) that start from a detection. */
cv::omnilines::DetectionResult detectionOfTwelveLines(const cv::omnilines::CameraModel& camera,
                                                      double sigma, uint64_t seed,
                                                      cv::Point2d startPoint, double startRvl);

/** A detection of @p camera whose line-images are @p lines (simulateLineImages()): their normals
    (n_z >= 0), their noisy points (@p truePoints: the noise-free ones) as inliers, the image
    size 1024x768, and @p startPoint, @p startRvl as the detection's principal point and r_vl:
    the input of the fits that start from a detection. */
cv::omnilines::DetectionResult detectionOfLines(
    const cv::omnilines::CameraModel& camera,
    const std::vector<cv::omnilines::SyntheticLine>& lines, cv::Point2d startPoint, double startRvl,
    bool truePoints);

}  // namespace omnilines_test

#endif
