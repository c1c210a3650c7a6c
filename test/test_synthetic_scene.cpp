// SPDX-License-Identifier: Apache-2.0
// Rendered synthetic images and their ground truth: the scene's boundary lines, the normals,
// the image lengths, the Canny edges of the renders against the true curves, seeding, the
// field of view, and the truth file round trip.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <map>
#include <opencv2/imgproc.hpp>

#include "simulation/synthetic_scene_internal.hpp"
#include "synthetic_truth_distance.hpp"
#include "test_support.hpp"

using namespace cv::omnilines;

namespace {

const cv::Size kSize(320, 240);

//! Every model at a few r_vl for a 320 x 240 image (0.45, 0.7, 0.95 of the half-diagonal).
std::vector<CameraModel> smallZoo() {
    const cv::Point2d pp(160.3, 119.6);
    std::vector<CameraModel> zoo{CameraModel::perspective(140, pp)};
    for (int type = 1; type < CAMERA_MODEL_COUNT; ++type) {
        for (double fraction : {0.45, 0.7, 0.95}) {
            const double rvl = rvlForImage(kSize, fraction);
            if (type == MODEL_HYPER) {
                for (double f : {0.5 * rvl, 2.0 * rvl}) zoo.emplace_back(type, rvl, pp, f);
            } else {
                zoo.emplace_back(type, rvl, pp);
            }
        }
    }
    return zoo;
}

//! Noise-free, adaptive supersampling (the same image up to sub-pixel details, see the test
//! "adaptive supersampling matches full supersampling"), to keep the tests fast.
RenderParams cleanParams() {
    RenderParams p;
    p.noiseSigma = 0;
    p.adaptive = true;
    return p;
}

}  // namespace

TEST_CASE("boundary lines of painted boxes are exact", "[synthetic_scene]") {
    const cv::Point3d lo(-1, 0, 0), hi(1, 5, 2.5);
    // Six different grey levels: the twelve box edges, nothing else.
    Scene s = Scene::box(lo, hi, {10, 40, 70, 100, 130, 160});
    std::vector<SceneSegment> b = s.boundarySegments();
    REQUIRE(b.size() == 12u);
    for (const SceneSegment& seg : b) CHECK(seg.label == "corner");
    // The floor (face 4) and the ceiling (face 5) equal to the walls x = min: two edges vanish.
    s = Scene::box(lo, hi, {10, 40, 70, 100, 10, 10});
    CHECK(s.boundarySegments().size() == 10u);
    // A door on the wall x = min, standing on the floor, of another grey level: its three free
    // edges, and the floor edge of that wall split into three pieces (10 = wall = floor).
    s.faces()[0].patches.push_back(ScenePatch(cv::Rect2d(1, 0, 1, 2), 200, "door"));
    b = s.boundarySegments();
    int doors = 0, corners = 0;
    for (const SceneSegment& seg : b) (seg.label == "door" ? doors : corners)++;
    CHECK(doors == 3);
    CHECK(corners == 11);  // 10 box edges, one of them (x = min, z = 0) now the door bottom
    // A 4 x 10 checkerboard floor: 3 + 9 interior lines running the full face.
    s = Scene::box(lo, hi, {10, 40, 70, 100, 130, 160});
    s.faces()[4].tileSize = cv::Size2d(0.5, 0.5);
    s.faces()[4].tileOrigin = cv::Point2d(-1, 0);
    s.faces()[4].tileIntensity = 190;
    int tiles = 0;
    for (const SceneSegment& seg : s.boundarySegments()) {
        if (seg.label != "tile") continue;
        ++tiles;
        const double len = cv::norm(seg.p1 - seg.p0);
        CHECK((std::abs(len - 2.0) < 1e-12 || std::abs(len - 5.0) < 1e-12));
        CHECK(seg.p0.z == 0.0);
    }
    CHECK(tiles == 12);
}

TEST_CASE("the corridor: every boundary separates two grey levels, seeds vary it",
          "[synthetic_scene]") {
    const Scene a = Scene::corridor();
    const std::vector<SceneSegment> lines = a.boundarySegments();
    CHECK(lines.size() > 80u);  // 131 for the canonical corridor
    for (const SceneSegment& seg : lines) {
        const cv::Point3d m = 0.5 * (seg.p0 + seg.p1);
        // On the box surface.
        const bool onX = std::abs(std::abs(m.x) - a.boxMax().x) < 1e-9;
        const bool onY = std::abs(m.y) < 1e-9 || std::abs(m.y - a.boxMax().y) < 1e-9;
        const bool onZ = std::abs(m.z) < 1e-9 || std::abs(m.z - a.boxMax().z) < 1e-9;
        CHECK((onX || onY || onZ));
    }
    const Scene b = Scene::corridor(), c = [] {
        CorridorParams p;
        p.seed = 7;
        return Scene::corridor(p);
    }();
    CHECK(b.boundarySegments().size() == lines.size());
    CHECK(c.boxMax() != a.boxMax());
    // Neighbouring grey levels differ by >= 17 for any seed (the Palette comment): sample both
    // sides of the midpoint of every line, within each face that holds it.
    double minContrast = 255;
    for (uint64 seed = 0; seed <= 30; ++seed) {
        CorridorParams p;
        p.seed = seed;
        const Scene s = Scene::corridor(p);
        for (const SceneSegment& seg : s.boundarySegments()) {
            const cv::Vec3d m(0.5 * (seg.p0 + seg.p1)), d(seg.p1 - seg.p0);
            std::vector<double> levels;
            for (const SceneFace& f : s.faces()) {
                if (std::abs(m[f.axis] - f.offset) > 1e-9) continue;
                int ia, ib;
                scene_detail::faceAxes(f.axis, ia, ib);
                const bool alongA = std::abs(d[ia]) > std::abs(d[ib]);
                for (double side : {-1e-5, 1e-5}) {
                    cv::Point2d ab(m[ia], m[ib]);
                    (alongA ? ab.y : ab.x) += side;
                    if (f.extent.contains(ab)) levels.push_back(f.intensityAt(ab));
                }
            }
            REQUIRE(levels.size() == 2u);
            minContrast = std::min(minContrast, std::abs(levels[0] - levels[1]));
        }
    }
    CHECK(minContrast >= 17);  // measured 19.0 over seeds 0..30
}

TEST_CASE("ground-truth normals are perpendicular to the rays of their lines",
          "[synthetic_scene]") {
    const Scene scene = Scene::corridor();
    for (int view : {VIEW_CORRIDOR, VIEW_VERTICAL}) {
        const CameraPose pose = presetPose(scene, view).perturbed(scene, 3, 0.1, 5 + view);
        for (const CameraModel& cam : smallZoo()) {
            INFO(omnilines_test::describe(cam) << " view " << view);
            RenderParams p = cleanParams();
            p.supersampling = 1;  // the image does not matter here
            const SyntheticImage img = renderSyntheticImage(cam, kSize, scene, pose, p);
            REQUIRE(!img.lines.empty());
            for (const SyntheticSegment& l : img.lines) {
                CHECK(std::abs(cv::norm(l.normal) - 1) < 1e-12);
                const cv::Vec3d c0 = pose.toCamera(cv::Vec3d(l.p0.x, l.p0.y, l.p0.z));
                const cv::Vec3d c1 = pose.toCamera(cv::Vec3d(l.p1.x, l.p1.y, l.p1.z));
                CHECK(cv::norm(c0 - cv::Vec3d(l.p0Camera)) < 1e-12);
                CHECK(cv::norm(c1 - cv::Vec3d(l.p1Camera)) < 1e-12);
                // The sign convention: n = P0 x P1 / |P0 x P1|.
                CHECK(cv::norm(c0.cross(c1) / cv::norm(c0.cross(c1)) - l.normal) < 1e-12);
                CHECK(l.imageLength > 0);
                double len = 0, worstDot = 0, left = 0, bottom = 0;
                int outsideDomain = 0;
                for (const auto& poly : l.imagePolylines)
                    for (size_t i = 0; i < poly.size(); ++i) {
                        cv::Vec3d ray;
                        if (!cam.pixelToRay(poly[i], ray)) {
                            ++outsideDomain;
                            continue;
                        }
                        worstDot = std::max(worstDot, std::abs(ray.dot(l.normal)));
                        left = std::min(left, poly[i].x + 0.5);
                        bottom = std::max(bottom, poly[i].y - (kSize.height - 0.5));
                        if (i) len += cv::norm(poly[i] - poly[i - 1]);
                    }
                CHECK(outsideDomain == 0);
                CHECK(worstDot < 1e-9);
                CHECK(left >= 0);
                CHECK(bottom <= 0);
                CHECK(len == Approx(l.imageLength).epsilon(1e-12));
            }
        }
    }
}

TEST_CASE("image lengths and chord deviations in closed form", "[synthetic_scene]") {
    const Scene scene = Scene::corridor();
    const CameraPose pose = CameraPose::alongCorridor(scene);
    const cv::Point2d pp(160, 120);
    // Perspective: a line-image is the straight segment between the projected endpoints.
    const CameraModel persp = CameraModel::perspective(150, pp);
    const SyntheticImage img = renderSyntheticImage(persp, kSize, scene, pose, cleanParams());
    int whole = 0;
    for (const SyntheticSegment& l : img.lines) {
        CHECK(l.chordDeviation < 1e-6);
        cv::Point2d a, b;
        if (!persp.rayToPixel(cv::Vec3d(l.p0Camera), a) ||
            !persp.rayToPixel(cv::Vec3d(l.p1Camera), b))
            continue;
        const cv::Rect2d inside(0, 0, kSize.width - 1, kSize.height - 1);
        if (!inside.contains(a) || !inside.contains(b)) continue;
        ++whole;
        CHECK(l.imageLength == Approx(cv::norm(a - b)).epsilon(1e-9));
    }
    CHECK(whole > 10);  // 50 lines wholly inside the image
    // Equiangular with the axis along the corridor: lines parallel to the axis are radial
    // (n_z = 0), straight; the others curve.
    const CameraModel fish(MODEL_EQUIANGULAR, 150, pp);
    const SyntheticImage f = renderSyntheticImage(fish, kSize, scene, pose, cleanParams());
    int radial = 0;
    for (const SyntheticSegment& l : f.lines) {
        const cv::Vec3d d = cv::Vec3d(l.p1Camera - l.p0Camera);
        if (std::abs(d[0]) + std::abs(d[1]) > 1e-12) continue;
        ++radial;
        CHECK(std::abs(l.normal[2]) < 1e-12);
        CHECK(l.chordDeviation < 1e-6);
    }
    CHECK(radial >= 4);
    const std::vector<int> curved = f.longCurvedLines(100, 5);
    CHECK(!curved.empty());
    for (size_t i = 0; i < f.lines.size(); ++i) {
        const bool selected = std::find(curved.begin(), curved.end(), int(i)) != curved.end();
        CHECK(selected == (f.lines[i].imageLength >= 100 && f.lines[i].chordDeviation >= 5));
    }
}

TEST_CASE("Canny edges of renders lie within 1 px of the ground-truth curves",
          "[synthetic_scene]") {
    const Scene scene = Scene::corridor();
    double worst = 1;
    for (int view : {VIEW_CORRIDOR, VIEW_VERTICAL}) {
        const CameraPose pose = presetPose(scene, view).perturbed(scene, 4, 0.15, 11 + view);
        for (const CameraModel& cam : smallZoo()) {
            INFO(omnilines_test::describe(cam) << " view " << view);
            RenderParams p = cleanParams();
            p.noiseSigma = 1.0;
            const SyntheticImage img = renderSyntheticImage(cam, kSize, scene, pose, p);
            cv::Mat edges, interior;
            cv::Canny(img.image, edges, 40, 100);
            // Away from the field-of-view border (the only occluding contour of the box).
            cv::erode(img.fieldOfViewMask, interior, cv::Mat(), cv::Point(-1, -1), 3);
            omnilines_test::TruthDistance distance(img.imageSize);
            distance.addLines(img);
            int total = 0, near = 0;
            for (int v = 2; v < kSize.height - 2; ++v)
                for (int u = 2; u < kSize.width - 2; ++u) {
                    if (!edges.at<uchar>(v, u) || !interior.at<uchar>(v, u)) continue;
                    ++total;
                    near += distance(cv::Point2d(u, v)) <= 1.0;
                }
            REQUIRE(total > 100);
            const double fraction = double(near) / total;
            CHECK(fraction >= 0.95);  // worst measured 0.991 (equisolid, r_vl 0.45 of 200)
            worst = std::min(worst, fraction);
        }
    }
    WARN("worst fraction of Canny edges within 1 px of the truth: " << worst);
}

TEST_CASE("the radial table matches pixelToRay", "[synthetic_scene]") {
    cv::RNG rng(3);
    double worst = 0;
    for (const CameraModel& cam : smallZoo()) {
        INFO(omnilines_test::describe(cam));
        const scene_detail::RadialTable table(cam, 250);
        int agree = 0;
        for (int i = 0; i < 2000; ++i) {
            const double x = rng.uniform(-160.0, 160.0), y = rng.uniform(-120.0, 120.0);
            const cv::Point2d px = cam.principalPoint() + cv::Point2d(x, y);
            cv::Vec3d exact, fast;
            const bool inExact = cam.pixelToRay(px, exact);
            REQUIRE(inExact == table.ray(x, y, fast));
            if (!inExact) continue;
            ++agree;
            // The error that matters: where the interpolated ray projects, in pixels.
            cv::Point2d back;
            REQUIRE(cam.rayToPixel(fast, back));
            worst = std::max(worst, cv::norm(back - px));
        }
        CHECK(agree > 0);
    }
    // measured 1.9e-6 px (orthographic next to its rim), < 6e-7 px for the other models
    CHECK(worst < 1e-5);
}

TEST_CASE("adaptive supersampling matches full supersampling", "[synthetic_scene]") {
    const Scene scene = Scene::corridor();
    for (int view : {VIEW_CORRIDOR, VIEW_VERTICAL}) {
        const CameraModel cam(MODEL_EQUISOLID, rvlForImage(kSize, 0.6), cv::Point2d(161, 118));
        RenderParams p = cleanParams();
        p.adaptive = false;
        const SyntheticImage full =
            renderSyntheticImage(cam, kSize, scene, presetPose(scene, view), p);
        p.adaptive = true;
        const SyntheticImage fast =
            renderSyntheticImage(cam, kSize, scene, presetPose(scene, view), p);
        cv::Mat diff;
        cv::absdiff(full.image, fast.image, diff);
        double maxDiff;
        cv::minMaxLoc(diff, nullptr, &maxDiff);
        // Only details thinner than a pixel passing between corner rays can differ.
        // Measured: mean 0.0094 (corridor; 13 pixels differ by more than 8, at 7-11 px from
        // the vanishing point), 0 (vertical).
        CHECK(cv::mean(diff)[0] < 0.05);
        CHECK(cv::countNonZero(diff > 8) < 40);
        CHECK(cv::countNonZero(full.fieldOfViewMask != fast.fieldOfViewMask) == 0);
    }
}

TEST_CASE("renders are black outside the field of view", "[synthetic_scene]") {
    const Scene scene = Scene::corridor();
    const CameraPose pose = CameraPose::alongCorridor(scene);
    const cv::Point2d pp(150.5, 130.25);
    struct Case {
        CameraModel cam;
        double maxElevation, circle, blackBeyond;
    };
    const double R = rvlForImage(kSize, 0.6);
    const std::vector<Case> cases = {
        {CameraModel(MODEL_ORTHOGRAPHIC, R, pp), 0, 0, R},      // the model's domain r <= R
        {CameraModel(MODEL_EQUIANGULAR, R, pp), 90, 0, R},      // FOV limit, phi = 90 deg
        {CameraModel(MODEL_PARA, R, pp), 0, 0.8 * R, 0.8 * R},  // image circle
        {CameraModel(MODEL_EQUISOLID, 0.5 * R, pp), 0, 0, std::sqrt(2.0) * 0.5 * R},  // phi = pi
    };
    for (const Case& c : cases) {
        INFO(omnilines_test::describe(c.cam));
        RenderParams p = cleanParams();
        p.noiseSigma = 3;
        p.blurSigma = 0.7;
        p.maxElevationDegrees = c.maxElevation;
        p.imageCircleRadius = c.circle;
        const SyntheticImage img = renderSyntheticImage(c.cam, kSize, scene, pose, p);
        int wrongOutside = 0, darkInside = 0, inside = 0;
        for (int v = 0; v < kSize.height; ++v)
            for (int u = 0; u < kSize.width; ++u) {
                const double r = cv::norm(cv::Point2d(u, v) - pp);
                const uchar g = img.image.at<uchar>(v, u);
                if (r > c.blackBeyond + 0.75) {
                    wrongOutside += g != 0 || img.fieldOfViewMask.at<uchar>(v, u) != 0;
                } else if (r < c.blackBeyond - 3) {  // blur and noise: darkest scene grey is 52
                    ++inside;
                    darkInside += g < 30;
                }
            }
        CHECK(wrongOutside == 0);
        CHECK(inside > 1000);
        CHECK(darkInside == 0);
    }
}

TEST_CASE("seeded renders are identical, and seeds change noise and scene", "[synthetic_scene]") {
    const CameraModel cam(MODEL_HYPER, 180, cv::Point2d(160, 120), 200);
    CorridorParams cp;
    cp.seed = 42;
    const Scene scene = Scene::corridor(cp);
    const CameraPose pose = presetPose(scene, VIEW_VERTICAL).perturbed(scene, 5, 0.2, 9);
    RenderParams p = cleanParams();
    p.noiseSigma = 4;
    p.noiseSeed = 77;
    const SyntheticImage a = renderSyntheticImage(cam, kSize, scene, pose, p);
    const SyntheticImage b = renderSyntheticImage(cam, kSize, scene, pose, p);
    CHECK(cv::countNonZero(a.image != b.image) == 0);
    REQUIRE(a.lines.size() == b.lines.size());
    for (size_t i = 0; i < a.lines.size(); ++i) {
        CHECK(a.lines[i].normal == b.lines[i].normal);
        CHECK(a.lines[i].imageLength == b.lines[i].imageLength);
    }
    // The thread count does not change the result.
    const int threads = cv::getNumThreads();
    cv::setNumThreads(1);
    const SyntheticImage single = renderSyntheticImage(cam, kSize, scene, pose, p);
    cv::setNumThreads(threads);
    CHECK(cv::countNonZero(a.image != single.image) == 0);
    // Another noise seed: another image, the same truth; the noise has the asked sigma.
    p.noiseSeed = 78;
    const SyntheticImage c = renderSyntheticImage(cam, kSize, scene, pose, p);
    CHECK(cv::countNonZero(a.image != c.image) > kSize.area() / 2);
    cv::Mat diff;
    a.image.convertTo(diff, CV_32F);
    cv::Mat other;
    c.image.convertTo(other, CV_32F);
    diff -= other;
    cv::Scalar mean, stddev;
    cv::meanStdDev(diff, mean, stddev, a.fieldOfViewMask);
    CHECK(stddev[0] == Approx(4 * std::sqrt(2.0)).epsilon(0.05));  // difference of two noises
    CHECK(c.lines.size() == a.lines.size());
    // Poses and trajectories are seeded too.
    CHECK(presetPose(scene, VIEW_VERTICAL).perturbed(scene, 5, 0.2, 9).rotation == pose.rotation);
    CHECK(presetPose(scene, VIEW_VERTICAL).perturbed(scene, 5, 0.2, 10).rotation != pose.rotation);
}

TEST_CASE("perturbed poses and corridor trajectories stay inside and are rotations",
          "[synthetic_scene]") {
    const Scene scene = Scene::corridor();
    const CameraPose start = CameraPose::alongCorridor(scene);
    for (uint64 seed = 1; seed <= 50; ++seed) {
        const CameraPose p = start.perturbed(scene, 5, 0.5, seed);
        CHECK(scene.contains(cv::Point3d(p.position[0], p.position[1], p.position[2]), 0.099));
        CHECK(cv::norm(p.rotation.t() * p.rotation - cv::Matx33d::eye()) < 1e-12);
        // The rotation angle is at most 2.5 sigma per axis: sqrt(3) * 12.5 deg.
        const double cosAngle = 0.5 * (cv::trace(start.rotation.t() * p.rotation) - 1);
        CHECK(std::acos(std::min(1.0, cosAngle)) <= std::sqrt(3.0) * 12.5 * CV_PI / 180 + 1e-12);
    }
    CorridorMotion m;
    const std::vector<CameraPose> poses = corridorTrajectory(scene, start, 700, m);
    REQUIRE(poses.size() == 700u);
    for (size_t i = 0; i < poses.size(); ++i) {
        const CameraPose& p = poses[i];
        CHECK(scene.contains(cv::Point3d(p.position[0], p.position[1], p.position[2]), 0.099));
        CHECK(cv::norm(p.rotation.t() * p.rotation - cv::Matx33d::eye()) < 1e-12);
        if (i > 0 && i < 400)  // forward at stepMetres per frame until 0.5 m before the end
            CHECK(p.position[1] - poses[i - 1].position[1] == Approx(m.stepMetres));
    }
    CHECK(poses.back().position[1] == Approx(scene.boxMax().y - 0.5));
    CHECK_THROWS_AS(corridorTrajectory(scene, start, 0, m), cv::Exception);
}

TEST_CASE("ground-truth files round-trip", "[synthetic_scene]") {
    const Scene scene = Scene::corridor();
    for (const CameraModel& cam : {CameraModel(MODEL_HYPER, 150, cv::Point2d(158.25, 121.5), 90),
                                   CameraModel::perspective(120, cv::Point2d(160, 120)),
                                   CameraModel(MODEL_EQUISOLID, 140, cv::Point2d(160, 120))}) {
        INFO(cam.name());
        RenderParams p;
        p.supersampling = 2;
        p.imageCircleRadius = 150;
        p.noiseSeed = 12345;
        const SyntheticImage a = renderSyntheticImage(
            cam, kSize, scene, presetPose(scene, VIEW_CORRIDOR).perturbed(scene, 2, 0.1, 3), p);
        cv::FileStorage out(".yaml", cv::FileStorage::WRITE | cv::FileStorage::MEMORY);
        writeSyntheticTruth(out, a);
        const std::string text = out.releaseAndGetString();
        cv::FileStorage in(text, cv::FileStorage::READ | cv::FileStorage::MEMORY);
        const SyntheticImage b = readSyntheticTruth(in.root());
        CHECK(b.camera.type() == cam.type());
        CHECK(b.camera.rvl() == cam.rvl());
        CHECK(b.camera.hyperFocal() == cam.hyperFocal());
        CHECK(b.camera.principalPoint() == cam.principalPoint());
        CHECK(b.imageSize == kSize);
        CHECK(b.pose.rotation == a.pose.rotation);
        CHECK(b.pose.position == a.pose.position);
        CHECK(b.params.supersampling == 2);
        CHECK(b.params.imageCircleRadius == 150);
        CHECK(b.params.noiseSeed == 12345u);
        REQUIRE(b.lines.size() == a.lines.size());
        for (size_t i = 0; i < a.lines.size(); ++i) {
            CHECK(b.lines[i].normal == a.lines[i].normal);
            CHECK(b.lines[i].p0 == a.lines[i].p0);
            CHECK(b.lines[i].p1Camera == a.lines[i].p1Camera);
            CHECK(b.lines[i].imageLength == a.lines[i].imageLength);
            CHECK(b.lines[i].chordDeviation == a.lines[i].chordDeviation);
            CHECK(b.lines[i].label == a.lines[i].label);
        }
        CHECK(b.longCurvedLines(50, 2) == a.longCurvedLines(50, 2));
    }
    cv::FileStorage bad("%YAML:1.0\nmodel: para\n",
                        cv::FileStorage::READ | cv::FileStorage::MEMORY);
    CHECK_THROWS_AS(readSyntheticTruth(bad.root()), cv::Exception);
}

TEST_CASE("bad render settings are rejected", "[synthetic_scene]") {
    const Scene scene = Scene::corridor();
    const CameraModel cam(MODEL_PARA, 150, cv::Point2d(160, 120));
    const CameraPose pose = CameraPose::alongCorridor(scene);
    RenderParams p;
    CHECK_THROWS_AS(renderSyntheticImage(cam, cv::Size(0, 10), scene, pose, p), cv::Exception);
    CHECK_THROWS_AS(renderSyntheticImage(cam, kSize, Scene(), pose, p), cv::Exception);
    CameraPose outside = pose;
    outside.position[2] = -1;
    CHECK_THROWS_AS(renderSyntheticImage(cam, kSize, scene, outside, p), cv::Exception);
    CameraPose skew = pose;
    skew.rotation(0, 1) = 0.5;
    CHECK_THROWS_AS(renderSyntheticImage(cam, kSize, scene, skew, p), cv::Exception);
    for (int k : {0, 17}) {
        RenderParams q = p;
        q.supersampling = k;
        CHECK_THROWS_AS(renderSyntheticImage(cam, kSize, scene, pose, q), cv::Exception);
    }
    RenderParams q = p;
    q.noiseSigma = NAN;
    CHECK_THROWS_AS(renderSyntheticImage(cam, kSize, scene, pose, q), cv::Exception);
    q = p;
    q.maxElevationDegrees = 190;
    CHECK_THROWS_AS(renderSyntheticImage(cam, kSize, scene, pose, q), cv::Exception);
    CorridorParams cp;
    cp.width = -1;
    CHECK_THROWS_AS(Scene::corridor(cp), cv::Exception);
    CHECK_THROWS_AS(Scene::box(cv::Point3d(0, 0, 0), cv::Point3d(1, 1, 0), {1, 2, 3, 4, 5, 6}),
                    cv::Exception);
    CHECK(rvlForImage(cv::Size(1024, 768), 1.0) == 640.0);
    CHECK_THROWS_AS(rvlForImage(cv::Size(1024, 768), 0), cv::Exception);
}
