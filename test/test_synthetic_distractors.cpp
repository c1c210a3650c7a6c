// SPDX-License-Identifier: Apache-2.0
// Curved distractors of the synthetic scenes (Scene::addCurvedDistractors): seeding, placement,
// the straight lines they cut, their outlines in the ground truth against the rendered edges;
// the noise sigma on a flat scene; seeded renders of the harder scenes.
#include <catch2/catch.hpp>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "synthetic_truth_distance.hpp"
#include "test_support.hpp"

using namespace cv::omnilines;

namespace {

//! Axis-aligned half extents of an ellipse's bounding box.
cv::Point2d halfExtents(const SceneEllipse& e) {
    const double c = std::cos(e.angleDegrees * CV_PI / 180),
                 s = std::sin(e.angleDegrees * CV_PI / 180);
    const double ra = e.semiAxes.width, rb = e.semiAxes.height;
    return cv::Point2d(std::sqrt(ra * ra * c * c + rb * rb * s * s),
                       std::sqrt(ra * ra * s * s + rb * rb * c * c));
}

Scene corridorWithDistractors(uint64 seed, double density = 0.5) {
    Scene s = Scene::corridor();
    CurvedDistractorParams p;
    p.density = density;
    p.seed = seed;
    s.addCurvedDistractors(p);
    return s;
}

RenderParams noiseFree(int supersampling) {
    RenderParams p;
    p.noiseSigma = 0;
    p.supersampling = supersampling;
    return p;
}

}  // namespace

TEST_CASE("curved distractors are seeded, sized, contrasted and inside their faces",
          "[synthetic_scene]") {
    const Scene plain = Scene::corridor();
    for (const SceneFace& f : plain.faces()) {  // off by default
        CHECK(f.ellipses.empty());
        CHECK(f.cables.empty());
    }
    const Scene a = corridorWithDistractors(5), b = corridorWithDistractors(5);
    const Scene c = corridorWithDistractors(6);
    const CurvedDistractorParams p;
    int shapes = 0, cables = 0, differ = 0;
    double area = 0;
    for (size_t fi = 0; fi < 6; ++fi) {
        const SceneFace& f = a.faces()[fi];
        area += f.extent.area();
        REQUIRE(f.ellipses.size() == b.faces()[fi].ellipses.size());
        REQUIRE(f.cables.size() == b.faces()[fi].cables.size());
        shapes += static_cast<int>(f.ellipses.size() + f.cables.size());
        cables += static_cast<int>(f.cables.size());
        differ += f.ellipses.size() != c.faces()[fi].ellipses.size();
        for (size_t i = 0; i < f.ellipses.size(); ++i) {
            const SceneEllipse& e = f.ellipses[i];
            CHECK(e.center == b.faces()[fi].ellipses[i].center);
            CHECK(e.intensity == b.faces()[fi].ellipses[i].intensity);
            if (i < c.faces()[fi].ellipses.size())
                differ += e.center != c.faces()[fi].ellipses[i].center;
            // Inside the face, 1 cm from its edges.
            const cv::Point2d h = halfExtents(e);
            CHECK(e.center.x - h.x >= f.extent.x + 0.01 - 1e-9);
            CHECK(e.center.x + h.x <= f.extent.x + f.extent.width - 0.01 + 1e-9);
            CHECK(e.center.y - h.y >= f.extent.y + 0.01 - 1e-9);
            CHECK(e.center.y + h.y <= f.extent.y + f.extent.height - 0.01 + 1e-9);
            // Sizes and contrasts in the documented ranges.
            CHECK(e.semiAxes.width <= p.maxRadius + 1e-12);
            CHECK(e.semiAxes.height <= e.semiAxes.width + 1e-12);
            if (e.label == "circle") CHECK(e.semiAxes.width == e.semiAxes.height);
            const double contrast = std::abs(e.intensity - plain.faces()[fi].intensityAt(e.center));
            CHECK(contrast >= p.minContrast - 1e-9);
            CHECK(contrast <= p.maxContrast + 1e-9);
        }
        for (const SceneCable& k : f.cables) {
            const double t0 = k.along == 0 ? f.extent.x : f.extent.y;
            const double t1 = t0 + (k.along == 0 ? f.extent.width : f.extent.height);
            CHECK(k.start - k.halfWidth >= t0 + 0.005);
            CHECK(k.end + k.halfWidth <= t1 - 0.005);
            CHECK(k.halfWidth >= p.minCableHalfWidth - 1e-12);
            CHECK(k.halfWidth <= p.maxCableHalfWidth + 1e-12);
            CHECK((f.axis == 2 ? k.amplitude > 0 : k.sag > 0));
        }
    }
    // floor(density A + u) shapes per face, less the few that do not fit.
    CHECK(shapes <= p.density * area + 6);
    CHECK(shapes >= 0.9 * p.density * area - 6);
    CHECK(cables >= 0.05 * shapes);  // cableShare 0.12
    CHECK(cables <= 0.22 * shapes);
    CHECK(differ > 0);
    CurvedDistractorParams bad;
    bad.minRadius = 0;
    Scene s = Scene::corridor();
    CHECK_THROWS_AS(s.addCurvedDistractors(bad), cv::Exception);
    bad = CurvedDistractorParams();
    bad.density = -1;
    CHECK_THROWS_AS(s.addCurvedDistractors(bad), cv::Exception);
    CHECK_THROWS_AS(Scene().addCurvedDistractors(CurvedDistractorParams()), cv::Exception);
}

TEST_CASE("distractors cut the straight lines they cover, exactly where they cross",
          "[synthetic_scene]") {
    // A circle of radius 0.2 over the tile edge x = 0 of a checkerboard floor (cells 0.5 m):
    // that edge, one line y in [0, 5], becomes y in [0, 2.05] and [2.45, 5].
    Scene s =
        Scene::box(cv::Point3d(-1, 0, 0), cv::Point3d(1, 5, 2.5), {10, 40, 70, 100, 130, 160});
    SceneFace& floor = s.faces()[4];
    floor.tileSize = cv::Size2d(0.5, 0.5);
    floor.tileOrigin = cv::Point2d(-1, 0);
    floor.tileIntensity = 190;
    SceneEllipse e;
    e.center = cv::Point2d(0, 2.25);
    e.semiAxes = cv::Size2d(0.2, 0.2);
    e.intensity = 60;
    floor.ellipses.push_back(e);
    std::vector<std::pair<double, double> > pieces;
    for (const SceneSegment& seg : s.boundarySegments())
        if (seg.label == "tile" && std::abs(seg.p0.x) < 1e-12 && std::abs(seg.p1.x) < 1e-12)
            pieces.push_back({std::min(seg.p0.y, seg.p1.y), std::max(seg.p0.y, seg.p1.y)});
    std::sort(pieces.begin(), pieces.end());
    REQUIRE(pieces.size() == 2u);
    CHECK(pieces[0].first == Approx(0).margin(1e-12));
    CHECK(pieces[0].second == Approx(2.05).margin(1e-9));
    CHECK(pieces[1].first == Approx(2.45).margin(1e-9));
    CHECK(pieces[1].second == Approx(5).margin(1e-12));

    // A cable hanging across the top edge z = 1.2 of a wall band: that edge is cut twice, and
    // each cut ends on the cable's outline (just inside: cable on both sides; just outside: the
    // band below and the wall above).
    Scene w =
        Scene::box(cv::Point3d(-1, 0, 0), cv::Point3d(1, 5, 2.5), {150, 40, 70, 100, 130, 160});
    w.faces()[0].patches.push_back(ScenePatch(cv::Rect2d(0, 1.0, 5, 0.2), 200, "band"));
    SceneCable k;
    k.along = 0;
    k.start = 1;
    k.end = 4;
    k.base = 1.5;
    k.sag = 0.4;
    k.halfWidth = 0.02;
    k.intensity = 20;
    w.faces()[0].cables.push_back(k);
    std::vector<double> ends;
    for (const SceneSegment& seg : w.boundarySegments())
        if (seg.label == "band" && std::abs(seg.p0.z - 1.2) < 1e-12) {
            ends.push_back(std::min(seg.p0.y, seg.p1.y));
            ends.push_back(std::max(seg.p0.y, seg.p1.y));
        }
    std::sort(ends.begin(), ends.end());
    REQUIRE(ends.size() == 6u);  // three pieces
    CHECK(ends.front() == Approx(0).margin(1e-12));
    CHECK(ends.back() == Approx(5).margin(1e-12));
    const SceneFace& wall = w.faces()[0];
    for (size_t i = 1; i + 1 < ends.size(); i += 2) {
        // The gap (ends[i], ends[i + 1]) is under the cable.
        for (double y : {ends[i] + 1e-6, ends[i + 1] - 1e-6}) {
            CHECK(wall.intensityAt(cv::Point2d(y, 1.2 + 1e-8)) == 20);
            CHECK(wall.intensityAt(cv::Point2d(y, 1.2 - 1e-8)) == 20);
        }
        for (double y : {ends[i] - 1e-6, ends[i + 1] + 1e-6}) {
            CHECK(wall.intensityAt(cv::Point2d(y, 1.2 + 1e-8)) == 150);
            CHECK(wall.intensityAt(cv::Point2d(y, 1.2 - 1e-8)) == 200);
        }
    }
    // Invalid shapes are rejected by the renderer and by boundarySegments.
    w.faces()[0].cables[0].end = 0.5;
    CHECK_THROWS_AS(w.boundarySegments(), cv::Exception);
}

TEST_CASE("distractor outlines in the ground truth are where the render has edges",
          "[synthetic_scene]") {
    const cv::Size size(480, 360);
    const Scene scene = corridorWithDistractors(3);
    for (int view : {VIEW_CORRIDOR, VIEW_VERTICAL}) {
        INFO("view " << view);
        const CameraModel cam(MODEL_EQUIANGULAR, rvlForImage(size, 0.6), cv::Point2d(240.3, 179.6));
        const SyntheticImage img =
            renderSyntheticImage(cam, size, scene, presetPose(scene, view), noiseFree(2));
        int painted = 0;
        for (const SyntheticDistractor& d : img.distractors)
            painted += d.label == "circle" || d.label == "ellipse" || d.label == "cable";
        CHECK(painted >= 20);
        omnilines_test::TruthDistance lines(size), outlines(size);
        lines.addLines(img);
        outlines.addDistractors(img);
        cv::Mat edges, interior;
        cv::Canny(img.image, edges, 20, 40);
        cv::erode(img.fieldOfViewMask, interior, cv::Mat(), cv::Point(-1, -1), 3);
        // Every edge pixel is on a line or on a distractor outline...
        int total = 0, onTruth = 0, onOutlineOnly = 0;
        for (int v = 2; v < size.height - 2; ++v)
            for (int u = 2; u < size.width - 2; ++u) {
                if (!edges.at<uchar>(v, u) || !interior.at<uchar>(v, u)) continue;
                ++total;
                const cv::Point2d q(u, v);
                const bool onLine = lines(q) <= 1.0, onOutline = outlines(q) <= 1.0;
                onTruth += onLine || onOutline;
                onOutlineOnly += onOutline && !onLine;
            }
        CHECK(onTruth >= 0.95 * total);
        CHECK(onOutlineOnly > 300);
        // ...and the outlines away from the lines have an edge pixel next to them.
        cv::Mat near;
        cv::dilate(edges, near, cv::getStructuringElement(cv::MORPH_RECT, cv::Size(5, 5)));
        int checked = 0, matched = 0;
        for (const SyntheticDistractor& d : img.distractors)
            for (const auto& poly : d.imagePolylines)
                for (size_t i = 0; i < poly.size(); i += 4) {
                    const int u = cvRound(poly[i].x), v = cvRound(poly[i].y);
                    if (u < 3 || v < 3 || u >= size.width - 3 || v >= size.height - 3) continue;
                    if (!interior.at<uchar>(v, u) || lines(poly[i]) < 3) continue;
                    ++checked;
                    matched += near.at<uchar>(v, u) != 0;
                }
        CHECK(checked > 300);
        CHECK(matched >= 0.85 * checked);
        WARN("view " << view << ": " << 100.0 * onTruth / total
                     << " % of the edge pixels on a line or an outline, "
                     << 100.0 * matched / checked << " % of the outline points next to an edge");
    }
}

TEST_CASE("the inside of a distractor has its grey level in the render", "[synthetic_scene]") {
    const cv::Size size(480, 360);
    const Scene scene = corridorWithDistractors(11);
    const CameraModel cam(MODEL_STEREOGRAPHIC, rvlForImage(size, 0.6), cv::Point2d(240, 180));
    const CameraPose pose = presetPose(scene, VIEW_CORRIDOR);
    const SyntheticImage img = renderSyntheticImage(cam, size, scene, pose, noiseFree(4));
    int tested = 0;
    for (const SyntheticDistractor& d : img.distractors) {
        if (d.face < 0 || d.label == "cable" || d.imageLength < 60) continue;
        const SceneFace& f = scene.faces()[d.face];
        const SceneEllipse& e = f.ellipses[d.index];
        if (f.intensityAt(e.center) != e.intensity) continue;  // covered by a later shape
        int ia = f.axis == 0 ? 1 : 0, ib = f.axis == 2 ? 1 : 2;
        cv::Vec3d X;
        X[f.axis] = f.offset;
        X[ia] = e.center.x;
        X[ib] = e.center.y;
        cv::Point2d px;
        if (!cam.rayToPixel(pose.toCamera(X), px)) continue;
        const int u = cvRound(px.x), v = cvRound(px.y);
        if (u < 1 || v < 1 || u >= size.width - 1 || v >= size.height - 1) continue;
        ++tested;
        CHECK(std::abs(img.image.at<uchar>(v, u) - e.intensity) <= 1.0);
    }
    CHECK(tested >= 3);
}

TEST_CASE("the noise has the requested sigma on a flat scene", "[synthetic_scene]") {
    // Six faces of one grey level: no edge anywhere, every pixel of the field of view is 128.
    const Scene flat =
        Scene::box(cv::Point3d(-1, 0, 0), cv::Point3d(1, 6, 2.5), {128, 128, 128, 128, 128, 128});
    const cv::Size size(320, 240);
    const CameraModel cam(MODEL_EQUIANGULAR, 140, cv::Point2d(160.5, 119.5));
    const CameraPose pose = CameraPose::alongCorridor(flat);
    RenderParams p = noiseFree(2);
    SyntheticImage img = renderSyntheticImage(cam, size, flat, pose, p);
    const int inside = cv::countNonZero(img.fieldOfViewMask);
    REQUIRE(inside > 30000);
    CHECK(cv::countNonZero((img.image != 128) & img.fieldOfViewMask) == 0);
    for (double sigma : {2.0, 4.0}) {
        p.noiseSigma = sigma;
        p.noiseSeed = 9;
        img = renderSyntheticImage(cam, size, flat, pose, p);
        cv::Scalar mean, stddev;
        cv::meanStdDev(img.image, mean, stddev, img.fieldOfViewMask);
        // Rounding to 8 bits adds 1/12 to the variance.
        CHECK(stddev[0] == Approx(std::sqrt(sigma * sigma + 1.0 / 12)).epsilon(0.02));
        CHECK(std::abs(mean[0] - 128) < 0.05);
    }
}

TEST_CASE("renders of the harder scenes are seeded and thread-independent", "[synthetic_scene]") {
    const cv::Size size(320, 240);
    const CameraModel cam(MODEL_PARA, 100, cv::Point2d(160.25, 119.75));
    RenderParams p;
    p.noiseSigma = 4;
    p.noiseSeed = 21;
    p.maxElevationDegrees = 100;
    p.rimBand = true;
    p.reflection = true;
    p.adaptive = true;
    const Scene scene = corridorWithDistractors(8);
    const CameraPose pose = presetPose(scene, VIEW_VERTICAL);
    const SyntheticImage a = renderSyntheticImage(cam, size, scene, pose, p);
    const SyntheticImage b = renderSyntheticImage(cam, size, corridorWithDistractors(8), pose, p);
    CHECK(cv::countNonZero(a.image != b.image) == 0);
    CHECK(cv::countNonZero(a.sceneMask != b.sceneMask) == 0);
    REQUIRE(a.lines.size() == b.lines.size());
    REQUIRE(a.distractors.size() == b.distractors.size());
    for (size_t i = 0; i < a.distractors.size(); ++i) {
        CHECK(a.distractors[i].label == b.distractors[i].label);
        CHECK(a.distractors[i].imageLength == b.distractors[i].imageLength);
    }
    const int threads = cv::getNumThreads();
    cv::setNumThreads(1);
    const SyntheticImage single = renderSyntheticImage(cam, size, scene, pose, p);
    cv::setNumThreads(threads);
    CHECK(cv::countNonZero(a.image != single.image) == 0);
    REQUIRE(single.distractors.size() == a.distractors.size());
    // Another distractor seed: another image and other outlines.
    const SyntheticImage c = renderSyntheticImage(cam, size, corridorWithDistractors(9), pose, p);
    CHECK(cv::countNonZero(a.image != c.image) > 1000);
    // The truth file keeps the optics settings and the distractors (without polylines).
    cv::FileStorage out(".yaml", cv::FileStorage::WRITE | cv::FileStorage::MEMORY);
    writeSyntheticTruth(out, a);
    cv::FileStorage in(out.releaseAndGetString(), cv::FileStorage::READ | cv::FileStorage::MEMORY);
    const SyntheticImage r = readSyntheticTruth(in.root());
    CHECK(r.params.rimBand);
    CHECK(r.params.reflection);
    CHECK(r.params.rimBandWidth == p.rimBandWidth);
    CHECK(r.params.reflectionRadius == p.reflectionRadius);
    CHECK(r.params.haloIntensity == p.haloIntensity);
    REQUIRE(r.distractors.size() == a.distractors.size());
    for (size_t i = 0; i < a.distractors.size(); ++i) {
        CHECK(r.distractors[i].label == a.distractors[i].label);
        CHECK(r.distractors[i].face == a.distractors[i].face);
        CHECK(r.distractors[i].index == a.distractors[i].index);
        CHECK(r.distractors[i].radius == a.distractors[i].radius);
        CHECK(r.distractors[i].imageLength == a.distractors[i].imageLength);
    }
}
