// SPDX-License-Identifier: Apache-2.0
// Model export (export_models.hpp): the Mei model of cv::omnidir and the Kannala-Brandt model
// of cv::fisheye reproduce CameraModel::rayToPixel through OpenCV's own projectPoints, and the
// Kalibr / COLMAP writers carry the numbers.
#include <catch2/catch.hpp>
#include <cmath>
#include <functional>
#include <opencv2/calib3d.hpp>
#include <random>
#include <sstream>

#include "test_support.hpp"

#if defined(OMNILINES_HAVE_CCALIB) && __has_include(<opencv2/ccalib/omnidir.hpp>)
#include <opencv2/ccalib/omnidir.hpp>
#define OMNILINES_TEST_OMNIDIR 1
#endif

using namespace cv::omnilines;
using omnilines_test::describe;

namespace {

const cv::Size kImage(1280, 960);
const cv::Point2d kPrincipal(641.3, 478.6);

//! Unit rays with elevation uniform in [0, maxElevation] and uniform azimuth (seeded).
std::vector<cv::Vec3d> raysUpTo(double maxElevation, int n, unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(0, 1);
    std::vector<cv::Vec3d> rays;
    for (int i = 0; i < n; ++i) {
        const double phi = maxElevation * (i == 0 ? 1.0 : u(rng));
        const double az = 2 * CV_PI * u(rng);
        rays.emplace_back(std::sin(phi) * std::cos(az), std::sin(phi) * std::sin(az),
                          std::cos(phi));
    }
    return rays;
}

//! The exported frame of a ray: (x, -y, z) when the export negates y.
cv::Vec3d toExportFrame(const cv::Vec3d& r, bool yNegated) {
    return yNegated ? cv::Vec3d(r[0], -r[1], r[2]) : r;
}

//! Largest image distance between cv::fisheye::projectPoints and CameraModel::rayToPixel.
double fisheyeDiscrepancy(const CameraModel& cam, const KannalaBrandtModel& kb,
                          const std::vector<cv::Vec3d>& rays) {
    std::vector<cv::Vec3d> object;
    for (const cv::Vec3d& r : rays) object.push_back(toExportFrame(r, kb.yNegated));
    std::vector<cv::Point2d> image;
    cv::fisheye::projectPoints(object, image, cv::Vec3d(0, 0, 0), cv::Vec3d(0, 0, 0), kb.K, kb.D);
    double worst = 0;
    for (size_t i = 0; i < rays.size(); ++i) {
        cv::Point2d ours;
        REQUIRE(cam.rayToPixel(rays[i], ours));
        worst = std::max(worst, cv::norm(image[i] - ours));
    }
    return worst;
}

/** The unified model written out from its definition (export_models.hpp), for builds without
    cv::omnidir: m = X_s / (Z_s + xi), distortion (1 + k1 |m|^2 + k2 |m|^4), then K. */
cv::Point2d meiProject(const MeiModel& m, const cv::Vec3d& ray) {
    const cv::Vec3d s = ray / cv::norm(ray);
    const double x = s[0] / (s[2] + m.xi), y = s[1] / (s[2] + m.xi), r2 = x * x + y * y;
    const double d = 1 + m.D[0] * r2 + m.D[1] * r2 * r2;
    return cv::Point2d(m.K(0, 0) * x * d + m.K(0, 2), m.K(1, 1) * y * d + m.K(1, 2));
}

double meiDiscrepancyByFormula(const CameraModel& cam, const MeiModel& mei,
                               const std::vector<cv::Vec3d>& rays) {
    double worst = 0;
    for (const cv::Vec3d& r : rays) {
        cv::Point2d ours;
        REQUIRE(cam.rayToPixel(r, ours));
        worst = std::max(worst, cv::norm(meiProject(mei, toExportFrame(r, mei.yNegated)) - ours));
    }
    return worst;
}

std::vector<CameraModel> exportZoo() {
    return {CameraModel(MODEL_PARA, 480, kPrincipal),
            CameraModel(MODEL_HYPER, 480, kPrincipal, 700),
            CameraModel(MODEL_HYPER, 300, kPrincipal, 3000),
            CameraModel(MODEL_STEREOGRAPHIC, 420, kPrincipal),
            CameraModel(MODEL_EQUIANGULAR, 480, kPrincipal),
            CameraModel(MODEL_EQUIANGULAR, 900, kPrincipal),
            CameraModel(MODEL_EQUISOLID, 480, kPrincipal),
            CameraModel(MODEL_ORTHOGRAPHIC, 640, kPrincipal),
            CameraModel::perspective(450, kPrincipal)};
}

}  // namespace

TEST_CASE("the sphere models export exactly to the unified model", "[export]") {
    // para / stereographic: xi = 1, gamma = r_vl; hyper: xi = cos(chi), gamma = r_vl xi
    // [BC eq 3]; perspective: xi = 0, gamma = f.
    const CameraModel para(MODEL_PARA, 480, kPrincipal);
    MeiModel m = fitMeiModel(para, CV_PI * 0.9);
    CHECK(m.exact);
    CHECK(m.xi == 1.0);
    CHECK(m.K(0, 0) == 480.0);
    CHECK(m.K(1, 1) == 480.0);
    CHECK(m.yNegated);
    const CameraModel hyper(MODEL_HYPER, 480, kPrincipal, 700);
    m = fitMeiModel(hyper, 2.0);
    CHECK(m.xi == Approx(700 / std::hypot(480.0, 700.0)).epsilon(1e-14));
    CHECK(m.K(0, 0) == Approx(480 * m.xi).epsilon(1e-14));
    for (const CameraModel& cam : exportZoo()) {
        MeiModel mei = fitMeiModel(cam, imageMaxElevation(cam, kImage));
        if (!mei.exact) continue;
        INFO(describe(cam));
        const auto rays = raysUpTo(mei.maxElevation * 0.999, 2000, 7);
        CHECK(meiDiscrepancyByFormula(cam, mei, rays) < 1e-7);
        mei = fitMeiModel(cam, imageMaxElevation(cam, kImage), 0.1, EXPORT_FRAME_OMNILINES);
        CHECK_FALSE(mei.yNegated);
        CHECK(mei.K(1, 1) * cam.mirrorSign() > 0);
        CHECK(meiDiscrepancyByFormula(cam, mei, rays) < 1e-7);
    }
}

TEST_CASE("fitted unified models stay within 0.1 px over the covered field of view", "[export]") {
    for (const CameraModel& cam : exportZoo()) {
        const MeiModel mei = fitMeiModel(cam, imageMaxElevation(cam, kImage), 0.1);
        INFO(describe(cam) << " covered " << 2 * mei.maxElevation * 180 / CV_PI << " deg, max "
                           << mei.maxError << " px");
        CHECK(mei.maxError <= 0.1);
        CHECK(meiDiscrepancyByFormula(cam, mei, raysUpTo(mei.maxElevation, 3000, 11)) < 0.1);
    }
    // Measured coverage at 0.1 px of a 1280x960 image: equiangular r_vl = 480 covers 224 of
    // its 300 deg, equisolid 216, orthographic (r_vl = 480) 147 of 180 deg.
    const MeiModel eq = fitMeiModel(CameraModel(MODEL_EQUIANGULAR, 480, kPrincipal), CV_PI, 0.1);
    CHECK(eq.maxElevation * 360 / CV_PI > 215);
    CHECK(eq.xi > 1);  // a fisheye beyond 180 deg needs xi > 1
}

TEST_CASE("cv::omnidir::projectPoints agrees with the exported unified model", "[export]") {
#ifndef OMNILINES_TEST_OMNIDIR
    OMNILINES_SKIP("this test runner is built without opencv_ccalib (cv::omnidir)");
#else
    for (const CameraModel& cam : exportZoo()) {
        for (int frame : {EXPORT_FRAME_POSITIVE_FOCAL, EXPORT_FRAME_OMNILINES}) {
            const MeiModel mei = fitMeiModel(cam, imageMaxElevation(cam, kImage), 0.1, frame);
            INFO(describe(cam) << " frame " << frame << " covered "
                               << 2 * mei.maxElevation * 180 / CV_PI << " deg");
            const auto rays = raysUpTo(mei.maxElevation * 0.999, 3000, 13);
            std::vector<cv::Vec3d> object;
            for (const cv::Vec3d& r : rays) object.push_back(toExportFrame(r, mei.yNegated));
            std::vector<cv::Point2d> image;
            cv::omnidir::projectPoints(object, image, cv::Vec3d(0, 0, 0), cv::Vec3d(0, 0, 0),
                                       cv::Mat(mei.K), mei.xi, cv::Mat(mei.D));
            double worst = 0;
            for (size_t i = 0; i < rays.size(); ++i) {
                cv::Point2d ours;
                REQUIRE(cam.rayToPixel(rays[i], ours));
                worst = std::max(worst, cv::norm(image[i] - ours));
            }
            CHECK(worst < (mei.exact ? 1e-6 : 0.1));
        }
    }
#endif
}

TEST_CASE("cv::fisheye::projectPoints agrees with the exported Kannala-Brandt model", "[export]") {
    for (const CameraModel& cam : exportZoo()) {
        for (int frame : {EXPORT_FRAME_POSITIVE_FOCAL, EXPORT_FRAME_OMNILINES}) {
            const KannalaBrandtModel kb =
                fitKannalaBrandt(cam, imageMaxElevation(cam, kImage), 0.1, frame);
            INFO(describe(cam) << " frame " << frame << " covered "
                               << 2 * kb.maxElevation * 180 / CV_PI << " deg, fit max "
                               << kb.maxError);
            CHECK(kb.maxElevation <= kannalaBrandtMaxElevation());
            CHECK(kb.maxError <= 0.1);
            CHECK(kb.yNegated == (cam.isCatadioptric() && frame == EXPORT_FRAME_POSITIVE_FOCAL));
            const double worst = fisheyeDiscrepancy(cam, kb, raysUpTo(kb.maxElevation, 3000, 17));
            CHECK(worst < (kb.exact ? 1e-6 : 0.1));
            // Measured: every model of this zoo covers the whole field of view asked (the
            // image's, at most 179 deg) within 0.007 px.
            CHECK(kb.maxElevation ==
                  Approx(std::min(imageMaxElevation(cam, kImage), kannalaBrandtMaxElevation())));
        }
    }
}

TEST_CASE("cv::fisheye images only rays in front of the camera", "[export]") {
    // theta = atan(|(x/z, y/z)|) in cv::fisheye: a ray 100 deg from the axis lands where the
    // ray 80 deg from the axis (mirrored through the centre) does, so the export stops at 89.5.
    const CameraModel cam(MODEL_EQUIANGULAR, 480, kPrincipal);
    const KannalaBrandtModel kb = fitKannalaBrandt(cam, CV_PI);
    CHECK(kb.exact);
    CHECK(kb.maxElevation == Approx(89.5 * CV_PI / 180));
    const double phi = 100 * CV_PI / 180;
    std::vector<cv::Vec3d> object{cv::Vec3d(std::sin(phi), 0, std::cos(phi))};
    std::vector<cv::Point2d> image;
    cv::fisheye::projectPoints(object, image, cv::Vec3d(0, 0, 0), cv::Vec3d(0, 0, 0), kb.K, kb.D);
    cv::Point2d ours;
    REQUIRE(cam.rayToPixel(object[0], ours));
    CHECK(image[0].x < kPrincipal.x);  // wrong side of the principal point
    CHECK(ours.x > kPrincipal.x);
}

TEST_CASE("a smaller tolerance covers a smaller field of view", "[export]") {
    const CameraModel persp = CameraModel::perspective(450, kPrincipal);
    const double full = imageMaxElevation(persp, kImage);
    const KannalaBrandtModel loose = fitKannalaBrandt(persp, full, 0.1);
    const KannalaBrandtModel tight = fitKannalaBrandt(persp, full, 0.002);
    CHECK(loose.maxElevation == Approx(full));
    CHECK(tight.maxElevation < loose.maxElevation);
    CHECK(tight.maxError <= 0.002);
    const KannalaBrandtModel any = fitKannalaBrandt(persp, full, 0);
    CHECK(any.maxElevation == Approx(full));
}

TEST_CASE("the image's field of view comes from its farthest corner", "[export]") {
    const CameraModel eq(MODEL_EQUIANGULAR, 500, cv::Point2d(99.5, 49.5));
    // Corners at (-0.5, -0.5) .. (199.5, 99.5): farthest is 100 * sqrt(1.25) from the centre.
    const double r = std::hypot(100.0, 50.0);
    CHECK(imageMaxElevation(eq, cv::Size(200, 100)) == Approx(r / (2 * 500 / CV_PI)));
    const CameraModel ortho(MODEL_ORTHOGRAPHIC, 50, cv::Point2d(99.5, 49.5));
    CHECK(imageMaxElevation(ortho, cv::Size(200, 100)) == Approx(CV_PI / 2));
    CHECK_THROWS_AS(imageMaxElevation(eq, cv::Size(0, 10)), cv::Exception);
}

TEST_CASE("export arguments are checked", "[export]") {
    const CameraModel cam(MODEL_EQUISOLID, 480, kPrincipal);
    CHECK_THROWS_AS(fitMeiModel(cam, 0), cv::Exception);
    CHECK_THROWS_AS(fitMeiModel(cam, NAN), cv::Exception);
    CHECK_THROWS_AS(fitKannalaBrandt(cam, -1), cv::Exception);
    CHECK_THROWS_AS(fitKannalaBrandt(cam, 1, INFINITY), cv::Exception);
    CHECK_THROWS_AS(fitKannalaBrandt(cam, 1, 0.1, 7), cv::Exception);
}

TEST_CASE("Kalibr and COLMAP files carry the exported numbers", "[export]") {
    const CameraModel hyper(MODEL_HYPER, 480, kPrincipal, 700);
    const MeiModel mei = fitMeiModel(hyper, imageMaxElevation(hyper, kImage));
    const std::string omni = kalibrOmniCamchain(mei, kImage, "hyper");
    CHECK(omni.find("camera_model: omni") != std::string::npos);
    CHECK(omni.find("distortion_model: radtan") != std::string::npos);
    CHECK(omni.find("resolution: [1280, 960]") != std::string::npos);
    CHECK(omni.find("y negated") != std::string::npos);
    // The intrinsics line parses back to [xi, fu, fv, pu, pv].
    const size_t at = omni.find("intrinsics: [");
    REQUIRE(at != std::string::npos);
    std::istringstream in(omni.substr(at + 13));
    double v[5];
    char sep;
    for (int i = 0; i < 5; ++i) in >> v[i] >> sep;
    CHECK(v[0] == Approx(mei.xi).epsilon(1e-11));
    CHECK(v[1] == Approx(mei.K(0, 0)).epsilon(1e-11));
    CHECK(v[3] == Approx(kPrincipal.x).epsilon(1e-11));
    CHECK(v[4] == Approx(kPrincipal.y).epsilon(1e-11));

    const CameraModel eqs(MODEL_EQUISOLID, 480, kPrincipal);
    const KannalaBrandtModel kb = fitKannalaBrandt(eqs, imageMaxElevation(eqs, kImage));
    const std::string equi = kalibrEquidistantCamchain(kb, kImage, "equisolid");
    CHECK(equi.find("camera_model: pinhole") != std::string::npos);
    CHECK(equi.find("distortion_model: equidistant") != std::string::npos);
    const std::string colmap = colmapCamerasTxt(kb, kImage, "equisolid");
    const size_t line = colmap.find("\n1 OPENCV_FISHEYE ");
    REQUIRE(line != std::string::npos);
    std::istringstream cl(colmap.substr(line + 1));
    int id = 0, w = 0, h = 0;
    std::string model;
    double p[8];
    cl >> id >> model >> w >> h;
    for (double& x : p) cl >> x;
    CHECK(id == 1);
    CHECK(w == 1280);
    CHECK(h == 960);
    CHECK(p[0] == Approx(kb.K(0, 0)).epsilon(1e-11));
    CHECK(p[2] == Approx(kPrincipal.x + 0.5).epsilon(1e-11));  // COLMAP pixel centres at +0.5
    CHECK(p[3] == Approx(kPrincipal.y + 0.5).epsilon(1e-11));
    CHECK(p[4] == Approx(kb.D[0]).epsilon(1e-10));
    CHECK(p[7] == Approx(kb.D[3]).epsilon(1e-10));
    CHECK_THROWS_AS(colmapCamerasTxt(kb, kImage, "equisolid", 0), cv::Exception);

    // cv::FileStorage round trip of the OpenCV exports.
    cv::FileStorage fs(".yml", cv::FileStorage::WRITE | cv::FileStorage::MEMORY);
    writeOpenCVFisheye(fs, kb, kImage, "equisolid");
    const std::string text = fs.releaseAndGetString();
    cv::FileStorage rd(text, cv::FileStorage::READ | cv::FileStorage::MEMORY);
    cv::Mat k, d;
    rd["camera_matrix"] >> k;
    rd["distortion_coefficients"] >> d;
    REQUIRE(k.rows == 3);
    CHECK(k.at<double>(0, 0) == kb.K(0, 0));
    REQUIRE(d.total() == 4);
    CHECK(d.at<double>(0, 3) == kb.D[3]);
    CHECK(static_cast<double>(rd["covered_fov_deg"]) == Approx(kb.maxElevation * 360 / CV_PI));
}

namespace {

//! The calibrate result of issue 14: f_x 327.7, f_y 309.0, skew 28.4 [BA eq 5].
ParacatadioptricIntrinsics skewedPara() {
    const double fx = 327.7, fy = 309.0;
    return ParacatadioptricIntrinsics(std::sqrt(fx / fy), std::sqrt(fx * fy), 28.4, 512.4, 383.1);
}

CameraModel squarePart(const ParacatadioptricIntrinsics& h) {
    return CameraModel(MODEL_PARA, h.fc, cv::Point2d(h.cx, h.cy));
}

cv::Matx22d transformOf(const ParacatadioptricIntrinsics& h) {
    return cv::Matx22d(h.rc, h.sk / h.fc, 0, 1 / h.rc);
}

//! Largest distance between @p project (rays in the exported frame (x, -y, z)) and [BA eq 1-2].
double paraDiscrepancy(const ParacatadioptricIntrinsics& h, const std::vector<cv::Vec3d>& rays,
                       const std::function<cv::Point2d(const cv::Vec3d&)>& project) {
    double worst = 0;
    for (const cv::Vec3d& r : rays) {
        cv::Point2d truth;
        REQUIRE(paracatadioptricProject(h, r, truth));
        worst = std::max(worst, cv::norm(project(cv::Vec3d(r[0], -r[1], r[2])) - truth));
    }
    return worst;
}

}  // namespace

TEST_CASE("a skewed, non-square para calibration exports to the unified model with its skew",
          "[export][skew]") {
    const ParacatadioptricIntrinsics h = skewedPara();
    const CameraModel cam = squarePart(h);
    const double phi = 80 * CV_PI / 180;
    const MeiModel mei = fitMeiModel(cam, phi, 0.1, EXPORT_FRAME_POSITIVE_FOCAL, transformOf(h));
    // cv::omnidir's K holds all of H_c: exact.
    CHECK(mei.exact);
    CHECK(mei.xi == 1.0);
    CHECK(cv::norm(cv::Mat(mei.K), cv::Mat(h.matrix()), cv::NORM_INF) < 1e-9);
    CHECK(mei.K(0, 0) == Approx(327.7).epsilon(1e-12));
    CHECK(mei.K(1, 1) == Approx(309.0).epsilon(1e-12));
    CHECK(mei.K(0, 1) == Approx(28.4).epsilon(1e-12));
    CHECK(mei.droppedSkew == 0);
    CHECK(mei.maxError < 1e-9);
    const auto rays = raysUpTo(phi, 3000, 23);
    CHECK(paraDiscrepancy(h, rays, [&](const cv::Vec3d& r) {
              const cv::Vec3d s = r / cv::norm(r);
              const double x = s[0] / (s[2] + 1), y = s[1] / (s[2] + 1);
              return cv::Point2d(mei.K(0, 0) * x + mei.K(0, 1) * y + mei.K(0, 2),
                                 mei.K(1, 1) * y + mei.K(1, 2));
          }) < 1e-9);
#ifdef OMNILINES_TEST_OMNIDIR
    // Through cv::omnidir itself.
    std::vector<cv::Vec3d> object;
    for (const cv::Vec3d& r : rays) object.emplace_back(r[0], -r[1], r[2]);
    std::vector<cv::Point2d> image;
    cv::omnidir::projectPoints(object, image, cv::Vec3d(0, 0, 0), cv::Vec3d(0, 0, 0),
                               cv::Mat(mei.K), mei.xi, cv::Mat(mei.D));
    double worst = 0;
    for (size_t i = 0; i < rays.size(); ++i) {
        cv::Point2d truth;
        REQUIRE(paracatadioptricProject(h, rays[i], truth));
        worst = std::max(worst, cv::norm(image[i] - truth));
    }
    CHECK(worst < 1e-6);
#endif

    // A target without a skew (Kalibr): left out, measured, never exact.
    const MeiModel noSkew =
        fitMeiModel(cam, phi, 0.1, EXPORT_FRAME_POSITIVE_FOCAL, transformOf(h), false);
    CHECK_FALSE(noSkew.exact);
    CHECK(noSkew.K(0, 1) == 0);
    CHECK(noSkew.droppedSkew == Approx(28.4).epsilon(1e-12));
    CHECK(noSkew.K(0, 0) == Approx(327.7).epsilon(1e-12));
    CHECK(noSkew.K(1, 1) == Approx(309.0).epsilon(1e-12));
    // The error of a missing skew s is s |y| with |y| = tan(phi / 2) at most [BA eq 1].
    CHECK(noSkew.maxError == Approx(28.4 * std::tan(phi / 2)).epsilon(1e-3));
    const double seen =
        paraDiscrepancy(h, rays, [&](const cv::Vec3d& r) { return meiProject(noSkew, r); });
    CHECK(seen <= noSkew.maxError * (1 + 1e-6));
    CHECK(seen >= 0.95 * noSkew.maxError);
    CHECK_THROWS_AS(kalibrOmniCamchain(mei, kImage, "para"), cv::Exception);  // has a skew
    const std::string camchain = kalibrOmniCamchain(noSkew, kImage, "para");
    CHECK(camchain.find("skew 28.4 px cannot be held") != std::string::npos);
    CHECK(camchain.find("not exact") != std::string::npos);
}

TEST_CASE("a skewed, non-square para calibration exports to cv::fisheye with alpha",
          "[export][skew]") {
    const ParacatadioptricIntrinsics h = skewedPara();
    const CameraModel cam = squarePart(h);
    const double phi = 70 * CV_PI / 180;
    const KannalaBrandtModel kb =
        fitKannalaBrandt(cam, phi, 0.1, EXPORT_FRAME_POSITIVE_FOCAL, transformOf(h));
    CHECK_FALSE(kb.exact);  // Kannala-Brandt is fitted to a para camera
    CHECK(kb.maxElevation == Approx(phi));
    CHECK(kb.maxError <= 0.1);
    // f_y / f_x and alpha as H_c has them.
    CHECK(kb.K(1, 1) / kb.K(0, 0) == Approx(309.0 / 327.7).epsilon(1e-12));
    CHECK(kb.alpha() == Approx(28.4 / 327.7).epsilon(1e-12));
    const auto rays = raysUpTo(phi, 3000, 29);
    std::vector<cv::Vec3d> object;
    for (const cv::Vec3d& r : rays) object.emplace_back(r[0], -r[1], r[2]);
    std::vector<cv::Point2d> image;
    cv::fisheye::projectPoints(object, image, cv::Vec3d(0, 0, 0), cv::Vec3d(0, 0, 0), kb.K, kb.D,
                               kb.alpha());
    double worst = 0;
    for (size_t i = 0; i < rays.size(); ++i) {
        cv::Point2d truth;
        REQUIRE(paracatadioptricProject(h, rays[i], truth));
        worst = std::max(worst, cv::norm(image[i] - truth));
    }
    INFO("cv::fisheye " << worst << " px, reported " << kb.maxError);
    CHECK(worst <= kb.maxError * 1.05 + 1e-9);

    // COLMAP's OPENCV_FISHEYE has no skew: left out and measured.
    const KannalaBrandtModel noSkew =
        fitKannalaBrandt(cam, phi, 0.1, EXPORT_FRAME_POSITIVE_FOCAL, transformOf(h), false);
    CHECK(noSkew.droppedSkew == Approx(kb.K(0, 1)).epsilon(1e-12));
    CHECK(noSkew.maxError > 10 * kb.maxError);
    CHECK_THROWS_AS(colmapCamerasTxt(kb, kImage, "para"), cv::Exception);
    CHECK(colmapCamerasTxt(noSkew, kImage, "para").find("cannot be held") != std::string::npos);
    CHECK_THROWS_AS(fitKannalaBrandt(cam, phi, 0.1, 0, cv::Matx22d(1, 0, 0.1, 1)), cv::Exception);
}
