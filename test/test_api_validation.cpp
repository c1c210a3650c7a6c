// SPDX-License-Identifier: Apache-2.0
// Library API validation (issue 7): every public function given an invalid argument (unknown
// enum value, non-finite or out-of-range number, empty or malformed array, null output) raises
// cv::Exception with a message, instead of undefined behaviour or a garbage result. Under the
// sanitizer build these calls also show that the error paths neither leak nor read out of range.
#include <catch2/catch.hpp>
#include <cmath>
#include <functional>
#include <limits>
#include <opencv2/omnilines.hpp>
#include <opencv2/omnilines/paracatadioptric_simulation.hpp>
#include <opencv2/omnilines/simulation.hpp>

using namespace cv;
using namespace cv::omnilines;

namespace {

const double kNaN = std::numeric_limits<double>::quiet_NaN();
const double kInf = std::numeric_limits<double>::infinity();

struct Call {
    const char* what;
    std::function<void()> call;
};

//! Each call must throw cv::Exception with a non-empty message.
void expectAllThrow(const std::vector<Call>& calls) {
    for (const Call& c : calls) {
        INFO(c.what);
        bool threw = false;
        try {
            c.call();
        } catch (const cv::Exception& e) {
            threw = true;
            CHECK_FALSE(e.err.empty());
        }
        CHECK(threw);
    }
}

const CameraModel kCamera(MODEL_EQUIANGULAR, 300, Point2d(320, 240));
const ParacatadioptricIntrinsics kPara(1.0, 250, 0, 320, 240);

Conic unitCircle() {
    return Conic(1, 0, 1, 0, 0, -1);
}

}  // namespace

TEST_CASE("API validation: camera models and line-images", "[api]") {
    expectAllThrow({
        {"unknown model", [] { CameraModel(99, 300, Point2d(0, 0)); }},
        {"negative r_vl", [] { CameraModel(MODEL_PARA, -1, Point2d(0, 0)); }},
        {"NaN r_vl", [] { CameraModel(MODEL_PARA, kNaN, Point2d(0, 0)); }},
        {"infinite principal point", [] { CameraModel(MODEL_PARA, 300, Point2d(kInf, 0)); }},
        {"hyper without focal", [] { CameraModel(MODEL_HYPER, 300, Point2d(0, 0), 0); }},
        {"perspective focal 0", [] { CameraModel::perspective(0, Point2d(0, 0)); }},
        {"native parameter NaN",
         [] { CameraModel::fromNativeParameter(MODEL_EQUIANGULAR, kNaN, Point2d(0, 0)); }},
        {"hyper xi 1",
         [] { CameraModel::fromNativeParameter(MODEL_HYPER, 200, Point2d(0, 0), 1); }},
        {"withRvl NaN", [] { kCamera.withRvl(kNaN); }},
        {"withPrincipalPoint NaN", [] { kCamera.withPrincipalPoint(Point2d(kNaN, 0)); }},
        {"model name 99", [] { cameraModelName(99); }},
        {"model from name", [] { cameraModelFromName("fisheye"); }},
        {"line-image zero normal", [] { LineImage(kCamera, Vec3d(0, 0, 0)); }},
        {"line-image NaN normal", [] { LineImage(kCamera, Vec3d(kNaN, 0, 1)); }},
    });
}

TEST_CASE("API validation: conics and conic fitting", "[api][conic]") {
    const std::vector<Point2d> five = {{1, 0}, {0, 1}, {-1, 0}, {0, -1}, {0.7, 0.7}};
    expectAllThrow({
        {"fromRotatedRect of an empty box",
         [] { Conic::fromRotatedRect(RotatedRect(Point2f(0, 0), Size2f(0, 3), 0)); }},
        {"intersectLineConic null output",
         [] { intersectLineConic(Vec3d(1, 0, 0), unitCircle(), nullptr); }},
        {"intersectLineConic NaN line",
         [] {
             std::vector<ComplexPoint> out;
             intersectLineConic(Vec3d(kNaN, 0, 1), unitCircle(), &out);
         }},
        {"intersectConics zero conic",
         [] {
             std::vector<ComplexPoint> out;
             intersectConics(Conic(), unitCircle(), &out);
         }},
        {"intersectConics null output",
         [] { intersectConics(unitCircle(), unitCircle(), nullptr); }},
        {"polarLine of a NaN point", [] { polarLine(unitCircle(), Vec3d(kNaN, 0, 1)); }},
        {"polarLine of a zero conic", [] { polarLine(Conic(), Vec3d(0, 0, 1)); }},
        {"conicThroughPoints null output",
         [] { conicThroughPoints(std::vector<ComplexPoint>(5), nullptr); }},
        {"fitConic unknown method",
         [&] {
             Conic c;
             fitConic(five, 42, c);
         }},
        {"fitConic NaN point",
         [&] {
             std::vector<Point2d> p = five;
             p[2].y = kNaN;
             Conic c;
             fitConic(p, CONIC_FIT_AMS, c);
         }},
        {"fitConic 8-bit array",
         [] {
             Conic c;
             fitConic(Mat(5, 2, CV_8UC1, Scalar(1)), CONIC_FIT_AMS, c);
         }},
        {"fitConic three columns",
         [] {
             Conic c;
             fitConic(Mat(5, 3, CV_64FC1, Scalar(1)), CONIC_FIT_AMS, c);
         }},
        {"fitConic zero iterations",
         [&] {
             Conic c;
             ConicFitOptions o;
             o.maxIterations = 0;
             fitConic(five, CONIC_FIT_GRAD, c, o);
         }},
        {"fitConic NaN tolerance",
         [&] {
             Conic c;
             ConicFitOptions o;
             o.tolerance = kNaN;
             fitConic(five, CONIC_FIT_ORTHO, c, o);
         }},
        {"method name 42", [] { conicFitMethodName(42); }},
        {"method from name", [] { conicFitMethodFromName("taubin"); }},
    });
}

TEST_CASE("API validation: paracatadioptric calibration and CATPARB", "[api][para][catparb]") {
    const ParacatadioptricIntrinsics negative(1.0, -250, 0, 320, 240);
    std::vector<std::vector<Point2d> > nanLines(3, std::vector<Point2d>(10, Point2d(1, 2)));
    nanLines[1][4].x = kNaN;
    expectAllThrow({
        {"validate negative f_c", [&] { negative.validate(); }},
        {"validate NaN c_x", [] { ParacatadioptricIntrinsics(1, 250, 0, kNaN, 0).validate(); }},
        {"fromMatrix lower triangle",
         [] { ParacatadioptricIntrinsics::fromMatrix(Matx33d(250, 0, 1, 5, 250, 1, 0, 0, 1)); }},
        {"line-image of bad intrinsics",
         [&] { paracatadioptricLineImage(negative, Vec3d(0, 0, 1)); }},
        {"line-image of a zero normal", [] { paracatadioptricLineImage(kPara, Vec3d(0, 0, 0)); }},
        {"line-image of a NaN normal", [] { paracatadioptricLineImage(kPara, Vec3d(0, kNaN, 1)); }},
        {"normal of a zero conic", [] { paracatadioptricNormal(kPara, Conic()); }},
        {"normal with bad intrinsics", [&] { paracatadioptricNormal(negative, unitCircle()); }},
        {"project with bad intrinsics",
         [&] {
             Point2d p;
             paracatadioptricProject(negative, Vec3d(0, 0, 1), p);
         }},
        {"back-project a NaN pixel", [] { paracatadioptricBackProject(kPara, Point2d(kNaN, 1)); }},
        {"calibrateFromLineImages null output",
         [] {
             std::vector<Conic> c(3, unitCircle());
             calibrateFromLineImages(c, nullptr);
         }},
        {"calibrator negative aspect ratio",
         [] {
             ParacatadioptricCalibrator::Params p;
             p.aspectRatio = -1;
             ParacatadioptricCalibrator::create(p);
         }},
        {"calibrator zero iterations",
         [] {
             ParacatadioptricCalibrator::Params p;
             p.maxIterations = 0;
             ParacatadioptricCalibrator::create(p);
         }},
        {"calibrate NaN point",
         [&] {
             ParacatadioptricCalibration r;
             ParacatadioptricCalibrator::create()->calibrate(nanLines, r);
         }},
        {"CATPARB unknown method",
         [] {
             CatParbFitter::Params p;
             p.method = 9;
             CatParbFitter::create(p);
         }},
        {"CATPARB bad intrinsics",
         [&] {
             CatParbFitter::Params p;
             p.intrinsics = negative;
             CatParbFitter::create(p);
         }},
        {"CATPARB NaN point",
         [&] {
             CatParbFitter::Params p;
             p.intrinsics = kPara;
             Conic c;
             Vec3d n;
             CatParbFitter::create(p)->fit(nanLines[1], c, n);
         }},
        {"simulation of bad intrinsics",
         [&] { simulateParacatadioptricLines(negative, ParacatadioptricSimulationParams()); }},
        {"simulation with 0 lines",
         [] {
             ParacatadioptricSimulationParams p;
             p.lines = 0;
             simulateParacatadioptricLines(kPara, p);
         }},
    });
}

TEST_CASE("API validation: minimal solvers", "[api][solvers]") {
    const std::vector<Point2d> three = {{10, 0}, {0, 12}, {-9, 3}};
    const std::vector<Vec2d> grads = {{1, 0}, {0, 1}};
    std::vector<LineImageCandidate> out;
    expectAllThrow({
        {"three points: perspective",
         [&] { solveLineImageThreePoints(MODEL_PERSPECTIVE, 0, three, &out); }},
        {"three points: model 99", [&] { solveLineImageThreePoints(99, 0, three, &out); }},
        {"three points: hyper focal NaN",
         [&] { solveLineImageThreePoints(MODEL_HYPER, kNaN, three, &out); }},
        {"three points: null output",
         [&] { solveLineImageThreePoints(MODEL_PARA, 0, three, nullptr); }},
        {"two points: order 3",
         [&] { solveLineImageTwoPointsGradients(MODEL_PARA, 0, 3, three, grads, &out); }},
        {"two points: null output",
         [&] { solveLineImageTwoPointsGradients(MODEL_PARA, 0, 1, three, grads, nullptr); }},
    });
}

TEST_CASE("API validation: rectification, export and vanishing points", "[api][rectify][export]") {
    Mat map1, map2, out;
    expectAllThrow({
        {"view 99", [] { RectifiedView(99, Size(64, 48), 90); }},
        {"view size 0", [] { RectifiedView(RECTIFY_PERSPECTIVE, Size(0, 48), 90); }},
        {"perspective fov 180", [] { RectifiedView(RECTIFY_PERSPECTIVE, Size(64, 48), 180); }},
        {"fov NaN", [] { RectifiedView(RECTIFY_CYLINDRICAL, Size(64, 48), kNaN); }},
        {"yaw inf", [] { RectifiedView(RECTIFY_PERSPECTIVE, Size(64, 48), 90, kInf); }},
        {"reference frame 99", [] { RectifiedView::referenceRotation(kCamera, 99); }},
        {"view name 99", [] { rectificationViewName(99); }},
        {"view from name", [] { rectificationViewFromName("fisheye"); }},
        {"frame name 99", [] { rectificationFrameName(99); }},
        {"frame from name", [] { rectificationFrameFromName("sideways"); }},
        {"maps: view 99",
         [&] { computeRectificationMaps(kCamera, 99, Size(64, 48), 90, 0, 0, map1, map2); }},
        {"rectify an empty image", [&] { rectifyImage(Mat(), kCamera, RectifiedView(), out); }},
        {"rectify with interpolation 99",
         [&] { rectifyImage(Mat(48, 64, CV_8UC1, Scalar(0)), kCamera, RectifiedView(), out, 99); }},
        {"image elevation of an empty size", [] { imageMaxElevation(kCamera, Size(0, 0)); }},
        {"Mei fit: negative elevation", [] { fitMeiModel(kCamera, -0.5); }},
        {"Mei fit: NaN elevation", [] { fitMeiModel(kCamera, kNaN); }},
        {"Mei fit: frame 99", [] { fitMeiModel(kCamera, 1.0, 0.1, 99); }},
        {"Kannala-Brandt fit: NaN tolerance", [] { fitKannalaBrandt(kCamera, 1.0, kNaN); }},
        {"COLMAP: empty image size",
         [] { colmapCamerasTxt(fitKannalaBrandt(kCamera, 1.0), Size(0, 0), "equiangular"); }},
        {"Kalibr: empty image size",
         [] { kalibrOmniCamchain(fitMeiModel(kCamera, 1.0), Size(-1, 480), "equiangular"); }},
        {"vanishing direction: NaN minimum angle",
         [] {
             Vec3d d;
             vanishingDirection(Vec3d(1, 0, 0), Vec3d(0, 1, 0), d, kNaN);
         }},
    });
}

TEST_CASE("API validation: documented failures are results, not garbage", "[api]") {
    // These report bad input through their result, as documented: false or an empty list.
    Point2d p(-1, -1);
    CHECK_FALSE(paracatadioptricProject(kPara, Vec3d(kNaN, 0, 1), p));
    CHECK_FALSE(paracatadioptricProject(kPara, Vec3d(0, 0, 0), p));
    std::vector<Point2d> points(3);
    CHECK(vanishingPoints(kCamera, Vec3d(0, 0, 0), points) == 0);
    CHECK(points.empty());
    CHECK(vanishingPoints(kCamera, Vec3d(kNaN, 0, 1), points) == 0);
    Vec3d d(7, 7, 7);
    CHECK_FALSE(vanishingDirection(Vec3d(1, 0, 0), Vec3d(kNaN, 1, 0), d));
    CHECK(d == Vec3d(7, 7, 7));
    CHECK(std::isnan(angleBetweenLines(Vec3d(0, 0, 0), Vec3d(1, 0, 0))));
    std::vector<LineImageCandidate> out(2);
    CHECK(solveLineImageThreePoints(MODEL_PARA, 0, {{1, 2}, {kNaN, 3}, {4, 5}}, &out) == 0);
    CHECK(out.empty());
}

TEST_CASE("API validation: synthetic scenes and the detector", "[api][detector]") {
    const Scene scene = Scene::corridor();
    const cv::Ptr<LineImageDetector> detector = LineImageDetector::create();
    DetectionResult result;
    const Mat image(48, 64, CV_8UC1, Scalar(0));
    expectAllThrow({
        {"render an empty size",
         [&] { renderSyntheticImage(kCamera, Size(0, 10), scene, presetPose(scene, 0)); }},
        {"preset view 9", [&] { presetPose(scene, 9); }},
        {"r_vl for an empty image", [] { rvlForImage(Size(0, 0), 0.5); }},
        {"r_vl fraction NaN", [] { rvlForImage(Size(64, 48), kNaN); }},
        {"detect an empty image",
         [&] { detector->detect(Mat(), MODEL_PARA, Point2d(0, 0), result); }},
        {"detect: perspective",
         [&] { detector->detect(image, MODEL_PERSPECTIVE, Point2d(30, 20), result); }},
        {"detect: principal point outside",
         [&] { detector->detect(image, MODEL_PARA, Point2d(100, 20), result); }},
        {"detect: mask of another size",
         [&] {
             detector->detect(image, MODEL_PARA, Point2d(30, 20), result,
                              Mat(10, 10, CV_8UC1, Scalar(255)));
         }},
        {"detector: negative threshold",
         [] {
             LineImageDetector::Params p;
             p.thresholdPx = -1;
             LineImageDetector::create(p);
         }},
    });
}

TEST_CASE("API validation: the detector on images of 1 to 7 pixels finds nothing",
          "[api][detector]") {
    // Found by the bad-input review: the automatic valid area read 4x4 corners, out of bounds
    // below 4 px (a raw ROI assertion). Tiny images are valid input without line-images.
    const cv::Ptr<LineImageDetector> detector = LineImageDetector::create();
    for (int side = 1; side <= 7; ++side)
        for (int value : {0, 128, 255}) {
            INFO("side " << side << " value " << value);
            const Mat image(side, side + 1, CV_8UC1, Scalar(value));
            DetectionResult result;
            REQUIRE_NOTHROW(detector->detect(image, MODEL_EQUIANGULAR,
                                             Point2d(side / 2.0, (side - 1) / 2.0), result));
            CHECK_FALSE(result.found());
        }
}
