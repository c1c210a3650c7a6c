// SPDX-License-Identifier: Apache-2.0
// The optics of the renders about the principal point (RenderParams): the rim band just inside
// the field-of-view circle and the camera's reflection with its halo, at the documented radii
// and concentric with the principal point; the scene they hide is out of the ground truth.
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <map>

#include "test_support.hpp"

using namespace cv::omnilines;

namespace {

//! Bilinear grey level of an 8-bit image at (x, y).
double bilinear(const cv::Mat& img, cv::Point2d p) {
    const int x = static_cast<int>(std::floor(p.x)), y = static_cast<int>(std::floor(p.y));
    const double fx = p.x - x, fy = p.y - y;
    const auto g = [&](int u, int v) { return static_cast<double>(img.at<uchar>(v, u)); };
    return (1 - fy) * ((1 - fx) * g(x, y) + fx * g(x + 1, y)) +
           fy * ((1 - fx) * g(x, y + 1) + fx * g(x + 1, y + 1));
}

/** The radius in [r0, r1] where the profile along direction @p theta from @p centre crosses
    @p level (first crossing, linear interpolation between samples 0.02 px apart); NaN if none. */
double crossing(const cv::Mat& img, cv::Point2d centre, double theta, double r0, double r1,
                double level) {
    const cv::Point2d d(std::cos(theta), std::sin(theta));
    double prev = bilinear(img, centre + r0 * d);
    for (double r = r0 + 0.02; r <= r1; r += 0.02) {
        const double g = bilinear(img, centre + r * d);
        if ((prev - level) * (g - level) <= 0 && prev != g)
            return r - 0.02 + 0.02 * (level - prev) / (g - prev);
        prev = g;
    }
    return std::numeric_limits<double>::quiet_NaN();
}

}  // namespace

TEST_CASE("the field-of-view radius of a render", "[synthetic_scene]") {
    const cv::Point2d pp(320, 240);
    RenderParams p;
    p.maxElevationDegrees = 105;
    CHECK(renderFieldOfViewRadius(CameraModel(MODEL_EQUIANGULAR, 300, pp), p) ==
          Approx(300 * 105.0 / 90));
    CHECK(renderFieldOfViewRadius(CameraModel(MODEL_PARA, 300, pp), p) ==
          Approx(300 * std::tan(52.5 * CV_PI / 180)));
    p.imageCircleRadius = 200;
    CHECK(renderFieldOfViewRadius(CameraModel(MODEL_EQUIANGULAR, 300, pp), p) == 200);
    p = RenderParams();
    CHECK(renderFieldOfViewRadius(CameraModel(MODEL_ORTHOGRAPHIC, 300, pp), p) == Approx(300));
    CHECK(std::isinf(renderFieldOfViewRadius(CameraModel(MODEL_PARA, 300, pp), p)));
    // A rim band needs a bounded field of view.
    p.rimBand = true;
    const Scene scene = Scene::corridor();
    CHECK_THROWS_AS(
        renderSyntheticImage(CameraModel(MODEL_PARA, 100, cv::Point2d(80, 60)), cv::Size(160, 120),
                             scene, CameraPose::alongCorridor(scene), p),
        cv::Exception);
    p.rimBandWidth = 0;
    p.maxElevationDegrees = 100;
    CHECK_THROWS_AS(
        renderSyntheticImage(CameraModel(MODEL_PARA, 100, cv::Point2d(80, 60)), cv::Size(160, 120),
                             scene, CameraPose::alongCorridor(scene), p),
        cv::Exception);
}

TEST_CASE("the rim band and the reflection are concentric with the principal point",
          "[synthetic_scene]") {
    // A box of one grey level (128): the only edges are those of the optics.
    const Scene flat =
        Scene::box(cv::Point3d(-1, 0, 0), cv::Point3d(1, 6, 2.5), {128, 128, 128, 128, 128, 128});
    const cv::Size size(640, 480);
    const cv::Point2d pp(320.3, 239.6);
    const CameraModel cam(MODEL_PARA, 160, pp);
    RenderParams p;
    p.noiseSigma = 0;
    p.maxElevationDegrees = 105;
    p.rimBand = true;
    p.reflection = true;
    const double R = renderFieldOfViewRadius(cam, p);
    REQUIRE(R == Approx(160 * std::tan(52.5 * CV_PI / 180)));  // 208.5 px, inside the image
    // The documented radii (RenderParams): band over [0.96 R, R], faded in over its inner half;
    // disc 0.15 r_vl = 24 px; halo out to 1.4 x 24, its outer half fading.
    const double rimInner = 0.96 * R, rimFull = rimInner + 0.02 * R;
    const double rimMid = 0.5 * (rimInner + rimFull);
    const double disc = 24, haloFade = 1.2 * disc, haloOuter = 1.4 * disc;
    const double haloMid = 0.5 * (haloFade + haloOuter);
    const SyntheticImage img =
        renderSyntheticImage(cam, size, flat, CameraPose::vertical(flat, 0.5, 1.2), p);

    double worst = 0;
    for (int k = 0; k < 72; ++k) {
        const double theta = 2 * CV_PI * k / 72;
        INFO("azimuth " << k * 5 << " deg");
        // Each edge is a point-symmetric ramp, so the mid level is crossed at its middle.
        const double rd = crossing(img.image, pp, theta, disc - 4, disc + 4, 0.5 * (30 + 190));
        const double rh =
            crossing(img.image, pp, theta, haloFade - 1, haloOuter + 1, 0.5 * (190 + 128));
        const double rr =
            crossing(img.image, pp, theta, rimInner - 3, rimFull + 2, 0.5 * (128 + 235));
        REQUIRE(std::isfinite(rd));
        REQUIRE(std::isfinite(rh));
        REQUIRE(std::isfinite(rr));
        worst =
            std::max({worst, std::abs(rd - disc), std::abs(rh - haloMid), std::abs(rr - rimMid)});
        // The flat parts.
        const cv::Point2d d(std::cos(theta), std::sin(theta));
        CHECK(std::abs(bilinear(img.image, pp + (disc - 2.5) * d) - 30) <= 1);
        CHECK(std::abs(bilinear(img.image, pp + (disc + 2.5) * d) - 190) <= 1);
        CHECK(std::abs(bilinear(img.image, pp + (haloOuter + 1.5) * d) - 128) <= 1);
        CHECK(std::abs(bilinear(img.image, pp + (rimInner - 1.5) * d) - 128) <= 1);
        CHECK(std::abs(bilinear(img.image, pp + (rimFull + 1.5) * d) - 235) <= 1);
    }
    CHECK(worst < 0.3);  // measured 0.06 px
    WARN("largest distance of the optics' edges from their documented radii: " << worst << " px");

    // The scene mask hides what the optics hide: weight >= 0.9, where the smoothstep fades
    // 3 x^2 - 2 x^3 have reached 0.9 (x = 0.8042), inside the halo and toward the rim.
    const double x90 = 0.80420;
    const double haloHidden = haloOuter - x90 * (haloOuter - haloFade);
    const double rimHidden = rimInner + x90 * (rimFull - rimInner);
    int wrong = 0;
    for (int v = 0; v < size.height; ++v)
        for (int u = 0; u < size.width; ++u) {
            const double r = cv::norm(cv::Point2d(u, v) - pp);
            const bool shown = img.sceneMask.at<uchar>(v, u) != 0;
            if (r < haloHidden - 0.01 || r > rimHidden + 0.01) wrong += shown;
            if (r > haloHidden + 0.01 && r < rimHidden - 0.01) wrong += !shown;
        }
    CHECK(wrong == 0);
    // The ground truth names the optics' circles with their radii.
    std::map<std::string, double> radius;
    for (const SyntheticDistractor& d : img.distractors) {
        CHECK(d.face == -1);
        CHECK(d.imageLength == Approx(2 * CV_PI * d.radius).epsilon(0.01));  // whole circles
        radius[d.label] = d.radius;
    }
    CHECK(radius.size() == 4u);
    CHECK(radius["reflection"] == Approx(disc).margin(1e-9));
    CHECK(radius["halo"] == Approx(haloMid).margin(1e-9));
    CHECK(radius["rim"] == Approx(rimMid).margin(1e-9));
    CHECK(radius["fov"] == Approx(R).margin(1e-9));

    // On the corridor, no ground-truth line is visible where the optics hide the scene.
    const Scene corridor = Scene::corridor();
    const SyntheticImage c =
        renderSyntheticImage(cam, size, corridor, presetPose(corridor, VIEW_VERTICAL), p);
    int points = 0, hidden = 0;
    for (const SyntheticSegment& l : c.lines)
        for (const auto& poly : l.imagePolylines)
            for (const cv::Point2d& q : poly) {
                ++points;
                const double r = cv::norm(q - pp);
                hidden += r < haloHidden - 1e-6 || r > rimHidden + 1e-6;
            }
    CHECK(points > 1000);
    CHECK(hidden == 0);
    // Without the optics the same lines reach into those zones.
    RenderParams plain = p;
    plain.rimBand = plain.reflection = false;
    const SyntheticImage d =
        renderSyntheticImage(cam, size, corridor, presetPose(corridor, VIEW_VERTICAL), plain);
    int inZones = 0;
    for (const SyntheticSegment& l : d.lines)
        for (const auto& poly : l.imagePolylines)
            for (const cv::Point2d& q : poly) {
                const double r = cv::norm(q - pp);
                inZones += r < haloHidden - 1 || r > rimHidden + 1;
            }
    CHECK(inZones > 100);
    CHECK(cv::countNonZero(d.sceneMask != d.fieldOfViewMask) == 0);
}
