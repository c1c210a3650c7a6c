// SPDX-License-Identifier: Apache-2.0
// CLI: --distortion of simulate and detect (issue 16): a rendered distorted corridor, its terms
// recovered by detect --distortion 2 and carried by the result file into export; bad values of
// the option are refused with exit 2.
#include <catch2/catch.hpp>
#include <cmath>
#include <opencv2/core.hpp>

#include "cli_runner.hpp"
#include "test_support.hpp"

using omnilines_test::runOmnicalib;

namespace {

std::vector<double> listOf(const cv::FileNode& node) {
    std::vector<double> out;
    for (const cv::FileNode& n : node) out.push_back(static_cast<double>(n));
    return out;
}

}  // namespace

TEST_CASE("omnicalib detect --distortion recovers rendered terms", "[cli][distortion]") {
    if (omnilines_test::omnicalibPath().empty()) OMNILINES_SKIP("no omnicalib in this build");
    const std::string dir = omnilines_test::scratchDir("cli_distortion");
    // Equiangular, r_vl 400, d = (0.1, -0.03): the profile moves by 9 px; a pose 5 deg off the
    // corridor's axis (--seed 1), whose long wall lines carry the curvature.
    const auto render = runOmnicalib({"simulate", "render", "--model", "equiangular", "--rvl",
                                      "400", "--distortion", "0.1,-0.03", "--seed", "1", "-o",
                                      dir + "/img.png", "--truth", dir + "/truth.yaml"});
    INFO(render.err);
    REQUIRE(render.exitCode == 0);
    cv::FileStorage truth(dir + "/truth.yaml", cv::FileStorage::READ);
    CHECK(listOf(truth["distortion"]).size() == 2);

    const auto r = runOmnicalib({"detect", dir + "/img.png", "--model", "equiangular",
                                 "--distortion", "2", "-o", dir + "/out.yaml"});
    INFO(r.err);
    REQUIRE(r.exitCode == 0);
    CHECK(r.out.find("distortion: 2 terms") != std::string::npos);
    cv::FileStorage fs(dir + "/out.yaml", cv::FileStorage::READ);
    const std::vector<double> d = listOf(fs["distortion"]);
    REQUIRE(d.size() == 2);
    // Measured: d = (0.0946, -0.0286), r_vl 400.03 (+0.007 %), the point 0.03 px off.
    CHECK(std::abs(d[0] - 0.1) < 0.02);
    CHECK(std::abs(d[1] + 0.03) < 0.01);
    CHECK(std::abs(static_cast<double>(fs["r_vl"]) / 400 - 1) < 2e-3);
    const std::vector<double> pp = listOf(fs["principal_point"]);
    CHECK(std::hypot(pp[0] - 512, pp[1] - 384) < 0.5);
    CHECK(static_cast<int>(fs["distortion_fit"]["terms"]) == 2);
    CHECK(static_cast<double>(fs["distortion_fit"]["rms_fitted_px"]) <
          static_cast<double>(fs["distortion_fit"]["rms_ideal_px"]));

    // The terms travel with the calibration: export fits the distorted profile (not exact).
    const auto e = runOmnicalib(
        {"export", dir + "/out.yaml", "--to", "opencv-fisheye", "-o", dir + "/kb.yaml"});
    INFO(e.err);
    REQUIRE(e.exitCode == 0);
    cv::FileStorage kb(dir + "/kb.yaml", cv::FileStorage::READ);
    CHECK(static_cast<int>(kb["exact"]) == 0);
}

TEST_CASE("omnicalib --distortion refuses bad values", "[cli][distortion]") {
    if (omnilines_test::omnicalibPath().empty()) OMNILINES_SKIP("no omnicalib in this build");
    const std::string dir = omnilines_test::scratchDir("cli_distortion_bad");
    for (const char* bad : {"4", "-1", "two", "1.5", ""}) {
        const auto r = runOmnicalib({"detect", dir + "/none.png", "--model", "equiangular",
                                     "--distortion", bad, "-o", dir + "/out.yaml"});
        INFO(bad << ": " << r.err);
        CHECK(r.exitCode == 2);
    }
    const auto r = runOmnicalib({"detect", dir + "/none.png", "--model", "equiangular",
                                 "--distortion", "7", "-o", dir + "/out.yaml"});
    CHECK(r.err.find("--distortion must be none, auto or a number of terms 0..3") !=
          std::string::npos);
    for (const char* bad : {"-1.5", "0.1,0.1,0.1,0.1", "x"}) {
        const auto s = runOmnicalib({"simulate", "render", "--model", "equiangular", "--distortion",
                                     bad, "-o", dir + "/img.png"});
        INFO(bad << ": " << s.err);
        CHECK(s.exitCode == 2);
        CHECK(s.err.find("--distortion") != std::string::npos);
    }
    const auto p = runOmnicalib({"simulate", "render", "--model", "perspective", "--distortion",
                                 "0.1", "-o", dir + "/img.png"});
    CHECK(p.exitCode == 2);
}

TEST_CASE("omnicalib video --distortion fits once and detects every frame with the terms",
          "[cli][distortion][video]") {
    if (omnilines_test::omnicalibPath().empty()) OMNILINES_SKIP("no omnicalib in this build");
    const std::string dir = omnilines_test::scratchDir("cli_distortion_video");
    const auto seq =
        runOmnicalib({"simulate", "sequence", "--model", "equiangular", "--rvl", "400",
                      "--distortion", "0.1,-0.03", "--frames", "4", "--seed", "1", "-o", dir});
    INFO(seq.err);
    REQUIRE(seq.exitCode == 0);
    std::string csv[2];
    for (int threads : {1, 2}) {
        const std::string out = dir + "/rows" + std::to_string(threads) + ".csv";
        const std::string summary = dir + "/summary" + std::to_string(threads) + ".yaml";
        const auto r = runOmnicalib({"video", dir + "/frames/%04d.png", "--model", "equiangular",
                                     "--distortion", "2", "--threads", std::to_string(threads),
                                     "-o", out, "--summary", summary});
        INFO(r.err);
        REQUIRE(r.exitCode == 0);
        csv[threads - 1] = omnilines_test::readFile(out);
        cv::FileStorage fs(summary, cv::FileStorage::READ);
        const std::vector<double> d = listOf(fs["distortion"]);
        REQUIRE(d.size() == 2);
        CHECK(static_cast<int>(fs["distortion_frame"]) == 0);
        // Every frame detected with the fitted camera: r_vl within 0.5 % of the truth.
        CHECK(std::abs(static_cast<double>(fs["r_vl_median"]) / 400 - 1) < 5e-3);
        CHECK(static_cast<int>(fs["frames_ok"]) == 4);
    }
    CHECK(csv[0] == csv[1]);  // the same rows for any --threads
}

TEST_CASE("omnicalib detect --model auto --distortion compares the families with their terms",
          "[cli][distortion]") {
    if (omnilines_test::omnicalibPath().empty()) OMNILINES_SKIP("no omnicalib in this build");
    const std::string dir = omnilines_test::scratchDir("cli_distortion_auto_model");
    const auto render =
        runOmnicalib({"simulate", "render", "--model", "equisolid", "--rvl", "400", "--distortion",
                      "0.05", "--sampling", "adaptive", "-o", dir + "/img.png"});
    INFO(render.err);
    REQUIRE(render.exitCode == 0);
    const auto r = runOmnicalib({"detect", dir + "/img.png", "--model", "auto", "--distortion",
                                 "auto", "--principal-point", "512,384", "-o", dir + "/out.yaml"});
    INFO(r.out << r.err);
    REQUIRE(r.exitCode == 0);
    CHECK(r.out.find("model with distortion:") != std::string::npos);
    cv::FileStorage fs(dir + "/out.yaml", cv::FileStorage::READ);
    const cv::FileNode c = fs["model_selection_distortion"];
    REQUIRE(c.isMap());
    // The family kept is the ideal comparison's; every candidate carries its score and terms.
    CHECK(static_cast<std::string>(c["family"]) ==
          static_cast<std::string>(fs["model_selection"]["family"]));
    CHECK(static_cast<std::string>(fs["model"]) == static_cast<std::string>(c["family"]));
    REQUIRE(c["candidates"].size() >= 2);
    double best = 1e30;
    for (const cv::FileNode& k : c["candidates"]) {
        CHECK(static_cast<double>(k["score"]) > 0);
        CHECK(static_cast<int>(k["terms"]) >= 0);
        best = std::min(best, static_cast<double>(k["score"]));
    }
    CHECK(static_cast<double>(c["best_fit_score"]) == Approx(best));
}
