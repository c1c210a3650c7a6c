// SPDX-License-Identifier: Apache-2.0
// CLI: omnicalib rectify on a rendered image: the output equals the library's rectifyImage,
// default sizes per view, and bad options exit 2 with one line naming the option and no output.
#include <algorithm>
#include <catch2/catch.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/omnilines.hpp>
#include <opencv2/omnilines/simulation.hpp>

#include "cli_runner.hpp"
#include "test_support.hpp"

using namespace cv::omnilines;
using omnilines_test::listDir;
using omnilines_test::pathExists;
using omnilines_test::runOmnicalib;

namespace {

const cv::Size kSize(320, 240);

CameraModel fisheye() {
    return CameraModel(MODEL_EQUIANGULAR, rvlForImage(kSize, 0.9), cv::Point2d(159.5, 119.5));
}

//! A folder with a rendered corridor image img.png and its calibration calib.yaml.
std::string sceneDir(const std::string& name) {
    const std::string dir = omnilines_test::scratchDir(name);
    const Scene scene = Scene::corridor();
    const SyntheticImage img =
        renderSyntheticImage(fisheye(), kSize, scene, presetPose(scene, VIEW_CORRIDOR));
    REQUIRE(cv::imwrite(dir + "/img.png", img.image));
    cv::FileStorage fs(dir + "/calib.yaml", cv::FileStorage::WRITE);
    fisheye().write(fs);
    fs << "image_size" << std::vector<int>{kSize.width, kSize.height};
    fs.release();
    return dir;
}

}  // namespace

TEST_CASE("omnicalib rectify draws the library's rectified view", "[cli][rectify]") {
    if (omnilines_test::omnicalibPath().empty()) OMNILINES_SKIP("no omnicalib in this build");
    const std::string dir = sceneDir("cli_rectify_ok");
    const auto r = runOmnicalib({"rectify", dir + "/img.png", "--calibration", dir + "/calib.yaml",
                                 "--view", "perspective", "--fov", "100", "--yaw", "20", "--pitch",
                                 "-5", "-o", dir + "/persp.png"});
    INFO(r.err);
    REQUIRE(r.exitCode == 0);
    CHECK(r.out.find("focal_px") != std::string::npos);
    const cv::Mat out = cv::imread(dir + "/persp.png", cv::IMREAD_UNCHANGED);
    REQUIRE(out.size() == kSize);  // perspective default: the input's size
    const cv::Mat in = cv::imread(dir + "/img.png", cv::IMREAD_UNCHANGED);
    cv::Mat expected;
    rectifyImage(in, fisheye(), RectifiedView(RECTIFY_PERSPECTIVE, kSize, 100, 20, -5), expected);
    CHECK(cv::norm(out, expected, cv::NORM_INF) == 0);
    std::vector<std::string> names = listDir(dir);
    std::sort(names.begin(), names.end());
    CHECK(names == std::vector<std::string>{"calib.yaml", "img.png", "persp.png"});
}

TEST_CASE("omnicalib rectify default sizes of the panoramas", "[cli][rectify]") {
    if (omnilines_test::omnicalibPath().empty()) OMNILINES_SKIP("no omnicalib in this build");
    const std::string dir = sceneDir("cli_rectify_sizes");
    struct Case {
        std::vector<std::string> extra;
        cv::Size size;
    };
    const Case cases[] = {
        {{"--view", "equirectangular"}, cv::Size(480, 240)},
        {{"--view", "cylindrical", "--interpolation", "cubic"}, cv::Size(480, 120)},
        {{"--view", "cylindrical", "--size", "200x50", "--frame", "axis-up"}, cv::Size(200, 50)},
    };
    for (const Case& c : cases) {
        std::vector<std::string> args{
            "rectify", dir + "/img.png", "--calibration", dir + "/calib.yaml",
            "-o",      dir + "/pano.png"};
        args.insert(args.end(), c.extra.begin(), c.extra.end());
        const auto r = runOmnicalib(args);
        INFO(r.err);
        REQUIRE(r.exitCode == 0);
        CHECK(cv::imread(dir + "/pano.png", cv::IMREAD_UNCHANGED).size() == c.size);
    }
}

TEST_CASE("bad input to omnicalib rectify exits 2 with one line and no output", "[cli][rectify]") {
    if (omnilines_test::omnicalibPath().empty()) OMNILINES_SKIP("no omnicalib in this build");
    const std::string dir = sceneDir("cli_rectify_bad");
    const cv::Mat small(100, 100, CV_8UC1, cv::Scalar(50));
    REQUIRE(cv::imwrite(dir + "/small.png", small));
    omnilines_test::writeFile(dir + "/garbage.png", "not an image at all");
    struct Case {
        std::vector<std::string> args;
        std::string mention;
    };
    const std::string img = dir + "/img.png", calib = dir + "/calib.yaml";
    const Case cases[] = {
        {{"--fov", "0"}, "--fov"},
        {{"--fov", "180"}, "--fov"},
        {{"--fov", "nan"}, "--fov"},
        {{"--fov", "-30"}, "--fov"},
        {{"--view", "cylindrical", "--fov", "400"}, "--fov"},
        {{"--yaw", "inf"}, "--yaw"},
        {{"--yaw", "1e9"}, "--yaw"},
        {{"--pitch", "200"}, "--pitch"},
        {{"--pitch", "abc"}, "--pitch"},
        {{"--size", "0x10"}, "--size"},
        {{"--size", "12"}, "--size"},
        {{"--size", "99999x10"}, "--size"},
        {{"--view", "fisheye"}, "fisheye"},
        {{"--frame", "sideways"}, "sideways"},
        {{"--interpolation", "lanczos9"}, "lanczos9"},
    };
    for (const Case& c : cases) {
        std::vector<std::string> args{"rectify", img,  "--calibration",
                                      calib,     "-o", dir + "/out.png"};
        args.insert(args.end(), c.args.begin(), c.args.end());
        std::string joined;
        for (const auto& a : c.args) joined += a + " ";
        INFO("rectify ... " << joined);
        const auto r = runOmnicalib(args);
        CHECK(r.signal == 0);
        CHECK(r.exitCode == 2);
        CHECK(r.errLines() == 1);
        CHECK(r.err.find(c.mention) != std::string::npos);
        CHECK_FALSE(pathExists(dir + "/out.png"));
    }
    // Wrong image, wrong calibration, unwritable output.
    const std::vector<std::pair<std::vector<std::string>, std::string> > files = {
        {{"rectify", dir + "/small.png", "--calibration", calib, "-o", dir + "/out.png"},
         "100x100"},
        {{"rectify", dir + "/garbage.png", "--calibration", calib, "-o", dir + "/out.png"},
         "garbage.png"},
        {{"rectify", dir + "/none.png", "--calibration", calib, "-o", dir + "/out.png"},
         "none.png"},
        {{"rectify", img, "--calibration", dir + "/none.yaml", "-o", dir + "/out.png"},
         "none.yaml"},
        {{"rectify", img, "--calibration", dir, "-o", dir + "/out.png"}, "directory"},
        {{"rectify", img, "--calibration", calib, "-o", dir + "/no/such/out.png"}, "no/such"},
        {{"rectify", img, "--calibration", calib, "-o", dir + "/out.unknownext"}, "out.unknownext"},
        {{"rectify", img, "-o", dir + "/out.png"}, "--calibration"},
    };
    for (const auto& f : files) {
        INFO(f.first[1] << " " << f.first.back());
        const auto r = runOmnicalib(f.first);
        CHECK(r.exitCode == 2);
        CHECK(r.errLines() == 1);
        CHECK(r.err.find(f.second) != std::string::npos);
    }
    std::vector<std::string> names = listDir(dir);
    std::sort(names.begin(), names.end());
    CHECK(names == std::vector<std::string>{"calib.yaml", "garbage.png", "img.png", "small.png"});
}
