// SPDX-License-Identifier: Apache-2.0
// A program outside the omnilines build that uses an installed omnilines: it renders a fisheye
// image of the synthetic corridor and finds its line-images and r_vl. The detection runs the
// joint refinement (NLopt), so linking a static libomnilines.a fails unless the package
// (CMake config or omnilines.pc) brings NLopt too. Exit code 0 when r_vl is within 3% of the
// truth, 1 otherwise. Built by test/downstream_consumer.cmake through find_package and through
// pkg-config.
#include <cmath>
#include <cstdio>
#include <opencv2/omnilines.hpp>
#include <opencv2/omnilines/simulation.hpp>

int main() {
    using namespace cv::omnilines;
    const cv::Size size(640, 480);
    const cv::Point2d pp(size.width / 2.0, size.height / 2.0);
    const double rvlTruth = rvlForImage(size, 0.7);
    const CameraModel camera(MODEL_EQUIANGULAR, rvlTruth, pp);
    const Scene scene = Scene::corridor();
    RenderParams params;
    params.noiseSeed = 7;
    const SyntheticImage rendered =
        renderSyntheticImage(camera, size, scene, presetPose(scene, VIEW_CORRIDOR), params);

    DetectionResult result;
    LineImageDetector::create()->detect(rendered.image, MODEL_EQUIANGULAR, pp, result);
    const double relativeError = result.found() ? std::abs(result.rvl / rvlTruth - 1) : 1.0;
    std::printf("consumer: %zu line-images, r_vl %.1f px (truth %.1f px, error %.2f%%)\n",
                result.lines.size(), result.rvl, rvlTruth, 100 * relativeError);
    return relativeError < 0.03 ? 0 : 1;
}
