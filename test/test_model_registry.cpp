// SPDX-License-Identifier: Apache-2.0
// The camera-model registry is open: an eighth model, defined here and nowhere in src/, is
// registered at run time and then goes through everything a built-in model goes through —
// names, pixel <-> ray, the line-image distances of LineImage and of the detector's kernel, the
// minimal solvers, and detection on a rendered corridor. This is what the "Adding a model" note
// of modules/omnilines/src/models/camera_models.hpp describes. It is its own executable
// (omnilines_registry_tests) so that the main suite keeps exactly the seven built-in models.
#include <catch2/catch.hpp>
#include <cmath>
#include <opencv2/omnilines/line_image.hpp>
#include <opencv2/omnilines/line_image_detector.hpp>
#include <opencv2/omnilines/minimal_solvers.hpp>
#include <opencv2/omnilines/model_selection.hpp>
#include <opencv2/omnilines/synthetic_scene.hpp>
#include <random>

#include "geometry/line_image_geometry.hpp"
#include "models/camera_models.hpp"

using namespace cv::omnilines;
using models::ModelParams;

namespace {

/** A test-only fisheye: r = c tan(phi / 3), c = 3 f, the stereographic law r = 2 f tan(phi / 2)
    with a third instead of a half. At phi = 90 deg r = c tan(30 deg) = c / sqrt(3), so r_vl = R
    gives c = sqrt(3) R; phi < 180 deg images r < c tan(60 deg) = 3 R.
    alpha = -r cot(phi), phi = 3 atan(t), t = r / c:
      alpha'  = -cot(phi) + r phi' / sin^2(phi),              phi'  = 3 / (c (1 + t^2)),
      alpha'' = (2 phi' + r phi'') / sin^2(phi) - 2 r phi'^2 cos(phi) / sin^3(phi),
                                                             phi'' = -6 t / (c^2 (1 + t^2)^2).
    Near the axis, with cot(x) ~ 1/x - x/3 and atan(t) ~ t - t^3/3: alpha ~ -c/3 + 8 c t^2 / 9. */
struct Tritangent : models::ModelDefaults<Tritangent> {
    static constexpr const char* name = "tritangent";
    static constexpr const char* aliases = "tri-tangent, tan3";
    static constexpr const char* formula = "r = 3 f tan(phi/3)";
    static constexpr const char* parameter = "own parameter: f = r_vl / sqrt(3)";

    static double c(const ModelParams& p) { return std::sqrt(3.0) * p.R; }
    static double radius(double phi, const ModelParams& p) { return c(p) * std::tan(phi / 3); }
    static double elevation(double r, const ModelParams& p) { return 3 * std::atan(r / c(p)); }
    static double alpha(double r, const ModelParams& p) {
        const double t = r / c(p);
        if (t < 1e-4) return -c(p) / 3 + 8 * c(p) * t * t / 9;
        const double phi = elevation(r, p);
        return -r * std::cos(phi) / std::sin(phi);
    }
    static double dAlpha(double r, const ModelParams& p) {
        const double cc = c(p), t = r / cc;
        if (t < 1e-4) return 16 * t / 9;
        const double phi = elevation(r, p), s = std::sin(phi);
        const double d1 = 3 / (cc * (1 + t * t));
        return -std::cos(phi) / s + r * d1 / (s * s);
    }
    static double d2Alpha(double r, const ModelParams& p) {
        const double cc = c(p), t = r / cc;
        if (t < 1e-4) return 16 / (9 * cc);
        const double phi = elevation(r, p), s = std::sin(phi), co = std::cos(phi);
        const double d1 = 3 / (cc * (1 + t * t));
        const double d2 = -6 * t / (cc * cc * (1 + t * t) * (1 + t * t));
        return (2 * d1 + r * d2) / (s * s) - 2 * r * d1 * d1 * co / (s * s * s);
    }
    static double maxElevation(const ModelParams&) { return models::kPi; }
    static double native(const ModelParams& p) { return p.R / std::sqrt(3.0); }
    static ModelParams fromNative(double f, double) { return ModelParams{std::sqrt(3.0) * f, 0}; }
};

//! The id of the test model, registered on first use (once per process).
int tritangent() {
    static const int id = models::registerModel<Tritangent>();
    return id;
}

const cv::Point2d kPP(255.6, 191.3);

//! Central difference of f at x with step h.
template <class F>
double centralDifference(F f, double x, double h) {
    return (f(x + h) - f(x - h)) / (2 * h);
}

}  // namespace

TEST_CASE("registry: a model registered from a test file gets the next id and its names",
          "[registry]") {
    const int id = tritangent();
    CHECK(id == CAMERA_MODEL_COUNT);
    CHECK(cameraModelCount() == CAMERA_MODEL_COUNT + 1);
    CHECK(cameraModelName(id) == "tritangent");
    CHECK(cameraModelFromName("tritangent") == id);
    CHECK(cameraModelFromName("tan3") == id);  // aliases, as "equidistant" for equiangular
    CHECK(cameraModelFromName("tri-tangent") == id);
    CHECK(cameraModelAliases(id) == std::vector<std::string>{"tri-tangent", "tan3"});
    CHECK(cameraModelNames().back() == "tritangent");
    CHECK(cameraModelDescription(id).find("r = 3 f tan(phi/3)") == 0);
    CHECK(cameraModelHasRvl(id));
    CHECK_FALSE(cameraModelNeedsHyperFocal(id));
    CHECK(cameraModelFamily(id) == "tritangent");
    // The built-in ids are untouched, and a name cannot be taken twice.
    CHECK(cameraModelFromName("equidistant") == MODEL_EQUIANGULAR);
    CHECK_THROWS_AS(models::registerModel<Tritangent>(), cv::Exception);
    CHECK_THROWS_AS(CameraModel(id + 1, 300, kPP), cv::Exception);
}

TEST_CASE("registry: the test model's camera, pixel <-> ray and alpha derivatives", "[registry]") {
    const int id = tritangent();
    const double R = 300;
    const CameraModel cam(id, R, kPP);
    CHECK(cam.name() == "tritangent");
    CHECK(cam.mirrorSign() == 1);
    CHECK_FALSE(cam.isCatadioptric());
    CHECK(cam.nativeParameter() == Approx(R / std::sqrt(3.0)).epsilon(1e-14));
    const CameraModel back = CameraModel::fromNativeParameter(id, cam.nativeParameter(), kPP);
    CHECK(back.rvl() == Approx(R).epsilon(1e-14));
    CHECK(cam.maxRadius() == Approx(3 * R).epsilon(1e-12));
    // r_vl is the image of the 90-degree rays and alpha vanishes there [BC eq 8].
    CHECK(cam.elevationFromRadius(R) == Approx(models::kPi / 2).epsilon(1e-14));
    CHECK(std::abs(cam.alpha(R)) < 1e-12 * R);
    // YAML round trip through the registered name.
    cv::FileStorage out("tritangent.yaml", cv::FileStorage::WRITE | cv::FileStorage::MEMORY);
    out << "camera"
        << "{";
    cam.write(out);
    out << "}";
    const std::string text = out.releaseAndGetString();
    cv::FileStorage in(text, cv::FileStorage::READ | cv::FileStorage::MEMORY);
    CameraModel read;
    read.read(in["camera"]);
    CHECK(read.type() == id);
    CHECK(read.rvl() == R);

    int checked = 0;
    for (double dx = -2.9 * R; dx <= 2.9 * R; dx += 0.1 * R) {
        for (double dy = -2.9 * R; dy <= 2.9 * R; dy += 0.1 * R) {
            const double r = std::hypot(dx, dy);
            if (r > 2.9 * R) continue;
            const cv::Point2d px(kPP.x + dx, kPP.y + dy);
            cv::Vec3d ray;
            REQUIRE(cam.pixelToRay(px, ray));
            cv::Point2d again;
            REQUIRE(cam.rayToPixel(ray, again));
            CHECK(cv::norm(again - px) < 1e-9 * std::max(1.0, r));
            if (r > 1) {  // rays are proportional to (x, s y, -alpha(r)) [BC eq 5-6]
                cv::Vec3d expected(dx, dy, -cam.alpha(r));
                expected /= cv::norm(expected);
                CHECK(cv::norm(ray - expected) < 1e-12);
            }
            ++checked;
        }
    }
    CHECK(checked > 2000);
    // Analytic derivatives against central differences, including the series near the axis.
    for (double r : {1e-3, 0.2 * R, 0.7 * R, R, 1.6 * R, 2.5 * R}) {
        INFO("r " << r);
        const double h = 1e-4 * std::max(r, 1.0);
        const auto a = [&](double x) { return cam.alpha(x); };
        const auto d = [&](double x) { return cam.dAlpha(x); };
        CHECK(cam.dAlpha(r) == Approx(centralDifference(a, r, h)).epsilon(1e-6).margin(1e-9));
        CHECK(cam.d2Alpha(r) == Approx(centralDifference(d, r, h)).epsilon(1e-6).margin(1e-9));
    }
    // The gradient quantities of [BC Table 5] come from the defaults: K1 = alpha'(R).
    const models::ModelOps& ops = models::modelOps(id);
    CHECK(ops.K1(ModelParams{R, 0}) == Approx(cam.dAlpha(R)).epsilon(1e-14));
    CHECK(ops.K1(ModelParams{1, 0}) == Approx(ops.K1(ModelParams{R, 0})).epsilon(1e-12));
}

TEST_CASE("registry: line-image distances of the test model, LineImage and detector kernel",
          "[registry]") {
    const int id = tritangent();
    const double R = 250;
    const CameraModel cam(id, R, kPP);
    const cv::Vec3d n = cv::normalize(cv::Vec3d(0.3, -0.5, 0.6));
    const LineImage line(cam, n);
    CHECK_FALSE(line.hasConic());
    CHECK_THROWS_AS(line.conic(), cv::Exception);
    CHECK_THROWS_AS(line.equisolidQuartic(), cv::Exception);
    const std::vector<std::vector<cv::Point2d> > pieces = line.samplePolylines(2.0, 2.5 * R);
    REQUIRE(!pieces.empty());
    std::vector<cv::Point2d> on;
    for (const auto& piece : pieces) on.insert(on.end(), piece.begin(), piece.end());
    REQUIRE(on.size() > 100);

    // The detector's kernel: rays at r_vl = R through the model's jet, the first-order distance.
    const detection::ModelEval eval(id, 0.0);
    std::vector<float> x, y;
    std::vector<int> idx;
    for (size_t i = 0; i < on.size(); ++i) {
        // LineImage: on the curve, the distances vanish; one pixel along the gradient is 1 px.
        const cv::Point2d& p = on[i];
        CHECK(std::abs(line.approximateDistance(p)) < 1e-6);
        const cv::Vec2d g = line.distanceGradient(p);
        const cv::Point2d step = cv::Point2d(g[0], g[1]) * (1.0 / cv::norm(g));
        CHECK(std::abs(line.approximateDistance(p + step)) == Approx(1.0).margin(0.02));
        x.push_back(static_cast<float>(p.x + step.x));  // pixels, as the detector's chains
        y.push_back(static_cast<float>(p.y + step.y));
        idx.push_back(static_cast<int>(i));
    }
    detection::PointRays rays;
    detection::computeRays(eval, R, x.data(), y.data(), idx, kPP, rays);
    int valid = 0;
    for (size_t i = 0; i < idx.size(); ++i) {
        if (!rays.valid[i]) continue;
        ++valid;
        CHECK(detection::approximateDistance(rays, i, n) == Approx(1.0).margin(0.02));
    }
    CHECK(valid == static_cast<int>(idx.size()));
    // The jet the kernel uses agrees with the camera's own functions.
    models::AlphaJet j;
    eval.ops->jet(0.8 * R, eval.params(R), j);
    CHECK(j.alpha == Approx(cam.alpha(0.8 * R)).epsilon(1e-14));
    CHECK(j.d1 == Approx(cam.dAlpha(0.8 * R)).epsilon(1e-14));
    CHECK(j.d2 == Approx(cam.d2Alpha(0.8 * R)).epsilon(1e-14));
    CHECK(eval.maxRadius(R) == Approx(3 * R).epsilon(1e-12));
}

TEST_CASE("registry: the minimal solvers run on the test model", "[registry]") {
    const int id = tritangent();
    std::mt19937 rng(15);
    std::uniform_real_distribution<double> uni(-1, 1);
    int exact = 0, firstOrder = 0, secondOrder = 0, samples = 0;
    for (int trial = 0; trial < 40; ++trial) {
        const double R = 150 + 200 * (uni(rng) + 1) / 2;
        const CameraModel cam(id, R, cv::Point2d(0, 0));
        const cv::Vec3d n = cv::normalize(cv::Vec3d(uni(rng), uni(rng), 0.4 + 0.5 * uni(rng)));
        const LineImage line(cam, n);
        const auto pieces = line.samplePolylines(1.0, 1.6 * R);
        if (pieces.empty() || pieces.front().size() < 60) continue;
        const std::vector<cv::Point2d>& pts = pieces.front();
        ++samples;
        const size_t a = pts.size() / 6, b = pts.size() / 2, c = pts.size() - 1 - pts.size() / 6;
        // Three points [BC eq 13], by the default scan of the plumb-line function: exact.
        std::vector<LineImageCandidate> out;
        solveLineImageThreePoints(id, 0, {pts[a], pts[b], pts[c]}, &out);
        for (const LineImageCandidate& k : out)
            if (std::abs(k.rvl / R - 1) < 1e-9 && std::abs(std::abs(k.normal.dot(n)) - 1) < 1e-9)
                ++exact;
        // Two points and gradients [BC eq 28, 31] with the default K1, K2: approximations of
        // alpha about r_vl, close for points near the vanishing-line circle.
        std::vector<cv::Point2d> two = {pts[a], pts[c]};
        std::vector<cv::Vec2d> grads;
        for (const cv::Point2d& p : two) grads.push_back(line.distanceGradient(p));
        solveLineImageTwoPointsGradients(id, 0, 1, two, grads, &out);
        if (out.size() == 1 && std::abs(out[0].rvl / R - 1) < 0.25) ++firstOrder;
        solveLineImageTwoPointsGradients(id, 0, 2, two, grads, &out);
        if (out.size() == 1 && std::abs(out[0].rvl / R - 1) < 0.1) ++secondOrder;
    }
    INFO("samples " << samples << " exact " << exact << " first " << firstOrder << " second "
                    << secondOrder);
    REQUIRE(samples >= 20);
    CHECK(exact == samples);
    CHECK(firstOrder >= 0.8 * samples);
    CHECK(secondOrder >= 0.8 * samples);
}

TEST_CASE("registry: the scan solver agrees with the closed forms of the built-in models",
          "[registry]") {
    // The default three-point entry used by the test model, run on built-in models whose
    // closed-form solvers [BC Table 3] are the reference.
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> uni(-1, 1);
    for (int model :
         {MODEL_STEREOGRAPHIC, MODEL_EQUIANGULAR, MODEL_ORTHOGRAPHIC, MODEL_EQUISOLID}) {
        INFO(cameraModelName(model));
        int compared = 0;
        for (int trial = 0; trial < 20; ++trial) {
            const CameraModel cam(model, 300, cv::Point2d(0, 0));
            const cv::Vec3d n = cv::normalize(cv::Vec3d(uni(rng), uni(rng), 0.5 + 0.4 * uni(rng)));
            const auto pieces = LineImage(cam, n).samplePolylines(1.0, 0.95 * 300);
            if (pieces.empty() || pieces.front().size() < 60) continue;
            const auto& p = pieces.front();
            const std::vector<cv::Point2d> three = {p[p.size() / 8], p[p.size() / 2],
                                                    p[p.size() - 1 - p.size() / 8]};
            std::vector<LineImageCandidate> closed, scanned;
            solveLineImageThreePoints(model, 0, three, &closed);
            models::solveThreePointsByScan(model, 0, three, &scanned);
            bool found = false;
            for (const LineImageCandidate& s : scanned)
                if (std::abs(s.rvl / 300 - 1) < 1e-9) found = true;
            CHECK(found);
            for (const LineImageCandidate& k : closed) {
                bool matched = false;
                for (const LineImageCandidate& s : scanned)
                    if (std::abs(s.rvl / k.rvl - 1) < 1e-7) matched = true;
                CHECK(matched);
            }
            ++compared;
        }
        CHECK(compared >= 10);
    }
}

TEST_CASE("registry: detection on a rendered corridor of the test model", "[registry]") {
    const int id = tritangent();
    const cv::Size size(512, 384);
    const double rvl = rvlForImage(size, 0.7);
    const CameraModel cam(id, rvl, kPP);
    const Scene scene = Scene::corridor();
    const SyntheticImage truth =
        renderSyntheticImage(cam, size, scene, presetPose(scene, VIEW_VERTICAL), RenderParams());
    DetectionResult res;
    LineImageDetector::create()->detect(truth.image, id, kPP, res);
    INFO("r_vl " << res.rvl << " true " << rvl << " line-images " << res.lines.size());
    REQUIRE(res.found());
    CHECK(res.model == id);
    CHECK(std::abs(res.rvl / rvl - 1) < 0.02);
    CHECK(res.lines.size() >= 6);
    // Every detected line-image lies on a truth line.
    int onTruth = 0;
    for (const auto& l : res.lines) {
        double best = 180;
        for (const SyntheticSegment& s : truth.lines)
            best = std::min(
                best, std::acos(std::min(1.0, std::abs(l.normal.dot(s.normal)))) * 180 / CV_PI);
        if (best < 2) ++onTruth;
    }
    CHECK(onTruth >= 0.8 * res.lines.size());
}
