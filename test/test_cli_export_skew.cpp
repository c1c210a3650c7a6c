// SPDX-License-Identifier: Apache-2.0
// CLI (issue 14, item 2): omnicalib export of a full calibrate result (H_c with f_x 327.7,
// f_y 309.0, skew 28.4) carries every parameter each format can hold, and where one cannot be
// held says so and measures what it costs. Each format is round-tripped: cv::omnidir and
// cv::fisheye through OpenCV's own projectPoints (cv::omnidir where it is installed), Kalibr and
// COLMAP through their documented model equations; the truth is [BA eq 1-2] on H_c.
#include <catch2/catch.hpp>
#include <cmath>
#include <fstream>
#include <opencv2/calib3d.hpp>
#include <opencv2/omnilines.hpp>
#include <random>
#include <sstream>

#include "cli_runner.hpp"
#include "test_support.hpp"

#if defined(OMNILINES_HAVE_CCALIB) && __has_include(<opencv2/ccalib/omnidir.hpp>)
#include <opencv2/ccalib/omnidir.hpp>
#define OMNILINES_TEST_OMNIDIR 1
#endif

using namespace cv::omnilines;
using omnilines_test::runOmnicalib;

namespace {

//! The number after "key: " in @p text (the export's report).
double reported(const std::string& text, const std::string& key) {
    const size_t at = text.find(key + ": ");
    REQUIRE(at != std::string::npos);
    return std::stod(text.substr(at + key.size() + 2));
}

//! Unit rays up to @p phi from the axis, in the exported frame (x, -y, z) and in ours.
struct Rays {
    std::vector<cv::Vec3d> ours, exported;
};
Rays raysUpTo(double phi, int n) {
    std::mt19937 rng(31);
    std::uniform_real_distribution<double> u(0, 1);
    Rays r;
    for (int i = 0; i < n; ++i) {
        const double e = phi * (i == 0 ? 1.0 : u(rng)), az = 2 * CV_PI * u(rng);
        const cv::Vec3d ray(std::sin(e) * std::cos(az), std::sin(e) * std::sin(az), std::cos(e));
        r.ours.push_back(ray);
        r.exported.emplace_back(ray[0], -ray[1], ray[2]);
    }
    return r;
}

//! Largest distance of @p pixels (the exported model's) to [BA eq 1-2] on the true H_c.
double worstError(const ParacatadioptricIntrinsics& h, const Rays& rays,
                  const std::vector<cv::Point2d>& pixels) {
    double worst = 0;
    for (size_t i = 0; i < rays.ours.size(); ++i) {
        cv::Point2d truth;
        REQUIRE(paracatadioptricProject(h, rays.ours[i], truth));
        worst = std::max(worst, cv::norm(pixels[i] - truth));
    }
    return worst;
}

//! Kannala-Brandt as Kalibr's pinhole-equi and COLMAP's OPENCV_FISHEYE define it (no skew).
cv::Point2d kbProject(double fx, double fy, double cx, double cy, const double k[4],
                      const cv::Vec3d& ray) {
    const double a = ray[0] / ray[2], b = ray[1] / ray[2], r = std::hypot(a, b);
    const double t = std::atan(r), t2 = t * t;
    const double td = t * (1 + t2 * (k[0] + t2 * (k[1] + t2 * (k[2] + t2 * k[3]))));
    return cv::Point2d(fx * td / r * a + cx, fy * td / r * b + cy);
}

//! The numbers inside the first "[...]" after @p key.
std::vector<double> listAfter(const std::string& text, const std::string& key) {
    const size_t at = text.find(key);
    REQUIRE(at != std::string::npos);
    std::string inner = text.substr(text.find('[', at) + 1);
    inner = inner.substr(0, inner.find(']'));
    std::vector<double> v;
    std::stringstream ss(inner);
    for (std::string item; std::getline(ss, item, ',');) v.push_back(std::stod(item));
    return v;
}

}  // namespace

TEST_CASE("omnicalib export of a skewed calibrate result carries f_x, f_y and the skew",
          "[cli][export][skew]") {
    if (omnilines_test::omnicalibPath().empty()) OMNILINES_SKIP("no omnicalib in this build");
    const std::string dir = omnilines_test::scratchDir("cli_export_skew");
    const double fx = 327.7, fy = 309.0, skew = 28.4;
    const ParacatadioptricIntrinsics truth(std::sqrt(fx / fy), std::sqrt(fx * fy), skew, 512, 384);
    // Noise-free points of the camera, calibrated by omnicalib calibrate as a user would.
    auto r = runOmnicalib({"simulate", "para-points",
                           "--rc",     std::to_string(truth.rc),
                           "--fc",     std::to_string(truth.fc),
                           "--sk",     "28.4",
                           "--cx",     "512",
                           "--cy",     "384",
                           "--lines",  "5",
                           "--points", "60",
                           "--arc",    "120",
                           "--seed",   "3",
                           "-o",       dir + "/points.csv"});
    REQUIRE(r.exitCode == 0);
    const std::string calib = dir + "/calib.yaml";
    r = runOmnicalib({"calibrate", dir + "/points.csv", "--image-size", "1024x768", "-o", calib});
    INFO(r.err);
    REQUIRE(r.exitCode == 0);
    // What calibrate found is the truth of the exports below.
    cv::FileStorage cf(calib, cv::FileStorage::READ);
    const ParacatadioptricIntrinsics h(cf["r_c"].real(), cf["f_c"].real(), cf["s_k"].real(),
                                       cf["c_x"].real(), cf["c_y"].real());
    CHECK(h.sk == Approx(skew).epsilon(1e-5));
    CHECK(h.rc * h.fc == Approx(fx).epsilon(1e-5));
    const double phi = 80 * CV_PI / 180;
    const std::string fov = "160";

    SECTION("opencv-omnidir: K holds f_x, f_y and s; exact") {
        r = runOmnicalib(
            {"export", calib, "--to", "opencv-omnidir", "--fov", fov, "-o", dir + "/omnidir.yaml"});
        INFO(r.err);
        REQUIRE(r.exitCode == 0);
        CHECK(r.out.find("exact: true") != std::string::npos);
        CHECK(r.err.empty());
        cv::FileStorage fs(dir + "/omnidir.yaml", cv::FileStorage::READ);
        cv::Mat k, d;
        fs["camera_matrix"] >> k;
        fs["distortion_coefficients"] >> d;
        REQUIRE(k.size() == cv::Size(3, 3));
        CHECK(k.at<double>(0, 0) == Approx(h.rc * h.fc).epsilon(1e-12));
        CHECK(k.at<double>(1, 1) == Approx(h.fc / h.rc).epsilon(1e-12));
        CHECK(k.at<double>(0, 1) == Approx(h.sk).epsilon(1e-12));
        const double xi = fs["xi"].real();
        const Rays rays = raysUpTo(phi, 2000);
        std::vector<cv::Point2d> image;
#ifdef OMNILINES_TEST_OMNIDIR
        cv::omnidir::projectPoints(rays.exported, image, cv::Vec3d(0, 0, 0), cv::Vec3d(0, 0, 0), k,
                                   xi, d);
#else
        WARN("cv::omnidir is not installed: the unified model by its equations");
        for (const cv::Vec3d& e : rays.exported) {
            const double x = e[0] / (e[2] + xi), y = e[1] / (e[2] + xi);
            image.emplace_back(k.at<double>(0, 0) * x + k.at<double>(0, 1) * y + k.at<double>(0, 2),
                               k.at<double>(1, 1) * y + k.at<double>(1, 2));
        }
#endif
        CHECK(worstError(h, rays, image) < 1e-6);
    }

    SECTION("opencv-fisheye: K and alpha hold f_x, f_y and the skew") {
        r = runOmnicalib(
            {"export", calib, "--to", "opencv-fisheye", "--fov", fov, "-o", dir + "/fisheye.yaml"});
        INFO(r.err);
        REQUIRE(r.exitCode == 0);
        CHECK(r.out.find("exact: false") != std::string::npos);  // Kannala-Brandt is fitted
        const double maxError = reported(r.out, "max_error_px");
        CHECK(maxError <= 0.1);
        cv::FileStorage fs(dir + "/fisheye.yaml", cv::FileStorage::READ);
        cv::Mat k, d;
        fs["camera_matrix"] >> k;
        fs["distortion_coefficients"] >> d;
        const double alpha = fs["alpha"].real();
        CHECK(alpha == Approx(h.sk / (h.rc * h.fc)).epsilon(1e-9));
        CHECK(k.at<double>(0, 1) == Approx(alpha * k.at<double>(0, 0)).epsilon(1e-12));
        CHECK(k.at<double>(1, 1) / k.at<double>(0, 0) == Approx(1 / (h.rc * h.rc)).epsilon(1e-9));
        const Rays rays = raysUpTo(reported(r.out, "covered_fov_deg") * CV_PI / 360, 2000);
        std::vector<cv::Point2d> image;
        cv::fisheye::projectPoints(rays.exported, image, cv::Vec3d(0, 0, 0), cv::Vec3d(0, 0, 0), k,
                                   d, alpha);
        const double worst = worstError(h, rays, image);
        INFO("cv::fisheye " << worst << " px, reported " << maxError);
        CHECK(worst <= maxError * 1.05 + 1e-9);
    }

    SECTION("kalibr omni: f_u, f_v carried, the skew left out and measured") {
        r = runOmnicalib(
            {"export", calib, "--to", "kalibr", "--fov", fov, "-o", dir + "/camchain.yaml"});
        INFO(r.err);
        REQUIRE(r.exitCode == 0);
        CHECK(r.out.find("exact: false") != std::string::npos);
        CHECK(reported(r.out, "dropped_skew_px") == Approx(h.sk).epsilon(1e-6));
        CHECK(r.err.find("skew") != std::string::npos);
        const double maxError = reported(r.out, "max_error_px");
        const std::string text = omnilines_test::readFile(dir + "/camchain.yaml");
        CHECK(text.find("cannot be held") != std::string::npos);
        const std::vector<double> in = listAfter(text, "intrinsics:");
        REQUIRE(in.size() == 5u);
        CHECK(in[1] == Approx(h.rc * h.fc).epsilon(1e-9));
        CHECK(in[2] == Approx(h.fc / h.rc).epsilon(1e-9));
        const Rays rays = raysUpTo(phi, 4000);
        std::vector<cv::Point2d> image;
        for (const cv::Vec3d& e : rays.exported) {
            const double x = e[0] / (e[2] + in[0]), y = e[1] / (e[2] + in[0]);
            image.emplace_back(in[1] * x + in[3], in[2] * y + in[4]);
        }
        const double worst = worstError(h, rays, image);
        INFO("Kalibr " << worst << " px, reported " << maxError);
        CHECK(worst <= maxError * (1 + 1e-6));
        CHECK(worst >= 0.95 * maxError);  // the reported error is what the file costs
    }

    SECTION("colmap OPENCV_FISHEYE: f_x, f_y carried, the skew left out and measured") {
        r = runOmnicalib(
            {"export", calib, "--to", "colmap", "--fov", fov, "-o", dir + "/cameras.txt"});
        INFO(r.err);
        REQUIRE(r.exitCode == 0);
        CHECK(r.out.find("exact: false") != std::string::npos);
        CHECK(r.err.find("skew") != std::string::npos);
        const double maxError = reported(r.out, "max_error_px");
        const std::string text = omnilines_test::readFile(dir + "/cameras.txt");
        const size_t line = text.find("\n1 OPENCV_FISHEYE ");
        REQUIRE(line != std::string::npos);
        std::istringstream cl(text.substr(line + 1));
        int id = 0, w = 0, hh = 0;
        std::string model;
        double p[8];
        cl >> id >> model >> w >> hh;
        for (double& x : p) cl >> x;
        CHECK(p[1] / p[0] == Approx(1 / (h.rc * h.rc)).epsilon(1e-9));
        const Rays rays = raysUpTo(reported(r.out, "covered_fov_deg") * CV_PI / 360, 4000);
        std::vector<cv::Point2d> image;
        for (const cv::Vec3d& e : rays.exported)  // COLMAP's pixel centres are at +0.5
            image.push_back(kbProject(p[0], p[1], p[2] - 0.5, p[3] - 0.5, p + 4, e));
        const double worst = worstError(h, rays, image);
        INFO("COLMAP " << worst << " px, reported " << maxError);
        CHECK(worst <= maxError * (1 + 1e-3));
        CHECK(worst >= 0.95 * maxError);
    }
}
