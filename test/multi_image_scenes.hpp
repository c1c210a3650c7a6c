// SPDX-License-Identifier: Apache-2.0
// Rendered sets of images of one camera (different poses, same lens) for the multi-image and
// CLI tests.
#ifndef OMNILINES_TEST_MULTI_IMAGE_SCENES_HPP
#define OMNILINES_TEST_MULTI_IMAGE_SCENES_HPP

#include <opencv2/omnilines/synthetic_scene.hpp>
#include <string>
#include <vector>

namespace omnilines_test {

/** Image @p i of a set: alternately corridor and vertical views perturbed by 6 deg / 0.3 m
    (seed 5 + i), field of view 210 deg, adaptive supersampling. */
inline cv::Mat renderSetImage(const cv::omnilines::CameraModel& camera, cv::Size size, int i) {
    using namespace cv::omnilines;
    const Scene scene = Scene::corridor();
    const uint64 seed = 5u + static_cast<uint64>(i);
    const CameraPose pose =
        presetPose(scene, i % 2 ? VIEW_VERTICAL : VIEW_CORRIDOR).perturbed(scene, 6, 0.3, seed);
    RenderParams rp;
    rp.adaptive = true;
    rp.maxElevationDegrees = camera.type() == MODEL_ORTHOGRAPHIC ? 0 : 105;
    rp.noiseSeed = seed;
    return renderSyntheticImage(camera, size, scene, pose, rp).image;
}

/** A corridor view (VIEW_CORRIDOR) perturbed by 3 deg / 0.1 m with @p seed, adaptive
    supersampling: one more image of the same camera for each seed. */
inline cv::Mat renderCorridorImage(const cv::omnilines::CameraModel& camera, cv::Size size,
                                   int seed) {
    using namespace cv::omnilines;
    const Scene scene = Scene::corridor();
    RenderParams rp;
    rp.adaptive = true;
    const CameraPose pose =
        presetPose(scene, VIEW_CORRIDOR).perturbed(scene, 3, 0.1, static_cast<uint64>(seed));
    return renderSyntheticImage(camera, size, scene, pose, rp).image;
}

}  // namespace omnilines_test

#endif
