// SPDX-License-Identifier: Apache-2.0
// Rectification (rectification.hpp): view geometry, remap maps, and straight 3D lines coming
// out straight in perspective views of rendered images.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <random>

#include "simulation/vanishing_edges.hpp"
#include "test_support.hpp"

using namespace cv::omnilines;
namespace vd = cv::omnilines::vanishing_detail;

namespace {

//! RMS distance of points to their total-least-squares line.
double straightLineRms(const std::vector<cv::Point2d>& pts) {
    cv::Vec4d l;
    cv::fitLine(pts, l, cv::DIST_L2, 0, 1e-9, 1e-9);
    double s = 0;
    for (const cv::Point2d& p : pts) {
        const double d = (p.x - l[2]) * l[1] - (p.y - l[3]) * l[0];
        s += d * d;
    }
    return std::sqrt(s / pts.size());
}

//! Largest distance of points to the infinite line through a and b.
double maxDistanceToLine(const std::vector<cv::Point2d>& pts, cv::Point2d a, cv::Point2d b) {
    const cv::Point2d d = (b - a) / cv::norm(b - a);
    double m = 0;
    for (const cv::Point2d& p : pts) m = std::max(m, std::abs((p - a).cross(d)));
    return m;
}

struct StraightnessResult {
    int lines = 0;           //!< lines measured
    double worstRms = 0;     //!< largest RMS residual of a line fit, pixels
    double medianRms = 0;    //!< median of the RMS residuals
    double worstOffset = 0;  //!< largest distance of an edge point from the true line, pixels
};

/** Renders @p camera at @p pose, rectifies to @p view, and measures the straightness of the
    edges of every ground-truth line whose perspective image is at least 60 px long. */
StraightnessResult measureStraightness(const CameraModel& camera, cv::Size size,
                                       const CameraPose& pose, const RectifiedView& view) {
    const Scene scene = Scene::corridor();
    RenderParams rp;
    rp.noiseSeed = 5;
    const SyntheticImage img = renderSyntheticImage(camera, size, scene, pose, rp);
    cv::Mat rectified;
    rectifyImage(img.image, camera, view, rectified);
    cv::Mat validMask;
    rectifyImage(img.fieldOfViewMask, camera, view, validMask, cv::INTER_NEAREST);
    const vd::EdgeImage edges = vd::detectEdges(rectified, 30, 70, validMask);
    std::vector<std::vector<cv::Point2d> > segments;
    for (const SyntheticSegment& s : img.lines) {
        cv::Point2d a, b;
        if (vd::perspectiveSegment(view, cv::Vec3d(s.p0Camera), cv::Vec3d(s.p1Camera), &a, &b))
            segments.push_back({a, b});
        else
            segments.push_back({});
    }
    StraightnessResult r;
    std::vector<double> rms;
    for (size_t i = 0; i < segments.size(); ++i) {
        if (segments[i].size() != 2 || cv::norm(segments[i][1] - segments[i][0]) < 60) continue;
        const auto pts = vd::edgePointsNearCurve(edges, segments, i, 2.0, 6.0);
        if (pts.size() < 40) continue;
        rms.push_back(straightLineRms(pts));
        r.worstOffset =
            std::max(r.worstOffset, maxDistanceToLine(pts, segments[i][0], segments[i][1]));
    }
    r.lines = static_cast<int>(rms.size());
    if (!rms.empty()) {
        r.worstRms = *std::max_element(rms.begin(), rms.end());
        std::nth_element(rms.begin(), rms.begin() + rms.size() / 2, rms.end());
        r.medianRms = rms[rms.size() / 2];
    }
    return r;
}

}  // namespace

TEST_CASE("view names round trip", "[rectify]") {
    for (int v = RECTIFY_PERSPECTIVE; v <= RECTIFY_EQUIRECTANGULAR; ++v)
        CHECK(rectificationViewFromName(rectificationViewName(v)) == v);
    for (int f = RECTIFY_FRAME_AUTO; f <= RECTIFY_FRAME_AXIS_UP; ++f)
        CHECK(rectificationFrameFromName(rectificationFrameName(f)) == f);
    CHECK_THROWS_AS(rectificationViewFromName("fisheye"), cv::Exception);
    CHECK_THROWS_AS(rectificationFrameFromName("sideways"), cv::Exception);
    CHECK_THROWS_AS(rectificationViewName(3), cv::Exception);
}

TEST_CASE("view pixels -> rays -> pixels round trip", "[rectify]") {
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> u(0, 1);
    for (int v = RECTIFY_PERSPECTIVE; v <= RECTIFY_EQUIRECTANGULAR; ++v) {
        // 400 px over 300 deg: an equirectangular height of 120 px stays within the poles.
        const cv::Size size(400, v == RECTIFY_EQUIRECTANGULAR ? 120 : 300);
        for (double yaw : {0.0, 37.0, -120.0}) {
            const RectifiedView view(
                v, size, v == RECTIFY_PERSPECTIVE ? 110 : 300, yaw, 21.0,
                RectifiedView::referenceRotation(CameraModel(MODEL_PARA, 300, cv::Point2d(0, 0))));
            INFO("view " << v << " yaw " << yaw);
            for (int i = 0; i < 500; ++i) {
                const cv::Point2d p(u(rng) * (size.width - 1), u(rng) * (size.height - 1));
                cv::Vec3d ray;
                REQUIRE(view.pixelToRay(p, ray));
                CHECK(cv::norm(ray) == Approx(1.0));
                cv::Point2d back;
                REQUIRE(view.rayToPixel(ray, back));
                CHECK(cv::norm(back - p) < 1e-8);
            }
        }
    }
}

TEST_CASE("yaw, pitch and the reference frames turn the view as documented", "[rectify]") {
    const cv::Size size(101, 81);  // centre pixel (50, 40)
    const cv::Point2d centre(50, 40), below(50, 60);
    const auto rayAt = [](const RectifiedView& v, cv::Point2d p) {
        cv::Vec3d r;
        REQUIRE(v.pixelToRay(p, r));
        return r;
    };
    const auto near = [](const cv::Vec3d& a, const cv::Vec3d& b) {
        return cv::norm(a - b) < 1e-12;
    };
    CHECK(near(rayAt(RectifiedView(RECTIFY_PERSPECTIVE, size, 90), centre), cv::Vec3d(0, 0, 1)));
    // Positive yaw turns to the right (+x), positive pitch up (-y).
    CHECK(near(rayAt(RectifiedView(RECTIFY_PERSPECTIVE, size, 90, 90, 0), centre),
               cv::Vec3d(1, 0, 0)));
    CHECK(near(rayAt(RectifiedView(RECTIFY_PERSPECTIVE, size, 90, 0, 90), centre),
               cv::Vec3d(0, -1, 0)));
    const CameraModel para(MODEL_PARA, 300, cv::Point2d(0, 0));
    const CameraModel fish(MODEL_EQUIANGULAR, 300, cv::Point2d(0, 0));
    CHECK(RectifiedView::referenceRotation(fish) == cv::Matx33d::eye());
    const cv::Matx33d down = RectifiedView::referenceRotation(para);
    CHECK(down == RectifiedView::referenceRotation(fish, RECTIFY_FRAME_AXIS_DOWN));
    for (int frame : {RECTIFY_FRAME_AXIS_DOWN, RECTIFY_FRAME_AXIS_UP}) {
        const cv::Matx33d b = RectifiedView::referenceRotation(para, frame);
        CHECK(cv::determinant(b) == Approx(1.0));
        const RectifiedView v(RECTIFY_PERSPECTIVE, size, 90, 0, 0, b);
        CHECK(near(rayAt(v, centre), cv::Vec3d(1, 0, 0)));  // horizontal, along camera x
        // The lower half of the view looks toward +z (axis down) or -z (axis up).
        const double z = rayAt(v, below)[2];
        CHECK((frame == RECTIFY_FRAME_AXIS_DOWN ? z > 0.1 : z < -0.1));
        // Pitch 90 looks up: along -z for axis down.
        const RectifiedView up(RECTIFY_PERSPECTIVE, size, 90, 0, 90, b);
        CHECK(near(rayAt(up, centre),
                   cv::Vec3d(0, 0, frame == RECTIFY_FRAME_AXIS_DOWN ? -1.0 : 1.0)));
    }
}

TEST_CASE("equirectangular and cylindrical coordinates are longitude and latitude", "[rectify]") {
    const cv::Size size(720, 360);
    const RectifiedView eq(RECTIFY_EQUIRECTANGULAR, size, 360);
    CHECK(eq.focal() == Approx(720 / (2 * CV_PI)));
    cv::Point2d p;
    REQUIRE(eq.rayToPixel(cv::Vec3d(1, 0, 0), p));  // longitude +90 deg
    CHECK(p.x == Approx(359.5 + 180).margin(1e-9));
    CHECK(p.y == Approx(179.5).margin(1e-9));
    REQUIRE(eq.rayToPixel(cv::Vec3d(0, 1, 1), p));  // latitude 45 deg down
    CHECK(p.x == Approx(359.5).margin(1e-9));
    CHECK(p.y == Approx(179.5 + 90).margin(1e-9));
    cv::Vec3d ray;
    CHECK_FALSE(RectifiedView(RECTIFY_EQUIRECTANGULAR, cv::Size(100, 400), 90)
                    .pixelToRay(cv::Point2d(50, 0), ray));  // beyond the pole
    // Cylindrical: points on a line parallel to the view's vertical axis share a column, and
    // rows are the tangent of the elevation.
    const RectifiedView cyl(RECTIFY_CYLINDRICAL, size, 360);
    cv::Point2d a, b;
    REQUIRE(cyl.rayToPixel(cv::Vec3d(2, -3, 1), a));
    REQUIRE(cyl.rayToPixel(cv::Vec3d(2, 5, 1), b));
    CHECK(a.x == Approx(b.x).margin(1e-9));
    CHECK(b.y - a.y == Approx(cyl.focal() * 8 / std::sqrt(5.0)).margin(1e-9));
    CHECK_FALSE(cyl.rayToPixel(cv::Vec3d(0, 1, 0), a));  // the cylinder's axis
}

TEST_CASE("rectification maps send each pixel to the camera pixel of its ray", "[rectify]") {
    const CameraModel cam(MODEL_EQUISOLID, 300, cv::Point2d(320.2, 239.7));
    const RectifiedView view(RECTIFY_CYLINDRICAL, cv::Size(360, 120), 270, 15, -10);
    cv::Mat mx, my;
    computeRectificationMaps(cam, view, mx, my);
    REQUIRE(mx.type() == CV_32FC1);
    REQUIRE(my.size() == view.size());
    for (int v = 0; v < 120; v += 7) {
        for (int u = 0; u < 360; u += 11) {
            cv::Vec3d ray;
            cv::Point2d p;
            REQUIRE(view.pixelToRay(cv::Point2d(u, v), ray));
            REQUIRE(cam.rayToPixel(ray, p));
            CHECK(mx.at<float>(v, u) == Approx(p.x).margin(1e-3));
            CHECK(my.at<float>(v, u) == Approx(p.y).margin(1e-3));
        }
    }
    // The functional form with AUTO reference gives the same maps.
    cv::Mat mx2, my2;
    computeRectificationMaps(cam, RECTIFY_CYLINDRICAL, cv::Size(360, 120), 270, 15, -10, mx2, my2);
    CHECK(cv::norm(mx, mx2, cv::NORM_INF) == 0);
    CHECK(cv::norm(my, my2, cv::NORM_INF) == 0);
}

TEST_CASE("rays outside the model's field of view map to -1", "[rectify]") {
    // An orthographic fisheye sees only the front hemisphere (z >= 0).
    const CameraModel ortho(MODEL_ORTHOGRAPHIC, 200, cv::Point2d(200, 200));
    const RectifiedView view(RECTIFY_EQUIRECTANGULAR, cv::Size(360, 180), 360);
    cv::Mat mx, my;
    computeRectificationMaps(ortho, view, mx, my);
    int outside = 0, wrong = 0;
    for (int v = 0; v < 180; ++v)
        for (int u = 0; u < 360; ++u) {
            cv::Vec3d ray;
            REQUIRE(view.pixelToRay(cv::Point2d(u, v), ray));
            const bool invisible = mx.at<float>(v, u) == -1.f && my.at<float>(v, u) == -1.f;
            outside += invisible;
            wrong += invisible != (ray[2] < 0);
        }
    CHECK(wrong == 0);
    CHECK(outside == 180 * 180);  // longitudes beyond +-90 deg: exactly half
    // remap draws them black.
    cv::Mat white(400, 400, CV_8UC1, cv::Scalar(255)), out;
    rectifyImage(white, ortho, view, out);
    CHECK(out.at<uchar>(90, 5) == 0);
    CHECK(out.at<uchar>(90, 180) == 255);
}

TEST_CASE("a perspective view of a pinhole camera with the same pinhole is the identity",
          "[rectify]") {
    const cv::Size size(320, 240);
    const double f = 250;
    const CameraModel pinhole = CameraModel::perspective(f, cv::Point2d(159.5, 119.5));
    const double fov = 2 * std::atan(160 / f) * 180 / CV_PI;
    const RectifiedView view(RECTIFY_PERSPECTIVE, size, fov);
    CHECK(view.focal() == Approx(f));
    cv::Mat mx, my;
    computeRectificationMaps(pinhole, view, mx, my);
    double worst = 0;
    for (int v = 0; v < size.height; ++v)
        for (int u = 0; u < size.width; ++u)
            worst = std::max(
                worst, std::hypot(double(mx.at<float>(v, u)) - u, double(my.at<float>(v, u)) - v));
    CHECK(worst < 1e-3);
    // The plane normal of a view line: the line v = 119.5 (y = 0) is the plane y = 0.
    const cv::Vec3d n = view.planeNormalOfLine(cv::Vec3d(0, 1, -119.5));
    CHECK(std::abs(n[1]) == Approx(1.0));
}

TEST_CASE("bad rectification arguments are rejected", "[rectify]") {
    const cv::Size s(100, 100);
    CHECK_THROWS_AS(RectifiedView(RECTIFY_PERSPECTIVE, s, 180), cv::Exception);
    CHECK_THROWS_AS(RectifiedView(RECTIFY_PERSPECTIVE, s, 0), cv::Exception);
    CHECK_THROWS_AS(RectifiedView(RECTIFY_CYLINDRICAL, s, 361), cv::Exception);
    CHECK_THROWS_AS(RectifiedView(RECTIFY_EQUIRECTANGULAR, s, NAN), cv::Exception);
    CHECK_THROWS_AS(RectifiedView(RECTIFY_PERSPECTIVE, cv::Size(0, 5), 90), cv::Exception);
    CHECK_THROWS_AS(RectifiedView(RECTIFY_PERSPECTIVE, s, 90, INFINITY, 0), cv::Exception);
    CHECK_THROWS_AS(RectifiedView(RECTIFY_PERSPECTIVE, s, 90, 0, NAN), cv::Exception);
    CHECK_THROWS_AS(RectifiedView(7, s, 90), cv::Exception);
    CHECK_THROWS_AS(
        RectifiedView(RECTIFY_PERSPECTIVE, s, 90, 0, 0, cv::Matx33d(2, 0, 0, 0, 1, 0, 0, 0, 1)),
        cv::Exception);
    CHECK_THROWS_AS(RectifiedView(RECTIFY_CYLINDRICAL, s, 90).cameraMatrix(), cv::Exception);
    CHECK_THROWS_AS(RectifiedView::referenceRotation(CameraModel(), 9), cv::Exception);
}

TEST_CASE("3D lines come out straight in perspective views of rendered images", "[rectify]") {
    const cv::Size size(480, 360);
    const Scene scene = Scene::corridor();
    struct Case {
        CameraModel camera;
        CameraPose pose;
        RectifiedView view;
        const char* what;
    };
    const CameraModel fish(MODEL_EQUIANGULAR, rvlForImage(size, 1.0), cv::Point2d(239.5, 179.5));
    const CameraModel para(MODEL_PARA, rvlForImage(size, 1.0), cv::Point2d(239.5, 179.5));
    const cv::Matx33d up = RectifiedView::referenceRotation(para, RECTIFY_FRAME_AXIS_UP);
    const Case cases[] = {
        {fish, presetPose(scene, VIEW_CORRIDOR), RectifiedView(RECTIFY_PERSPECTIVE, size, 100),
         "equiangular along the corridor, centre view"},
        {fish, presetPose(scene, VIEW_CORRIDOR),
         RectifiedView(RECTIFY_PERSPECTIVE, size, 80, 55, 20), "equiangular, view turned 55 deg"},
        {para, presetPose(scene, VIEW_VERTICAL),
         RectifiedView(RECTIFY_PERSPECTIVE, cv::Size(320, 240), 90, 30, 45, up),
         "para looking up, view 45 deg above the horizon"},
    };
    for (const Case& c : cases) {
        INFO(c.what);
        const StraightnessResult r = measureStraightness(c.camera, size, c.pose, c.view);
        INFO("lines " << r.lines << " worst RMS " << r.worstRms << " median RMS " << r.medianRms
                      << " worst offset " << r.worstOffset);
        CHECK(r.lines >= 6);
        // Measured (noise sigma 2): worst RMS 0.31 / 0.37 / 0.18 px, median 0.10 / 0.12 / 0.10
        // px; edge points within 0.63 / 0.83 / 0.49 px of the true line.
        CHECK(r.worstRms < 0.5);
        CHECK(r.worstOffset < 1.5);
    }
}

TEST_CASE("the same edges are curved in the fisheye image (the check can fail)", "[rectify]") {
    const cv::Size size(480, 360);
    const Scene scene = Scene::corridor();
    const CameraModel fish(MODEL_EQUIANGULAR, rvlForImage(size, 1.0), cv::Point2d(239.5, 179.5));
    const SyntheticImage img =
        renderSyntheticImage(fish, size, scene, presetPose(scene, VIEW_CORRIDOR));
    const vd::EdgeImage edges = vd::detectEdges(img.image, 30, 70, img.fieldOfViewMask);
    std::vector<std::vector<cv::Point2d> > curves;
    for (const SyntheticSegment& s : img.lines)
        curves.push_back(s.imagePolylines.empty() ? std::vector<cv::Point2d>()
                                                  : s.imagePolylines[0]);
    double worst = 0;
    for (size_t i = 0; i < curves.size(); ++i) {
        if (img.lines[i].chordDeviation < 8) continue;
        const auto pts = vd::edgePointsNearCurve(edges, curves, i, 2.0, 6.0);
        if (pts.size() < 40) continue;
        worst = std::max(worst, straightLineRms(pts));
    }
    CHECK(worst > 2.0);
}
