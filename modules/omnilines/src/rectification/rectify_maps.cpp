// SPDX-License-Identifier: Apache-2.0
// cv::remap maps from a calibrated camera to a RectifiedView, and the rectified image.
#include "opencv2/omnilines/rectification.hpp"

namespace cv {
namespace omnilines {

namespace {

//! Fills rows of the two maps: output pixel -> view ray -> camera pixel, -1 outside the model.
class RectificationMapBody : public ParallelLoopBody {
  public:
    RectificationMapBody(const CameraModel& camera, const RectifiedView& view, Mat& mapX, Mat& mapY)
        : camera_(camera), view_(view), mapX_(mapX), mapY_(mapY) {}

    void operator()(const Range& rows) const override {
        for (int v = rows.start; v < rows.end; ++v) {
            float* mx = mapX_.ptr<float>(v);
            float* my = mapY_.ptr<float>(v);
            for (int u = 0; u < mapX_.cols; ++u) {
                Vec3d ray;
                Point2d p;
                if (view_.pixelToRay(Point2d(u, v), ray) && camera_.rayToPixel(ray, p)) {
                    mx[u] = static_cast<float>(p.x);
                    my[u] = static_cast<float>(p.y);
                } else {
                    mx[u] = -1.f;
                    my[u] = -1.f;
                }
            }
        }
    }

  private:
    const CameraModel& camera_;
    const RectifiedView& view_;
    Mat& mapX_;
    Mat& mapY_;
};

}  // namespace

void computeRectificationMaps(const CameraModel& camera, const RectifiedView& view,
                              OutputArray map1, OutputArray map2) {
    map1.create(view.size(), CV_32FC1);
    map2.create(view.size(), CV_32FC1);
    Mat mapX = map1.getMat(), mapY = map2.getMat();
    parallel_for_(Range(0, mapX.rows), RectificationMapBody(camera, view, mapX, mapY));
}

void computeRectificationMaps(const CameraModel& camera, int view, Size outSize, double fovDegrees,
                              double yawDeg, double pitchDeg, OutputArray map1, OutputArray map2) {
    const RectifiedView geometry(view, outSize, fovDegrees, yawDeg, pitchDeg,
                                 RectifiedView::referenceRotation(camera, RECTIFY_FRAME_AUTO));
    computeRectificationMaps(camera, geometry, map1, map2);
}

void rectifyImage(InputArray image, const CameraModel& camera, const RectifiedView& view,
                  OutputArray rectified, int interpolation) {
    CV_Assert(!image.empty());
    Mat mapX, mapY;
    computeRectificationMaps(camera, view, mapX, mapY);
    remap(image, rectified, mapX, mapY, interpolation, BORDER_CONSTANT, Scalar::all(0));
}

}  // namespace omnilines
}  // namespace cv
