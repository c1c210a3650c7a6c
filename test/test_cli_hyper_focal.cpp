// SPDX-License-Identifier: Apache-2.0
// CLI: omnicalib detect --model hyper without --hyper-focal (issue 16): the focal of a rendered
// hyperbolic-mirror corridor estimated from its line-images, written to hyper_focal_fit, and a
// batch, which has one f for every image, still refused without it.
#include <catch2/catch.hpp>
#include <cmath>
#include <opencv2/core.hpp>

#include "cli_runner.hpp"
#include "test_support.hpp"

using omnilines_test::runOmnicalib;

TEST_CASE("omnicalib detect --model hyper estimates the focal when it is not given",
          "[cli][hyper_focal]") {
    if (omnilines_test::omnicalibPath().empty()) OMNILINES_SKIP("no omnicalib in this build");
    const std::string dir = omnilines_test::scratchDir("cli_hyper_focal");
    const auto render =
        runOmnicalib({"simulate", "render", "--model", "hyper", "--rvl", "400", "--hyper-focal",
                      "400", "--sampling", "adaptive", "-o", dir + "/img.png"});
    INFO(render.err);
    REQUIRE(render.exitCode == 0);
    const auto r = runOmnicalib({"detect", dir + "/img.png", "--model", "hyper",
                                 "--principal-point", "512,384", "-o", dir + "/out.yaml"});
    INFO(r.out << r.err);
    REQUIRE(r.exitCode == 0);
    CHECK(r.out.find("hyper focal estimated") != std::string::npos);
    cv::FileStorage fs(dir + "/out.yaml", cv::FileStorage::READ);
    const double f = static_cast<double>(fs["hyper_focal"]);
    const cv::FileNode fit = fs["hyper_focal_fit"];
    REQUIRE(fit.isMap());
    // Measured: f 400.6 px (sd 4.3), r_vl 399.80 (-0.05 %).
    CHECK(std::abs(f / 400 - 1) < 0.02);
    CHECK(static_cast<double>(fit["hyper_focal"]) == Approx(f));
    const double sd = static_cast<double>(fit["hyper_focal_sigma"]);
    CHECK(sd > 0);
    CHECK(std::abs(f - 400) < 4 * sd);
    CHECK(static_cast<int>(fit["determined"]) == 1);
    CHECK(std::abs(static_cast<double>(fs["r_vl"]) / 400 - 1) < 3e-3);

    // A batch shares one f: it still needs --hyper-focal.
    const auto batch = runOmnicalib(
        {"detect", dir + "/img.png", dir + "/img.png", "--model", "hyper", "-o", dir + "/batch"});
    CHECK(batch.exitCode == 2);
    CHECK(batch.err.find("--hyper-focal") != std::string::npos);
}

TEST_CASE("omnicalib calibrate-images --model hyper estimates the focal from all the images",
          "[cli][hyper_focal]") {
    if (omnilines_test::omnicalibPath().empty()) OMNILINES_SKIP("no omnicalib in this build");
    const std::string dir = omnilines_test::scratchDir("cli_hyper_focal_images");
    std::vector<std::string> args = {"calibrate-images"};
    for (const char* seed : {"1", "2"}) {
        const std::string image = dir + "/img" + seed + ".png";
        const auto render =
            runOmnicalib({"simulate", "render", "--model", "hyper", "--rvl", "400", "--hyper-focal",
                          "600", "--seed", seed, "--sampling", "adaptive", "-o", image});
        INFO(render.err);
        REQUIRE(render.exitCode == 0);
        args.push_back(image);
    }
    for (const char* a : {"--model", "hyper", "--principal-point", "512,384", "-o"})
        args.push_back(a);
    args.push_back(dir + "/calib.yaml");
    const auto r = runOmnicalib(args);
    INFO(r.out << r.err);
    REQUIRE(r.exitCode == 0);
    cv::FileStorage fs(dir + "/calib.yaml", cv::FileStorage::READ);
    // Measured with three poses: f 599.2 px (sd 4.4) for a truth of 600.
    const double f = static_cast<double>(fs["hyper_focal"]);
    CHECK(std::abs(f / 600 - 1) < 0.03);
    REQUIRE(fs["hyper_focal_fit"].isMap());
    CHECK(static_cast<int>(fs["hyper_focal_fit"]["determined"]) == 1);
    CHECK(std::abs(static_cast<double>(fs["r_vl"]) / 400 - 1) < 3e-3);
}
