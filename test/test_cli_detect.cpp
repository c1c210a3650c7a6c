// SPDX-License-Identifier: Apache-2.0
// CLI: omnicalib detect on a rendered image: the result file, the overlay, exit codes and
// one-line messages, and that a failed run writes no output file (and leaves an older one as it
// was: test_cli_failed_runs.cpp).
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/omnilines/synthetic_scene.hpp>

#include "cli_runner.hpp"
#include "test_support.hpp"

using namespace cv::omnilines;
using omnilines_test::listDir;
using omnilines_test::pathExists;
using omnilines_test::runOmnicalib;

namespace {

const cv::Size kSize(512, 384);
const cv::Point2d kPrincipalPoint(255.5, 191.5);

//! A scratch folder holding a rendered corridor image "img.png" of @p model.
std::string sceneDir(const std::string& name, int model, double* trueRvl, double hyperFocal = 0) {
    const std::string dir = omnilines_test::scratchDir(name);
    const double rvl = rvlForImage(kSize, 0.7);
    const CameraModel camera(model, rvl, kPrincipalPoint, hyperFocal);
    const Scene scene = Scene::corridor();
    const SyntheticImage img =
        renderSyntheticImage(camera, kSize, scene, presetPose(scene, VIEW_VERTICAL));
    REQUIRE(cv::imwrite(dir + "/img.png", img.image));
    if (trueRvl) *trueRvl = rvl;
    return dir;
}

std::string pp() {
    return std::to_string(kPrincipalPoint.x) + "," + std::to_string(kPrincipalPoint.y);
}

std::string readText(const std::string& path) {
    std::ifstream f(path, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>());
}

}  // namespace

TEST_CASE("omnicalib detect writes the result and the overlay", "[cli][detector]") {
    if (omnilines_test::omnicalibPath().empty()) OMNILINES_SKIP("no omnicalib in this build");
    double rvl = 0;
    const std::string dir = sceneDir("cli_detect_ok", MODEL_EQUIANGULAR, &rvl);
    const auto r = runOmnicalib({"detect", dir + "/img.png", "--model", "equiangular",
                                 "--principal-point", pp(), "-o", dir + "/out.yaml", "--overlay",
                                 dir + "/overlay.png", "--inlier-points"});
    INFO(r.err);
    REQUIRE(r.exitCode == 0);
    CHECK(r.out.find("r_vl") != std::string::npos);
    // Exactly the input and the two outputs: no temporary file is left behind.
    std::vector<std::string> names = listDir(dir);
    std::sort(names.begin(), names.end());
    CHECK(names == std::vector<std::string>{"img.png", "out.yaml", "overlay.png"});

    cv::FileStorage fs(dir + "/out.yaml", cv::FileStorage::READ);
    REQUIRE(fs.isOpened());
    CHECK(static_cast<std::string>(fs["format"]) == "omnilines-detection");
    CHECK(static_cast<std::string>(fs["model"]) == "equiangular");
    REQUIRE(fs["image_size"].size() == 2);
    CHECK(static_cast<int>(fs["image_size"][0]) == kSize.width);
    CHECK(static_cast<int>(fs["image_size"][1]) == kSize.height);
    CHECK(static_cast<double>(fs["principal_point"][0]) == Approx(kPrincipalPoint.x));
    CHECK(static_cast<double>(fs["principal_point"][1]) == Approx(kPrincipalPoint.y));
    CHECK(static_cast<double>(fs["r_vl"]) == Approx(rvl).epsilon(0.003));
    CHECK(fs["hyper_focal"].empty());
    const cv::FileNode lines = fs["lines"];
    REQUIRE(lines.isSeq());
    REQUIRE(lines.size() >= 5u);
    for (const cv::FileNode& l : lines) {
        REQUIRE(l["normal"].size() == 3);
        const cv::Vec3d n(l["normal"][0], l["normal"][1], l["normal"][2]);
        CHECK(cv::norm(n) == Approx(1).epsilon(1e-6));
        CHECK(static_cast<int>(l["inliers"]) >= 30);
        CHECK(static_cast<int>(l["inlier_points"].size()) == 2 * static_cast<int>(l["inliers"]));
        CHECK(static_cast<double>(l["r_vl"]) > 0);
    }
    const cv::Mat overlay = cv::imread(dir + "/overlay.png", cv::IMREAD_UNCHANGED);
    CHECK(overlay.size() == kSize);
    CHECK(overlay.channels() == 3);

    // Same seed, same file; without --principal-point it is estimated (the image is rendered
    // with the image centre as its principal point).
    const auto again =
        runOmnicalib({"detect", dir + "/img.png", "--model", "equiangular", "--principal-point",
                      pp(), "-o", dir + "/again.yaml", "--inlier-points"});
    REQUIRE(again.exitCode == 0);
    std::string a = readText(dir + "/out.yaml"), b = readText(dir + "/again.yaml");
    a.erase(0, a.find("model:"));
    b.erase(0, b.find("model:"));
    CHECK(a == b);
    const auto centre = runOmnicalib(
        {"detect", dir + "/img.png", "--model", "equiangular", "-o", dir + "/centre.yaml"});
    REQUIRE(centre.exitCode == 0);
    cv::FileStorage fc(dir + "/centre.yaml", cv::FileStorage::READ);
    CHECK(static_cast<double>(fc["principal_point"][0]) ==
          Approx((kSize.width - 1) / 2.0).margin(2.0));
    CHECK(static_cast<double>(fc["principal_point"][1]) ==
          Approx((kSize.height - 1) / 2.0).margin(2.0));
    CHECK(static_cast<std::string>(fc["principal_point_status"]) != "given");
}

TEST_CASE("omnicalib detect: hyper with its focal, solvers and a params file", "[cli][detector]") {
    if (omnilines_test::omnicalibPath().empty()) OMNILINES_SKIP("no omnicalib in this build");
    double rvl = 0;
    const std::string dir = sceneDir("cli_detect_hyper", MODEL_HYPER, &rvl, 300);
    {
        std::ofstream params(dir + "/params.yaml");
        params << "%YAML:1.0\n---\nthresholdPx: 1.2\nminInliers: 25\n";
    }
    const auto r =
        runOmnicalib({"detect", dir + "/img.png", "--model", "hyper", "--hyper-focal", "300",
                      "--principal-point", pp(), "--solver", "3pt", "--seed", "7", "--params",
                      dir + "/params.yaml", "--threads", "2", "-o", dir + "/out.yaml"});
    INFO(r.err);
    REQUIRE(r.exitCode == 0);
    cv::FileStorage fs(dir + "/out.yaml", cv::FileStorage::READ);
    CHECK(static_cast<double>(fs["hyper_focal"]) == 300);
    CHECK(static_cast<double>(fs["r_vl"]) == Approx(rvl).epsilon(0.005));
    CHECK(static_cast<int>(fs["seed"]) == 7);
    CHECK(static_cast<std::string>(fs["solver"]) == "3pt");
}

TEST_CASE("omnicalib detect: bad input exits 2 with one line and leaves no file",
          "[cli][detector]") {
    if (omnilines_test::omnicalibPath().empty()) OMNILINES_SKIP("no omnicalib in this build");
    const std::string dir = sceneDir("cli_detect_bad", MODEL_PARA, nullptr);
    omnilines_test::writeFile(dir + "/empty.png", "");
    omnilines_test::writeFile(dir + "/text.png", "this is not an image\n");
    REQUIRE(cv::imwrite(dir + "/smallmask.png", cv::Mat(10, 10, CV_8UC1, cv::Scalar(255))));
    const std::string img = dir + "/img.png", out = dir + "/out.yaml";
    struct Case {
        std::vector<std::string> args;
        std::string mention;
    };
    const std::vector<Case> cases = {
        {{"detect", dir + "/missing.png", "--model", "para", "-o", out}, "missing.png"},
        {{"detect", dir + "/empty.png", "--model", "para", "-o", out}, "empty"},
        {{"detect", dir + "/text.png", "--model", "para", "-o", out}, "text.png"},
        {{"detect", dir, "--model", "para", "-o", out}, "directory"},
        {{"detect", img, "--model", "fisheye", "-o", out}, "fisheye"},
        {{"detect", img, "--model", "perspective", "-o", out}, "perspective"},
        {{"detect", img, "--model", "para", "--principal-point", "nan,3", "-o", out},
         "--principal-point"},
        {{"detect", img, "--model", "para", "--principal-point", "600,100", "-o", out}, "outside"},
        {{"detect", img, "--model", "hyper", "--hyper-focal", "0", "-o", out}, "--hyper-focal"},
        {{"detect", img, "--model", "hyper", "--hyper-focal", "nan", "-o", out}, "--hyper-focal"},
        {{"detect", img, "--model", "para", "--solver", "4pt", "-o", out}, "4pt"},
        {{"detect", img, "--model", "para", "--mask", dir + "/nomask.png", "-o", out},
         "nomask.png"},
        {{"detect", img, "--model", "para", "--mask", dir + "/smallmask.png", "-o", out}, "--mask"},
        {{"detect", img, "--model", "para", "--params", dir + "/noparams.yaml", "-o", out},
         "noparams.yaml"},
        {{"detect", img, "--model", "para", "-o", dir + "/out.txt"}, "-o"},
        {{"detect", img, "--model", "para", "-o", dir + "/nofolder/out.yaml"}, "nofolder"},
        {{"detect", img, "--model", "para", "-o", out, "--overlay", dir + "/ov.xyz"}, "--overlay"},
        {{"detect", img, "--model", "para", "-o", img}, "-o"},
        {{"detect", img, "--model", "para"}, "output"},
    };
    for (const Case& c : cases) {
        std::string joined;
        for (const auto& a : c.args) joined += a + " ";
        INFO("omnicalib " << joined);
        const auto r = runOmnicalib(c.args);
        INFO("stderr: " << r.err);
        CHECK(r.signal == 0);
        CHECK(r.exitCode == 2);
        CHECK(r.errLines() == 1);
        CHECK(r.err.find(c.mention) != std::string::npos);
        CHECK_FALSE(pathExists(out));
    }
    // The input image is never touched.
    CHECK(!cv::imread(img).empty());
}

TEST_CASE("omnicalib detect: no line-image exits 1 and keeps an older result", "[cli][detector]") {
    if (omnilines_test::omnicalibPath().empty()) OMNILINES_SKIP("no omnicalib in this build");
    const std::string dir = omnilines_test::scratchDir("cli_detect_none");
    REQUIRE(cv::imwrite(dir + "/flat.png", cv::Mat(kSize, CV_8UC1, cv::Scalar(120))));
    omnilines_test::writeFile(dir + "/out.yaml", "stale\n");
    omnilines_test::writeFile(dir + "/ov.png", "stale\n");
    const auto r = runOmnicalib({"detect", dir + "/flat.png", "--model", "equiangular", "-o",
                                 dir + "/out.yaml", "--overlay", dir + "/ov.png"});
    CHECK(r.exitCode == 1);
    CHECK(r.errLines() == 1);
    CHECK(r.err.find("no line-image") != std::string::npos);
    CHECK(readText(dir + "/out.yaml") == "stale\n");
    CHECK(readText(dir + "/ov.png") == "stale\n");
    CHECK(listDir(dir).size() == 3u);  // no temporary left
}
