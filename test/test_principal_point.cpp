// SPDX-License-Identifier: Apache-2.0
// The principal point from the line-images: the derivative of the residual with respect to the
// centred point, exact recovery by refinePrincipalPoint on noise-free line-images, the
// valid-area circle, the score, and estimatePrincipalPoint on rendered images.
#include <catch2/catch.hpp>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <opencv2/omnilines/principal_point.hpp>
#include <opencv2/omnilines/synthetic_lines.hpp>
#include <opencv2/omnilines/synthetic_scene.hpp>

#include "geometry/line_image_geometry.hpp"
#include "test_support.hpp"

using namespace cv::omnilines;
using namespace cv::omnilines::detection;

namespace {

const int kModels[] = {MODEL_PARA,          MODEL_HYPER,        MODEL_EQUIANGULAR,
                       MODEL_STEREOGRAPHIC, MODEL_ORTHOGRAPHIC, MODEL_EQUISOLID};

//! A detection made of the noise-free points of simulated line-images.
DetectionResult exactDetection(const CameraModel& cam, cv::Point2d pp, double rvl, uint64 seed) {
    SyntheticLineParams sp;
    sp.lines = 10;
    sp.pointsPerLine = 100;
    sp.arcDegrees = 70;
    sp.maxElevationDegrees = 78;  // orthographic points within 98.5 % of r_vl (sin 78 deg)
    sp.minNormalZ = 0.2;
    sp.seed = seed;
    DetectionResult d =
        omnilines_test::detectionOfLines(cam, simulateLineImages(cam, sp), pp, rvl, true);
    for (DetectedLineImage& l : d.lines) {
        // Start the normals about 0.5 deg away.
        l.normal += cv::Vec3d(0.006, -0.004, 0.003);
        l.normal /= cv::norm(l.normal);
    }
    return d;
}

SyntheticImage renderCorridor(int model, double rvl, cv::Point2d pp, int view, uint64 seed) {
    const Scene scene = Scene::corridor();
    const CameraModel camera(model, rvl, pp, model == MODEL_HYPER ? rvl : 0);
    RenderParams rp;
    rp.maxElevationDegrees = model == MODEL_ORTHOGRAPHIC ? 0 : 105;
    rp.noiseSeed = seed;
    rp.adaptive = true;
    return renderSyntheticImage(camera, cv::Size(640, 480), scene,
                                presetPose(scene, view).perturbed(scene, 2.0, 0.1, seed), rp);
}

}  // namespace

TEST_CASE("principal point: residual derivative with respect to the centred point",
          "[principal_point]") {
    cv::RNG rng(11);
    for (int model : kModels) {
        const double R = 400;
        const ModelEval m(model, model == MODEL_HYPER ? 350 : 0);
        double worst = 0;
        for (int t = 0; t < 200; ++t) {
            // Points within 80 % of the domain radius (orthographic r < R, equisolid r < sqrt2 R).
            const double rMax = std::min(0.8 * m.maxRadius(R), 1.5 * R);
            const double r = rng.uniform(1.0, rMax), a = rng.uniform(0.0, 2 * CV_PI);
            const double cx = r * std::cos(a), cy = r * std::sin(a);
            cv::Vec3d n(rng.uniform(-1.0, 1.0), rng.uniform(-1.0, 1.0), rng.uniform(0.1, 1.0));
            n /= cv::norm(n);
            cv::Vec2d dc;
            const double e = residualWithPointGradient(m, cx, cy, R, n, nullptr, nullptr, &dc);
            if (!std::isfinite(e) || std::abs(e) > 1e4) continue;
            const double h = 1e-4;
            const double fx = (residualWithPointGradient(m, cx + h, cy, R, n, 0, 0, 0) -
                               residualWithPointGradient(m, cx - h, cy, R, n, 0, 0, 0)) /
                              (2 * h);
            const double fy = (residualWithPointGradient(m, cx, cy + h, R, n, 0, 0, 0) -
                               residualWithPointGradient(m, cx, cy - h, R, n, 0, 0, 0)) /
                              (2 * h);
            const double scale = std::max(1.0, std::abs(fx) + std::abs(fy));
            worst = std::max(worst, std::max(std::abs(dc[0] - fx), std::abs(dc[1] - fy)) / scale);
        }
        INFO(cameraModelName(model));
        CHECK(worst < 1e-6);  // measured below 2e-8 for every model
    }
}

TEST_CASE("principal point: exact recovery from noise-free line-images, every model",
          "[principal_point]") {
    const cv::Point2d truth(523.25, 371.5);
    for (int model : kModels) {
        const double R = 400;
        const CameraModel cam(model, R, truth, model == MODEL_HYPER ? 350 : 0);
        DetectionResult d = exactDetection(cam, truth + cv::Point2d(4, -3), 1.02 * R, 5);
        REQUIRE(d.lines.size() == 10);
        cv::Point2d pp = d.principalPoint;
        double rvl = 0;
        cv::Matx22d cov;
        // Two rounds (the second from the first's result), as estimatePrincipalPoint does.
        for (int round = 0; round < 2; ++round) {
            REQUIRE(refinePrincipalPoint(d, 20, 32, pp, rvl, cov));
            d.principalPoint = pp;
            d.rvl = rvl;
        }
        INFO(cameraModelName(model) << " pp " << pp << " rvl " << rvl);
        CHECK(cv::norm(pp - truth) < 1e-3);  // measured below 1e-5 px
        CHECK(std::abs(rvl / R - 1) < 1e-6);
        // No noise: the covariance is tiny but finite.
        CHECK(std::sqrt(cov(0, 0) + cov(1, 1)) < 1e-3);
    }
}

TEST_CASE("principal point: bad arguments", "[principal_point]") {
    DetectionResult empty;
    cv::Point2d pp;
    double rvl;
    cv::Matx22d cov;
    CHECK_THROWS_AS(refinePrincipalPoint(empty, 20, 32, pp, rvl, cov), cv::Exception);
    const CameraModel cam(MODEL_PARA, 300, cv::Point2d(320, 240));
    const DetectionResult d = exactDetection(cam, cv::Point2d(320, 240), 300, 3);
    CHECK_THROWS_AS(refinePrincipalPoint(d, 0, 32, pp, rvl, cov), cv::Exception);
    CHECK_THROWS_AS(refinePrincipalPoint(d, 20, 0, pp, rvl, cov), cv::Exception);
    DetectionResult r;
    PrincipalPointEstimate est;
    CHECK_THROWS_AS(
        estimatePrincipalPoint(cv::Ptr<LineImageDetector>(), cv::Mat(), MODEL_PARA, r, est),
        cv::Exception);
    PrincipalPointParams p;
    p.startFromImageCentre = p.startFromValidArea = false;
    CHECK_THROWS_AS(estimatePrincipalPoint(LineImageDetector::create(),
                                           cv::Mat(100, 100, CV_8UC1, cv::Scalar(0)), MODEL_PARA, r,
                                           est, cv::noArray(), p),
                    cv::Exception);
    CHECK_THROWS_AS(principalPointStatusName(7), cv::Exception);
    CHECK(principalPointStatusName(PRINCIPAL_POINT_ILL_CONDITIONED) == "ill_conditioned");
    CHECK_THROWS_AS(scoreDetections({d}, 0), cv::Exception);
}

TEST_CASE("principal point: circle of the valid-area border", "[principal_point]") {
    cv::Mat mask(480, 640, CV_8UC1, cv::Scalar(0));
    // A disc cut by the top and bottom of the frame, drawn with 1/16 px precision.
    cv::circle(mask, cv::Point(330 * 16 + 5, 231 * 16 + 12), 260 * 16, cv::Scalar(255), -1,
               cv::LINE_8, 4);
    cv::Point2d c;
    double r = 0;
    REQUIRE(fitValidAreaCircle(mask, c, r));
    CHECK(cv::norm(c - cv::Point2d(330 + 5 / 16.0, 231 + 12 / 16.0)) < 0.5);  // measured 0.1 px
    CHECK(std::abs(r - 260) < 1.0);
    // The whole frame valid: no border inside the frame, no circle.
    CHECK_FALSE(fitValidAreaCircle(cv::Mat(480, 640, CV_8UC1, cv::Scalar(255)), c, r));
    // A square is not a circle.
    cv::Mat square(480, 640, CV_8UC1, cv::Scalar(0));
    cv::rectangle(square, cv::Rect(100, 100, 300, 300), cv::Scalar(255), -1);
    CHECK_FALSE(fitValidAreaCircle(square, c, r));
    CHECK_THROWS_AS(fitValidAreaCircle(cv::Mat(), c, r), cv::Exception);
}

TEST_CASE("principal point: score of exact and of wrong detections", "[principal_point]") {
    const cv::Point2d pp(320, 240);
    const CameraModel cam(MODEL_EQUIANGULAR, 300, pp);
    DetectionResult exact = exactDetection(cam, pp, 300, 9);
    // The true normals instead of the perturbed starts of exactDetection.
    SyntheticLineParams sp;
    sp.lines = 10;
    sp.pointsPerLine = 100;
    sp.arcDegrees = 70;
    sp.maxElevationDegrees = 78;
    sp.minNormalZ = 0.2;
    sp.seed = 9;
    const std::vector<SyntheticLine> truth = simulateLineImages(cam, sp);
    for (size_t i = 0; i < truth.size(); ++i) exact.lines[i].normal = truth[i].normal;
    DetectionResult wrongRvl = exact;
    wrongRvl.rvl = 330;
    DetectionResult nothing;
    const std::vector<double> s = scoreDetections({exact, wrongRvl, nothing}, 1.5);
    // Exact: only the penalty, 1.5^2 (1 + 2 * 10) / 1000 points.
    CHECK(s[0] == Approx(2.25 * 21 / 1000).epsilon(1e-6));
    CHECK(s[1] > 5 * s[0]);
    CHECK(s[2] == Approx(2.25));
}

TEST_CASE("principal point: estimated on rendered images 15 px off the centre",
          "[principal_point][detector]") {
    const cv::Point2d truth(319.5 + 12, 239.5 - 9);
    for (int model : {MODEL_EQUIANGULAR, MODEL_PARA}) {
        const SyntheticImage img = renderCorridor(model, 250, truth, VIEW_CORRIDOR, 17);
        DetectionResult res;
        PrincipalPointEstimate est;
        estimatePrincipalPoint(LineImageDetector::create(), img.image, model, res, est);
        INFO(cameraModelName(model)
             << " estimate " << est.principalPoint << " start " << est.startName << " sd "
             << est.standardDeviationPx << " " << est.reason);
        REQUIRE(res.found());
        CHECK(est.status == PRINCIPAL_POINT_ESTIMATED);
        CHECK(res.principalPoint == est.principalPoint);
        CHECK(cv::norm(est.principalPoint - truth) < 2.0);  // measured
        // r_vl as good as with the true point (para: 1.5 % off 250 px even then, 640x480).
        DetectionResult atTruth;
        LineImageDetector::create()->detect(img.image, model, truth, atTruth);
        CHECK(std::abs(res.rvl / atTruth.rvl - 1) < 0.005);  // measured
    }
}

TEST_CASE("principal point: ill-conditioned when the line-images do not fix it",
          "[principal_point][detector]") {
    const cv::Point2d truth(319.5 + 12, 239.5 - 9);
    const SyntheticImage img = renderCorridor(MODEL_EQUIANGULAR, 250, truth, VIEW_CORRIDOR, 17);
    // Only a small window of the image: a few short arcs.
    cv::Mat mask(img.image.size(), CV_8UC1, cv::Scalar(0));
    cv::rectangle(mask, cv::Rect(420, 60, 110, 110), cv::Scalar(255), -1);
    DetectionResult res;
    PrincipalPointEstimate est;
    estimatePrincipalPoint(LineImageDetector::create(), img.image, MODEL_EQUIANGULAR, res, est,
                           mask);
    INFO("estimate " << est.principalPoint << " sd " << est.standardDeviationPx << " "
                     << est.reason);
    CHECK(est.status == PRINCIPAL_POINT_ILL_CONDITIONED);
    CHECK_FALSE(est.reason.empty());
    CHECK(est.principalPoint == est.start);
}

TEST_CASE("principal point: the border's centre fused as a prior, and refused when it disagrees",
          "[principal_point][detector]") {
    const cv::Point2d truth(319.5 + 6, 239.5 - 4);
    const Scene scene = Scene::corridor();
    const CameraModel camera(MODEL_EQUIANGULAR, 250, truth);
    RenderParams rp;
    rp.maxElevationDegrees = 105;
    rp.rimBand = true;
    rp.noiseSeed = 5;
    const SyntheticImage img =
        renderSyntheticImage(camera, cv::Size(640, 480), scene,
                             presetPose(scene, VIEW_CORRIDOR).perturbed(scene, 2.0, 0.1, 5), rp);
    DetectionResult res;
    PrincipalPointEstimate est;
    estimatePrincipalPoint(LineImageDetector::create(), img.image, MODEL_EQUIANGULAR, res, est);
    INFO("estimate " << est.principalPoint << " start " << est.start << " sd "
                     << est.standardDeviationPx << " " << est.reason);
    CHECK(est.startName == "valid_area_circle");
    CHECK(est.status == PRINCIPAL_POINT_ESTIMATED);
    CHECK(est.borderPriorUsed);
    CHECK(cv::norm(est.principalPoint - truth) < 1.0);  // measured 0.2 px
    // The prior has a floor: the fused deviation is at most the border's own (1.44 px here).
    CHECK(est.standardDeviationPx <= 0.003 * 480 + 1e-9);

    // Without the prior the lines alone decide, from the same start.
    PrincipalPointParams noPrior;
    noPrior.borderCentreFraction = 0;
    estimatePrincipalPoint(LineImageDetector::create(), img.image, MODEL_EQUIANGULAR, res, est,
                           cv::noArray(), noPrior);
    CHECK_FALSE(est.borderPriorUsed);
    CHECK(est.status == PRINCIPAL_POINT_ESTIMATED);
    CHECK(cv::norm(est.principalPoint - truth) < 1.0);

    // A user mask whose border is a circle 25 px off the point: the two disagree by far more
    // than their deviations, so the border is not fused and the lines move the point back.
    cv::Mat mask(img.image.size(), CV_8UC1, cv::Scalar(0));
    cv::circle(mask, cv::Point(cvRound(truth.x) + 25, cvRound(truth.y)), 200, cv::Scalar(255), -1);
    estimatePrincipalPoint(LineImageDetector::create(), img.image, MODEL_EQUIANGULAR, res, est,
                           mask);
    CHECK(est.startName == "valid_area_circle");
    CHECK(cv::norm(est.start - truth) > 20);
    CHECK_FALSE(est.borderPriorUsed);
    CHECK(est.status == PRINCIPAL_POINT_ESTIMATED);
    // Measured 2.37 px (from 25 px): the mask also cuts the outer arcs, which fix the point best.
    CHECK(cv::norm(est.principalPoint - truth) < 3.0);
}
