// SPDX-License-Identifier: Apache-2.0
// Sample: the seven camera models, a round trip pixel -> ray -> pixel, and a line-image.
#include <cstdio>
#include <opencv2/omnilines.hpp>

int main() {
    using namespace cv::omnilines;
    const cv::Point2d pp(512, 384);
    for (const std::string& name : cameraModelNames()) {
        const int type = cameraModelFromName(name);
        const CameraModel cam = type == MODEL_PERSPECTIVE ? CameraModel::perspective(400, pp)
                                                          : CameraModel(type, 400, pp, 300);
        cv::Vec3d ray;
        cv::Point2d back;
        const cv::Point2d px(700, 300);
        if (!cam.pixelToRay(px, ray) || !cam.rayToPixel(ray, back)) {
            std::printf("%-13s pixel (700, 300) is outside the model's domain\n", name.c_str());
            continue;
        }
        const LineImage line(cam, cv::Vec3d(0.3, -0.2, 0.9));
        std::printf(
            "%-13s ray (%+.4f %+.4f %+.4f)  round trip error %.2e px  K1 %.3f  "
            "line-image pieces %zu\n",
            name.c_str(), ray[0], ray[1], ray[2], cv::norm(back - px), cam.K1(),
            line.samplePolylines(2.0, 1000).size());
    }
    return 0;
}
