// SPDX-License-Identifier: Apache-2.0
// CLI: omnicalib export to cv::omnidir, cv::fisheye, Kalibr and COLMAP: the files hold what
// the library computes, the covered field of view is reported, bad options exit 2.
#include <algorithm>
#include <catch2/catch.hpp>
#include <fstream>
#include <opencv2/omnilines.hpp>

#include "cli_runner.hpp"
#include "test_support.hpp"

using namespace cv::omnilines;
using omnilines_test::listDir;
using omnilines_test::pathExists;
using omnilines_test::runOmnicalib;

namespace {

const cv::Size kSize(1024, 768);

std::string readText(const std::string& path) {
    std::ifstream f(path, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>());
}

//! A calibration file of @p camera for kSize images, written as omnicalib writes them.
std::string writeCalibration(const std::string& path, const CameraModel& camera) {
    cv::FileStorage fs(path, cv::FileStorage::WRITE);
    camera.write(fs);
    fs << "image_size" << std::vector<int>{kSize.width, kSize.height};
    fs.release();
    return path;
}

}  // namespace

TEST_CASE("omnicalib export writes the four formats", "[cli][export]") {
    if (omnilines_test::omnicalibPath().empty()) OMNILINES_SKIP("no omnicalib in this build");
    const std::string dir = omnilines_test::scratchDir("cli_export_ok");
    const CameraModel para(MODEL_PARA, 316, cv::Point2d(517, 395));
    const std::string calib = writeCalibration(dir + "/para.yaml", para);

    auto r = runOmnicalib({"export", calib, "--to", "kalibr", "-o", dir + "/camchain.yaml"});
    INFO(r.err);
    REQUIRE(r.exitCode == 0);
    CHECK(r.out.find("exact: true") != std::string::npos);
    const std::string kalibr = readText(dir + "/camchain.yaml");
    CHECK(kalibr.find("camera_model: omni") != std::string::npos);
    CHECK(kalibr.find("intrinsics: [1, 316, 316, 517, 395]") != std::string::npos);

    r = runOmnicalib({"export", calib, "--to", "opencv-fisheye", "-o", dir + "/fisheye.yml"});
    REQUIRE(r.exitCode == 0);
    // The paracatadioptric image covers more than cv::fisheye can: a one-line warning.
    CHECK(r.errLines() == 1);
    CHECK(r.err.find("warning") != std::string::npos);
    CHECK(r.out.find("covered_fov_deg: 179.000") != std::string::npos);
    const KannalaBrandtModel kb = fitKannalaBrandt(para, imageMaxElevation(para, kSize));
    cv::FileStorage fs(dir + "/fisheye.yml", cv::FileStorage::READ);
    REQUIRE(fs.isOpened());
    cv::Mat k, d;
    fs["camera_matrix"] >> k;
    fs["distortion_coefficients"] >> d;
    CHECK(cv::norm(k, cv::Mat(kb.K), cv::NORM_INF) < 1e-9);
    CHECK(cv::norm(d.reshape(1, 4), cv::Mat(kb.D), cv::NORM_INF) < 1e-12);
    fs.release();

    r = runOmnicalib({"export", calib, "--to", "colmap", "-o", dir + "/cameras.txt"});
    REQUIRE(r.exitCode == 0);
    CHECK(readText(dir + "/cameras.txt").find("1 OPENCV_FISHEYE 1024 768 ") != std::string::npos);

    r = runOmnicalib({"export", calib, "--to", "opencv-omnidir", "--frame", "omnilines", "-o",
                      dir + "/omnidir.json"});
    REQUIRE(r.exitCode == 0);
    cv::FileStorage js(dir + "/omnidir.json", cv::FileStorage::READ);
    REQUIRE(js.isOpened());
    js["camera_matrix"] >> k;
    CHECK(k.at<double>(1, 1) == -316.0);  // the omnilines frame keeps the mirror in fy
    CHECK(static_cast<double>(js["xi"]) == 1.0);
    js.release();

    std::vector<std::string> names = listDir(dir);
    std::sort(names.begin(), names.end());
    CHECK(names == std::vector<std::string>{"camchain.yaml", "cameras.txt", "fisheye.yml",
                                            "omnidir.json", "para.yaml"});
}

TEST_CASE("omnicalib export --fov and --tolerance bound the fit", "[cli][export]") {
    if (omnilines_test::omnicalibPath().empty()) OMNILINES_SKIP("no omnicalib in this build");
    const std::string dir = omnilines_test::scratchDir("cli_export_fov");
    const std::string calib = writeCalibration(
        dir + "/eqs.yaml", CameraModel(MODEL_EQUISOLID, 420, cv::Point2d(512, 384)));
    auto r = runOmnicalib({"export", calib, "--to", "kalibr", "--kalibr-model", "equidistant",
                           "--fov", "150", "-o", dir + "/k.yaml"});
    INFO(r.err);
    REQUIRE(r.exitCode == 0);
    CHECK(r.err.empty());
    CHECK(r.out.find("covered_fov_deg: 150.000") != std::string::npos);
    CHECK(readText(dir + "/k.yaml").find("distortion_model: equidistant") != std::string::npos);
    r = runOmnicalib(
        {"export", calib, "--to", "opencv-omnidir", "--tolerance", "0.01", "-o", dir + "/o.yml"});
    REQUIRE(r.exitCode == 0);
    CHECK(r.err.find("warning") != std::string::npos);
}

TEST_CASE("bad input to omnicalib export exits 2 with one line and no output", "[cli][export]") {
    if (omnilines_test::omnicalibPath().empty()) OMNILINES_SKIP("no omnicalib in this build");
    const std::string dir = omnilines_test::scratchDir("cli_export_bad");
    const std::string calib = writeCalibration(
        dir + "/c.yaml", CameraModel(MODEL_EQUIANGULAR, 420, cv::Point2d(512, 384)));
    struct Case {
        std::vector<std::string> args;
        std::string mention;
    };
    const Case cases[] = {
        {{"--to", "matlab"}, "matlab"},
        {{"--to", "kalibr", "--kalibr-model", "ds"}, "ds"},
        {{"--to", "kalibr", "--frame", "left"}, "left"},
        {{"--to", "colmap", "--fov", "-1"}, "--fov"},
        {{"--to", "colmap", "--fov", "0"}, "--fov"},
        {{"--to", "colmap", "--fov", "400"}, "--fov"},
        {{"--to", "colmap", "--fov", "nan"}, "--fov"},
        {{"--to", "colmap", "--tolerance", "inf"}, "--tolerance"},
        {{"--to", "colmap", "--tolerance", "-0.1"}, "--tolerance"},
        {{}, "--to"},
    };
    for (const Case& c : cases) {
        std::vector<std::string> args{"export", calib, "-o", dir + "/out.txt"};
        args.insert(args.end(), c.args.begin(), c.args.end());
        std::string joined;
        for (const auto& a : c.args) joined += a + " ";
        INFO("export ... " << joined);
        const auto r = runOmnicalib(args);
        CHECK(r.signal == 0);
        CHECK(r.exitCode == 2);
        CHECK(r.errLines() == 1);
        CHECK(r.err.find(c.mention) != std::string::npos);
        CHECK_FALSE(pathExists(dir + "/out.txt"));
    }
    const auto r = runOmnicalib({"export", calib, "--to", "colmap", "-o", dir + "/no/out.txt"});
    CHECK(r.exitCode == 2);
    CHECK(r.err.find("no/out.txt") != std::string::npos);
    CHECK(listDir(dir) == std::vector<std::string>{"c.yaml"});
}
