// SPDX-License-Identifier: Apache-2.0
// drawDetection: an overlay of a DetectionResult: the valid area, each line-image's whole
// curve inside the field of view (thin), its inlier arc (thick), the vanishing-line circle and
// the principal point.
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "detector/detector_internal.hpp"
#include "opencv2/omnilines/line_image.hpp"

namespace cv {
namespace omnilines {

//! Well separated colours: hues stepped by the golden angle.
static Scalar lineColour(int i) {
    const double hue = std::fmod(i * 0.618033988749895, 1.0) * 180;
    Mat hsv(1, 1, CV_8UC3, Scalar(hue, 230, 255)), bgr;
    cvtColor(hsv, bgr, COLOR_HSV2BGR);
    const Vec3b c = bgr.at<Vec3b>(0, 0);
    return Scalar(c[0], c[1], c[2]);
}

static const int kShift = 4;  // sub-pixel drawing: coordinates times 16

static Point fixedPoint(Point2d p) {
    return Point(cvRound(p.x * (1 << kShift)), cvRound(p.y * (1 << kShift)));
}

static void drawPolyline(Mat& img, const std::vector<Point2d>& pts, const Scalar& colour,
                         int thickness, double maxJump) {
    for (size_t i = 1; i < pts.size(); ++i) {
        if (norm(pts[i] - pts[i - 1]) > maxJump) continue;
        line(img, fixedPoint(pts[i - 1]), fixedPoint(pts[i]), colour, thickness, LINE_AA, kShift);
    }
}

/** The valid area of the detection: outside the outer border and inside the inner occlusion
    the image is dimmed, and both circles are drawn (orange, blue), so that a reader sees at once
    which part of the image the detector looked at. */
static void drawValidArea(Mat& img, const ValidArea& area, int thickness) {
    if (!area.outerFound && !area.innerFound) return;
    Mat keep(img.size(), CV_8UC1, Scalar(area.outerFound ? 0 : 255));
    if (area.outerFound)
        circle(keep, fixedPoint(area.outerCentre), cvRound(area.outerRadius * (1 << kShift)),
               Scalar(255), FILLED, LINE_8, kShift);
    if (area.innerFound)
        circle(keep, fixedPoint(area.innerCentre), cvRound(area.innerRadius * (1 << kShift)),
               Scalar(0), FILLED, LINE_8, kShift);
    Mat dimmed;
    img.convertTo(dimmed, -1, 0.45);
    dimmed.copyTo(img, ~keep);
    if (area.outerFound)
        circle(img, fixedPoint(area.outerCentre), cvRound(area.outerRadius * (1 << kShift)),
               Scalar(0, 140, 255), thickness, LINE_AA, kShift);
    if (area.innerFound)
        circle(img, fixedPoint(area.innerCentre), cvRound(area.innerRadius * (1 << kShift)),
               Scalar(255, 120, 0), thickness, LINE_AA, kShift);
}

void drawDetection(InputOutputArray image, const DetectionResult& result, int thickness) {
    CV_Assert(!image.empty() && image.depth() == CV_8U &&
              (image.channels() == 1 || image.channels() == 3));
    CV_Assert(thickness >= 1);
    if (image.channels() == 1) {
        Mat bgr;
        cvtColor(image.getMat(), bgr, COLOR_GRAY2BGR);
        image.assign(bgr);
    }
    Mat img = image.getMat();
    const Point2d pp = result.principalPoint;
    const int thin = std::max(1, thickness / 2);
    drawValidArea(img, result.validArea, thin);
    if (result.found()) {
        const CameraModel camera = result.camera();
        // The farthest image corner bounds the radius worth drawing.
        double maxRadius = 0;
        for (Point2d c : {Point2d(0, 0), Point2d(img.cols, 0), Point2d(0, img.rows),
                          Point2d(img.cols, img.rows)})
            maxRadius = std::max(maxRadius, norm(c - pp));
        // Vanishing-line circle, dashed.
        const int dashes = 96;
        for (int i = 0; i < dashes; i += 2) {
            const double a0 = 2 * models::kPi * i / dashes, a1 = 2 * models::kPi * (i + 1) / dashes;
            std::vector<Point2d> arc;
            for (int k = 0; k <= 4; ++k) {
                const double a = a0 + (a1 - a0) * k / 4;
                arc.emplace_back(pp.x + result.rvl * std::cos(a), pp.y + result.rvl * std::sin(a));
            }
            drawPolyline(img, arc, Scalar(255, 255, 255), thin, 1e9);
        }
        // The whole curves on a layer blended at one half, so that the inlier arcs, drawn
        // opaque on top, stand out.
        Mat layer = img.clone();
        for (size_t i = 0; i < result.lines.size(); ++i) {
            const LineImage curve(camera, result.lines[i].normal);
            for (const std::vector<Point2d>& piece : curve.samplePolylines(3.0, maxRadius))
                drawPolyline(layer, piece, lineColour(static_cast<int>(i)), thin, 50);
        }
        addWeighted(img, 0.5, layer, 0.5, 0, img);
        for (size_t i = 0; i < result.lines.size(); ++i) {
            const DetectedLineImage& l = result.lines[i];
            std::vector<Point2d> arc(l.inliers.begin(), l.inliers.end());
            drawPolyline(img, arc, lineColour(static_cast<int>(i)), thickness + 1, 6);
        }
    }
    drawMarker(img, Point(cvRound(pp.x), cvRound(pp.y)), Scalar(0, 0, 255), MARKER_CROSS, 15,
               std::max(1, thin), LINE_AA);
}

}  // namespace omnilines
}  // namespace cv
