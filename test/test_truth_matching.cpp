// SPDX-License-Identifier: Apache-2.0
// evaluateLineImages, the rule of the detector benchmarks: the truth's own lines give 100 %
// precision and recall, a distractor's or an optics edge gives 0 % precision, and the normal and
// pixel tolerances decide.
#include <catch2/catch.hpp>
#include <cmath>

#include "test_support.hpp"

using namespace cv::omnilines;

namespace {

struct Reported {
    std::vector<cv::Vec3d> normals;
    std::vector<std::vector<cv::Point2f> > inliers;
    void add(const cv::Vec3d& n, const std::vector<std::vector<cv::Point2d> >& polylines) {
        std::vector<cv::Point2f> pts;
        for (const auto& poly : polylines)
            for (const cv::Point2d& q : poly) pts.push_back(cv::Point2f(q));
        normals.push_back(n);
        inliers.push_back(pts);
    }
};

//! @p n turned by @p degrees about an axis perpendicular to it.
cv::Vec3d tilted(const cv::Vec3d& n, double degrees) {
    cv::Vec3d axis = n.cross(cv::Vec3d(0, 0, 1));
    if (cv::norm(axis) < 1e-6) axis = n.cross(cv::Vec3d(1, 0, 0));
    axis /= cv::norm(axis);
    const double a = degrees * CV_PI / 180;
    return std::cos(a) * n + std::sin(a) * axis.cross(n);  // Rodrigues, axis _|_ n
}

//! The normal of the plane through the viewpoint and the rays of two pixels.
cv::Vec3d planeThrough(const CameraModel& cam, cv::Point2d a, cv::Point2d b) {
    cv::Vec3d ra, rb;
    REQUIRE(cam.pixelToRay(a, ra));
    REQUIRE(cam.pixelToRay(b, rb));
    const cv::Vec3d n = ra.cross(rb);
    return n / cv::norm(n);
}

}  // namespace

TEST_CASE("the truth matcher: 100 % on the truth's own lines, 0 % on distractor edges",
          "[synthetic_scene]") {
    const cv::Size size(640, 480);
    Scene scene = Scene::corridor();
    CurvedDistractorParams dp;
    dp.seed = 4;
    scene.addCurvedDistractors(dp);
    const CameraModel cam(MODEL_HYPER, rvlForImage(size, 0.6), cv::Point2d(320.5, 239.5), 300);
    RenderParams p;
    p.noiseSigma = 0;
    p.adaptive = true;
    p.maxElevationDegrees = 105;
    p.rimBand = true;
    p.reflection = true;
    const SyntheticImage img =
        renderSyntheticImage(cam, size, scene, presetPose(scene, VIEW_VERTICAL), p);

    // Every truth line reported as itself.
    Reported own;
    for (const SyntheticSegment& l : img.lines) own.add(l.normal, l.imagePolylines);
    const TruthEvaluation e = evaluateLineImages(img, own.normals, own.inliers);
    REQUIRE(e.matches.size() == img.lines.size());
    CHECK(e.truePositives == static_cast<int>(img.lines.size()));
    CHECK(e.precision() == 1.0);
    REQUIRE(e.expectedLines.size() >= 5);
    CHECK(e.recall() == 1.0);
    for (size_t i = 0; i < e.matches.size(); ++i) {
        REQUIRE(e.matches[i].line >= 0);
        // Matched to itself or to a line of the same plane.
        CHECK(std::abs(img.lines[e.matches[i].line].normal.dot(img.lines[i].normal)) >
              std::cos(0.25 * CV_PI / 180));
        CHECK(e.matches[i].normalErrorDegrees < 0.25);
        CHECK(e.matches[i].distractor == -1);
    }
    // The same pixels with a normal 3 deg off are no longer the image of that line; 1 deg is.
    const std::vector<int> expected = e.expectedLines;
    Reported off, close;
    for (int l : expected) {
        off.add(tilted(img.lines[l].normal, 3.0), img.lines[l].imagePolylines);
        close.add(tilted(img.lines[l].normal, 1.0), img.lines[l].imagePolylines);
    }
    const TruthEvaluation eo = evaluateLineImages(img, off.normals, off.inliers);
    CHECK(eo.truePositives == 0);
    CHECK(eo.recall() == 0.0);
    const TruthEvaluation ec = evaluateLineImages(img, close.normals, close.inliers);
    CHECK(ec.truePositives == static_cast<int>(expected.size()));
    CHECK(ec.recall() == 1.0);
    for (const LineImageMatch& m : ec.matches)
        CHECK(m.normalErrorDegrees == Approx(1.0).epsilon(1e-6));

    // A distractor's outline, reported with the plane through two of its rays: 0 % precision,
    // attributed to that distractor; likewise the inner edge of the rim band.
    int painted = -1, rim = -1;
    for (size_t d = 0; d < img.distractors.size(); ++d) {
        const SyntheticDistractor& x = img.distractors[d];
        if (x.label == "rim") rim = static_cast<int>(d);
        if ((x.label == "circle" || x.label == "ellipse") &&
            (painted < 0 || x.imageLength > img.distractors[painted].imageLength))
            painted = static_cast<int>(d);
    }
    REQUIRE(painted >= 0);
    REQUIRE(rim >= 0);
    REQUIRE(img.distractors[painted].imageLength > 60);
    for (int d : {painted, rim}) {
        INFO(img.distractors[d].label);
        const auto& polys = img.distractors[d].imagePolylines;
        const auto& longest = *std::max_element(
            polys.begin(), polys.end(),
            [](const std::vector<cv::Point2d>& a, const std::vector<cv::Point2d>& b) {
                return a.size() < b.size();
            });
        Reported r;
        r.add(planeThrough(cam, longest.front(), longest[longest.size() / 2]), {longest});
        const TruthEvaluation ed = evaluateLineImages(img, r.normals, r.inliers);
        CHECK(ed.truePositives == 0);
        CHECK(ed.precision() == 0.0);
        REQUIRE(ed.matches.size() == 1u);
        CHECK(ed.matches[0].line == -1);
        CHECK(ed.matches[0].distractor == d);
    }

    // A line whose pixels are moved 3 px off the truth is no match (1.5 px tolerance).
    Reported shifted;
    const SyntheticSegment& l0 = img.lines[expected.front()];
    std::vector<std::vector<cv::Point2d> > moved = l0.imagePolylines;
    for (auto& poly : moved)
        for (size_t i = 0; i < poly.size(); ++i) {
            const cv::Point2d t = poly[std::min(i + 1, poly.size() - 1)] - poly[i > 0 ? i - 1 : 0];
            poly[i] += 3.0 * cv::Point2d(-t.y, t.x) / cv::norm(t);
        }
    shifted.add(l0.normal, moved);
    CHECK(evaluateLineImages(img, shifted.normals, shifted.inliers).truePositives == 0);

    // Nothing reported: precision undefined, recall 0.
    const TruthEvaluation none = evaluateLineImages(img, {}, {});
    CHECK(std::isnan(none.precision()));
    CHECK(none.recall() == 0.0);
    // Bad input.
    CHECK_THROWS_AS(evaluateLineImages(img, own.normals, {}), cv::Exception);
    SyntheticImage fromFile = img;
    fromFile.sceneMask.release();
    CHECK_THROWS_AS(evaluateLineImages(fromFile, own.normals, own.inliers), cv::Exception);
}
