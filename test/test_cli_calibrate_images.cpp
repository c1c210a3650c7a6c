// SPDX-License-Identifier: Apache-2.0
// CLI: omnicalib calibrate-images: a joint calibration from rendered images of one camera, with
// an image of another camera (rejected) and a non-image file (listed) mixed in; bad input.
#include <catch2/catch.hpp>
#include <opencv2/imgcodecs.hpp>

#include "cli_runner.hpp"
#include "multi_image_scenes.hpp"
#include "test_support.hpp"

using namespace cv::omnilines;
using omnilines_test::listDir;
using omnilines_test::pathExists;
using omnilines_test::runOmnicalib;

TEST_CASE("omnicalib calibrate-images: joint r_vl, the other camera rejected",
          "[cli][multi_image]") {
    if (omnilines_test::omnicalibPath().empty()) OMNILINES_SKIP("no omnicalib in this build");
    const std::string dir = omnilines_test::scratchDir("cli_calibrate_images");
    REQUIRE(::system(("mkdir -p '" + dir + "/in'").c_str()) == 0);
    const cv::Size size(512, 384);
    const double rvl = rvlForImage(size, 0.7);
    for (int i = 0; i < 5; ++i) {
        // b2.png comes from a lens with 25 % larger r_vl.
        const CameraModel cam(MODEL_EQUISOLID, i == 2 ? 1.25 * rvl : rvl,
                              cv::Point2d(255.5, 191.5));
        REQUIRE(cv::imwrite(dir + "/in/b" + std::to_string(i) + ".png",
                            omnilines_test::renderSetImage(cam, size, i)));
    }
    omnilines_test::writeFile(dir + "/in/readme.txt", "not an image\n");
    const auto r =
        runOmnicalib({"calibrate-images", dir + "/in", "--model", "equisolid", "--principal-point",
                      "255.5,191.5", "-o", dir + "/calib.yaml", "--per-image", dir + "/per"});
    INFO(r.err);
    REQUIRE(r.exitCode == 0);
    cv::FileStorage fs(dir + "/calib.yaml", cv::FileStorage::READ);
    REQUIRE(fs.isOpened());
    CHECK(static_cast<std::string>(fs["format"]) == "omnilines-detection");
    CHECK(static_cast<std::string>(fs["model"]) == "equisolid");
    CHECK(static_cast<int>(fs["images"]) == 4);
    CHECK(static_cast<int>(fs["input_images"]) == 6);
    const double joint = static_cast<double>(fs["r_vl"]);
    INFO("joint r_vl " << joint << " truth " << rvl);
    CHECK(std::abs(joint / rvl - 1) < 0.004);  // measured 0.08 %
    CHECK(static_cast<double>(fs["r_vl_sigma"]) > 0);
    const cv::FileNode rejected = fs["rejected"];
    REQUIRE(rejected.size() == 2);
    CHECK(static_cast<std::string>(rejected[0]["image"]) == dir + "/in/b2.png");
    CHECK(static_cast<std::string>(rejected[0]["reason"]).find("consensus") != std::string::npos);
    CHECK(static_cast<std::string>(rejected[1]["image"]) == dir + "/in/readme.txt");
    CHECK(fs["per_image"].size() == 6);
    CHECK(fs["lines"].size() > 10);
    CHECK(listDir(dir + "/per").size() == 5);
}

TEST_CASE("omnicalib calibrate-images: bad input exits 2 with one line and writes nothing",
          "[cli][multi_image]") {
    if (omnilines_test::omnicalibPath().empty()) OMNILINES_SKIP("no omnicalib in this build");
    const std::string dir = omnilines_test::scratchDir("cli_calibrate_images_bad");
    const cv::Size size(256, 192);
    const CameraModel cam(MODEL_EQUIANGULAR, rvlForImage(size, 0.7), cv::Point2d(127.5, 95.5));
    const std::string a = dir + "/a.png", b = dir + "/b.png";
    REQUIRE(cv::imwrite(a, omnilines_test::renderSetImage(cam, size, 0)));
    REQUIRE(cv::imwrite(b, omnilines_test::renderSetImage(cam, size, 1)));
    const std::string small = dir + "/small.png";
    REQUIRE(cv::imwrite(small, cv::Mat(48, 64, CV_8UC1, cv::Scalar(255))));
    const std::string out = dir + "/c.yaml";
    const std::vector<std::vector<std::string> > cases{
        {"calibrate-images", a, "--model", "equiangular", "-o", out},
        {"calibrate-images", a, dir + "/none.png", "--model", "equiangular", "-o", out},
        {"calibrate-images", a, b, "--model", "perspective", "-o", out},
        {"calibrate-images", a, b, "--model", "hyper", "--hyper-focal", "0", "-o", out},
        {"calibrate-images", a, b, "--model", "equiangular", "-o", dir + "/c.txt"},
        {"calibrate-images", a, b, "--model", "equiangular", "-o", dir + "/no/c.yaml"},
        {"calibrate-images", a, b, "--model", "equiangular", "-o", out, "--principal-point",
         "900,10"},
        {"calibrate-images", a, b, "--model", "equiangular", "-o", out, "--reject-sigmas", "0"},
        {"calibrate-images", a, b, "--model", "equiangular", "-o", out, "--per-image", a},
        {"calibrate-images", a, b, "--model", "equiangular", "-o", out, "--mask", small},
    };
    for (const auto& args : cases) {
        const auto r = runOmnicalib(args);
        INFO(args.back() << "\n" << r.err);
        CHECK(r.exitCode == 2);
        CHECK(r.errLines() == 1);
        CHECK(listDir(dir).size() == 3);
    }
}
