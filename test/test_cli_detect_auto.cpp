// SPDX-License-Identifier: Apache-2.0
// CLI: omnicalib detect without --principal-point (estimated, principal_point_status) and with
// --model auto (model_selection), and their bad input.
#include <catch2/catch.hpp>
#include <cmath>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/omnilines/synthetic_scene.hpp>

#include "cli_runner.hpp"
#include "test_support.hpp"

using namespace cv::omnilines;
using omnilines_test::pathExists;
using omnilines_test::runOmnicalib;

namespace {

const cv::Size kSize(640, 480);
//! The true principal point, 11.7 px off the image centre.
const cv::Point2d kTruePoint(319.5 + 9, 239.5 - 7);

//! A scratch folder holding a rendered corridor image "img.png" of @p model.
std::string sceneDir(const std::string& name, int model) {
    const std::string dir = omnilines_test::scratchDir(name);
    const CameraModel camera(model, 250, kTruePoint, model == MODEL_HYPER ? 250 : 0);
    const Scene scene = Scene::corridor();
    RenderParams rp;
    rp.adaptive = true;
    rp.maxElevationDegrees = 105;
    const SyntheticImage img = renderSyntheticImage(
        camera, kSize, scene, presetPose(scene, VIEW_CORRIDOR).perturbed(scene, 2.0, 0.1, 17), rp);
    REQUIRE(cv::imwrite(dir + "/img.png", img.image));
    return dir;
}

cv::Point2d pointOf(const cv::FileNode& n) {
    return cv::Point2d(static_cast<double>(n[0]), static_cast<double>(n[1]));
}

}  // namespace

TEST_CASE("omnicalib detect estimates the principal point without --principal-point",
          "[cli][detector][principal_point]") {
    if (omnilines_test::omnicalibPath().empty()) OMNILINES_SKIP("no omnicalib in this build");
    const std::string dir = sceneDir("cli_detect_pp", MODEL_EQUIANGULAR);
    const auto r = runOmnicalib(
        {"detect", dir + "/img.png", "--model", "equiangular", "-o", dir + "/est.yaml"});
    INFO(r.err);
    REQUIRE(r.exitCode == 0);
    cv::FileStorage fs(dir + "/est.yaml", cv::FileStorage::READ);
    CHECK(static_cast<std::string>(fs["principal_point_status"]) == "estimated");
    const cv::Point2d pp = pointOf(fs["principal_point"]);
    INFO("estimated " << pp);
    CHECK(cv::norm(pp - kTruePoint) < 2.0);  // measured 0.13 px
    CHECK(r.out.find(") estimated (sd ") != std::string::npos);
    CHECK(static_cast<double>(fs["r_vl"]) == Approx(250).epsilon(0.01));
    // The rendered field of view ends inside the frame: its rim circle is the start.
    CHECK(static_cast<std::string>(fs["principal_point_start_name"]) == "valid_area_circle");
    CHECK(cv::norm(pointOf(fs["principal_point_start"]) - kTruePoint) < 1.0);  // measured 0.2
    // Fused with the border's centre: the deviation is below the border's own, 0.3 % of the
    // shorter side (1.44 px), and above the floor-free line estimate's (measured 1.15 px).
    CHECK(static_cast<double>(fs["principal_point_sd"]) < 0.003 * 480);
    CHECK(static_cast<int>(fs["principal_point_border_prior"]) == 1);
    CHECK(fs["model_selection"].empty());

    // Given: kept as it is, and said so.
    const auto g = runOmnicalib({"detect", dir + "/img.png", "--model", "equiangular",
                                 "--principal-point", "328.5,232.5", "-o", dir + "/given.yaml"});
    REQUIRE(g.exitCode == 0);
    cv::FileStorage fg(dir + "/given.yaml", cv::FileStorage::READ);
    CHECK(static_cast<std::string>(fg["principal_point_status"]) == "given");
    CHECK(pointOf(fg["principal_point"]) == kTruePoint);
    CHECK(fg["principal_point_start"].empty());

    // A small window of the image: the line-images do not fix the point.
    cv::Mat mask(kSize, CV_8UC1, cv::Scalar(0));
    cv::rectangle(mask, cv::Rect(420, 60, 110, 110), cv::Scalar(255), -1);
    REQUIRE(cv::imwrite(dir + "/window.png", mask));
    const auto w = runOmnicalib({"detect", dir + "/img.png", "--model", "equiangular", "--mask",
                                 dir + "/window.png", "-o", dir + "/window.yaml"});
    INFO(w.err);
    if (w.exitCode == 0) {
        cv::FileStorage fw(dir + "/window.yaml", cv::FileStorage::READ);
        CHECK(static_cast<std::string>(fw["principal_point_status"]) == "ill_conditioned");
        CHECK_FALSE(static_cast<std::string>(fw["principal_point_note"]).empty());
        CHECK(pointOf(fw["principal_point"]) == pointOf(fw["principal_point_start"]));
        // The summary line says so too (issue 14, item 5).
        CHECK(w.out.find("ill-conditioned") != std::string::npos);
    } else {
        CHECK(w.exitCode == 1);  // nothing found at all is "could not be done"
    }
}

TEST_CASE("omnicalib detect --model auto picks the family and reports the runner-up",
          "[cli][detector][model_selection]") {
    if (omnilines_test::omnicalibPath().empty()) OMNILINES_SKIP("no omnicalib in this build");
    const std::string dir = sceneDir("cli_detect_auto", MODEL_EQUIANGULAR);
    const auto r = runOmnicalib({"detect", dir + "/img.png", "--model", "auto", "--principal-point",
                                 "328.5,232.5", "-o", dir + "/auto.yaml"});
    INFO(r.err);
    REQUIRE(r.exitCode == 0);
    cv::FileStorage fs(dir + "/auto.yaml", cv::FileStorage::READ);
    CHECK(static_cast<std::string>(fs["model"]) == "equiangular");
    const cv::FileNode sel = fs["model_selection"];
    REQUIRE(sel.isMap());
    CHECK(static_cast<std::string>(sel["family"]) == "equiangular");
    const std::string runnerUp = sel["runner_up"];
    CHECK_FALSE(runnerUp.empty());
    CHECK(runnerUp != "equiangular");
    CHECK(static_cast<double>(sel["score"]) < static_cast<double>(sel["runner_up_score"]));
    const cv::FileNode scores = sel["scores"];
    CHECK(scores.size() == 4);  // no hyper without --hyper-focal
    CHECK(scores["hyper"].empty());
    CHECK(static_cast<double>(scores["equiangular"]) == Approx(static_cast<double>(sel["score"])));
    CHECK(static_cast<std::string>(fs["principal_point_status"]) == "given");

    // With --hyper-focal the hyper model is a candidate too; the point is estimated.
    const auto h = runOmnicalib({"detect", dir + "/img.png", "--model", "auto", "--hyper-focal",
                                 "250", "-o", dir + "/auto_hyper.yaml"});
    INFO(h.err);
    REQUIRE(h.exitCode == 0);
    cv::FileStorage fh(dir + "/auto_hyper.yaml", cv::FileStorage::READ);
    CHECK(fh["model_selection"]["scores"].size() == 5);
    CHECK_FALSE(fh["model_selection"]["scores"]["hyper"].empty());
    // The chosen family has the lowest score. (Which one it is in this small, nearly
    // equiangular-equisolid-ambiguous view depends on the estimated points: equisolid, 2.5 px
    // off, scores better than equiangular at the true point; see
    // doc/principal-point-and-model.md.)
    std::string lowest;
    double lowestScore = 1e300;
    for (const cv::FileNode& n : fh["model_selection"]["scores"])
        if (static_cast<double>(n) < lowestScore) {
            lowestScore = static_cast<double>(n);
            lowest = n.name();
        }
    CHECK(static_cast<std::string>(fh["model_selection"]["family"]) == lowest);
    CHECK(static_cast<std::string>(fh["principal_point_status"]) == "estimated");
}

TEST_CASE("omnicalib detect --model auto: bad input and images without lines",
          "[cli][detector][model_selection]") {
    if (omnilines_test::omnicalibPath().empty()) OMNILINES_SKIP("no omnicalib in this build");
    const std::string dir = omnilines_test::scratchDir("cli_detect_auto_bad");
    REQUIRE(cv::imwrite(dir + "/grey.png", cv::Mat(kSize, CV_8UC1, cv::Scalar(90))));
    const std::string img = dir + "/grey.png", out = dir + "/out.yaml";
    struct Case {
        std::vector<std::string> args;
        int code;
        std::string mention;
    };
    const std::vector<Case> cases = {
        {{"detect", img, "--model", "automatic", "-o", out}, 2, "automatic"},
        {{"detect", img, "--model", "auto", "--hyper-focal", "0", "-o", out}, 2, "--hyper-focal"},
        {{"detect", img, "--model", "auto", "--principal-point", "900,1", "-o", out}, 2, "outside"},
        {{"detect", img, "--model", "auto", "-o", out}, 1, "no line-image"},
        {{"detect", img, "--model", "equisolid", "-o", out}, 1, "no line-image"},
    };
    for (const Case& c : cases) {
        std::string joined;
        for (const auto& a : c.args) joined += a + " ";
        INFO("omnicalib " << joined << "\nstderr: ");
        const auto r = runOmnicalib(c.args);
        INFO(r.err);
        CHECK(r.signal == 0);
        CHECK(r.exitCode == c.code);
        CHECK(r.errLines() == 1);
        CHECK(r.err.find(c.mention) != std::string::npos);
        CHECK_FALSE(pathExists(out));
    }
}
