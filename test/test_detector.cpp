// SPDX-License-Identifier: Apache-2.0
// LineImageDetector on rendered corridor images with ground truth: r_vl and normals of every
// model, the solver choices, determinism across thread counts, the image circle, masks, bad
// arguments, Params round trips, drawing, and the real sample images when present.
#include <catch2/catch.hpp>
#include <cmath>
#include <map>
#include <opencv2/core/utility.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/omnilines/line_image_detector.hpp>
#include <opencv2/omnilines/synthetic_scene.hpp>

#include "test_support.hpp"

using namespace cv::omnilines;

namespace {

const cv::Size kSize(512, 384);
const cv::Point2d kPrincipalPoint(255.6, 191.3);

struct Render {
    SyntheticImage truth;
    double hyperFocal = 0;
};

//! A 512 x 384 render of the canonical corridor (cached: each is rendered once per run).
const Render& render(int model, double fraction, int view, double circle = 0) {
    static std::map<std::tuple<int, double, int, double>, Render> cache;
    const auto key = std::make_tuple(model, fraction, view, circle);
    auto it = cache.find(key);
    if (it != cache.end()) return it->second;
    Render r;
    const double rvl = rvlForImage(kSize, fraction);
    r.hyperFocal = model == MODEL_HYPER ? 0.8 * rvl : 0;
    const CameraModel camera(model, rvl, kPrincipalPoint, r.hyperFocal);
    const Scene scene = Scene::corridor();
    RenderParams params;
    params.imageCircleRadius = circle;
    r.truth = renderSyntheticImage(camera, kSize, scene, presetPose(scene, view), params);
    return cache.emplace(key, r).first->second;
}

DetectionResult detectOn(const Render& r, LineImageDetector::Params params = {},
                         cv::InputArray mask = cv::noArray()) {
    params.hyperFocal = r.hyperFocal;
    DetectionResult result;
    LineImageDetector::create(params)->detect(r.truth.image, r.truth.camera.type(), kPrincipalPoint,
                                              result, mask);
    return result;
}

//! Angle in degrees between a detected normal and the closest ground-truth normal.
double closestTruthAngle(const SyntheticImage& truth, const cv::Vec3d& n) {
    double best = 180;
    for (const SyntheticSegment& s : truth.lines) {
        const double c = std::min(1.0, std::abs(n.dot(s.normal)));
        best = std::min(best, std::acos(c) * 180 / CV_PI);
    }
    return best;
}

double medianOf(std::vector<double> v) {
    REQUIRE(!v.empty());
    std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
    return v[v.size() / 2];
}

}  // namespace

TEST_CASE("detector: r_vl and normals of every model on rendered corridors", "[detector]") {
    // Vertical view (axis up the corridor) at r_vl = 0.7 of the half-diagonal, 512 x 384.
    for (int model : {MODEL_PARA, MODEL_HYPER, MODEL_EQUIANGULAR, MODEL_STEREOGRAPHIC,
                      MODEL_ORTHOGRAPHIC, MODEL_EQUISOLID}) {
        const Render& r = render(model, 0.7, VIEW_VERTICAL);
        const DetectionResult res = detectOn(r);
        INFO(cameraModelName(model) << " r_vl " << res.rvl << " true " << r.truth.rvl());
        REQUIRE(res.found());
        CHECK(res.refined);
        CHECK(std::abs(res.rvl / r.truth.rvl() - 1) < 0.003);  // measured 0.16 % hyper, <= 0.06 %
        CHECK(res.model == model);
        CHECK(res.principalPoint == kPrincipalPoint);
        CHECK(res.imageSize == kSize);
        CHECK(res.nativeParameter == Approx(res.camera().nativeParameter()));
        std::vector<double> angles;
        for (const DetectedLineImage& l : res.lines) {
            CHECK(cv::norm(l.normal) == Approx(1));
            CHECK(l.normal[2] >= 0);
            CHECK(l.inliers.size() >= 30u);
            CHECK(l.residual < 1.0);  // measured <= 0.39 px
            CHECK(std::isfinite(l.rvl));
            angles.push_back(closestTruthAngle(r.truth, l.normal));
        }
        CHECK(medianOf(angles) < 0.2);  // measured <= 0.048 deg
    }
}

TEST_CASE("detector: the three solver choices agree", "[detector]") {
    for (int model : {MODEL_EQUIANGULAR, MODEL_PARA, MODEL_EQUISOLID}) {
        const Render& r = render(model, 0.7, VIEW_VERTICAL);
        for (int solver : {SOLVER_3PT, SOLVER_2PT_FIRST, SOLVER_2PT_SECOND}) {
            LineImageDetector::Params p;
            p.solver = solver;
            const DetectionResult res = detectOn(r, p);
            INFO(cameraModelName(model) << " solver " << solver << " r_vl " << res.rvl);
            REQUIRE(res.found());
            CHECK(std::abs(res.rvl / r.truth.rvl() - 1) < 0.003);  // measured <= 0.054 %
        }
    }
}

TEST_CASE("detector: same seed, same result with one and two threads", "[detector]") {
    const Render& r = render(MODEL_EQUIANGULAR, 0.45, VIEW_CORRIDOR);
    const int threads = cv::getNumThreads();
    cv::setNumThreads(1);
    const DetectionResult a = detectOn(r);
    cv::setNumThreads(2);
    const DetectionResult b = detectOn(r);
    cv::setNumThreads(threads);
    REQUIRE(a.found());
    CHECK(a.rvl == b.rvl);
    CHECK(a.rvlMedian == b.rvlMedian);
    REQUIRE(a.lines.size() == b.lines.size());
    for (size_t i = 0; i < a.lines.size(); ++i) {
        CHECK(a.lines[i].normal == b.lines[i].normal);
        CHECK(a.lines[i].inliers == b.lines[i].inliers);
        CHECK(a.lines[i].rvl == b.lines[i].rvl);
    }
    // Another seed gives another RANSAC run, and about the same calibration.
    LineImageDetector::Params p;
    p.seed = 12345;
    const DetectionResult c = detectOn(r, p);
    REQUIRE(c.found());
    CHECK(std::abs(c.rvl / a.rvl - 1) < 0.003);
}

TEST_CASE("detector: a prior r_vl range is honoured", "[detector]") {
    const Render& r = render(MODEL_EQUIANGULAR, 0.7, VIEW_VERTICAL);
    const double truth = r.truth.rvl();
    LineImageDetector::Params p;
    p.rvlMin = 0.9 * truth;
    p.rvlMax = 1.1 * truth;
    const DetectionResult inside = detectOn(r, p);
    REQUIRE(inside.found());
    CHECK(std::abs(inside.rvl / truth - 1) < 0.003);
    // A prior that excludes the truth: whatever is found stays inside it.
    p.rvlMin = 1.3 * truth;
    p.rvlMax = 1.6 * truth;
    const DetectionResult outside = detectOn(r, p);
    if (outside.found()) {
        CHECK(outside.rvl >= p.rvlMin);
        CHECK(outside.rvl <= p.rvlMax);
    }
}

TEST_CASE("detector: the image circle never becomes a line-image", "[detector]") {
    // Black surround beyond radius 170 about the principal point; with and without the
    // concentric-chain rejection (the valid area alone must remove the rim).
    for (bool reject : {true, false}) {
        for (int model : {MODEL_EQUIANGULAR, MODEL_PARA}) {
            const Render& r = render(model, 0.7, VIEW_VERTICAL, 170);
            LineImageDetector::Params p;
            p.rejectConcentricChains = reject;
            const DetectionResult res = detectOn(r, p);
            INFO(cameraModelName(model) << " reject " << reject);
            REQUIRE(res.found());
            CHECK(std::abs(res.rvl / r.truth.rvl() - 1) < 0.003);
            for (const DetectedLineImage& l : res.lines) {
                int onRim = 0;
                for (const cv::Point2f& q : l.inliers)
                    onRim += std::abs(cv::norm(cv::Point2d(q) - kPrincipalPoint) - 170) < 4;
                CHECK(onRim < static_cast<int>(l.inliers.size()) / 2);
            }
        }
    }
}

TEST_CASE("detector: a mask is honoured", "[detector]") {
    const Render& r = render(MODEL_EQUIANGULAR, 0.7, VIEW_VERTICAL);
    cv::Mat mask(kSize, CV_8UC1, cv::Scalar(0));
    mask(cv::Rect(0, 0, kSize.width / 2, kSize.height)).setTo(255);
    LineImageDetector::Params p;
    const DetectionResult res = detectOn(r, p, mask);
    REQUIRE(res.found());
    for (const DetectedLineImage& l : res.lines)
        for (const cv::Point2f& q : l.inliers) CHECK(q.x < kSize.width / 2 - p.maskMargin + 1);
    CHECK(std::abs(res.rvl / r.truth.rvl() - 1) < 0.005);
}

TEST_CASE("detector: an image without lines gives an empty result", "[detector]") {
    const cv::Mat flat(kSize, CV_8UC1, cv::Scalar(128));
    DetectionResult res;
    LineImageDetector::create()->detect(flat, MODEL_EQUIANGULAR, kPrincipalPoint, res);
    CHECK_FALSE(res.found());
    CHECK(res.rvl == 0);
    CHECK(res.lines.empty());
    CHECK_THROWS_AS(res.camera(), cv::Exception);
}

TEST_CASE("detector: bad arguments throw cv::Exception", "[detector]") {
    const cv::Ptr<LineImageDetector> det = LineImageDetector::create();
    const cv::Mat img(kSize, CV_8UC1, cv::Scalar(100));
    DetectionResult res;
    const double nan = std::numeric_limits<double>::quiet_NaN();
    CHECK_THROWS_AS(det->detect(cv::Mat(), MODEL_PARA, kPrincipalPoint, res), cv::Exception);
    CHECK_THROWS_AS(det->detect(img, MODEL_PERSPECTIVE, kPrincipalPoint, res), cv::Exception);
    CHECK_THROWS_AS(det->detect(img, 42, kPrincipalPoint, res), cv::Exception);
    CHECK_THROWS_AS(det->detect(img, -1, kPrincipalPoint, res), cv::Exception);
    CHECK_THROWS_AS(det->detect(img, MODEL_PARA, cv::Point2d(nan, 3), res), cv::Exception);
    CHECK_THROWS_AS(det->detect(img, MODEL_PARA, cv::Point2d(-1, 3), res), cv::Exception);
    CHECK_THROWS_AS(det->detect(img, MODEL_PARA, cv::Point2d(3, 384), res), cv::Exception);
    CHECK_THROWS_AS(det->detect(img, MODEL_HYPER, kPrincipalPoint, res), cv::Exception);
    const cv::Mat smallMask(100, 100, CV_8UC1, cv::Scalar(255));
    CHECK_THROWS_AS(det->detect(img, MODEL_PARA, kPrincipalPoint, res, smallMask), cv::Exception);
    LineImageDetector::Params p;
    p.thresholdPx = -1;
    CHECK_THROWS_AS(LineImageDetector::create(p), cv::Exception);
    p = LineImageDetector::Params();
    p.solver = 7;
    CHECK_THROWS_AS(det->setParams(p), cv::Exception);
    p = LineImageDetector::Params();
    p.rvlMin = 500;
    p.rvlMax = 100;
    CHECK_THROWS_AS(p.validate(), cv::Exception);
}

TEST_CASE("detector: Params FileStorage round trip", "[detector]") {
    LineImageDetector::Params p;
    p.blurSigma = 0.7;
    p.cannyHigh = 55;
    p.solver = SOLVER_2PT_SECOND;
    p.hyperFocal = 321.5;
    p.rvlMin = 100;
    p.rvlMax = 900;
    p.refine = false;
    p.seed = 99;
    cv::FileStorage out(".yaml", cv::FileStorage::WRITE | cv::FileStorage::MEMORY);
    out << "params"
        << "{";
    p.write(out);
    out << "}";
    const std::string text = out.releaseAndGetString();
    cv::FileStorage in(text, cv::FileStorage::READ | cv::FileStorage::MEMORY);
    LineImageDetector::Params q;
    q.read(in["params"]);
    CHECK(q.blurSigma == p.blurSigma);
    CHECK(q.cannyHigh == p.cannyHigh);
    CHECK(q.solver == p.solver);
    CHECK(q.hyperFocal == p.hyperFocal);
    CHECK(q.rvlMin == p.rvlMin);
    CHECK(q.rvlMax == p.rvlMax);
    CHECK(q.refine == p.refine);
    CHECK(q.seed == p.seed);
    CHECK(q.thresholdPx == p.thresholdPx);
    // Missing fields keep their value; invalid ones throw and leave the Params unchanged.
    cv::FileStorage partial("%YAML:1.0\nparams: { thresholdPx: 2.5 }\n",
                            cv::FileStorage::READ | cv::FileStorage::MEMORY);
    q.read(partial["params"]);
    CHECK(q.thresholdPx == 2.5);
    CHECK(q.solver == SOLVER_2PT_SECOND);
    cv::FileStorage bad("%YAML:1.0\nparams: { thresholdPx: -2, solver: 0 }\n",
                        cv::FileStorage::READ | cv::FileStorage::MEMORY);
    CHECK_THROWS_AS(q.read(bad["params"]), cv::Exception);
    CHECK(q.thresholdPx == 2.5);
    CHECK(q.solver == SOLVER_2PT_SECOND);
    // The Algorithm interface writes and reads the same fields.
    const cv::Ptr<LineImageDetector> det = LineImageDetector::create(p);
    cv::FileStorage out2(".yaml", cv::FileStorage::WRITE | cv::FileStorage::MEMORY);
    det->write(out2);
    const std::string text2 = out2.releaseAndGetString();
    const cv::Ptr<LineImageDetector> det2 = LineImageDetector::create();
    cv::FileStorage in2(text2, cv::FileStorage::READ | cv::FileStorage::MEMORY);
    det2->read(in2.root());
    CHECK(det2->getParams().hyperFocal == p.hyperFocal);
    CHECK(det2->getParams().seed == p.seed);
    CHECK(det2->getDefaultName() == "omnilines.LineImageDetector");
}

TEST_CASE("detector: drawDetection overlays the curves", "[detector]") {
    const Render& r = render(MODEL_PARA, 0.7, VIEW_VERTICAL);
    const DetectionResult res = detectOn(r);
    REQUIRE(res.found());
    cv::Mat canvas = r.truth.image.clone();
    drawDetection(canvas, res, 2);
    REQUIRE(canvas.type() == CV_8UC3);
    // Every inlier arc is drawn in colour: the pixel under the middle inlier is not grey.
    for (const DetectedLineImage& l : res.lines) {
        const cv::Point2f q = l.inliers[l.inliers.size() / 2];
        const cv::Vec3b c = canvas.at<cv::Vec3b>(cvRound(q.y), cvRound(q.x));
        CHECK((c[0] != c[1] || c[1] != c[2]));
    }
    // An empty result only marks the principal point.
    cv::Mat plain = r.truth.image.clone();
    DetectionResult none;
    none.principalPoint = kPrincipalPoint;
    drawDetection(plain, none);
    cv::Mat grey;
    cv::cvtColor(r.truth.image, grey, cv::COLOR_GRAY2BGR);
    cv::Mat diff;
    cv::absdiff(plain, grey, diff);
    CHECK(cv::countNonZero(diff.reshape(1)) > 0);
    CHECK(cv::countNonZero(diff.reshape(1)) < 500);
}

TEST_CASE("detector: real images agree with their masks and across one camera",
          "[detector][real]") {
    const std::string dir = omnilines_test::sharedDataDir();
    if (dir.empty()) OMNILINES_SKIP("no shared real images (../shared/data/real)");
    std::vector<double> rvls;
    for (const char* name : {"paracat_1024x768_01", "paracat_1024x768_02"}) {
        const cv::Mat img = cv::imread(dir + "/" + name + ".jpg", cv::IMREAD_GRAYSCALE);
        cv::Mat mask = cv::imread(dir + "/" + name + ".pbm", cv::IMREAD_GRAYSCALE);
        REQUIRE(!img.empty());
        REQUIRE(!mask.empty());
        mask = 255 - mask;  // PBM 1 = black = the valid area of these masks
        DetectionResult res;
        LineImageDetector::create()->detect(img, MODEL_PARA, cv::Point2d(512, 384), res, mask);
        INFO(name << " r_vl " << res.rvl);
        REQUIRE(res.found());
        CHECK(res.lines.size() >= 5u);
        rvls.push_back(res.rvl);
        // Every inlier lies in the mask's valid area.
        for (const DetectedLineImage& l : res.lines)
            for (const cv::Point2f& q : l.inliers)
                CHECK(mask.at<uchar>(cvRound(q.y), cvRound(q.x)) == 255);
    }
    // One camera: the two estimates agree (measured 311.75 and 311.18 px, 0.2 %; the README of
    // the images gives about 316 px as a plausibility value).
    CHECK(std::abs(rvls[0] / rvls[1] - 1) < 0.01);
    CHECK(rvls[0] > 280);
    CHECK(rvls[0] < 350);
}
