// SPDX-License-Identifier: Apache-2.0
// The radial distortion on top of a model (doc/derivations/radial-distortion.md): the warp keeps
// r = r_vl at 90 deg, no terms is the ideal model exactly, pixel <-> ray round trips, and the
// closed-form alpha_d and its derivatives (CameraModel and the detector's kernel ModelEval)
// against central differences of the profile itself.
#include <catch2/catch.hpp>
#include <cmath>
#include <opencv2/omnilines/camera_model.hpp>

#include "geometry/line_image_geometry.hpp"
#include "models/radial_distortion.hpp"

using namespace cv::omnilines;

namespace {

const double kPi = 3.14159265358979323846;

//! Every model with an r_vl, as a camera with r_vl = 300 px (hyper with f = 400).
std::vector<CameraModel> idealCameras() {
    std::vector<CameraModel> out;
    for (int t = 0; t < CAMERA_MODEL_COUNT; ++t) {
        if (!cameraModelHasRvl(t)) continue;
        out.emplace_back(t, 300.0, cv::Point2d(512, 384), cameraModelNeedsHyperFocal(t) ? 400 : 0);
    }
    return out;
}

//! Terms that move r(theta) by several pixels inside the image and tens of pixels beyond r_vl.
const std::vector<double> kTerms = {0.3, -0.1};

}  // namespace

TEST_CASE("radial distortion: no terms is the ideal model, exactly", "[distortion]") {
    for (const CameraModel& c : idealCameras()) {
        const CameraModel z = c.withDistortion({0.0, 0.0});
        CHECK(z.distortion().empty());
        for (double r : {0.0, 10.0, 150.0, 299.0}) {
            if (r >= c.maxRadius()) continue;
            CHECK(z.alpha(r) == c.alpha(r));
            CHECK(z.dAlpha(r) == c.dAlpha(r));
        }
    }
}

TEST_CASE("radial distortion: r_vl stays the 90 deg radius and pixel <-> ray round trips",
          "[distortion]") {
    for (const CameraModel& ideal : idealCameras()) {
        const CameraModel c = ideal.withDistortion(kTerms);
        INFO(c.name());
        REQUIRE(c.distortion().size() == 2);
        // r_u(R) = R for any terms [doc/derivations/radial-distortion.md]
        CHECK(c.elevationFromRadius(300.0) == Approx(kPi / 2).margin(1e-12));
        CHECK(c.radiusFromElevation(kPi / 2) == Approx(300.0).epsilon(1e-12));
        // The warp moves the profile by more than 2 px somewhere inside the image (it is real;
        // about 5 px at most for orthographic, whose image ends at r_vl).
        double moved = 0;
        for (double r = 10; r < std::min(0.95 * c.maxRadius(), 500.0); r += 10)
            moved = std::max(moved, std::abs(c.undistortRadius(r) - r));
        CHECK(moved > 2);
        const double rMax = std::min(0.98 * c.maxRadius(), 550.0);
        for (double r = 0.5; r < rMax; r *= 1.37) {
            for (double az : {0.3, 2.1, -2.7}) {
                const cv::Point2d px(512 + r * std::cos(az), 384 + r * std::sin(az));
                cv::Vec3d ray;
                REQUIRE(c.pixelToRay(px, ray));
                cv::Point2d back;
                REQUIRE(c.rayToPixel(ray * 3.0, back));
                CHECK(cv::norm(back - px) < 1e-9 * std::max(1.0, r));
                // The ray is (x, s y, -alpha(r)) up to scale [BC eq 5, 10].
                const cv::Vec3d a(px.x - 512, c.mirrorSign() * (px.y - 384), -c.alpha(r));
                CHECK(cv::norm(ray.cross(a / cv::norm(a))) < 1e-9);
            }
        }
    }
}

TEST_CASE("radial distortion: alpha_d derivatives match central differences", "[distortion]") {
    for (const CameraModel& ideal : idealCameras()) {
        const CameraModel c = ideal.withDistortion({0.2, -0.1, 0.03});
        INFO(c.name());
        const double rMax = std::min(0.9 * c.maxRadius(), 500.0);
        for (double r = 5; r < rMax; r *= 1.5) {
            const double h = 1e-3;
            const double d1 = (c.alpha(r + h) - c.alpha(r - h)) / (2 * h);
            const double d2 = (c.dAlpha(r + h) - c.dAlpha(r - h)) / (2 * h);
            CHECK(c.dAlpha(r) == Approx(d1).epsilon(1e-6).margin(1e-8));
            CHECK(c.d2Alpha(r) == Approx(d2).epsilon(1e-5).margin(1e-8));
        }
    }
}

TEST_CASE("radial distortion: the kernel's alpha, k and their r_vl derivatives", "[distortion]") {
    const models::RadialDistortion radial({0.3, -0.1});
    for (const CameraModel& c : idealCameras()) {
        INFO(c.name());
        const detection::ModelEval m(c.type(), c.hyperFocal(), radial);
        const CameraModel d = c.withDistortion(radial.terms());
        const double R = 300;
        for (double r : {1e-3, 20.0, 120.0, 290.0, 420.0}) {
            if (r >= 0.95 * m.maxRadius(R)) continue;
            detection::AlphaTerms t;
            detection::alphaAndRDerivatives(m, r, R, t);
            CHECK(t.alpha == Approx(d.alpha(r)).epsilon(1e-12));
            CHECK(t.k == Approx(r > 1e-2 ? d.dAlpha(r) / r : d.d2Alpha(r)).epsilon(1e-6));
            const double h = 1e-4 * R;
            detection::AlphaTerms p, q;
            detection::alphaAndRDerivatives(m, r, R + h, p);
            detection::alphaAndRDerivatives(m, r, R - h, q);
            CHECK(t.dAlphaDR == Approx((p.alpha - q.alpha) / (2 * h)).epsilon(1e-5).margin(1e-9));
            CHECK(t.dkDR == Approx((p.k - q.k) / (2 * h)).epsilon(1e-4).margin(1e-12));
        }
    }
}

TEST_CASE("radial distortion: the warp's inverse and its fold", "[distortion]") {
    const models::RadialDistortion radial({0.3, -0.1});
    // r_u'(t) = 1 - 0.6 t^2 + 1.5 t^4 - 0.7 t^6 (radial_distortion.cpp): positive up to the fold
    // and zero there; r_u = r at r = 0 (slope 1) and at r = r_vl.
    const double fold = radial.foldRatio();
    const auto slope = [](double t) {
        return 1 - 0.6 * t * t + 1.5 * std::pow(t, 4) - 0.7 * std::pow(t, 6);
    };
    CHECK(fold > 1.3);
    CHECK(fold < 1.5);
    CHECK(slope(fold) == Approx(0).margin(1e-9));
    CHECK(radial.at(fold * 300, 300).du == Approx(0).margin(1e-9));
    CHECK(radial.at(0.7 * 300, 300).du == Approx(slope(0.7)).epsilon(1e-12));
    CHECK(radial.undistort(300, 300) == Approx(300).epsilon(1e-15));
    CHECK(radial.at(1e-3, 300).du == Approx(1).epsilon(1e-6));
    for (double r : {1e-6, 1.0, 100.0, 300.0, 400.0}) {
        const double u = radial.undistort(r, 300);
        CHECK(radial.distort(u, 300) == Approx(r).epsilon(1e-12));
    }
    CHECK(std::isnan(radial.distort(1e6, 300)));  // beyond the largest r_u before the fold
}

TEST_CASE("radial distortion: invalid terms are refused with a clear error", "[distortion]") {
    const CameraModel c(MODEL_EQUIANGULAR, 300, cv::Point2d(0, 0));
    CHECK_THROWS_WITH(c.withDistortion({0.1, 0.1, 0.1, 0.1}), Catch::Contains("at most 3"));
    CHECK_THROWS_WITH(c.withDistortion({std::nan("")}), Catch::Contains("not finite"));
    CHECK_THROWS_WITH(c.withDistortion({-1.5}), Catch::Contains("fold the image"));
    CHECK_THROWS_WITH(CameraModel::perspective(500, cv::Point2d(0, 0)).withDistortion({0.1}),
                      Catch::Contains("perspective"));
}

TEST_CASE("radial distortion: the camera's YAML carries the terms", "[distortion]") {
    const CameraModel c =
        CameraModel(MODEL_PARA, 210, cv::Point2d(320, 240)).withDistortion({-0.05, 0.01});
    cv::FileStorage out(".yml", cv::FileStorage::WRITE | cv::FileStorage::MEMORY);
    out << "camera"
        << "{";
    c.write(out);
    out << "}";
    const std::string text = out.releaseAndGetString();
    CHECK(text.find("distortion") != std::string::npos);
    cv::FileStorage in(text, cv::FileStorage::READ | cv::FileStorage::MEMORY);
    CameraModel back;
    back.read(in["camera"]);
    REQUIRE(back.distortion().size() == 2);
    CHECK(back.distortion()[0] == -0.05);
    CHECK(back.alpha(150) == Approx(c.alpha(150)).epsilon(1e-15));
    // And without terms the YAML is what it was.
    cv::FileStorage plain(".yml", cv::FileStorage::WRITE | cv::FileStorage::MEMORY);
    plain << "camera"
          << "{";
    CameraModel(MODEL_PARA, 210, cv::Point2d(320, 240)).write(plain);
    plain << "}";
    CHECK(plain.releaseAndGetString().find("distortion") == std::string::npos);
}
