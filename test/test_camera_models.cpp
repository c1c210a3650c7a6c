// SPDX-License-Identifier: Apache-2.0
// Camera models [BC §2, Tables 1, 2, 4, 5]: round trips, r_vl, conversions, derivatives.
#include <catch2/catch.hpp>
#include <cmath>

#include "test_support.hpp"

using namespace cv::omnilines;
using omnilines_test::cameraZoo;
using omnilines_test::describe;

static const double kPi = 3.14159265358979323846;

TEST_CASE("model names round trip and unknown names are rejected", "[models]") {
    const auto names = cameraModelNames();
    REQUIRE(names.size() == static_cast<size_t>(CAMERA_MODEL_COUNT));
    const char* expected[] = {"perspective",   "para",         "hyper",    "equiangular",
                              "stereographic", "orthographic", "equisolid"};
    for (int i = 0; i < CAMERA_MODEL_COUNT; ++i) {
        CHECK(names[i] == expected[i]);
        CHECK(cameraModelFromName(names[i]) == i);
    }
    CHECK_THROWS_AS(cameraModelFromName("fisheye"), cv::Exception);
    CHECK_THROWS_AS(CameraModel(MODEL_PARA, -1, cv::Point2d(0, 0)), cv::Exception);
    CHECK_THROWS_AS(CameraModel(MODEL_PARA, NAN, cv::Point2d(0, 0)), cv::Exception);
    CHECK_THROWS_AS(CameraModel(MODEL_HYPER, 300, cv::Point2d(0, 0), 0), cv::Exception);
    CHECK_THROWS_AS(CameraModel(MODEL_EQUIANGULAR, 300, cv::Point2d(INFINITY, 0)), cv::Exception);
    CHECK_THROWS_AS(CameraModel(9, 300, cv::Point2d(0, 0)), cv::Exception);
}

TEST_CASE("pixel -> ray -> pixel round trip over a pixel grid", "[models]") {
    for (const CameraModel& cam : cameraZoo()) {
        INFO(describe(cam));
        const cv::Point2d pp = cam.principalPoint();
        // Grid over the domain, up to 0.98 of the largest radius (or 3 r_vl where unbounded).
        const double rmax = std::isfinite(cam.maxRadius())
                                ? 0.98 * cam.maxRadius()
                                : (std::isfinite(cam.rvl()) ? 3 * cam.rvl() : 2000);
        int checked = 0;
        for (double dx = -rmax; dx <= rmax; dx += rmax / 20) {
            for (double dy = -rmax; dy <= rmax; dy += rmax / 20) {
                if (std::hypot(dx, dy) > rmax) continue;
                const cv::Point2d px(pp.x + dx, pp.y + dy);
                cv::Vec3d ray;
                REQUIRE(cam.pixelToRay(px, ray));
                CHECK(cv::norm(ray) == Approx(1.0).epsilon(1e-12));
                cv::Point2d back;
                REQUIRE(cam.rayToPixel(ray, back));
                const double rel = cv::norm(back - px) / std::max(1.0, std::hypot(dx, dy));
                CHECK(rel < 1e-9);
                ++checked;
            }
        }
        CHECK(checked > 1000);
    }
}

TEST_CASE("rays are proportional to (x, s y, -alpha(r)) [BC eq 5-6]", "[models]") {
    for (const CameraModel& cam : cameraZoo(false)) {
        INFO(describe(cam));
        for (double t : {0.1, 0.5, 0.9, 1.2, 1.7}) {
            const double r =
                std::isfinite(cam.maxRadius()) ? t / 1.8 * cam.maxRadius() : t * cam.rvl();
            const cv::Point2d px = cam.principalPoint() + cv::Point2d(r * 0.6, r * 0.8);
            cv::Vec3d ray;
            REQUIRE(cam.pixelToRay(px, ray));
            cv::Vec3d expected(0.6 * r, cam.mirrorSign() * 0.8 * r, -cam.alpha(r));
            expected /= cv::norm(expected);
            CHECK(cv::norm(ray - expected) < 1e-12);
            // alpha = -r cot(phi)
            const double phi = cam.elevationFromRadius(r);
            CHECK(cam.alpha(r) == Approx(-r / std::tan(phi)).epsilon(1e-10).margin(1e-9));
        }
    }
}

TEST_CASE("alpha vanishes at r_vl and the vanishing line is at 90 degrees [BC eq 8]", "[models]") {
    for (const CameraModel& cam : cameraZoo(false)) {
        INFO(describe(cam));
        CHECK(std::abs(cam.alpha(cam.rvl())) < 1e-9 * cam.rvl());
        CHECK(cam.radiusFromElevation(kPi / 2) == Approx(cam.rvl()).epsilon(1e-12));
        CHECK(cam.elevationFromRadius(cam.rvl()) == Approx(kPi / 2).epsilon(1e-12));
    }
}

TEST_CASE("conversions between r_vl and each model's own parameter [BC Tables 1-2]", "[models]") {
    const cv::Point2d pp(10, 20);
    const double f = 300;
    // Closed forms: r = h(90 deg) with h of Table 1 / eq 3.
    CHECK(CameraModel::fromNativeParameter(MODEL_PARA, f, pp).rvl() ==
          Approx(2 * f));  // r_vl = 2fp
    CHECK(CameraModel::fromNativeParameter(MODEL_STEREOGRAPHIC, f, pp).rvl() == Approx(2 * f));
    CHECK(CameraModel::fromNativeParameter(MODEL_EQUIANGULAR, f, pp).rvl() == Approx(f * kPi / 2));
    CHECK(CameraModel::fromNativeParameter(MODEL_ORTHOGRAPHIC, f, pp).rvl() == Approx(f));
    // Equisolid r = 2 f sin(phi/2) (Table 1 f): r_vl = sqrt(2) f; Table 2's f is twice that.
    CHECK(CameraModel::fromNativeParameter(MODEL_EQUISOLID, f, pp).rvl() ==
          Approx(std::sqrt(2.0) * f));
    // Hyper: r_vl = f tan(chi), xi = cos(chi)  [BC Table 2]
    const double chi = 0.7;
    const CameraModel hyper = CameraModel::fromNativeParameter(MODEL_HYPER, f, pp, std::cos(chi));
    CHECK(hyper.rvl() == Approx(f * std::tan(chi)));
    CHECK(hyper.xi() == Approx(std::cos(chi)));
    CHECK(hyper.hyperFocal() == Approx(f));
    // Both ways for every model of the zoo.
    for (const CameraModel& cam : cameraZoo()) {
        INFO(describe(cam));
        const CameraModel back = CameraModel::fromNativeParameter(cam.type(), cam.nativeParameter(),
                                                                  cam.principalPoint(), cam.xi());
        if (cam.type() == MODEL_PERSPECTIVE)
            CHECK(back.hyperFocal() == Approx(cam.hyperFocal()).epsilon(1e-12));
        else
            CHECK(back.rvl() == Approx(cam.rvl()).epsilon(1e-12));
        // Table 1 directly: the fisheye radius at phi from the native f.
        const double nf = cam.nativeParameter(), phi = 0.8;
        switch (cam.type()) {
            case MODEL_EQUIANGULAR:
                CHECK(cam.radiusFromElevation(phi) == Approx(nf * phi));
                break;
            case MODEL_STEREOGRAPHIC:
                CHECK(cam.radiusFromElevation(phi) == Approx(2 * nf * std::tan(phi / 2)));
                break;
            case MODEL_ORTHOGRAPHIC:
                CHECK(cam.radiusFromElevation(phi) == Approx(nf * std::sin(phi)));
                break;
            case MODEL_EQUISOLID:
                CHECK(cam.radiusFromElevation(phi) == Approx(2 * nf * std::sin(phi / 2)));
                break;
            case MODEL_PERSPECTIVE:
                CHECK(cam.radiusFromElevation(phi) == Approx(nf * std::tan(phi)));
                break;
            default:
                break;
        }
    }
}

TEST_CASE("alpha of [BC Table 2] in the paper's own parameters", "[models]") {
    const cv::Point2d pp(0, 0);
    const double r = 210;
    // para: r^2/(4fp) - fp
    const double fp = 180;
    CHECK(CameraModel::fromNativeParameter(MODEL_PARA, fp, pp).alpha(r) ==
          Approx(r * r / (4 * fp) - fp));
    // hyper: (-f + cos(chi) sqrt(r^2 + f^2)) / sin(chi)
    const double f = 400, chi = 0.9;
    CHECK(CameraModel::fromNativeParameter(MODEL_HYPER, f, pp, std::cos(chi)).alpha(r) ==
          Approx((-f + std::cos(chi) * std::sqrt(r * r + f * f)) / std::sin(chi)));
    // equiangular: -r cot(r/f)
    CHECK(CameraModel::fromNativeParameter(MODEL_EQUIANGULAR, f, pp).alpha(r) ==
          Approx(-r / std::tan(r / f)));
    // orthographic: -sqrt(f^2 - r^2)
    CHECK(CameraModel::fromNativeParameter(MODEL_ORTHOGRAPHIC, f, pp).alpha(r) ==
          Approx(-std::sqrt(f * f - r * r)));
    // equisolid with Table 2's F = 2 f1: (2r^2 - F^2) / (2 sqrt(F^2 - r^2))
    const double f1 = 250, F = 2 * f1;
    CHECK(CameraModel::fromNativeParameter(MODEL_EQUISOLID, f1, pp).alpha(r) ==
          Approx((2 * r * r - F * F) / (2 * std::sqrt(F * F - r * r))));
}

TEST_CASE("analytic derivatives of alpha agree with central differences", "[models]") {
    for (const CameraModel& cam : cameraZoo(false)) {
        INFO(describe(cam));
        const double rmax = std::isfinite(cam.maxRadius()) ? cam.maxRadius() : 3 * cam.rvl();
        for (double t : {0.05, 0.2, 0.45, 0.7, 0.9}) {
            const double r = t * rmax, h = 1e-3 * rmax;
            // Richardson-extrapolated central differences: error O(h^4).
            auto diff = [&](double (CameraModel::*fn)(double) const) {
                auto c = [&](double s) { return ((cam.*fn)(r + s) - (cam.*fn)(r - s)) / (2 * s); };
                return (4 * c(h / 2) - c(h)) / 3;
            };
            CHECK(cam.dAlpha(r) == Approx(diff(&CameraModel::alpha)).epsilon(1e-8).margin(1e-10));
            CHECK(cam.d2Alpha(r) == Approx(diff(&CameraModel::dAlpha)).epsilon(1e-8).margin(1e-12));
        }
    }
}

TEST_CASE("K1 and K2 of [BC Table 5]", "[models]") {
    const cv::Point2d pp(0, 0);
    for (double rvl : {300.0, 800.0}) {
        CHECK(CameraModel(MODEL_PARA, rvl, pp).K1() == Approx(1));
        CHECK(CameraModel(MODEL_PARA, rvl, pp).K2() == Approx(1));
        CHECK(CameraModel(MODEL_STEREOGRAPHIC, rvl, pp).K1() == Approx(1));
        CHECK(CameraModel(MODEL_STEREOGRAPHIC, rvl, pp).K2() == Approx(1));
        CHECK(CameraModel(MODEL_EQUIANGULAR, rvl, pp).K1() == Approx(kPi / 2));
        CHECK(CameraModel(MODEL_EQUIANGULAR, rvl, pp).K2() == Approx(kPi));
        CHECK(CameraModel(MODEL_EQUISOLID, rvl, pp).K1() == Approx(2));
        CHECK(CameraModel(MODEL_EQUISOLID, rvl, pp).K2() == Approx(6));
        CHECK(std::isinf(CameraModel(MODEL_ORTHOGRAPHIC, rvl, pp).K1()));
        for (double f : {200.0, 900.0}) {
            const CameraModel h(MODEL_HYPER, rvl, pp, f);
            const double c = std::cos(std::atan(rvl / f));
            CHECK(h.K1() == Approx(c));
            CHECK(h.K2() == Approx(c * c * c));
        }
    }
}

TEST_CASE("outside the domain is reported, never NaN rays", "[models]") {
    const cv::Point2d pp(100, 100);
    cv::Vec3d ray;
    cv::Point2d px;
    const CameraModel ortho(MODEL_ORTHOGRAPHIC, 300, pp);
    CHECK_FALSE(ortho.pixelToRay(pp + cv::Point2d(301, 0), ray));
    CHECK_FALSE(ortho.rayToPixel(cv::Vec3d(1, 0, -0.1), px));  // behind 90 degrees
    const CameraModel eq(MODEL_EQUIANGULAR, 300, pp);
    CHECK_FALSE(eq.pixelToRay(pp + cv::Point2d(600, 0), ray));  // phi = 180 deg
    CHECK(eq.pixelToRay(pp + cv::Point2d(599, 0), ray));
    CHECK_FALSE(eq.rayToPixel(cv::Vec3d(0, 0, -1), px));
    CHECK_FALSE(eq.rayToPixel(cv::Vec3d(0, 0, 0), px));
    CHECK_FALSE(eq.rayToPixel(cv::Vec3d(NAN, 0, 1), px));
    const CameraModel persp = CameraModel::perspective(300, pp);
    CHECK_FALSE(persp.rayToPixel(cv::Vec3d(1, 0, 0), px));
    const CameraModel hyper(MODEL_HYPER, 300, pp, 400);
    CHECK_FALSE(hyper.rayToPixel(cv::Vec3d(0.1, 0, -1), px));  // beyond acos(-xi)
    CHECK(std::isnan(hyper.elevationFromRadius(-1)));
}

TEST_CASE("FileStorage round trip of a camera model", "[models]") {
    for (const CameraModel& cam : cameraZoo()) {
        cv::FileStorage fs("camera.yaml", cv::FileStorage::WRITE | cv::FileStorage::MEMORY |
                                              cv::FileStorage::FORMAT_YAML);
        fs << "camera"
           << "{";
        cam.write(fs);
        fs << "}";
        const std::string text = fs.releaseAndGetString();
        cv::FileStorage in(text, cv::FileStorage::READ | cv::FileStorage::MEMORY);
        CameraModel back;
        back.read(in["camera"]);
        CHECK(back.type() == cam.type());
        CHECK(back.principalPoint() == cam.principalPoint());
        if (cam.type() != MODEL_PERSPECTIVE) CHECK(back.rvl() == cam.rvl());
        CHECK(back.hyperFocal() == cam.hyperFocal());
    }
    cv::FileStorage bad(
        "%YAML:1.0\ncamera: {model: para, r_vl: -3, principal_point: [1, 2]}",
        cv::FileStorage::READ | cv::FileStorage::MEMORY | cv::FileStorage::FORMAT_YAML);
    CameraModel c;
    CHECK_THROWS_AS(c.read(bad["camera"]), cv::Exception);
}
