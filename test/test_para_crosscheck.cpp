// SPDX-License-Identifier: Apache-2.0
// Cross-check of [BA] and [BC] on rendered paracatadioptric images: f_c from the
// paracatadioptric calibration of the image's line points equals r_vl from the line-image
// detector (for r_c = 1, s_k = 0, f_c is r_vl; DESIGN.md).
#include <catch2/catch.hpp>
#include <cmath>
#include <opencv2/omnilines.hpp>
#include <opencv2/omnilines/line_image_detector.hpp>
#include <opencv2/omnilines/simulation.hpp>
#include <opencv2/omnilines/synthetic_scene.hpp>

using namespace cv;
using namespace cv::omnilines;

TEST_CASE("rendered para images: calibrate's f_c and detect's r_vl agree within 1 %",
          "[para][crosscheck]") {
    const Size size(512, 384);
    const Point2d pp(255.6, 191.3);
    const Scene scene = Scene::corridor();
    for (const double rvl : {180.0, 240.0}) {
        const CameraModel camera(MODEL_PARA, rvl, pp);
        RenderParams rp;
        const SyntheticImage img =
            renderSyntheticImage(camera, size, scene, presetPose(scene, VIEW_VERTICAL), rp);
        DetectionResult det;
        LineImageDetector::create()->detect(img.image, MODEL_PARA, pp, det);
        REQUIRE(det.rvl > 0);
        // The line points of the image: the inliers of the detected line-images.
        std::vector<std::vector<Point2d> > lines;
        for (const DetectedLineImage& l : det.lines) {
            if (l.inliers.size() < 30) continue;
            std::vector<Point2d> pts(l.inliers.begin(), l.inliers.end());
            lines.push_back(pts);
        }
        REQUIRE(lines.size() >= 3);
        ParacatadioptricCalibrator::Params p;
        p.zeroSkew = true;
        p.aspectRatio = 1;  // square pixels, as rendered
        ParacatadioptricCalibration cal;
        REQUIRE(ParacatadioptricCalibrator::create(p)->calibrate(lines, cal) == PARA_CALIB_OK);
        INFO("true r_vl " << rvl << ", detect r_vl " << det.rvl << ", calibrate f_c "
                          << cal.intrinsics.fc << " centre " << cal.intrinsics.cx << ","
                          << cal.intrinsics.cy << " from " << lines.size() << " lines");
        CHECK(std::abs(cal.intrinsics.fc - det.rvl) < 0.01 * det.rvl);
        CHECK(std::abs(cal.intrinsics.fc - rvl) < 0.01 * rvl);
        // The calibration also finds the principal point the detector was given.
        CHECK(norm(Point2d(cal.intrinsics.cx, cal.intrinsics.cy) - pp) < 0.02 * rvl);
    }
}
